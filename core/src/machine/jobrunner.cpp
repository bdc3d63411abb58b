#include <skinscreen/machine/jobrunner.h>
#include "../common/jsonint.h"

#include <skinscreen/common/numbers.h>
#include <skinscreen/fabrication/gcodeinterpreter.h>
#include <skinscreen/io/files.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

namespace skinscreen::grbl {
namespace {

// In Run, no change of position for this long (plus the job's spin-up dwell) is a stall.
constexpr double kStallSeconds = 3.0;

bool skipped(const std::string& line) {
    // Comment-only lines need no round trip, and the studio replaces the job's M0 ink pauses with
    // its own (the operator confirms in the app; other senders stop at the M0).
    auto g = parseGrblLine(line);
    if (!g) return false;
    if (g->empty) return true;
    return g->words.size() == 1 && g->words[0].first == 'M' && g->words[0].second == 0;
}

bool synchronising(const std::string& line) {
    // GRBL empties its planner before a spindle change or a dwell: once such a line is
    // acknowledged, everything before it has been executed.
    auto g = parseGrblLine(line);
    if (!g) return false;
    for (auto [w, v] : g->words)
        if ((w == 'M' && (v == 3 || v == 5)) || (w == 'G' && v == 4)) return true;
    return false;
}

bool isMotion(const std::string& line) {
    auto g = parseGrblLine(line);
    if (!g) return false;
    for (auto [w, v] : g->words)
        if (w == 'X' || w == 'Y' || w == 'Z') return true;
    return false;
}

// The modal state after some lines, read through the one G-code interpreter.
struct Modal {
    double x = NAN, y = NAN, z = NAN, feed = NAN, spindle = 0;
    int motion = 0;
    bool gun = false;
    GcodeInterpreter gi;
    void apply(const std::string& line) {
        if (!gi.execute(line)) return;
        const GcodeState& s = gi.state();
        x = s.x, y = s.y, z = s.z, feed = s.feed, spindle = s.spindle, gun = s.gun;
        motion = s.motion == GcodeState::Motion::Linear ? 1 : 0;
    }
};

std::string num(double mm) { return formatMm(mm); } // as the job's G-code writes numbers

// Gun on, spin up, and plunge to depth z (mm, rounded up to the µm like the job): re-entering
// the skin at a resume point.
void reenter(std::vector<std::string>& pre, const MachineProfile& profile, double spindle, double z) {
    pre.push_back("M3 S" + std::to_string(int(spindle > 0 ? spindle : profile.gunSpindleS)));
    if (profile.gunSpinUpS > 0) pre.push_back("G4 P" + formatSeconds(profile.gunSpinUpS));
    pre.push_back("G1 Z" + num(std::ceil(z * 1000 - 1e-6) / 1000) + " F" + num(profile.zFeedMmPerMin));
}

} // namespace

namespace {
const char* statusName(Checkpoint::Status s) {
    switch (s) {
    case Checkpoint::Status::Stopped: return "stopped";
    case Checkpoint::Status::Running: return "running";
    case Checkpoint::Status::Finished: return "finished";
    }
    return "stopped";
}

std::optional<Checkpoint::Status> statusFromName(const std::string& name) {
    for (auto s : {Checkpoint::Status::Stopped, Checkpoint::Status::Running, Checkpoint::Status::Finished})
        if (name == statusName(s)) return s;
    return std::nullopt;
}
} // namespace

Checkpoint Checkpoint::marked(Status s, std::string isoTime) const {
    Checkpoint c = *this;
    c.status = s;
    c.statusTime = std::move(isoTime);
    return c;
}

std::optional<Message> resumeRefusal(const TattooJob& job, const Checkpoint& cp, std::string_view controller) {
    const std::string when = cp.statusTime.empty() ? std::string("an unknown time") : cp.statusTime;
    switch (cp.status) {
    case Checkpoint::Status::Finished:
        return SKS_MSG_IN("skinscreen", "the job finished at %1: its checkpoint is spent, and resuming would tattoo it again").with(when);
    case Checkpoint::Status::Running:
        return SKS_MSG_IN("skinscreen", "a run from this checkpoint started at %1 and did not stop cleanly, so where the "
                                         "needle got to is unknown: see the job's log, and prepare what is left as a new job")
            .with(when);
    case Checkpoint::Status::Stopped: break;
    }
    if (cp.designSha1 != job.designSha1) return SKS_MSG_IN("skinscreen", "the checkpoint belongs to another job");
    if (cp.ink < 0 || std::size_t(cp.ink) >= job.inks.size())
        return SKS_MSG_IN("skinscreen", "the checkpoint names ink %1, but the job has %2").with(cp.ink + 1, int(job.inks.size()));
    const std::size_t lines = job.inks[std::size_t(cp.ink)].gcode.size();
    if (cp.executed > lines || cp.acknowledged > lines)
        return SKS_MSG_IN("skinscreen", "the checkpoint is past the end of ink %1 (%2 lines)").with(cp.ink + 1, lines);
    if (!cp.controller.empty() && !controller.empty() && cp.controller != controller)
        return SKS_MSG_IN("skinscreen", "the job stopped on another controller (%1; this one is %2): its work "
                                         "coordinates are not this machine's")
            .with(cp.controller, std::string(controller));
    return std::nullopt;
}

std::string checkpointPathFor(const std::string& jobPath) { return jobPath + ".checkpoint.json"; }

std::optional<Message> spentCheckpointRefusal(const TattooJob& job, const std::vector<std::string>& paths) {
    for (const std::string& path : paths) {
        std::error_code ec;
        if (path.empty() || !std::filesystem::exists(path, ec)) continue;
        const auto text = readTextFile(path, 1u << 20);
        const auto onDisk = text ? Checkpoint::fromJson(*text) : std::nullopt;
        if (onDisk && onDisk->designSha1 == job.designSha1 && onDisk->status != Checkpoint::Status::Stopped)
            return resumeRefusal(job, *onDisk);
    }
    return std::nullopt;
}

std::string Checkpoint::toJson() const {
    nlohmann::json j = {{"format", "skinscreen.checkpoint"}, {"version", 1}, {"ink", ink},
                        {"acknowledged", acknowledged}, {"executed", executed}, {"sent", sent}, {"gun_on", gunOn},
                        {"position_exact", positionExact}, {"position_age_s", positionAgeS}, {"may_have_continued", mayHaveContinued},
                        {"reason", reason}, {"design_sha1", designSha1}, {"status", statusName(status)}};
    if (!statusTime.empty()) j["status_time"] = statusTime;
    if (!controller.empty()) j["controller"] = controller;
    if (position) j["position"] = {(*position)[0], (*position)[1], (*position)[2]};
    if (refused) j["refused"] = *refused;
    return j.dump(1) + "\n";
}

std::optional<Checkpoint> Checkpoint::fromJson(std::string_view text) {
    try {
        const auto j = nlohmann::json::parse(text);
        if (j.at("format").get<std::string>() != "skinscreen.checkpoint") return std::nullopt;
        Checkpoint c;
        c.ink = detail::integerOf<int>(j.at("ink"));
        c.acknowledged = detail::integerOf<std::size_t>(j.at("acknowledged"));
        c.executed = detail::integerOf<std::size_t>(j.at("executed"));
        c.gunOn = j.at("gun_on").get<bool>();
        c.positionExact = j.value("position_exact", false);
        c.positionAgeS = j.value("position_age_s", 0.0);
        c.mayHaveContinued = j.value("may_have_continued", false);
        c.sent = j.value("sent", c.acknowledged);
        if (j.contains("refused")) c.refused = detail::integerOf<std::size_t>(j.at("refused"));
        c.reason = j.at("reason").get<std::string>();
        c.designSha1 = j.at("design_sha1").get<std::string>();
        if (j.contains("position")) c.position = j.at("position").get<std::array<double, 3>>();
        // Checkpoints written before the status existed are of stopped jobs.
        const auto status = statusFromName(j.value("status", std::string("stopped")));
        if (!status) return std::nullopt;
        c.status = *status;
        c.statusTime = j.value("status_time", std::string());
        c.controller = j.value("controller", std::string());
        if (c.ink < 0 || c.executed > c.acknowledged) return std::nullopt;
        return c;
    } catch (const nlohmann::json::exception&) {
        return std::nullopt;
    }
}

ResumePlan resumePlan(const TattooJob& job, const Checkpoint& cp) {
    ResumePlan plan;
    plan.from = cp;
    plan.ink = std::clamp(cp.ink, 0, int(job.inks.size()) - 1);
    const auto& lines = job.inks[std::size_t(plan.ink)].gcode;
    const std::size_t executed = std::min(cp.executed, lines.size());
    // Lines sent but unacknowledged may have run too (a lost ok, a vanished port).
    const std::size_t acked = std::clamp(std::max(cp.acknowledged, cp.sent), executed, lines.size());
    Modal m;
    for (std::size_t i = 0; i < executed; ++i) m.apply(lines[i]);
    const double safeZ = (job.heightMap ? job.heightMap->maxZ() : 0.0) + job.profile.safeHeightMm;

    // The moves that may have run: from the first unexecuted line to the last acknowledged one.
    struct Seg { std::size_t line; std::array<double, 3> a, b; Modal before, after; };
    std::vector<Seg> segs;
    {
        Modal w = m;
        for (std::size_t i = executed; i < acked; ++i) {
            Modal next = w;
            next.apply(lines[i]);
            if (isMotion(lines[i]) && !std::isnan(w.x) && !std::isnan(w.z) && cp.refused != i)
                segs.push_back({i, {w.x, w.y, w.z}, {next.x, next.y, next.z}, w, next});
            w = next;
        }
    }
    auto length = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
        return std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) + (b[2] - a[2]) * (b[2] - a[2]));
    };
    // Find the segment holding the reported position: the nearest one within 20 µm (the first
    // of equals). Not merely the first within reach: a position 10 µm into a move is also 10 µm
    // from the end of the move before it, and resuming there tattooed those 10 µm twice (the soak
    // test).
    std::optional<std::pair<std::size_t, double>> onSeg; // segment index, distance along it
    if (cp.position) {
        const auto& p = *cp.position;
        double nearest = 0.02;
        for (std::size_t k = 0; k < segs.size(); ++k) {
            const auto& [line, a, b, before, after] = segs[k];
            const double L = length(a, b);
            const double t = L > 0 ? std::clamp(((p[0] - a[0]) * (b[0] - a[0]) + (p[1] - a[1]) * (b[1] - a[1]) + (p[2] - a[2]) * (b[2] - a[2])) / (L * L), 0.0, 1.0) : 1.0;
            const std::array<double, 3> q{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
            const double d = length(p, q);
            if (d < nearest - 1e-6) {
                nearest = d;
                onSeg = std::make_pair(k, t * L);
            }
        }
    }
    Modal at = m;
    std::array<double, 3> resumeAt{m.x, m.y, m.z};
    std::optional<std::array<double, 3>> partialTarget;
    plan.fromLine = executed;
    if (cp.mayHaveContinued) {
        // Everything acknowledged may have run: continue after it, never before it.
        Modal w = m;
        for (const Seg& sg : segs)
            if (sg.before.gun) plan.possibleGapMm += length(sg.a, sg.b);
        for (std::size_t i = executed; i < acked; ++i) w.apply(lines[i]);
        at = w;
        resumeAt = {w.x, w.y, w.z};
        plan.fromLine = acked;
    } else if (onSeg) {
        // Ahead by what can have run since the report (0 for an exact stop). The report's age is
        // counted from when the host read it, which is later than when the controller sampled its
        // position: a 100-byte report takes 9 ms on the wire at 115200 baud, and a report and the
        // reset after it can arrive in one read, the same instant to the host. Without that
        // allowance the soak test's reset in motion resumed 25 µm behind where the needle had
        // stopped and tattooed them twice.
        constexpr double kReportLatencyS = 0.025;
        double ahead = cp.positionExact ? 0.0
                                        : job.profile.maxFeedMmPerMin / 60.0 * (std::max(0.0, cp.positionAgeS) + kReportLatencyS) + 0.05;
        plan.possibleGapMm = cp.positionExact ? 0.0 : ahead;
        std::size_t k = onSeg->first;
        double along = onSeg->second + ahead;
        while (k < segs.size() && along >= length(segs[k].a, segs[k].b) - 1e-9) {
            along -= length(segs[k].a, segs[k].b);
            ++k;
            if (k < segs.size()) along = std::max(0.0, along);
        }
        if (k >= segs.size()) {
            // Past every acknowledged move: continue after them.
            plan.fromLine = acked;
            Modal w = m;
            for (std::size_t i = executed; i < acked; ++i) w.apply(lines[i]);
            at = w;
            resumeAt = {w.x, w.y, w.z};
        } else {
            const Seg& sg = segs[k];
            const double L = length(sg.a, sg.b), t = L > 0 ? along / L : 1.0;
            at = sg.before;
            at.motion = sg.after.motion;
            at.feed = sg.after.feed;
            resumeAt = {sg.a[0] + t * (sg.b[0] - sg.a[0]), sg.a[1] + t * (sg.b[1] - sg.a[1]), sg.a[2] + t * (sg.b[2] - sg.a[2])};
            partialTarget = sg.b;
            plan.fromLine = sg.line + 1;
        }
    } else if (executed < acked && std::any_of(segs.begin(), segs.end(), [](const Seg& sg) { return sg.before.gun; })) {
        // No position at all, and the needle may have been anywhere from the last line surely
        // run to the last acknowledged one: never redo a move that may have tattooed; continue
        // after them and say how much may be missing.
        const double off = job.profile.cartridgeOffset(job.inks[std::size_t(plan.ink)].id);
        for (const Seg& sg : segs) {
            const double surface = job.heightMap ? job.heightMap->at(sg.b[0], sg.b[1]) : 0.0;
            const bool inSkin = std::min(sg.a[2], sg.b[2]) - off - surface <= job.profile.liftoff.maxMm + 1e-3; // not hovering
            if (sg.before.gun && inSkin) plan.possibleGapMm += std::hypot(sg.b[0] - sg.a[0], sg.b[1] - sg.a[1]);
        }
        Modal w = m;
        for (std::size_t i = executed; i < acked; ++i) w.apply(lines[i]);
        at = w;
        resumeAt = {w.x, w.y, w.z};
        plan.fromLine = acked;
    }
    plan.resumeAt = resumeAt;
    auto& pre = plan.preamble;
    pre = {"G21 G90 G94 G54", "M5", "G0 Z" + num(safeZ)};
    if (cp.refused && *cp.refused < plan.fromLine && *cp.refused < lines.size() && isMotion(lines[*cp.refused])) {
        // The controller refused a line but ran the ones after it: do that one move on its own
        // first (from where it starts, at its depth), then go on where the needle stopped.
        Modal b4;
        for (std::size_t i = 0; i < *cp.refused; ++i) b4.apply(lines[i]);
        Modal af = b4;
        af.apply(lines[*cp.refused]);
        if (!std::isnan(b4.x) && !std::isnan(b4.z)) {
            pre.push_back("G0 X" + num(b4.x) + " Y" + num(b4.y));
            if (b4.gun) reenter(pre, job.profile, b4.spindle, b4.z);
            const double feed = std::isnan(af.feed) ? job.profile.tattooFeedMmPerMin : af.feed;
            pre.push_back((af.motion == 0 ? std::string("G0") : "G1") + " X" + num(af.x) + " Y" + num(af.y) + " Z" + num(af.z) +
                          (af.motion == 0 ? "" : " F" + num(feed)));
            pre.push_back("G1 Z" + num(safeZ) + " F" + num(job.profile.zFeedMmPerMin));
            pre.push_back("M5");
        }
    }
    if (!std::isnan(resumeAt[0]) && !std::isnan(resumeAt[1])) pre.push_back("G0 X" + num(resumeAt[0]) + " Y" + num(resumeAt[1]));
    if (at.gun && !std::isnan(resumeAt[2])) reenter(pre, job.profile, at.spindle, resumeAt[2]); // back to its depth
    if (partialTarget && length(resumeAt, *partialTarget) > 1e-4) {
        const double feed = std::isnan(at.feed) ? job.profile.tattooFeedMmPerMin : at.feed;
        pre.push_back((at.motion == 0 ? std::string("G0") : "G1") + " X" + num((*partialTarget)[0]) + " Y" +
                      num((*partialTarget)[1]) + " Z" + num((*partialTarget)[2]) + (at.motion == 0 ? "" : " F" + num(feed)));
    }
    // Restore the modal motion mode and feed the following lines rely on.
    if (at.motion == 1) pre.push_back("G1 F" + num(std::isnan(at.feed) ? job.profile.tattooFeedMmPerMin : at.feed));
    else pre.push_back("G0");
    return plan;
}

