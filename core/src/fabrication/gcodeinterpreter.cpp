#include <skinscreen/fabrication/gcodeinterpreter.h>

#include <skinscreen/fabrication/gcode.h>

#include <cmath>

namespace skinscreen {

bool GcodeStep::movesXY() const {
    auto changed = [](double a, double b) { return !(std::isnan(a) && std::isnan(b)) && a != b; };
    return changed(from[0], to[0]) || changed(from[1], to[1]);
}

GcodeState GcodeInterpreter::grblPowerOn() {
    GcodeState s;
    s.motion = GcodeState::Motion::Rapid;
    s.millimetres = true;
    s.absolute = true;
    return s;
}

Result<GcodeStep> GcodeInterpreter::execute(std::string_view line) {
    auto parsed = parseGrblLine(line);
    if (!parsed) {
        // GRBL's "bad number format", or its "unsupported or invalid g-code command".
        m_refusal = parsed.error().message.find("valid number") != std::string::npos ? 2 : 20;
        return parsed.error();
    }
    return execute(*parsed);
}

Result<GcodeStep> GcodeInterpreter::execute(const GcodeLine& parsed) {
    m_refusal = 20; // unless run() says better
    auto r = run(parsed);
    if (r) m_refusal = 0;
    return r;
}

Result<GcodeStep> GcodeInterpreter::run(const GcodeLine& line) {
    const GcodeLine* parsed = &line;
    GcodeState s = m_state;
    GcodeStep step;
    step.message = parsed->message;
    if (parsed->empty) {
        step.gun = s.gun;
        return step;
    }
    double target[3] = {GcodeState::kUnknown, GcodeState::kUnknown, GcodeState::kUnknown};
    bool axis[3] = {false, false, false};
    bool dwell = false, pause = false;
    double p = 0;
    for (auto [w, v] : parsed->words) {
        switch (w) {
        case 'G':
            if (v == 0) s.motion = GcodeState::Motion::Rapid;
            else if (v == 1) s.motion = GcodeState::Motion::Linear;
            else if (std::abs(v - 38.2) < 1e-9) s.motion = GcodeState::Motion::Probe;
            else if (v == 4) dwell = true;
            else if (v == 21) s.millimetres = true;
            else if (v == 90) s.absolute = true, s.incremental = false;
            else if (v == 91) s.absolute = false, s.incremental = true;
            break; // G17, G54, G94: the only plane, work system and feed mode the studio uses
        case 'M':
            if (v == 3) s.gun = true, step.spindleChange = true;
            else if (v == 5) s.gun = false, step.spindleChange = true;
            else if (v == 2 || v == 30) s.gun = false, step.spindleChange = true; // program end: GRBL stops the spindle
            else if (v == 0) pause = true;
            break;
        case 'S': s.spindle = v; break;
        case 'F':
            if (!(v > 0)) {
                m_refusal = v < 0 ? 4 : 22; // a negative value; F0 leaves the feed undefined
                return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "a feed rate must be positive"));
            }
            s.feed = v;
            break;
        case 'P': p = v; break;
        case 'X': target[0] = v, axis[0] = true; break;
        case 'Y': target[1] = v, axis[1] = true; break;
        case 'Z': target[2] = v, axis[2] = true; break;
        default: break; // N: a line number
        }
    }
    step.gun = s.gun;
    if (dwell) {
        if (!(p >= 0)) return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "a dwell needs P seconds >= 0"));
        step.kind = GcodeStep::Kind::Dwell;
        step.seconds = p;
    } else if (axis[0] || axis[1] || axis[2]) {
        if (s.motion == GcodeState::Motion::None) return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "motion without G0 or G1"));
        if (s.motion != GcodeState::Motion::Rapid && std::isnan(s.feed)) {
            m_refusal = 22; // feed rate has not yet been set
            return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "G1 without a feed rate"));
        }
        double* pos[3] = {&s.x, &s.y, &s.z};
        for (int a = 0; a < 3; ++a) {
            step.from[a] = *pos[a];
            if (!axis[a]) continue;
            if (s.incremental && std::isnan(*pos[a]))
                return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "an incremental move from an unknown position"));
            *pos[a] = s.incremental ? *pos[a] + target[a] : target[a];
        }
        for (int a = 0; a < 3; ++a) step.to[a] = *pos[a];
        step.kind = s.motion == GcodeState::Motion::Rapid    ? GcodeStep::Kind::Rapid
                    : s.motion == GcodeState::Motion::Linear ? GcodeStep::Kind::Linear
                                                             : GcodeStep::Kind::Probe;
        step.feed = step.kind == GcodeStep::Kind::Rapid ? 0.0 : s.feed;
        if (step.kind == GcodeStep::Kind::Probe) {
            // Where a probe stops is the machine's answer, not the program's: unknown from here.
            s.x = step.to[0], s.y = step.to[1], s.z = GcodeState::kUnknown;
        }
    } else if (pause) {
        step.kind = GcodeStep::Kind::Pause;
    }
    step.pause = pause; // M0 on a line with a motion: GRBL pauses after it
    m_state = s;
    return step;
}

} // namespace skinscreen
