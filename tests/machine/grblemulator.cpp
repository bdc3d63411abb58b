#include "grblemulator.h"

#include <skinscreen/common/numbers.h>

#include <skinscreen/fabrication/gcode.h>
#include <skinscreen/fabrication/gcodeinterpreter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

namespace skinscreen::testing {

using grbl::MachineState;

GrblEmulator::GrblEmulator(Options o) : m_o(o) {
    for (auto [n, v] : m_o.settings) applyKinematicSetting(n, v);
    if (m_o.alarmLocked) m_state = MachineState::Alarm;
    if (m_o.bannerQueued) boot();
}

void GrblEmulator::applyKinematicSetting(int n, double v) {
    if (!(v > 0)) return; // GRBL refuses a zero or negative rate; the report keeps what was asked
    auto& k = m_o.kinematics;
    if (n >= 110 && n <= 112) k.maxRate[n - 110] = v;
    else if (n >= 120 && n <= 122) k.accel[n - 120] = v;
    else if (n == 11) k.junctionDeviation = v;
}

void GrblEmulator::boot() {
    say("Grbl 1.1h ['$' for help]");
    if (m_o.alarmLocked) {
        m_state = MachineState::Alarm;
        say("[MSG:'$H'|'$X' to unlock]");
    }
}

std::string GrblEmulator::takeOutput() {
    std::string s;
    s.swap(m_out);
    return s;
}

std::array<double, 3> GrblEmulator::workPosition() const {
    return {m_pos[0] - m_o.wco[0], m_pos[1] - m_o.wco[1], m_pos[2] - m_o.wco[2]};
}

std::string GrblEmulator::statusReport() const {
    char buf[256];
    std::string st = grbl::toString(m_state);
    if (m_state == MachineState::Hold) st += ":" + std::to_string(m_holdSub);
    std::string out = "<" + st;
    const std::array<double, 3> p = (m_o.statusMask & 1) ? m_pos : workPosition();
    std::snprintf(buf, sizeof buf, "|%s:%.3f,%.3f,%.3f", (m_o.statusMask & 1) ? "MPos" : "WPos", p[0], p[1], p[2]);
    out += buf;
    if (m_o.statusMask & 2) {
        std::snprintf(buf, sizeof buf, "|Bf:%d,%d", m_o.plannerBlocks - int(m_planner.size()), m_o.rxBufferBytes - int(m_rx.size()));
        out += buf;
    }
    const double feedNow = m_planner.empty() ? 0.0 : m_planner.front().feed * (m_planner.front().rapid ? m_rapidOv : m_feedOv) / 100.0;
    std::snprintf(buf, sizeof buf, "|FS:%.0f,%d", feedNow, m_gun ? 600 * m_spindleOv / 100 : 0);
    out += buf;
    if (!m_o.pins.empty()) out += "|Pn:" + m_o.pins;
    // Like GRBL, WCO: and Ov: only every so many reports (and in the first one).
    const bool full = m_reportCount++ % std::max(1, m_o.wcoEvery) == 0;
    if (full) {
        std::snprintf(buf, sizeof buf, "|WCO:%.3f,%.3f,%.3f", m_o.wco[0], m_o.wco[1], m_o.wco[2]);
        out += buf;
    }
    if (full || m_overridesChanged) {
        std::snprintf(buf, sizeof buf, "|Ov:%d,%d,%d", m_feedOv, m_rapidOv, m_spindleOv);
        out += buf;
        m_overridesChanged = false;
    }
    return out + ">";
}

void GrblEmulator::realtime(char c) {
    // A controller that stopped answering still takes a soft reset (GRBL handles it in the
    // serial interrupt); everything else goes unanswered.
    if (m_silent && c != grbl::rt::kSoftReset) return;
    switch (c) {
    case grbl::rt::kStatus:
        if (m_sinceReport >= m_o.reportEveryS) {
            say(statusReport());
            m_sinceReport = 0;
        } else {
            m_reportPending = true;
        }
        break;
    case grbl::rt::kFeedHold:
        if (m_state == MachineState::Run || m_state == MachineState::Jog) {
            m_state = MachineState::Hold;
            m_holdSub = 1;
            m_holdTimer = 0.05; // decelerating
        }
        break;
    case grbl::rt::kCycleStart:
        if (m_state == MachineState::Hold && m_holdSub == 0) {
            m_state = m_planner.empty() ? MachineState::Idle : MachineState::Run;
            m_holdSub = -1;
        }
        break;
    case grbl::rt::kSoftReset: resetController(false); break;
    case grbl::rt::kFeedOverrideReset: setOverrides(100, m_rapidOv, m_spindleOv); break;
    case grbl::rt::kFeedOverridePlus10: setOverrides(m_feedOv + 10, m_rapidOv, m_spindleOv); break;
    case grbl::rt::kFeedOverrideMinus10: setOverrides(m_feedOv - 10, m_rapidOv, m_spindleOv); break;
    case grbl::rt::kFeedOverridePlus1: setOverrides(m_feedOv + 1, m_rapidOv, m_spindleOv); break;
    case grbl::rt::kFeedOverrideMinus1: setOverrides(m_feedOv - 1, m_rapidOv, m_spindleOv); break;
    case grbl::rt::kRapidOverrideReset: setOverrides(m_feedOv, 100, m_spindleOv); break;
    case grbl::rt::kRapidOverrideMedium: setOverrides(m_feedOv, 50, m_spindleOv); break;
    case grbl::rt::kRapidOverrideLow: setOverrides(m_feedOv, 25, m_spindleOv); break;
    case grbl::rt::kSpindleOverrideReset: setOverrides(m_feedOv, m_rapidOv, 100); break;
    case grbl::rt::kSpindleOverridePlus10: setOverrides(m_feedOv, m_rapidOv, m_spindleOv + 10); break;
    case grbl::rt::kSpindleOverrideMinus10: setOverrides(m_feedOv, m_rapidOv, m_spindleOv - 10); break;
    case grbl::rt::kSpindleOverridePlus1: setOverrides(m_feedOv, m_rapidOv, m_spindleOv + 1); break;
    case grbl::rt::kSpindleOverrideMinus1: setOverrides(m_feedOv, m_rapidOv, m_spindleOv - 1); break;
    case grbl::rt::kJogCancel:
        if (m_state == MachineState::Jog) {
            recordPartial();
            m_planner.clear();
            m_state = MachineState::Idle;
        }
        break;
    default: break;
    }
}

void GrblEmulator::setOverrides(int feed, int rapid, int spindle) {
    // GRBL's limits: feed and spindle 10-200 %, rapid 25, 50 or 100 %.
    feed = std::clamp(feed, 10, 200), spindle = std::clamp(spindle, 10, 200);
    if (feed == m_feedOv && rapid == m_rapidOv && spindle == m_spindleOv) return;
    m_feedOv = feed, m_rapidOv = rapid, m_spindleOv = spindle;
    m_overridesChanged = true; // the next report carries Ov: (GRBL reports a change at once)
    // GRBL recomputes the planned blocks' nominal speeds (plan_update_velocity_profile_parameters).
    double prevNominal = -1;
    for (Block& b : m_planner) {
        b.nominal = nominalOf(b);
        if (b.length > 0) b.maxEntrySqr = std::min({b.junctionSqr, b.nominal * b.nominal,
                                                    prevNominal >= 0 ? prevNominal * prevNominal : b.junctionSqr});
        prevNominal = b.nominal;
    }
    if (!m_planner.empty()) m_lastNominal = m_planner.back().nominal;
}

double GrblEmulator::nominalOf(const Block& b) const {
    if (b.rapid) return b.rate * m_rapidOv / 100.0;
    return std::min(b.feed / 60.0 * m_feedOv / 100.0, b.rate);
}

void GrblEmulator::recordPartial() {
    if (m_planner.empty() || m_progress <= 0) return;
    Block& b = m_planner.front();
    const auto wp = workPosition();
    Piece p{{b.a[0] - m_o.wco[0], b.a[1] - m_o.wco[1], b.a[2] - m_o.wco[2]}, wp, b.gun, b.rapid};
    m_pieces.push_back(p);
    b.a = m_pos;
    m_progress = 0;
}

void GrblEmulator::resetController(bool spontaneous) {
    m_silent = false; // a hung controller comes back after a reset
    m_frozenRun = false;
    const bool moving = !m_planner.empty() && m_state != MachineState::Hold;
    recordPartial();
    m_speed = 0;
    m_planner.clear();
    m_rx.clear();
    m_gun = false;
    m_gi = GcodeInterpreter(GcodeInterpreter::grblPowerOn());
    m_feedOv = m_rapidOv = m_spindleOv = 100; // a reset restores the overrides
    m_dwell = 0;
    m_dwellOkPending = false;
    m_target = m_pos;
    m_holdSub = -1;
    m_reportPending = false;
    if (moving) say("ALARM:3");
    say("");
    say("Grbl 1.1h ['$' for help]");
    m_state = moving || m_o.alarmLocked ? MachineState::Alarm : MachineState::Idle;
    if (moving || m_o.alarmLocked) say("[MSG:'$H'|'$X' to unlock]");
    (void)spontaneous;
}

void GrblEmulator::receive(std::string_view bytes) {
    m_received.append(bytes);
    if (m_o.resetOnOpenS > 0 && !m_opened) { // the port opened: DTR pulls the board into reset
        m_opened = true;
        m_rebooting = m_o.resetOnOpenS;
    }
    if (m_rebooting > 0) return; // a resetting board hears nothing
    for (char c : bytes) {
        const unsigned char u = static_cast<unsigned char>(c);
        if (c == '?' || c == '!' || c == '~' || c == 0x18 || u >= 0x80) {
            realtime(c);
            continue;
        }
        if (int(m_rx.size()) >= m_o.rxBufferBytes) {
            m_overflow = true; // GRBL would lose this byte
            continue;
        }
        m_rx += c;
        m_peakRx = std::max(m_peakRx, int(m_rx.size()));
    }
    processLines();
}

void GrblEmulator::processLines() {
    for (;;) {
        if (m_silent || m_dwellOkPending) return;
        const std::size_t nl = m_rx.find('\n');
        if (nl == std::string::npos) return;
        std::string line = m_rx.substr(0, nl);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (!processLine(line)) return; // stays in the buffer
        m_rx.erase(0, nl + 1);
    }
}

bool GrblEmulator::processLine(const std::string& line) {
    std::string u;
    for (char c : line)
        if (c != ' ') u += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (u.empty()) { say("ok"); return true; }
    if (u[0] == '$') {
        if (u == "$C") {
            // Check mode (GRBL's $C): from Idle only; leaving it resets the controller.
            if (m_state == MachineState::Check) {
                say("[MSG:Disabled]");
                say("ok");
                resetController(false);
                return true;
            }
            if (m_state != MachineState::Idle) { say("error:8"); return true; }
            m_state = MachineState::Check;
            say("[MSG:Enabled]");
        } else if (u == "$X") {
            if (m_state == MachineState::Alarm) say("[MSG:Caution: Unlocked]");
            m_state = MachineState::Idle;
        } else if (u == "$H") {
            m_pos = {0, 0, 0};
            m_target = m_pos;
            m_state = MachineState::Idle;
        } else if (u == "$$") {
            std::map<int, double> s = {{10, m_o.statusMask}, {11, 0.01}, {20, m_o.softLimits ? 1 : 0}, {30, 1000}, {32, 0},
                                       {100, 250}, {101, 250}, {102, 100}, {110, 3000}, {111, 3000}, {112, 120},
                                       {120, 200}, {121, 200}, {122, 50}};
            for (int a = 0; a < 3; ++a) s[130 + a] = m_o.maxTravelMm[std::size_t(a)];
            if (m_o.kinematics.on) { // what it moves by
                for (int a = 0; a < 3; ++a) {
                    s[110 + a] = m_o.kinematics.maxRate[a];
                    s[120 + a] = m_o.kinematics.accel[a];
                }
                s[11] = m_o.kinematics.junctionDeviation;
            }
            for (auto [n, v] : m_o.settings) s[n] = v;
            for (auto [n, v] : s)
                say("$" + std::to_string(n) + "=" + (n == 10 || n == 20 || n == 30 || n == 32 ? std::to_string(long(v)) : formatFixed(v, 3)));
        } else if (u == "$I") {
            say("[VER:1.1h.20190825:]");
            say("[OPT:V," + std::to_string(m_o.plannerBlocks) + "," + std::to_string(m_o.rxBufferBytes) + "]");
        } else if (u.rfind("$J=", 0) == 0) {
            if (m_state == MachineState::Alarm) { say("error:9"); return true; }
            auto g = parseGrblLine(u.substr(3));
            if (!g) { say("error:16"); return true; }
            bool rel = false;
            std::array<double, 3> t = m_target;
            double f = 0;
            for (auto [w, v] : g->words) {
                if (w == 'G' && v == 91) rel = true;
                if (w == 'X') t[0] = (rel ? m_target[0] : m_o.wco[0]) + v;
                if (w == 'Y') t[1] = (rel ? m_target[1] : m_o.wco[1]) + v;
                if (w == 'Z') t[2] = (rel ? m_target[2] : m_o.wco[2]) + v;
                if (w == 'F') f = v;
            }
            if (f <= 0) { say("error:22"); return true; }
            addBlock({m_target, t, f, false, false});
            m_target = t;
            m_state = MachineState::Jog;
        } else if (u.size() > 1 && std::isdigit(static_cast<unsigned char>(u[1]))) {
            // A setting write, $N=V, kept and reported by the next $$. As GRBL 1.1: soft limits
            // need homing ($22=1), else error:10.
            const std::size_t eq = u.find('=');
            if (eq == std::string::npos) { say("error:3"); return true; }
            const int n = std::atoi(u.substr(1, eq - 1).c_str());
            const double v = std::atof(u.substr(eq + 1).c_str());
            if (n == 20 && v != 0) {
                double homing = 0;
                for (auto [k, x] : m_o.settings)
                    if (k == 22) homing = x;
                if (homing != 1) { say("error:10"); return true; }
            }
            setSetting(n, v);
        } else {
            say("error:3");
            return true;
        }
        say("ok");
        return true;
    }
    if (m_state == MachineState::Alarm) { say("error:9"); return true; }
    if (u.rfind("G10L20P1", 0) == 0) {
        // The studio's Zero: the work offset from where the machine is (synchronised, like GRBL).
        if (!m_planner.empty()) return false;
        auto g = parseGrblLine(u.substr(8));
        if (!g) { say("error:20"); return true; }
        if (m_state != MachineState::Check)
            for (auto [w, v] : g->words) {
                const int axis = w == 'X' ? 0 : w == 'Y' ? 1 : w == 'Z' ? 2 : -1;
                if (axis >= 0) m_o.wco[std::size_t(axis)] = m_pos[std::size_t(axis)] - v;
            }
        say("ok");
        return true;
    }
    auto g = parseGrblLine(line);
    if (!g) {
        (void)m_gi.execute(line); // the number GRBL answers with
        say("error:" + std::to_string(m_gi.refusalCode()));
        return true;
    }
    if (g->empty) { say("ok"); return true; }
    // Synchronising commands wait for the planner to empty.
    bool sync = false, motionWords = false;
    for (auto [w, v] : g->words) {
        if ((w == 'M' && (v == 3 || v == 5 || v == 0)) || (w == 'G' && (v == 4 || v == 10))) sync = true;
        if (w == 'X' || w == 'Y' || w == 'Z') motionWords = true;
    }
    if (sync && !m_planner.empty()) return false;
    if (motionWords && int(m_planner.size()) >= m_o.plannerBlocks) return false;
    ++m_lines;
    if (m_fault.kind != Fault::Kind::None && m_lines == m_fault.line) {
        const Fault f = m_fault;
        m_fault = {};
        switch (f.kind) {
        case Fault::Kind::ErrorAt: say("error:" + std::to_string(f.code)); return true;
        case Fault::Kind::AlarmAt:
            recordPartial();
            m_planner.clear();
            m_state = MachineState::Alarm;
            m_gun = false;
            say("ALARM:" + std::to_string(f.code));
            m_rx.clear();
            return false;
        case Fault::Kind::ResetAt: resetController(true); return false;
        case Fault::Kind::SilenceAt: m_silent = true; return false;
        case Fault::Kind::FreezeAt: m_frozenRun = true; break; // the line is taken; nothing moves again
        case Fault::Kind::GarbageAt: {
            std::string junk;
            for (int i = 0; i < 24; ++i) junk += char(m_rng() % 256);
            m_out += junk;
            break;
        }
        default: break;
        }
    }
    // The G-code itself through the studio's one interpreter (GRBL's modal rules as the job
    // writer and the safety check read them); the emulator keeps machine coordinates (MPos =
    // WPos + WCO) and the parser's position, which a jog or homing moves too.
    const auto work = [&](const std::array<double, 3>& m) {
        return std::array<double, 3>{m[0] - m_o.wco[0], m[1] - m_o.wco[1], m[2] - m_o.wco[2]};
    };
    const auto wp = work(m_target);
    m_gi.setPosition(wp[0], wp[1], wp[2]);
    auto st = m_gi.execute(line);
    if (!st) { say("error:" + std::to_string(m_gi.refusalCode())); return true; }
    std::array<double, 3> t = m_target;
    if (st->motion())
        for (int a = 0; a < 3; ++a) t[std::size_t(a)] = st->to[a] + m_o.wco[std::size_t(a)];
    if (m_state == MachineState::Check) {
        // Check mode: parsed and answered, nothing moves, dwells and pauses are skipped, the gun
        // stays off (GRBL's gc_execute_line and mc_dwell in STATE_CHECK_MODE).
        m_target = t;
        say("ok");
        return true;
    }
    if (st->spindleChange) m_gun = st->gun; // synced: the planner is empty here when it changes
    if (st->motion()) {
        const bool rapid = st->kind != GcodeStep::Kind::Linear;
        addBlock({m_target, t, rapid ? m_o.rapidMmPerMin : st->feed, rapid, st->gun});
        m_target = t;
        if (m_state == MachineState::Idle) m_state = MachineState::Run;
    }
    if (st->pause) {
        m_state = MachineState::Hold;
        m_holdSub = 0;
    }
    if (st->kind == GcodeStep::Kind::Dwell && st->seconds > 0) {
        m_dwell = st->seconds;
        m_dwellOkPending = true; // ok after the dwell
        return true;
    }
    say("ok");
    return true;
}

void GrblEmulator::addBlock(Block b) {
    if (m_o.kinematics.on) {
        const auto& k = m_o.kinematics;
        double d[3], L2 = 0;
        for (int i = 0; i < 3; ++i) d[i] = b.b[std::size_t(i)] - b.a[std::size_t(i)], L2 += d[i] * d[i];
        b.length = std::sqrt(L2);
        if (b.length < 1e-9) return; // GRBL drops a zero-length block
        const std::array<double, 3> u{d[0] / b.length, d[1] / b.length, d[2] / b.length};
        // Each axis's rate and acceleration bound the block along its direction.
        double rate = 1e300, acc = 1e300;
        for (int i = 0; i < 3; ++i)
            if (std::abs(u[std::size_t(i)]) > 1e-12) {
                rate = std::min(rate, k.maxRate[i] / 60.0 / std::abs(u[std::size_t(i)]));
                acc = std::min(acc, k.accel[i] / std::abs(u[std::size_t(i)]));
            }
        b.rate = rate;
        b.nominal = nominalOf(b); // the programmed speed with the feed or rapid override
        b.accel = acc;
        if (m_planner.empty() && m_speed <= 0) {
            b.maxEntrySqr = 0; // from rest
        } else {
            // The junction: the speed whose centripetal acceleration on a circle that deviates
            // $11 from the corner stays within the acceleration along the corner's bisector.
            const double c = -(m_lastUnit[0] * u[0] + m_lastUnit[1] * u[1] + m_lastUnit[2] * u[2]);
            double vj2;
            if (c > 0.999999) {
                vj2 = 0;
            } else if (c < -0.999999) {
                vj2 = 1e300;
            } else {
                double j[3], n = 0;
                for (int i = 0; i < 3; ++i) j[i] = u[std::size_t(i)] - m_lastUnit[std::size_t(i)], n += j[i] * j[i];
                n = std::sqrt(n);
                double ja = 1e300;
                for (int i = 0; i < 3; ++i)
                    if (std::abs(j[i] / n) > 1e-12) ja = std::min(ja, k.accel[i] / std::abs(j[i] / n));
                const double sh = std::sqrt(0.5 * (1 - c));
                vj2 = ja * k.junctionDeviation * sh / (1 - sh);
            }
            b.junctionSqr = vj2;
            b.maxEntrySqr = std::min({vj2, m_lastNominal * m_lastNominal, b.nominal * b.nominal});
        }
        m_lastUnit = u;
        m_lastNominal = b.nominal;
    }
    m_planner.push_back(b);
}

// The front block's exit speed², planned backward from a stop at the last block held.
double GrblEmulator::frontExitSqr() const {
    double exit = 0;
    for (std::size_t k = m_planner.size(); k-- > 1;) {
        const Block& b = m_planner[k];
        exit = std::min(b.maxEntrySqr, exit + 2 * b.accel * b.length);
    }
    return m_planner.size() > 1 ? exit : 0.0;
}

void GrblEmulator::tick(double dt) {
    m_sinceReport += dt;
    if (m_reportPending && m_sinceReport >= m_o.reportEveryS && m_rebooting <= 0) {
        m_reportPending = false;
        say(statusReport());
        m_sinceReport = 0;
    }
    if (m_rebooting > 0) {
        m_rebooting -= dt;
        if (m_rebooting <= 0) {
            m_rebooting = 0;
            m_rx.clear();
            boot();
        }
        return;
    }
    if (m_frozenRun) return; // says Run, moves nothing
    if (m_state == MachineState::Hold && m_holdSub == 1) {
        m_holdTimer -= dt;
        if (m_holdTimer <= 0) {
            recordPartial();
            m_holdSub = 0;
        }
        return;
    }
    if (m_dwell > 0) {
        m_dwell -= dt;
        if (m_dwell <= 0) {
            m_dwell = 0;
            if (m_dwellOkPending) {
                m_dwellOkPending = false;
                say("ok");
            }
        }
    }
    if (m_dwell > 0 || ((m_state == MachineState::Run || m_state == MachineState::Jog) && !m_planner.empty())) m_busySeconds += dt;
    if (m_state == MachineState::Run || m_state == MachineState::Jog) {
        double left = dt;
        auto finishFront = [&] {
            Block& b = m_planner.front();
            m_pos = b.b;
            m_pieces.push_back({{b.a[0] - m_o.wco[0], b.a[1] - m_o.wco[1], b.a[2] - m_o.wco[2]},
                                {b.b[0] - m_o.wco[0], b.b[1] - m_o.wco[1], b.b[2] - m_o.wco[2]}, b.gun, b.rapid});
            m_planner.pop_front();
            m_progress = 0;
        };
        auto placeAlong = [&](const Block& b) {
            const double L = std::sqrt((b.b[0] - b.a[0]) * (b.b[0] - b.a[0]) + (b.b[1] - b.a[1]) * (b.b[1] - b.a[1]) +
                                       (b.b[2] - b.a[2]) * (b.b[2] - b.a[2]));
            const double t = L > 0 ? m_progress / L : 1;
            for (int i = 0; i < 3; ++i) m_pos[std::size_t(i)] = b.a[std::size_t(i)] + t * (b.b[std::size_t(i)] - b.a[std::size_t(i)]);
        };
        while (left > 0 && !m_planner.empty()) {
            Block& b = m_planner.front();
            if (!m_o.kinematics.on) {
                const double L = std::sqrt((b.b[0] - b.a[0]) * (b.b[0] - b.a[0]) + (b.b[1] - b.a[1]) * (b.b[1] - b.a[1]) +
                                           (b.b[2] - b.a[2]) * (b.b[2] - b.a[2]));
                const double v = b.feed / 60.0 * (b.rapid ? m_rapidOv : m_feedOv) / 100.0;
                const double need = (L - m_progress) / v;
                if (need <= left) {
                    left -= need;
                    finishFront();
                } else {
                    m_progress += v * left;
                    placeAlong(b);
                    left = 0;
                }
                continue;
            }
            // The rest of the front block from the current speed: up to the peak its length
            // allows (at most nominal), cruise, down to the exit speed the blocks behind it allow
            // now (replanned every tick, as GRBL replans when blocks arrive); exact per phase.
            const double R = std::max(0.0, b.length - m_progress), a = b.accel, vn = b.nominal;
            const double ve = std::sqrt(std::min(frontExitSqr(), vn * vn));
            const double v = std::min(m_speed, vn);
            double vp = std::min(vn, std::sqrt(std::max(0.0, (2 * a * R + v * v + ve * ve) / 2)));
            if (vp < v) vp = v; // too fast to make the exit: brake from here
            const double d1 = (vp * vp - v * v) / (2 * a), d3 = std::max(0.0, (vp * vp - ve * ve) / (2 * a));
            const double d2 = std::max(0.0, R - d1 - d3);
            const double t1 = (vp - v) / a, t2 = vp > 0 ? d2 / vp : 0, t3 = std::max(0.0, (vp - ve) / a);
            if (t1 + t2 + t3 <= left) {
                left -= t1 + t2 + t3;
                m_speed = ve;
                finishFront();
                continue;
            }
            double s = 0;
            const double tau = left;
            if (tau <= t1) {
                s = v * tau + 0.5 * a * tau * tau, m_speed = v + a * tau;
            } else if (tau <= t1 + t2) {
                s = d1 + vp * (tau - t1), m_speed = vp;
            } else {
                const double u = tau - t1 - t2;
                s = d1 + d2 + vp * u - 0.5 * a * u * u, m_speed = std::max(ve, vp - a * u);
            }
            m_progress += std::min(s, R);
            placeAlong(b);
            left = 0;
        }
        if (m_planner.empty()) {
            m_state = MachineState::Idle;
            m_speed = 0;
        }
    }
    processLines();
}

} // namespace skinscreen::testing