JobRunner::JobRunner(const TattooJob& job, int rx, int planner) : m_job(job), m_streamer(rx), m_plannerBlocks(planner) {
    m_phase = Phase::WaitingForInk;
}

JobRunner::JobRunner(const TattooJob& job, const ResumePlan& plan, int rx, int planner)
    : m_job(job), m_streamer(rx), m_plannerBlocks(planner) {
    m_ink = plan.ink;
    for (int k = 0; k < m_ink; ++k) m_doneBefore += job.inks[std::size_t(k)].gcode.size();
    // Nothing moves until the operator has confirmed the ink again: after a stop the gun may
    // have been cleaned, changed or refilled (issue 31: Resume moved the machine at once).
    m_pendingResume = plan;
    m_fromLine = m_acked = m_executed = std::min(plan.fromLine, job.inks[std::size_t(m_ink)].gcode.size());
    m_phase = Phase::WaitingForInk;
}

const std::string& JobRunner::inkMessage() const { return m_job.inks[std::size_t(m_ink)].operatorMessage; }

std::size_t JobRunner::linesTotal() const { return m_job.inks[std::size_t(m_ink)].gcode.size(); }

std::size_t JobRunner::linesOverall() const {
    std::size_t n = 0;
    for (const JobInk& i : m_job.inks) n += i.gcode.size();
    return n;
}

