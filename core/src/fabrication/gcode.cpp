#include <skinscreen/fabrication/gcode.h>

#include <skinscreen/common/numbers.h>
#include <skinscreen/fabrication/gcodeinterpreter.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

namespace skinscreen {
namespace {

} // namespace

std::string formatMm(double v) {
    char buf[32];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, std::abs(v) < 5e-4 ? 0.0 : v, std::chars_format::fixed, 3);
    if (ec != std::errc()) return "0";
    char* e = end;
    while (e > buf && e[-1] == '0') --e;
    if (e > buf && e[-1] == '.') --e;
    return std::string(buf, e);
}

std::string formatSeconds(double v) { return formatFixed(v, 2); }

std::vector<std::string> gcodeCommentLines(std::string_view text, std::size_t maxLine) {
    const std::size_t width = std::max<std::size_t>(maxLine, 3) - 2; // the parentheses
    std::vector<std::string> words;
    std::string word;
    for (char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '(' || c == ')' || c == ';' || u < 33 || u > 126) {
            if (c == ';') word += ','; // a clause break reads on; ';' could end a line for some readers
            if (!word.empty()) words.push_back(std::move(word)), word.clear();
        } else {
            word += c;
        }
    }
    if (!word.empty()) words.push_back(std::move(word));
    std::vector<std::string> lines;
    std::string line;
    for (std::string& w : words) {
        while (w.size() > width) { // longer than a line: split it
            if (!line.empty()) lines.push_back("(" + line + ")"), line.clear();
            lines.push_back("(" + w.substr(0, width) + ")");
            w.erase(0, width);
        }
        if (w.empty()) continue;
        if (!line.empty() && line.size() + 1 + w.size() > width) lines.push_back("(" + line + ")"), line.clear();
        line += (line.empty() ? "" : " ") + w;
    }
    if (!line.empty()) lines.push_back("(" + line + ")");
    return lines;
}

