#include <skinscreen/machine/grbl.h>

#include <skinscreen/common/numbers.h>
#include <skinscreen/common/text.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <map>

namespace skinscreen::grbl {
namespace {

bool toDouble(std::string_view s, double& v) {
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc() && p == s.data() + s.size() && std::isfinite(v);
}

bool toInt(std::string_view s, int& v) {
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc() && p == s.data() + s.size();
}

std::vector<std::string_view> split(std::string_view s, char sep) {
    std::vector<std::string_view> out;
    std::size_t pos = 0;
    for (;;) {
        const std::size_t e = s.find(sep, pos);
        out.push_back(s.substr(pos, e == std::string_view::npos ? std::string_view::npos : e - pos));
        if (e == std::string_view::npos) break;
        pos = e + 1;
    }
    return out;
}

std::optional<std::array<double, 3>> triple(std::string_view s) {
    const auto p = split(s, ',');
    if (p.size() < 3) return std::nullopt;
    std::array<double, 3> v{};
    for (int i = 0; i < 3; ++i)
        if (!toDouble(p[std::size_t(i)], v[std::size_t(i)])) return std::nullopt;
    return v;
}

} // namespace

std::string toString(MachineState s) {
    switch (s) {
    case MachineState::Disconnected: return "Disconnected";
    case MachineState::Unknown: return "Unknown";
    case MachineState::Idle: return "Idle";
    case MachineState::Run: return "Run";
    case MachineState::Hold: return "Hold";
    case MachineState::Jog: return "Jog";
    case MachineState::Alarm: return "Alarm";
    case MachineState::Door: return "Door";
    case MachineState::Check: return "Check";
    case MachineState::Home: return "Home";
    case MachineState::Sleep: return "Sleep";
    }
    return "Unknown";
}

std::optional<MachineState> parseMachineState(std::string_view n) {
    static const std::pair<const char*, MachineState> names[] = {
        {"Idle", MachineState::Idle}, {"Run", MachineState::Run}, {"Hold", MachineState::Hold},
        {"Jog", MachineState::Jog}, {"Alarm", MachineState::Alarm}, {"Door", MachineState::Door},
        {"Check", MachineState::Check}, {"Home", MachineState::Home}, {"Sleep", MachineState::Sleep}};
    for (auto [name, st] : names)
        if (n == name) return st;
    return std::nullopt;
}

std::string errorText(int code) {
    // GRBL 1.1 error codes (doc/csv/error_codes_en_US.csv of the GRBL repository).
    static const char* const texts[] = {
        nullptr,
        "G-code words consist of a letter and a value. Letter was not found.",
        "Numeric value format is not valid or missing an expected value.",
        "Grbl '$' system command was not recognized or supported.",
        "Negative value received for an expected positive value.",
        "Homing cycle is not enabled via settings.",
        "Minimum step pulse time must be greater than 3usec.",
        "EEPROM read failed. Reset and restored to default values.",
        "Grbl '$' command cannot be used unless Grbl is IDLE. Ensures smooth operation during a job.",
        "G-code locked out during alarm or jog state.",
        "Soft limits cannot be enabled without homing also enabled.",
        "Max characters per line exceeded. Line was not processed and executed.",
        "Grbl '$' setting value exceeds the maximum step rate supported.",
        "Safety door detected as opened and door state initiated.",
        "Build info or startup line exceeded EEPROM line length limit.",
        "Jog target exceeds machine travel. Command ignored.",
        "Jog command with no '=' or contains prohibited g-code.",
        "Laser mode requires PWM output.",
        nullptr,
        nullptr,
        "Unsupported or invalid g-code command found in block.",
        "More than one g-code command from same modal group found in block.",
        "Feed rate has not yet been set or is undefined.",
        "G-code command in block requires an integer value.",
        "Two G-code commands that both require the use of the XYZ axis words were detected in the block.",
        "A G-code word was repeated in the block.",
        "A G-code command implicitly or explicitly requires XYZ axis words in the block, but none were detected.",
        "N line number value is not within the valid range of 1 - 9,999,999.",
        "A G-code command was sent, but is missing some required P or L value words in the line.",
        "Grbl supports six work coordinate systems G54-G59. G59.1, G59.2, and G59.3 are not supported.",
        "The G53 G-code command requires either a G0 seek or G1 feed motion mode to be active.",
        "There are unused axis words in the block and G80 motion mode cancel is active.",
        "A G2 or G3 arc was commanded but there are no XYZ axis words in the selected plane to trace the arc.",
        "The motion command has an invalid target. G2, G3, and G38.2 generates this error, if the arc is impossible to generate or if the probe target is the current position.",
        "A G2 or G3 arc, traced with the radius definition, had a mathematical error when computing the arc geometry.",
        "A G2 or G3 arc, traced with the offset definition, is missing the IJK offset word in the selected plane to trace the arc.",
        "There are unused, leftover G-code words that aren't used by any command in the block.",
        "The G43.1 dynamic tool length offset command cannot apply an offset to an axis other than its configured axis.",
        "Tool number greater than max supported value."};
    if (code >= 1 && code < int(std::size(texts)) && texts[code]) return texts[code];
    return "Unknown GRBL error " + std::to_string(code) + ".";
}

std::string alarmText(int code) {
    static const char* const texts[] = {
        nullptr,
        "Hard limit triggered. Machine position is likely lost due to sudden and immediate halt. Re-homing is highly recommended.",
        "G-code motion target exceeds machine travel. Machine position safely retained. Alarm may be unlocked.",
        "Reset while in motion. Grbl cannot guarantee position. Lost steps are likely. Re-homing is highly recommended.",
        "Probe fail. The probe is not in the expected initial state before starting probe cycle.",
        "Probe fail. Probe did not contact the workpiece within the programmed travel.",
        "Homing fail. Reset during active homing cycle.",
        "Homing fail. Safety door was opened during active homing cycle.",
        "Homing fail. Cycle failed to clear limit switch when pulling off.",
        "Homing fail. Could not find limit switch within search distance.",
        "Homing fail. On dual axis machines, could not find the second limit switch for self-squaring."};
    if (code >= 1 && code < int(std::size(texts))) return texts[code];
    return "Unknown GRBL alarm " + std::to_string(code) + ".";
}

Reply parseReply(std::string_view line) {
    Reply r;
    r.text = std::string(line);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.remove_suffix(1);
    if (line == "ok") {
        r.kind = Reply::Kind::Ok;
        return r;
    }
    if (line.substr(0, 6) == "error:") {
        if (toInt(line.substr(6), r.code)) r.kind = Reply::Kind::Error;
        r.text = errorText(r.code);
        return r;
    }
    if (line.substr(0, 6) == "ALARM:") {
        if (toInt(line.substr(6), r.code)) r.kind = Reply::Kind::Alarm;
        r.text = alarmText(r.code);
        return r;
    }
    if (line.substr(0, 5) == "Grbl ") { // "Grbl 1.1h ['$' for help]"
        r.kind = Reply::Kind::Welcome;
        const std::size_t sp = line.find(' ', 5);
        r.text = std::string(line.substr(5, sp == std::string_view::npos ? std::string_view::npos : sp - 5));
        return r;
    }
    if (line.size() > 2 && line.front() == '<' && line.back() == '>') {
        const auto fields = split(line.substr(1, line.size() - 2), '|');
        const auto stateParts = split(fields[0], ':');
        const auto st = parseMachineState(stateParts[0]);
        if (!st) return r;
        r.kind = Reply::Kind::Status;
        StatusReport& s = r.status;
        s.state = *st;
        if (stateParts.size() > 1) {
            int sub = 0;
            if (toInt(stateParts[1], sub)) s.subState = sub;
        }
        for (std::size_t i = 1; i < fields.size(); ++i) {
            const std::string_view f = fields[i];
            const std::size_t c = f.find(':');
            if (c == std::string_view::npos) continue;
            const std::string_view key = f.substr(0, c), val = f.substr(c + 1);
            if (key == "MPos") s.mpos = triple(val);
            else if (key == "WPos") s.wpos = triple(val);
            else if (key == "WCO") s.wco = triple(val);
            else if (key == "Bf") {
                const auto p = split(val, ',');
                int a = 0, b = 0;
                if (p.size() == 2 && toInt(p[0], a) && toInt(p[1], b)) {
                    s.plannerBlocksFree = a;
                    s.rxBytesFree = b;
                }
            } else if (key == "FS") {
                const auto p = split(val, ',');
                double a = 0, b = 0;
                if (p.size() == 2 && toDouble(p[0], a) && toDouble(p[1], b)) {
                    s.feed = a;
                    s.spindle = b;
                }
            } else if (key == "F") {
                double a = 0;
                if (toDouble(val, a)) s.feed = a;
            } else if (key == "Ov") {
                const auto p = split(val, ',');
                std::array<int, 3> o{};
                if (p.size() == 3 && toInt(p[0], o[0]) && toInt(p[1], o[1]) && toInt(p[2], o[2])) s.overrides = o;
            } else if (key == "Pn") s.pins = std::string(val);
            else if (key == "Ln") {
                int n = 0;
                if (toInt(val, n)) s.lineNumber = n;
            } else if (key == "A") s.accessories = std::string(val);
        }
        // Fill the missing one of MPos/WPos from the work offset when known.
        if (s.mpos && s.wco && !s.wpos)
            s.wpos = std::array<double, 3>{(*s.mpos)[0] - (*s.wco)[0], (*s.mpos)[1] - (*s.wco)[1], (*s.mpos)[2] - (*s.wco)[2]};
        if (s.wpos && s.wco && !s.mpos)
            s.mpos = std::array<double, 3>{(*s.wpos)[0] + (*s.wco)[0], (*s.wpos)[1] + (*s.wco)[1], (*s.wpos)[2] + (*s.wco)[2]};
        return r;
    }
    if (line.size() > 2 && line.front() == '[' && line.back() == ']') {
        const std::string_view body = line.substr(1, line.size() - 2);
        if (body.substr(0, 4) == "MSG:") {
            r.kind = Reply::Kind::Message;
            r.text = std::string(body.substr(4));
        } else if (body.substr(0, 4) == "PRB:") {
            const auto p = split(body.substr(4), ':');
            if (auto t = triple(p[0])) {
                r.kind = Reply::Kind::Probe;
                r.probe = *t;
                r.probeOk = p.size() > 1 && p[1] == "1";
            }
        } else if (body.substr(0, 3) == "GC:") {
            r.kind = Reply::Kind::ParserState;
            r.text = std::string(body.substr(3));
        } else if (body.substr(0, 4) == "OPT:") {
            r.kind = Reply::Kind::BuildOption;
            const auto p = split(body.substr(4), ',');
            r.text = std::string(p[0]);
            if (p.size() >= 3) {
                int b = 0, x = 0;
                if (toInt(p[1], b) && toInt(p[2], x)) {
                    r.plannerBlocks = b;
                    r.rxBufferBytes = x;
                }
            }
        } else if (body.substr(0, 4) == "VER:") {
            r.kind = Reply::Kind::Version;
            r.text = std::string(body.substr(4));
        } else {
            r.kind = Reply::Kind::Feedback;
            r.text = std::string(body);
        }
        return r;
    }
    if (line.size() > 2 && line.front() == '$' && std::isdigit(static_cast<unsigned char>(line[1]))) {
        const std::size_t eq = line.find('=');
        int n = 0;
        double v = 0;
        if (eq != std::string_view::npos && toInt(line.substr(1, eq - 1), n) && toDouble(line.substr(eq + 1), v)) {
            r.kind = Reply::Kind::Setting;
            r.settingNumber = n;
            r.settingValue = v;
        }
        return r;
    }
    return r;
}

std::vector<std::string> LineSplitter::feed(std::string_view bytes) {
    std::vector<std::string> lines;
    for (char c : bytes) {
        if (c == '\n' || c == '\r') {
            if (!m_partial.empty()) lines.push_back(std::move(m_partial));
            m_partial.clear();
        } else if (static_cast<unsigned char>(c) >= 32 && static_cast<unsigned char>(c) < 127) {
            if (m_partial.size() < 256) m_partial += c;
            else ++m_garbage; // a line that never ends is noise
        } else {
            ++m_garbage;
        }
    }
    return lines;
}

std::string raiseLine(double zMm) { return "G0 Z" + formatFixed(zMm, 3); }

std::string jogLine(double dxMm, double dyMm, double dzMm, double feedMmPerMin) {
    return "$J=G21 G91 X" + formatFixed(dxMm, 3) + " Y" + formatFixed(dyMm, 3) + " Z" + formatFixed(dzMm, 3) + " F" +
           formatFixed(feedMmPerMin, 0);
}

bool writesEeprom(std::string_view line) {
    std::string u;
    for (char c : line)
        if (c != ' ') u += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (u.size() > 1 && u[0] == '$') {
        if (std::isdigit(static_cast<unsigned char>(u[1])) && u.find('=') != std::string::npos) return true;
        return u.rfind("$RST", 0) == 0 || u.rfind("$N", 0) == 0 || u.rfind("$I=", 0) == 0;
    }
    return u.find("G10L2") != std::string::npos || u.find("G10L20") != std::string::npos ||
           u.find("G28.1") != std::string::npos || u.find("G30.1") != std::string::npos;
}

void Streamer::enqueue(std::string line, long id) { m_queue.push_back({std::move(line), id}); }

std::optional<std::pair<std::string, long>> Streamer::next() {
    if (m_queue.empty() || m_eepromPending) return std::nullopt;
    const Item& it = m_queue.front();
    const int bytes = int(it.line.size()) + 1;
    const bool eeprom = writesEeprom(it.line);
    if (eeprom && !m_inFlight.empty()) return std::nullopt; // alone, after the rest is done
    if (m_inFlightBytes + bytes > m_capacity && !(m_inFlight.empty() && bytes <= m_capacity)) return std::nullopt;
    if (bytes > m_capacity) return std::nullopt; // can never fit (the caller validated lengths)
    auto out = std::make_pair(it.line, it.id);
    m_inFlight.emplace_back(it.id, bytes);
    m_inFlightBytes += bytes;
    m_peak = std::max(m_peak, m_inFlightBytes);
    m_eepromPending = eeprom;
    m_queue.pop_front();
    return out;
}

std::optional<long> Streamer::acknowledge() {
    if (m_inFlight.empty()) return std::nullopt;
    const auto [id, bytes] = m_inFlight.front();
    m_inFlight.pop_front();
    m_inFlightBytes -= bytes;
    if (m_inFlight.empty()) m_eepromPending = false;
    return id;
}

void Streamer::clear() {
    m_queue.clear();
    m_inFlight.clear();
    m_inFlightBytes = 0;
    m_eepromPending = false;
}

StatusReport StatusTracker::complete(StatusReport s, std::optional<double> arrivedAtS) {
    if (arrivedAtS && std::isfinite(*arrivedAtS)) {
        if (!m_arrivals.empty() && *arrivedAtS < m_arrivals.back()) m_arrivals.clear(); // a new clock
        m_arrivals.push_back(*arrivedAtS);
        while (m_arrivals.size() > 9) m_arrivals.pop_front();
    }
    if (s.wco) m_wco = s.wco;
    else s.wco = m_wco;
    if (s.overrides) m_overrides = s.overrides;
    else s.overrides = m_overrides;
    if (s.mpos && s.wco && !s.wpos)
        s.wpos = std::array<double, 3>{(*s.mpos)[0] - (*s.wco)[0], (*s.mpos)[1] - (*s.wco)[1], (*s.mpos)[2] - (*s.wco)[2]};
    if (s.wpos && s.wco && !s.mpos)
        s.mpos = std::array<double, 3>{(*s.wpos)[0] + (*s.wco)[0], (*s.wpos)[1] + (*s.wco)[1], (*s.wpos)[2] + (*s.wco)[2]};
    return s;
}

std::optional<double> StatusTracker::reportIntervalS() const {
    if (m_arrivals.size() < 3) return std::nullopt;
    std::vector<double> d;
    for (std::size_t i = 1; i < m_arrivals.size(); ++i) d.push_back(m_arrivals[i] - m_arrivals[i - 1]);
    std::nth_element(d.begin(), d.begin() + long(d.size() / 2), d.end());
    return d[d.size() / 2];
}

std::string pinsText(std::string_view pins) {
    std::string out;
    for (char c : pins) {
        const char* name = nullptr;
        switch (c) {
        case 'X': name = "X limit"; break;
        case 'Y': name = "Y limit"; break;
        case 'Z': name = "Z limit"; break;
        case 'P': name = "probe"; break;
        case 'D': name = "door"; break;
        case 'H': name = "hold button"; break;
        case 'R': name = "reset button"; break;
        case 'S': name = "cycle-start button"; break;
        default: break;
        }
        if (!name) continue;
        if (!out.empty()) out += ", ";
        out += name;
    }
    return out;
}

ControllerCheck checkJobAgainstController(const TattooJob& job, const Settings& settings,
                                          const std::optional<std::array<double, 3>>& wco) {
    ControllerCheck c;
    auto setting = [&](int n) -> std::optional<double> {
        auto it = settings.find(n);
        return it == settings.end() ? std::nullopt : std::optional<double>(it->second);
    };
    const JobExtent e = jobExtent(job);
    const char axes[3] = {'X', 'Y', 'Z'};
    for (int a = 0; a < 3 && !e.empty; ++a) {
        const auto travel = setting(130 + a);
        if (!travel) {
            c.warnings.push_back(SKS_MSG_IN("skinscreen", "the controller did not report its %1 travel ($%2); only the machine profile limits the job").with(axes[a], 130 + a));
            continue;
        }
        const double off = wco ? (*wco)[std::size_t(a)] : 0.0;
        const double lo = e.min[a] + off, hi = e.max[a] + off;
        if (e.max[a] - e.min[a] > *travel + 1e-6 || std::max(std::abs(lo), std::abs(hi)) > *travel + 1e-6)
            c.refusals.push_back(SKS_MSG_IN("skinscreen", "the job moves %1 to %2 mm (machine position), beyond the controller's %3 mm travel ($%4); "
                                         "check the machine profile and the work zero").with(axes[a], std::abs(lo) > std::abs(hi) ? lo : hi, *travel, 130 + a));
    }
    if (const auto soft = setting(20); !soft)
        c.warnings.push_back(SKS_MSG_IN("skinscreen", "the controller did not report soft limits ($20)"));
    else if (*soft == 0)
        c.warnings.push_back(SKS_MSG_IN("skinscreen", "soft limits are off ($20=0): the controller will not stop a move outside its travel; "
                                     "the studio checked the job's extent against $130-$132"));
    // Rates, accelerations and $11 (timing) and steps/mm (resolution): one table with the
    // controller settings view (compareSettings); a reported value that disagrees is a warning.
    for (const SettingComparison& sc : compareSettings(settings, job.profile))
        if (sc.controller && !sc.ok && (sc.effect == SettingComparison::Effect::Timing || sc.effect == SettingComparison::Effect::Resolution))
            c.warnings.push_back(sc.note);
    return c;
}

std::string settingName(int n) {
    static const std::map<int, std::string> names = {
        {0, "Step pulse time"}, {1, "Step idle delay"}, {2, "Step pulse invert"}, {3, "Step direction invert"},
        {4, "Invert step enable pin"}, {5, "Invert limit pins"}, {6, "Invert probe pin"}, {10, "Status report options"},
        {11, "Junction deviation"}, {12, "Arc tolerance"}, {13, "Report in inches"}, {20, "Soft limits enable"},
        {21, "Hard limits enable"}, {22, "Homing cycle enable"}, {23, "Homing direction invert"}, {24, "Homing locate feed rate"},
        {25, "Homing search seek rate"}, {26, "Homing switch debounce delay"}, {27, "Homing switch pull-off distance"},
        {30, "Maximum spindle speed"}, {31, "Minimum spindle speed"}, {32, "Laser-mode enable"},
        {100, "X-axis travel resolution"}, {101, "Y-axis travel resolution"}, {102, "Z-axis travel resolution"},
        {110, "X-axis maximum rate"}, {111, "Y-axis maximum rate"}, {112, "Z-axis maximum rate"},
        {120, "X-axis acceleration"}, {121, "Y-axis acceleration"}, {122, "Z-axis acceleration"},
        {130, "X-axis maximum travel"}, {131, "Y-axis maximum travel"}, {132, "Z-axis maximum travel"}};
    auto it = names.find(n);
    return it == names.end() ? std::string() : it->second;
}

std::vector<SettingComparison> compareSettings(const Settings& settings, const MachineProfile& p) {
    using E = SettingComparison::Effect;
    using N = SettingComparison::Need;
    std::vector<SettingComparison> out;
    auto add = [&](int n, const char* unit, double need, N kind, E effect) {
        SettingComparison sc;
        sc.number = n, sc.name = settingName(n), sc.unit = unit, sc.profile = need, sc.need = kind, sc.effect = effect;
        if (auto it = settings.find(n); it != settings.end()) sc.controller = it->second;
        const std::string at = "$" + std::to_string(n);
        if (!sc.controller) {
            sc.ok = false;
            sc.note = SKS_MSG_IN("skinscreen", "the controller did not report $%1").with(n);
            out.push_back(sc);
            return;
        }
        const double v = *sc.controller;
        sc.ok = kind == N::Equal ? std::abs(v - need) < 1e-9
                : n >= 100 && n <= 102 ? !(v > 0 && 1.0 / v > 1.0 / need + 1e-9) // steps/mm: a step no coarser
                : n == 11 ? v + 1e-9 >= need
                          : v + 1e-6 >= need;
        if (sc.ok) {
            out.push_back(sc);
            return;
        }
        // "$n=value" stays as GRBL reads it (C locale); the other numbers are for the reader.
        static const char axes[] = {'X', 'Y', 'Z'};
        switch (n) {
        case 11:
            sc.note = SKS_MSG_IN("skinscreen", "the junction deviation $11=%1 mm is below the %2 mm the time estimate assumed: corners are slower, "
                              "the job takes longer").with(formatFixed(v, 3), Message::number(need, 3));
            break;
        case 20: sc.note = SKS_MSG_IN("skinscreen", "soft limits are off ($20=0): the controller will not stop a move outside its travel"); break;
        case 30:
            sc.note = SKS_MSG_IN("skinscreen", "$30=%1 is below the gun's S%2: GRBL clamps the S word and the gun runs slower than calibrated").with(formatMm(v), formatMm(need));
            break;
        case 32: sc.note = SKS_MSG_IN("skinscreen", "laser mode is on ($32=1): GRBL switches the spindle output (the gun) by the motion; turn it off"); break;
        case 100: case 101: case 102:
            sc.note = SKS_MSG_IN("skinscreen", "%1 %2=%3 steps/mm gives %4 mm steps, coarser than the %5 mm the job was planned for: positions are rounded").with(axes[n - 100], at, formatFixed(v, 3), Message::number(1.0 / v, 4), Message::number(1.0 / need, 4));
            break;
        case 110: case 111: case 112:
            sc.note = SKS_MSG_IN("skinscreen", "the %1 max rate %2=%3 mm/min is below the %4 the time estimate assumed: the job takes longer").with(axes[n - 110], at, formatMm(v), need);
            break;
        case 120: case 121: case 122:
            sc.note = SKS_MSG_IN("skinscreen", "the %1 acceleration %2=%3 mm/s2 is below the %4 the time estimate assumed: the job takes longer").with(axes[n - 120], at, formatMm(v), need);
            break;
        default:
            sc.note = SKS_MSG_IN("skinscreen", "the %1 travel %2=%3 mm is shorter than the profile's %4 mm: a job near the bed's far edge is refused").with(axes[n - 130], at, formatMm(v), need);
        }
        out.push_back(sc);
    };
    add(11, "mm", p.junctionDeviationMm, N::AtLeast, E::Timing);
    add(20, "", 1, N::Equal, E::Safety);
    add(30, "", p.gunSpindleS, N::AtLeast, E::Safety);
    add(32, "", 0, N::Equal, E::Safety);
    add(100, "steps/mm", 10.0 / p.pixelPitchMm, N::AtLeast, E::Resolution);
    add(101, "steps/mm", 10.0 / p.lineSpacingMm, N::AtLeast, E::Resolution);
    add(102, "steps/mm", 1.0 / p.zStepMm, N::AtLeast, E::Resolution);
    add(110, "mm/min", std::max(p.rapidMmPerMin, p.tattooFeedMmPerMin), N::AtLeast, E::Timing);
    add(111, "mm/min", std::max(p.rapidMmPerMin, p.tattooFeedMmPerMin), N::AtLeast, E::Timing);
    add(112, "mm/min", p.zFeedMmPerMin, N::AtLeast, E::Timing);
    add(120, "mm/s2", p.xyAccelMmPerS2, N::AtLeast, E::Timing);
    add(121, "mm/s2", p.xyAccelMmPerS2, N::AtLeast, E::Timing);
    add(122, "mm/s2", p.zAccelMmPerS2, N::AtLeast, E::Timing);
    add(130, "mm", p.bedWidthMm, N::AtLeast, E::Travel);
    add(131, "mm", p.bedHeightMm, N::AtLeast, E::Travel);
    add(132, "mm", p.maxZMm, N::AtLeast, E::Travel);
    return out;
}

std::vector<SettingWrite> settingWritesFor(const Settings& settings, const MachineProfile& profile) {
    std::vector<SettingWrite> out;
    if (settings.empty()) return out;
    for (const SettingComparison& sc : compareSettings(settings, profile)) {
        const int n = sc.number;
        const bool writable = n == 11 || n == 20 || n == 30 || n == 32 || (n >= 110 && n <= 112) || (n >= 120 && n <= 122);
        if (sc.ok || !writable || !sc.controller) continue; // one it did not report may not exist on this firmware
        SettingWrite w;
        w.number = n;
        w.from = sc.controller;
        w.to = sc.profile;
        w.line = "$" + std::to_string(n) + "=" + formatShortest(sc.profile);
        out.push_back(std::move(w));
    }
    return out;
}

MachineProfile profileOnController(const MachineProfile& profile, const Settings& settings) {
    MachineProfile p = profile;
    auto get = [&](int n) -> std::optional<double> {
        auto it = settings.find(n);
        if (it == settings.end() || !std::isfinite(it->second) || it->second <= 0) return std::nullopt;
        return it->second;
    };
    if (auto x = get(110), y = get(111); x || y) p.rapidMmPerMin = std::min(x.value_or(p.rapidMmPerMin), y.value_or(p.rapidMmPerMin));
    if (auto z = get(112)) p.zFeedMmPerMin = *z;
    if (auto x = get(120), y = get(121); x || y) p.xyAccelMmPerS2 = std::min(x.value_or(p.xyAccelMmPerS2), y.value_or(p.xyAccelMmPerS2));
    if (auto z = get(122)) p.zAccelMmPerS2 = *z;
    if (auto j = get(11)) p.junctionDeviationMm = *j;
    return p;
}

MachineTime jobTimeOnController(const TattooJob& job, const Settings& settings, const std::optional<std::array<double, 3>>& position) {
    const MachineProfile p = profileOnController(job.profile, settings);
    MachineTime t = estimateJobTime(job, p);
    if (position) t += travelToStart(job, p, *position);
    return t;
}

bool ControllerEstimate::differs() const {
    return std::abs(controllerSeconds - profileSeconds) > std::max(1.0, 0.05 * profileSeconds);
}

ControllerEstimate estimateOnController(const TattooJob& job, const Settings& settings, const std::optional<std::array<double, 3>>& position) {
    ControllerEstimate e;
    e.used = profileOnController(job.profile, settings);
    const double travel = position ? travelToStart(job, e.used, *position).total() : 0.0;
    e.travelToStartSeconds = travel;
    e.controllerSeconds = estimateJobTime(job, e.used).total() + travel;
    e.profileSeconds = estimateJobTime(job, job.profile).total() + (position ? travelToStart(job, job.profile, *position).total() : 0.0);
    return e;
}

} // namespace skinscreen::grbl