std::size_t JobRunner::linesDoneOverall() const { return m_doneBefore + m_executed; }

void JobRunner::continueWithInk() {
    if (m_phase != Phase::WaitingForInk) return;
    if (m_pendingResume) {
        const ResumePlan plan = std::move(*m_pendingResume);
        m_pendingResume.reset();
        startInk(plan.ink, plan.fromLine, plan.preamble);
        return;
    }
    startInk(m_ink, 0, {});
}

void JobRunner::startInk(int ink, std::size_t fromLine, const std::vector<std::string>& preamble) {
    m_ink = ink;
    m_streamer.clear();
    m_ackedMotion.clear();
    m_refused.reset();
    m_fromLine = fromLine;
    m_acked = fromLine;
    m_executed = fromLine;
    m_preambleLeft = preamble.size();
    for (std::size_t k = 0; k < preamble.size(); ++k) m_streamer.enqueue(preamble[k], -1 - long(k));
    const auto& lines = m_job.inks[std::size_t(ink)].gcode;
    m_flags.assign(lines.size(), 0);
    for (std::size_t i = 0; i < lines.size(); ++i)
        m_flags[i] = std::uint8_t((isMotion(lines[i]) ? 1 : 0) | (synchronising(lines[i]) ? 2 : 0) | (skipped(lines[i]) ? 4 : 0));
    // Where each line leaves the needle, through the one G-code interpreter (from the ink's
    // first line, so a resume knows the modal state too).
    m_ends.assign(lines.size(), {NAN, NAN, NAN});
    GcodeInterpreter gi;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        (void)gi.execute(lines[i]); // a line it cannot read leaves the position as it was
        m_ends[i] = {gi.state().x, gi.state().y, gi.state().z};
    }
    m_along = double(fromLine);
    m_sent = fromLine;
    for (std::size_t i = fromLine; i < lines.size(); ++i)
        if (!(m_flags[i] & 4)) m_streamer.enqueue(lines[i], long(i));
    m_phase = Phase::Streaming;
    m_frozen = false;
    m_positionLost = false;
    m_awaitPostResetStatus = false;
    updateExecuted();
}