namespace {

std::string mm(double v) { return formatMm(v); }
// A height written to the µm, rounded up: never below what was planned (the safe height over a
// height map is rarely a whole number of µm, and a travel a fraction of a µm below it is refused).
std::string mmUp(double v) { return formatMm(std::ceil(v * 1000.0 - 1e-6) / 1000.0); }
std::string secs(double v) { return formatSeconds(v); }

// Keeps a GRBL comment printable and inside the line buffer.
std::string commentSafe(std::string s, std::size_t max) {
    for (char& c : s)
        if (c == '(' || c == ')' || c == ';' || static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = ' ';
    if (s.size() > max) s.resize(max);
    return s;
}

} // namespace

InkProgram gcodeForInk(const InkToolpath& path, const MachineProfile& profile, const HeightMap* hm,
                       const std::string& previousInk) {
    InkProgram prog;
    auto& g = prog.lines;
    const double safeZ = (hm ? hm->maxZ() : 0.0) + profile.safeHeightMm;
    prog.operatorMessage = (previousInk.empty() ? std::string() : "Wipe off the surplus " + previousInk +
                                                                      " ink (solvent, then degrease). ") +
                           "Cover the skin with a thin, even film of " + path.inkName + " ink, then continue.";
    g.push_back("(Skin-Screen Studio: ink " + commentSafe(path.inkId + " " + path.inkName, 40) + ")");
    g.push_back("G21 G90 G94");
    g.push_back("M5");
    g.push_back("G0 Z" + mmUp(safeZ));
    g.push_back("M0 (MSG," + commentSafe((previousInk.empty() ? "" : "clean " + previousInk + ", ") + "apply " + path.inkId + " ink", 50) + ")");
    int motion = 0; // 0 G0, 1 G1
    std::string sx, sy, sz = mmUp(safeZ); // the last written coordinates, as written
    double feed = -1;
    bool gun = false;
    for (const Move& m : path.moves) {
        switch (m.kind) {
        case MoveKind::GunOn:
            if (!gun) {
                g.push_back("M3 S" + std::to_string(profile.gunSpindleS));
                if (profile.gunSpinUpS > 0) g.push_back("G4 P" + secs(profile.gunSpinUpS));
                gun = true;
            }
            continue;
        case MoveKind::GunOff:
            if (gun) g.push_back("M5");
            gun = false;
            continue;
        case MoveKind::Dwell:
            g.push_back("G4 P" + secs(m.seconds));
            continue;
        case MoveKind::Pause:
            g.push_back("M0");
            continue;
        default: break;
        }
        const bool rapid = m.kind == MoveKind::Travel;
        std::string line;
        if (rapid != (motion == 0)) line = rapid ? "G0" : "G1";
        motion = rapid ? 0 : 1;
        // Needle heights are written rounded up to the µm, never below what was planned.
        std::string X = mm(m.x), Y = mm(m.y), Z = mmUp(m.z);
        if (X != sx) line += (line.empty() ? "X" : " X") + X;
        if (Y != sy) line += (line.empty() ? "Y" : " Y") + Y;
        if (Z != sz) line += (line.empty() ? "Z" : " Z") + Z;
        if (!rapid && m.feed != feed) {
            line += (line.empty() ? "F" : " F") + formatFixed(m.feed, 0);
            feed = m.feed;
        }
        if (line.empty() || line == "G0" || line == "G1") continue; // no motion
        if (rapid && line.find_first_of("XY") != std::string::npos) prog.resumePoints.push_back(g.size());
        g.push_back(std::move(line));
        sx = std::move(X); sy = std::move(Y); sz = std::move(Z);
    }
    if (gun) g.push_back("M5");
    g.push_back("G0 Z" + mmUp(safeZ));
    return prog;
}

Result<GcodeLine> parseGrblLine(std::string_view line) {
    GcodeLine out;
    auto fail = [](const Message& m) { return makeError(ErrorCode::ParseError, m); };
    if (line.size() >= 80) return fail(SKS_MSG("longer than GRBL's 80-character line buffer"));
    std::string code;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (static_cast<unsigned char>(c) > 126 || (static_cast<unsigned char>(c) < 32 && c != '\t' && c != '\r'))
            return fail(SKS_MSG("a byte GRBL does not accept"));
        if (c == '(') {
            const std::size_t e = line.find(')', i);
            if (e == std::string_view::npos) return fail(SKS_MSG("a comment without ')'"));
            const std::string_view body = line.substr(i + 1, e - i - 1);
            if (body.size() >= 4 && (body.substr(0, 4) == "MSG," || body.substr(0, 4) == "msg,")) out.message = std::string(body.substr(4));
            i = e;
            continue;
        }
        if (c == ';') break;
        if (c == ' ' || c == '\t' || c == '\r') continue;
        code += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
    unsigned seen = 0; // one bit per letter
    int motionWords = 0;
    for (std::size_t i = 0; i < code.size();) {
        const char letter = code[i];
        if (letter < 'A' || letter > 'Z') return fail(SKS_MSG("expected a letter, found '%1'", letter));
        std::size_t j = i + 1;
        while (j < code.size() && (std::isdigit(static_cast<unsigned char>(code[j])) || code[j] == '.' || code[j] == '-' || code[j] == '+')) ++j;
        double v = 0;
        const char* b = code.data() + i + 1;
        const char* e = code.data() + j;
        if (b < e && *b == '+') ++b;
        auto [p, ec] = std::from_chars(b, e, v);
        if (j == i + 1 || ec != std::errc() || p != e || !std::isfinite(v))
            return fail(SKS_MSG("word %1 has no valid number", letter));
        static const std::string allowed = "GMXYZFSPN";
        if (allowed.find(letter) == std::string::npos) return fail(SKS_MSG("word %1 is not used by GRBL 1.1 here", letter));
        if (letter == 'G') {
            static const double gs[] = {0, 1, 4, 17, 21, 38.2, 54, 90, 91, 94};
            if (std::none_of(std::begin(gs), std::end(gs), [&](double x) { return std::abs(x - v) < 1e-9; }))
                return fail(SKS_MSG("G%1 is not a GRBL 1.1 command this program may use", std::string(code.substr(i + 1, j - i - 1))));
            if (v == 0 || v == 1 || std::abs(v - 38.2) < 1e-9) ++motionWords;
        } else if (letter == 'M') {
            // M2 and M30 end a program (the exported .nc ends with M2, issue 32).
            if (v != 0 && v != 2 && v != 3 && v != 5 && v != 30)
                return fail(SKS_MSG("M%1 is not expected", std::string(code.substr(i + 1, j - i - 1))));
            if (seen & (1u << ('M' - 'A'))) return fail(SKS_MSG("two M words on one line"));
            seen |= 1u << ('M' - 'A');
        } else {
            if (seen & (1u << (letter - 'A'))) return fail(SKS_MSG("word %1 repeated", letter));
            seen |= 1u << (letter - 'A');
        }
        if (motionWords > 1) return fail(SKS_MSG("two motion commands on one line"));
        out.words.emplace_back(letter, v);
        i = j;
    }
    out.empty = out.words.empty();
    return out;
}

Status checkProgram(const std::vector<std::string>& lines, const MachineProfile& profile, const HeightMap* hm,
                    double cartridgeOffsetMm) {
    GcodeInterpreter gi;
    const double safeZ = (hm ? hm->maxZ() : 0.0) + profile.safeHeightMm;
    auto surf = [&](double px, double py) { return hm ? hm->at(px, py) : 0.0; };
    for (std::size_t n = 0; n < lines.size(); ++n) {
        auto fail = [&](const Message& m) {
            return Status(makeError(ErrorCode::InvalidArgument, SKS_MSG("G-code line %1 '%2': %3", n + 1, lines[n], m)));
        };
        auto parsed = parseGrblLine(lines[n]);
        if (!parsed) return fail(parsed.error());
        for (auto [w, v] : parsed->words) {
            if (w == 'G' && v == 91) return fail(SKS_MSG("incremental mode is not used by Skin-Screen jobs"));
            if (w == 'G' && std::abs(v - 38.2) < 1e-9) return fail(SKS_MSG("probing belongs in a probe program, not a tattoo job"));
            if (w == 'F' && (!(v > 0) || v > profile.maxFeedMmPerMin + 1e-9)) return fail(SKS_MSG("feed above the profile's limit"));
        }
        const bool axisWords = std::any_of(parsed->words.begin(), parsed->words.end(),
                                           [](const auto& w) { return w.first == 'X' || w.first == 'Y' || w.first == 'Z'; });
        const bool dwellLine = std::any_of(parsed->words.begin(), parsed->words.end(),
                                           [](const auto& w) { return w.first == 'G' && w.second == 4; });
        if (axisWords && !dwellLine && (!gi.state().millimetres || !gi.state().absolute)) {
            // Before the units and mode of this line take effect, as the old check read it.
            bool mm = gi.state().millimetres, abs = gi.state().absolute;
            for (auto [w, v] : parsed->words) {
                if (w == 'G' && v == 21) mm = true;
                if (w == 'G' && v == 90) abs = true;
            }
            if (!mm || !abs) return fail(SKS_MSG("motion before G21 and G90"));
        }
        auto step = gi.execute(*parsed); // the line read once, for the policy above and the interpreter
        if (!step) return fail(step.error());
        const GcodeState& st = gi.state();
        if (st.gun && !(st.spindle > 0)) return fail(SKS_MSG("M3 without a gun speed (S)"));
        if (!step->motion()) continue;
        const double* from = step->from;
        const double* to = step->to;
        if (std::isnan(from[2]) && (std::isnan(to[2]) || step->movesXY()))
            return fail(SKS_MSG("the first move must raise the needle (G0 Z…) alone"));
        if (!std::isnan(to[0]) && (to[0] < -1e-9 || to[0] > profile.bedWidthMm + 1e-9)) return fail(SKS_MSG("X outside the bed"));
        if (!std::isnan(to[1]) && (to[1] < -1e-9 || to[1] > profile.bedHeightMm + 1e-9)) return fail(SKS_MSG("Y outside the bed"));
        if (to[2] > profile.maxZMm + 1e-9) return fail(SKS_MSG("Z above the machine's travel"));
        const bool rapid = step->kind == GcodeStep::Kind::Rapid;
        if (rapid && step->gun) return fail(SKS_MSG("travel (G0) with the gun on"));
        if (rapid && step->movesXY() && to[2] < safeZ - 1e-6) return fail(SKS_MSG("travel below the safe height"));
        if (!std::isnan(to[0]) && !std::isnan(to[1])) {
            // The tip along the move: at both ends (the tip and a flat surface are both linear
            // along a move), and over a height map every quarter of its grid spacing.
            const bool startKnown = !std::isnan(from[0]) && !std::isnan(from[1]);
            const double len = startKnown ? std::hypot(to[0] - from[0], to[1] - from[1]) : 0;
            const int samples = hm ? std::max(1, int(std::ceil(len / (0.25 * std::min(hm->dx, hm->dy))))) : 1;
            for (int s = 0; s <= samples; ++s) {
                const double t = double(s) / samples;
                const double px = startKnown ? from[0] + t * (to[0] - from[0]) : to[0];
                const double py = startKnown ? from[1] + t * (to[1] - from[1]) : to[1];
                const double pz = std::isnan(from[2]) ? to[2] : from[2] + t * (to[2] - from[2]);
                // 1 µm of slack: coordinates are written to the µm (a tenth of a machine step).
                const double tip = pz - cartridgeOffsetMm - surf(px, py);
                if (tip < profile.liftoff.minMm - 1e-3)
                    return fail(SKS_MSG("the needle would go below the minimum liftoff above the surface"));
                // With the gun on, an XY move either tattoos (the tip within the liftoff limits)
                // or hovers (at or above the hover height); only the short moves onto and off
                // the skin within a pixel's first or last machine steps pass in between.
                if (step->gun && step->movesXY() && startKnown && len > profile.skinTransitionMm() + 1e-6 &&
                    tip > profile.liftoff.maxMm + 5e-3 && tip < profile.hoverHeightMm - 1e-3) // higher is safer: slack for rounding
                    return fail(SKS_MSG("with the gun on, the needle moves between the largest liftoff and the hover height"));
            }
        }
    }
    if (gi.state().gun) return Status(makeError(ErrorCode::InvalidArgument, SKS_MSG("the program ends with the gun on")));
    return {};
}

} // namespace skinscreen