std::vector<std::string> JobRunner::pump() {
    std::vector<std::string> out;
    if (m_phase != Phase::Streaming) return out;
    while (auto n = m_streamer.next()) {
        out.push_back(n->first);
        if (n->second >= 0) m_sent = std::size_t(n->second) + 1;
    }
    if (!out.empty()) m_sentAny = m_sentSinceReport = true;
    return out;
}

void JobRunner::fault(const Message& reason, bool assumeAcknowledgedExecuted) {
    if (assumeAcknowledgedExecuted) m_assumeAcked = true;
    if (m_phase == Phase::Faulted || m_phase == Phase::Finished) return;
    m_phase = Phase::Faulted;
    m_reason = reason.english();
    m_reasonMessage = reason;
    m_faultTime = m_now;
}

void JobRunner::locate(const std::array<double, 3>& p) {
    if (m_phase != Phase::Streaming && m_phase != Phase::Finishing) return;
    // The moves that may be running: from the first line not surely executed to the last
    // acknowledged. Zig-zag rows lie close together, so the first move (in program order) that
    // passes through the position is taken, not merely the nearest; a position farther than
    // half a millimetre from all of them (a report from before a jog) says nothing.
    constexpr double kOnPathMm = 0.02, kFarMm = 0.5;
    const std::size_t hi = std::min(m_acked, m_ends.size());
    double best = kFarMm, along = -1;
    for (std::size_t i = std::max<std::size_t>(m_executed, 1); i < hi; ++i) {
        if (!(m_flags[i] & 1)) continue;
        const auto& a = m_ends[i - 1];
        const auto& b = m_ends[i];
        if (!(std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]) && std::isfinite(b[0]) && std::isfinite(b[1]) &&
              std::isfinite(b[2])))
            continue;
        const double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        const double len2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        double t = 1;
        if (len2 > 1e-12) t = std::clamp(((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1] + (p[2] - a[2]) * d[2]) / len2, 0.0, 1.0);
        const double dist = std::hypot(p[0] - a[0] - t * d[0], p[1] - a[1] - t * d[1], p[2] - a[2] - t * d[2]);
        if (dist <= kOnPathMm) {
            along = double(i) + t;
            break;
        }
        if (dist < best) best = dist, along = double(i) + t;
    }
    if (along >= 0) m_along = std::max(m_along, along);
}

void JobRunner::updateExecuted() {
    const std::size_t total = m_flags.size();
    // Lines skipped on the wire count as acknowledged and executed once everything before them is.
    auto advanceSkipped = [&](std::size_t& n) {
        while (n < total && (m_flags[n] & 4)) ++n;
    };
    if (m_preambleLeft == 0) advanceSkipped(m_acked);
    if (m_executed == m_acked) advanceSkipped(m_executed);
    if (m_acked > total) m_acked = total;
}

void JobRunner::onReply(const Reply& r) {
    switch (r.kind) {
    case Reply::Kind::Ok:
    case Reply::Kind::Error: {
        auto id = m_streamer.acknowledge();
        if (!id) {
            if (m_phase == Phase::Streaming || m_phase == Phase::Finishing)
                fault(SKS_MSG_IN("skinscreen", "the controller acknowledged a line that was never sent (garbage on the line, or another sender?)"));
            return;
        }
        const auto& lines = m_job.inks[std::size_t(m_ink)].gcode;
        if (*id < 0) {
            if (m_preambleLeft) --m_preambleLeft;
        } else if (r.kind == Reply::Kind::Error) {
            m_refused = std::size_t(*id); // refused: not executed, and not counted as acknowledged
        } else {
            m_acked = std::max(m_acked, std::size_t(*id) + 1);
            if (m_flags[std::size_t(*id)] & 1) {
                m_ackedMotion.push_back(*id);
                if (int(m_ackedMotion.size()) > m_plannerBlocks + 1) m_ackedMotion.pop_front();
            }
            if (m_flags[std::size_t(*id)] & 2) m_executed = std::max(m_executed, m_acked);
        }
        if (r.kind == Reply::Kind::Error) {
            if (*id < 0)
                fault(SKS_MSG_IN("skinscreen", "GRBL refused resume line %1: error:%2 (%3)").with(-*id, r.code, r.text));
            else
                fault(SKS_MSG_IN("skinscreen", "GRBL refused line %1 '%2': error:%3 (%4)").with(*id + 1, lines[std::size_t(*id)], r.code, r.text));
            return;
        }
        updateExecuted();
        if (m_phase == Phase::Streaming && m_streamer.idle()) m_phase = Phase::Finishing;
        return;
    }
    case Reply::Kind::Alarm:
        if (r.code == 3) m_positionLost = true; // reset while in motion
        fault(SKS_MSG_IN("skinscreen", "ALARM:%1 (%2)").with(r.code, r.text));
        return;
    case Reply::Kind::Welcome:
        // A banner before the first line went out is the controller's own start-up.
        if (!m_sentAny) return;
        if (m_phase == Phase::Streaming || m_phase == Phase::Finishing)
            fault(SKS_MSG_IN("skinscreen", "the controller reset itself (start-up banner mid-job): power, cable or an emergency stop?"));
        // A reset drops whatever the controller had: nothing in flight will be acknowledged, and
        // what happens from now on (unlock, raising the needle) is not part of the job, so the
        // checkpoint stays as it was at the reset.
        m_streamer.clear();
        m_frozen = true;
        // A reset while the machine stood still keeps its position (GRBL reports ALARM:3 when it
        // did not): the next status report then says exactly where the needle stopped.
        m_awaitPostResetStatus = !m_positionLost;
        return;
    case Reply::Kind::Status: {
        // With GRBL's default $10=1 a report has MPos and only every 10-30th one the WCO: the
        // tracker completes each with the last offset, so every report gives a work position.
        const StatusReport s = m_tracker.complete(r.status, m_now);
        if (m_frozen) {
            if (m_awaitPostResetStatus && s.wpos &&
                (s.state == MachineState::Idle || s.state == MachineState::Alarm)) {
                m_position = s.wpos;
                m_positionExact = true;
                m_sentSinceReport = false;
                m_reportState = s.state;
                m_assumeAcked = false; // we know where it stopped, whatever it ran meanwhile
                m_statusTime = m_faultTime = m_now;
            }
            m_awaitPostResetStatus = false;
            return;
        }
        m_lastStatus = s;
        // The position's age is that of the report it came from: a report without one (no WCO
        // known yet) does not make an old position new.
        if (s.wpos) {
            m_position = s.wpos;
            m_statusTime = m_now;
            m_sentSinceReport = false;
            m_reportState = s.state;
        }
        // Motion has stopped (idle, hold complete, or an alarm, which halts it): the position is
        // where the needle is.
        m_positionExact = s.wpos && (s.state == MachineState::Idle || s.state == MachineState::Alarm ||
                                     (s.state == MachineState::Hold && s.subState == 0));
        if (s.wpos) {
            const bool moved = !m_lastMovePosition || s.state != MachineState::Run ||
                               std::abs((*s.wpos)[0] - (*m_lastMovePosition)[0]) + std::abs((*s.wpos)[1] - (*m_lastMovePosition)[1]) +
                                       std::abs((*s.wpos)[2] - (*m_lastMovePosition)[2]) > 1e-4;
            if (moved) {
                m_lastMovePosition = s.wpos;
                m_lastMoveTime = m_now;
            } else if ((m_phase == Phase::Streaming || m_phase == Phase::Finishing) &&
                       m_now - m_lastMoveTime > stallAllowanceS()) {
                fault(SKS_MSG_IN("skinscreen", "the controller reports Run but the needle has not moved for %1 s (a stalled motor or driver?)").with(formatFixed(m_now - m_lastMoveTime, 1)));
                return;
            }
        }
        if (s.state == MachineState::Alarm && m_phase != Phase::Faulted && m_phase != Phase::Finished) {
            fault(SKS_MSG_IN("skinscreen", "the controller is in alarm"));
            return;
        }
        // Motion lines still in the planner have not (all) run.
        if (s.plannerBlocksFree) {
            const int inUse = std::max(0, m_plannerBlocks - *s.plannerBlocksFree);
            if (inUse == 0 && m_streamer.linesInFlight() == 0) m_executed = std::max(m_executed, m_acked);
            else if (inUse > 0 && inUse <= int(m_ackedMotion.size()))
                m_executed = std::max(m_executed, std::size_t(m_ackedMotion[m_ackedMotion.size() - std::size_t(inUse)]));
        } else if (m_ackedMotion.size() > std::size_t(m_plannerBlocks) + 1) {
            // No Bf: (GRBL's default $10=1): the planner holds at most its blocks and the stepper
            // one more, so every acknowledged motion line before those has run. With the gun
            // running through an ink there are no spindle changes to synchronise on.
            m_executed = std::max(m_executed, std::size_t(m_ackedMotion[m_ackedMotion.size() - std::size_t(m_plannerBlocks) - 2]));
        }
        updateExecuted();
        if (s.wpos && !m_awaitPostResetStatus) locate(*s.wpos);
        if (m_phase == Phase::Finishing && s.state == MachineState::Idle && m_streamer.idle()) {
            m_executed = m_acked;
            updateExecuted();
            if (m_executed >= linesTotal()) {
                m_executed = linesTotal();
                if (m_ink + 1 < int(m_job.inks.size())) {
                    m_doneBefore += linesTotal();
                    ++m_ink;
                    m_acked = m_executed = 0;
                    m_along = 0;
                    m_phase = Phase::WaitingForInk;
                } else {
                    m_phase = Phase::Finished;
                }
            }
        }
        return;
    }
    case Reply::Kind::Unknown:
        if (m_phase == Phase::Streaming || m_phase == Phase::Finishing)
            fault(SKS_MSG_IN("skinscreen", "unreadable reply from the controller ('%1'): the serial line is garbled (cable, baud rate, another program on the port?)").with(r.text.substr(0, 40)));
        return;
    default:
        return;
    }
}

double JobRunner::stallAllowanceS() const {
    // A board that reports more slowly than it is asked gets two of its own intervals more: two
    // reports a long interval apart can show the same position during a short pause.
    return kStallSeconds + m_job.profile.gunSpinUpS + 2.0 * m_tracker.reportIntervalS().value_or(0.0);
}

Checkpoint JobRunner::checkpoint() const {
    if (m_pendingResume) {
        // Stopped again before the resume sent anything: the checkpoint it came from still holds
        // (a new one from here would lose the interrupted move the plan finishes).
        Checkpoint c = m_pendingResume->from;
        c.status = Checkpoint::Status::Stopped;
        c.statusTime.clear();
        if (!m_reason.empty()) c.reason = m_reason;
        return c;
    }
    Checkpoint c;
    c.ink = m_ink;
    c.acknowledged = m_acked;
    c.executed = std::min(m_executed, m_acked);
    c.sent = std::max(m_sent, m_acked);
    c.refused = m_refused;
    c.position = m_position;
    // An Idle report is where the needle was then; lines sent after it may have moved it since.
    c.positionExact = m_positionExact && !m_assumeAcked && !(m_sentSinceReport && m_reportState == MachineState::Idle);
    c.mayHaveContinued = m_assumeAcked;
    c.positionAgeS = std::max(0.0, (m_phase == Phase::Faulted ? m_faultTime : m_now) - m_statusTime);
    Modal m;
    const auto& lines = m_job.inks[std::size_t(m_ink)].gcode;
    for (std::size_t i = 0; i < c.executed && i < lines.size(); ++i) m.apply(lines[i]);
    c.gunOn = m.gun;
    c.reason = m_reason;
    c.designSha1 = m_job.designSha1;
    return c;
}

} // namespace skinscreen::grbl
