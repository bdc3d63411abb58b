// Streams jobs into the GRBL emulator with the core JobRunner: buffer use, order, starvation,
// and every fault followed by a resume (in simulated time, no serial port).
#include "grblemulator.h"
#include "rowjob.h"

#include <skinscreen/fabrication/gcode.h>
#include <skinscreen/fabrication/gcodeinterpreter.h>
#include <skinscreen/fabrication/timeestimate.h>
#include <skinscreen/machine/jobrunner.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

using namespace skinscreen;
using namespace skinscreen::grbl;
using skinscreen::testing::GrblEmulator;

namespace {

TattooJob makeJob(int w, int h, int inks, unsigned seed, double density = 0.8, double feedMmPerMin = 300) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0, 1);
    LiftoffMaps m;
    m.width = w;
    m.height = h;
    for (int k = 0; k < inks; ++k) {
        m.inkIds.push_back(std::string(1, "CMYK"[k]));
        m.inkNames.push_back(m.inkIds.back());
        std::vector<float> l(std::size_t(w) * h);
        for (float& v : l) v = u(rng) < density ? 0.5f + 0.4f * std::floor(u(rng) * 5) : NAN;
        m.liftoffMm.push_back(l);
    }
    MachineProfile p;
    p.tattooFeedMmPerMin = feedMmPerMin;
    auto job = buildJob(m, p, {w * 0.209, 5, 5}, {});
    EXPECT_TRUE(job.ok()) << job.error().message;
    return *job;
}

struct Bench {
    Bench() = default;
    explicit Bench(GrblEmulator::Options o) : emu(o) {}
    GrblEmulator emu;
    LineSplitter split;
    double t = 0, lastPoll = -1, lastReply = 0, lastStatusAt = -1;
    double starved = 0, streamingTime = 0;
    bool vanished = false;
    std::size_t garbageSeen = 0;
    std::vector<int> pieceInk; // which ink each executed piece belongs to

    double dt = 0.005;
    double replyTimeoutS = 1.0; // the harness's own "no reply" fault
    void step(JobRunner& r) {
        r.setTime(t);
        if (!vanished) {
            for (const std::string& l : r.pump()) emu.receive(l + "\n");
            if (t - lastPoll >= 0.2) { // 5 Hz status polling
                emu.receive("?");
                lastPoll = t;
            }
        }
        const bool pending = emu.rxHasLine();
        emu.tick(dt);
        t += dt;
        pieceInk.resize(emu.executed().size(), r.ink());
        if (r.phase() == JobRunner::Phase::Streaming && emu.state() == MachineState::Run) {
            streamingTime += dt;
            // The planner ran short while the sender still had lines and GRBL had none waiting.
            if (emu.plannerDepth() < 15 && !pending && r.streamer().queued() > 0 && !emu.busy()) starved += dt;
        }
        const std::string out = emu.takeOutput();
        if (vanished) return;
        if (!out.empty()) lastReply = t;
        for (const std::string& line : split.feed(out)) {
            if (!line.empty() && line[0] == '<') lastStatusAt = t;
            r.onReply(parseReply(line));
        }
        if (split.garbageBytes() > garbageSeen) {
            garbageSeen = split.garbageBytes();
            r.fault("garbage bytes from the controller");
        }
        if (t - lastReply > replyTimeoutS && r.phase() != JobRunner::Phase::Faulted && r.phase() != JobRunner::Phase::Finished)
            r.fault("no reply within 1 s", true);
    }
    template <typename P> bool runUntil(JobRunner& r, P done, double maxSeconds) {
        const double end = t + maxSeconds;
        while (t < end) {
            if (done()) return true;
            step(r);
        }
        return done();
    }
    /// The stop of the issue: hold, reset, raise the needle.
    void stop(JobRunner& r) {
        emu.receive("!");
        runUntil(r, [&] { return false; }, 0.3);
        emu.receive(std::string(1, rt::kSoftReset));
        // One status report after the reset, before anything moves: where the needle stopped.
        runUntil(r, [&] { return false; }, 0.25);
        emu.receive("$X\nG21 G90\nG0 Z5\n");
        runUntil(r, [&] { return false; }, 0.5);
        lastReply = t;
    }
};

// The tattooed coverage: per row (y), the union of gun-on XY intervals with the needle in the
// skin (the tip within the largest liftoff, 2.4 mm, on these flat jobs: hovering is not
// tattooing), and any overlap.
struct Coverage {
    std::map<long, std::vector<std::pair<double, double>>> rows; // key: ink and row
    double total = 0;
    void add(const GrblEmulator::Piece& p, int ink) {
        if (!p.gun || p.rapid || std::abs(p.a[1] - p.b[1]) > 1e-9 || std::abs(p.a[0] - p.b[0]) < 1e-9) return;
        if (std::max(p.a[2], p.b[2]) > 2.4 + 2e-3) return;
        rows[ink * 100000000L + std::lround(p.a[1] * 1000)].emplace_back(std::min(p.a[0], p.b[0]), std::max(p.a[0], p.b[0]));
        total += std::abs(p.a[0] - p.b[0]);
    }
    double unionLength() const {
        double u = 0;
        for (auto [y, v] : rows) {
            std::sort(v.begin(), v.end());
            double a = v[0].first, b = v[0].second;
            for (std::size_t i = 1; i < v.size(); ++i) {
                if (v[i].first > b + 1e-6) { u += b - a; a = v[i].first; b = v[i].second; }
                else b = std::max(b, v[i].second);
            }
            u += b - a;
        }
        return u;
    }
};

Coverage coverageOf(const Bench& b) {
    Coverage c;
    for (std::size_t i = 0; i < b.emu.executed().size(); ++i) c.add(b.emu.executed()[i], b.pieceInk[i]);
    return c;
}

} // namespace

TEST(GrblStreaming, AHundredThousandLinesWithoutOverflowLossOrStarvation) {
    // At the profile's top speed, so that the simulation is short; the stream is the same.
    const TattooJob job = makeJob(260, 160, 2, 3, 0.9, 3000);
    std::size_t lines = 0;
    for (const JobInk& i : job.inks) lines += i.gcode.size();
    ASSERT_GE(lines, 100000u);
    Bench b;
    b.dt = 0.02;
    b.emu.boot();
    JobRunner r(job);
    b.step(r); // the start-up banner
    for (std::size_t k = 0; k < job.inks.size(); ++k) {
        ASSERT_TRUE(b.runUntil(r, [&] { return r.phase() == JobRunner::Phase::WaitingForInk; }, 5)) << k;
        EXPECT_EQ(r.ink(), int(k));
        EXPECT_FALSE(r.inkMessage().empty());
        r.continueWithInk();
        ASSERT_TRUE(b.runUntil(r, [&] { return r.phase() == JobRunner::Phase::WaitingForInk || r.phase() == JobRunner::Phase::Finished ||
                                               r.phase() == JobRunner::Phase::Faulted; }, 1e6));
        ASSERT_NE(r.phase(), JobRunner::Phase::Faulted) << r.faultReason();
    }
    EXPECT_EQ(r.phase(), JobRunner::Phase::Finished);
    EXPECT_FALSE(b.emu.overflowed());
    EXPECT_LE(b.emu.peakRxBytes(), 128);
    EXPECT_GE(b.emu.peakRxBytes(), 100); // kept full
    EXPECT_LE(r.streamer().peakBytesInFlight(), 127);
    // Every line executed once, in order: the executed path is exactly the job's.
    const Coverage c = coverageOf(b);
    double expected = 0;
    for (const JobInk& i : job.inks) expected += i.tattooLengthMm;
    EXPECT_NEAR(c.total, expected, 1e-3 * expected);
    const double starvedShare = b.starved / b.streamingTime;
    std::printf("%zu lines, %.0f s simulated, planner starved %.3f %% of the streaming time, peak rx %d bytes\n",
                lines, b.t, 100 * starvedShare, b.emu.peakRxBytes());
    EXPECT_LT(starvedShare, 0.01);
}

namespace {

struct FaultCase {
    const char* name;
    GrblEmulator::Fault fault;
    bool vanish = false;
};

} // namespace

TEST(GrblStreaming, EveryFaultStopsSafelyAndTheResumeFinishesWithoutRepeating) {
    const TattooJob job = makeJob(40, 30, 2, 9, 0.7);
    // The reference: the same job without faults.
    Coverage ref;
    {
        Bench b;
        JobRunner r(job);
        while (r.phase() != JobRunner::Phase::Finished) {
            ASSERT_NE(r.phase(), JobRunner::Phase::Faulted) << r.faultReason();
            if (r.phase() == JobRunner::Phase::WaitingForInk) r.continueWithInk();
            b.step(r);
        }
        ref = coverageOf(b);
    }
    using K = GrblEmulator::Fault::Kind;
    const FaultCase cases[] = {
        {"error mid-job", {K::ErrorAt, 900, 22}},
        {"alarm mid-job", {K::AlarmAt, 900, 1}},
        {"controller reset (banner)", {K::ResetAt, 900, 0}},
        {"garbage bytes", {K::GarbageAt, 900, 0}},
        {"no reply (timeout)", {K::SilenceAt, 900, 0}},
        {"port vanished", {}, true},
    };
    // As the polite emulator reports, and as GRBL 1.1h does by default ($10=1: MPos, no Bf:,
    // WCO: only every 10th report, with a work offset that matters).
    GrblEmulator::Options strict = GrblEmulator::Options::firmwareLike();
    strict.bannerQueued = false; // no connect here: the runner starts on an open line
    strict.resetOnOpenS = 0;
    strict.wco = {12.5, -7.25, 1.5};
    // And while hovering: the emulator's count (G-code lines, not comments) of the first hover
    // move (gun on, XY, at the hover height) after line 600 of the first ink and in the second.
    std::vector<long> positions = {900L, 1377L, 2950L}; // while plunging, mid-row, and in the second ink
    {
        long counted = 0;
        for (std::size_t k = 0; k < job.inks.size(); ++k) {
            GcodeInterpreter gi;
            bool found = false;
            for (const std::string& l : job.inks[k].gcode) {
                auto st = gi.execute(l);
                ASSERT_TRUE(st.ok());
                if (!parseGrblLine(l)->empty) ++counted;
                if (!found && counted > (k == 0 ? 600 : 0) && st->kind == GcodeStep::Kind::Linear && st->gun && st->movesXY() &&
                    st->to[2] >= job.profile.hoverHeightMm - 1e-6) {
                    positions.push_back(counted);
                    found = true;
                }
            }
            ASSERT_TRUE(found) << "ink " << k << " never hovers";
        }
    }
    for (bool firmwareLike : {false, true})
    for (long at : positions)
    for (FaultCase fc : cases) {
        fc.fault.line = at;
        SCOPED_TRACE(std::string(fc.name) + " at line " + std::to_string(at) + (firmwareLike ? ", $10=1" : ", polite"));
        Bench b = firmwareLike ? Bench(strict) : Bench();
        b.emu.inject(fc.fault);
        JobRunner r(job);
        r.continueWithInk();
        bool vanishedOnce = false;
        while (r.phase() != JobRunner::Phase::Faulted) {
            ASSERT_NE(r.phase(), JobRunner::Phase::Finished) << "the fault never happened";
            if (r.phase() == JobRunner::Phase::WaitingForInk) r.continueWithInk();
            if (fc.vanish && !vanishedOnce && b.emu.linesProcessed() >= at) {
                b.vanished = vanishedOnce = true;
                r.fault("the serial port disappeared", true);
            }
            b.step(r);
        }
        if (fc.vanish) { // the controller ran on; then the port comes back (and resets it)
            for (int i = 0; i < 20000; ++i) b.step(r);
            b.vanished = false;
        }
        b.stop(r);
        // A safe state: gun off, needle up.
        EXPECT_FALSE(b.emu.gunOn());
        EXPECT_GE(b.emu.workPosition()[2], 5.0 - 1e-9);
        const Checkpoint cp = r.checkpoint();
        const auto back = Checkpoint::fromJson(cp.toJson());
        ASSERT_TRUE(back);
        EXPECT_EQ(back->executed, cp.executed);
        const ResumePlan plan = resumePlan(job, *back);
        // The preamble is a safe program start.
        std::vector<std::string> prog = plan.preamble;
        const auto& lines = job.inks[std::size_t(plan.ink)].gcode;
        prog.insert(prog.end(), lines.begin() + long(plan.fromLine), lines.end());
        EXPECT_TRUE(checkProgram(prog, job.profile, nullptr, 0).ok()) << checkProgram(prog, job.profile, nullptr, 0).error().message;
        if (std::getenv("SKINSCREEN_DEBUG_RESUME")) {
            std::printf("refused %ld acked %zu sent %zu executed %zu from %zu\n", cp.refused ? long(*cp.refused) : -1L, cp.acknowledged, cp.sent, cp.executed, plan.fromLine);
            for (const auto& l : plan.preamble) std::printf("  %s\n", l.c_str());
            for (std::size_t i = cp.executed > 3 ? cp.executed - 3 : 0; i < cp.executed + 3 && i < lines.size(); ++i) std::printf("  [%zu] %s\n", i, lines[i].c_str());
        }
        const std::size_t resumeFrom = b.emu.executed().size();
        if (std::getenv("SKINSCREEN_DEBUG_RESUME")) std::printf("resume starts at piece %zu\n", resumeFrom);
        JobRunner resumed(job, plan);
        while (resumed.phase() != JobRunner::Phase::Finished) {
            ASSERT_NE(resumed.phase(), JobRunner::Phase::Faulted) << resumed.faultReason();
            if (resumed.phase() == JobRunner::Phase::WaitingForInk) resumed.continueWithInk();
            b.step(resumed);
        }
        const Coverage got = coverageOf(b);
        if (std::getenv("SKINSCREEN_DEBUG_RESUME"))
            for (std::size_t i = 0; i < b.emu.executed().size(); ++i) {
                const auto& pc = b.emu.executed()[i];
                if (i + 12 >= resumeFrom && i < resumeFrom + 4)
                    std::printf("  piece %zu: %.3f,%.3f,%.3f -> %.3f,%.3f,%.3f gun %d rapid %d\n", i, pc.a[0], pc.a[1], pc.a[2], pc.b[0], pc.b[1], pc.b[2], pc.gun, pc.rapid);
            }
        const double overlap = got.total - got.unionLength();
        std::printf("%-26s stopped at ink %d line %zu (exact %d), resumed at %zu, possible gap %.3f mm, tattooed %.3f of %.3f mm, overlap %.4f mm\n",
                    fc.name, cp.ink, cp.executed, int(cp.positionExact), plan.fromLine, plan.possibleGapMm, got.unionLength(),
                    ref.unionLength(), overlap);
        EXPECT_LT(overlap, 1e-3) << "a tattooing move was repeated";
        EXPECT_LE(got.unionLength(), ref.unionLength() + 1e-3);
        EXPECT_GE(got.unionLength(), ref.unionLength() - plan.possibleGapMm - 1e-3);
        if (cp.positionExact) {
            EXPECT_NEAR(got.unionLength(), ref.unionLength(), 1e-3) << "an exact stop resumes exactly";
        }
    }
}

// A controller that keeps answering, reports Run, and moves nothing (a stalled motor): stopped
// within 5 s, safely, and resumable without repeating a tattooing move.
TEST(GrblStreaming, AFrozenControllerIsStoppedWithinFiveSeconds) {
    const TattooJob job = makeJob(40, 30, 2, 9, 0.7);
    for (bool firmwareLike : {false, true}) {
        GrblEmulator::Options o;
        if (firmwareLike) {
            o = GrblEmulator::Options::firmwareLike();
            o.bannerQueued = false;
            o.resetOnOpenS = 0;
        }
        Bench b(o);
        b.emu.inject({GrblEmulator::Fault::Kind::FreezeAt, 300, 0}); // mid-row of the first ink
        JobRunner r(job);
        r.continueWithInk();
        double frozeAt = -1;
        while (r.phase() != JobRunner::Phase::Faulted) {
            ASSERT_NE(r.phase(), JobRunner::Phase::Finished) << "the freeze was never noticed";
            if (r.phase() == JobRunner::Phase::WaitingForInk) r.continueWithInk();
            if (frozeAt < 0 && b.emu.frozen()) frozeAt = b.t;
            b.step(r);
            ASSERT_LT(b.t, 600.0) << "phase " << int(r.phase()) << " state " << grbl::toString(b.emu.state()) << " frozen " << b.emu.frozen()
                                  << " lines " << b.emu.linesProcessed() << " depth " << b.emu.plannerDepth() << " busy " << b.emu.busy()
                                  << " pos " << b.emu.workPosition()[0] << "," << b.emu.workPosition()[1] << "," << b.emu.workPosition()[2];
        }
        ASSERT_GE(frozeAt, 0.0);
        EXPECT_LT(b.t - frozeAt, 5.0) << (firmwareLike ? "$10=1" : "polite");
        EXPECT_NE(r.faultReason().find("has not moved"), std::string::npos) << r.faultReason();
        b.stop(r);
        EXPECT_FALSE(b.emu.gunOn());
    }
}

// A board that answers `?` only every 1.5 s ($10=1, sparse WCO:): the runner measures that
// interval, does not take the long gaps between reports for a stall, and after an emergency stop
// (a reset in motion, ALARM:3: the position is lost) the checkpoint carries the true age of its
// last position, calls it inexact, and the resume starts far enough ahead to repeat nothing.
TEST(GrblStreaming, ASlowReportingBoardGivesOldPositionsThatResumeAsInexact) {
    const TattooJob job = makeJob(40, 30, 2, 9, 0.7);
    GrblEmulator::Options o;
    o.statusMask = 1;
    o.wcoEvery = 10;
    o.wco = {12.5, -7.25, 1.5};
    o.reportEveryS = 1.5;
    Coverage ref;
    {
        Bench b(o);
        b.replyTimeoutS = 4.0;
        JobRunner r(job);
        while (r.phase() != JobRunner::Phase::Finished) {
            ASSERT_NE(r.phase(), JobRunner::Phase::Faulted) << r.faultReason() << " (a slow board is not a stalled one)";
            if (r.phase() == JobRunner::Phase::WaitingForInk) r.continueWithInk();
            b.step(r);
        }
        ASSERT_TRUE(r.reportIntervalS());
        EXPECT_NEAR(*r.reportIntervalS(), 1.5, 0.05);
        EXPECT_GE(r.stallAllowanceS(), 3.0 + 2 * 1.5);
        ref = coverageOf(b);
    }
    Bench b(o);
    b.replyTimeoutS = 4.0;
    JobRunner r(job);
    r.continueWithInk();
    while (b.emu.linesProcessed() < 1377) b.step(r); // mid-row
    // The last report is a second old, and the needle is moving (not in a dwell).
    while (b.t - b.lastStatusAt < 1.0 || b.emu.state() != MachineState::Run || b.emu.plannerDepth() == 0) b.step(r);
    b.emu.receive(std::string(1, rt::kSoftReset));  // the emergency stop: reset at once
    const double resetAt = b.t, reportAt = b.lastStatusAt;
    b.runUntil(r, [&] { return r.phase() == JobRunner::Phase::Faulted; }, 1.0);
    ASSERT_EQ(r.phase(), JobRunner::Phase::Faulted);
    b.emu.receive("$X\nG21 G90\nG0 Z5\n");
    b.runUntil(r, [&] { return false; }, 3.0);
    const Checkpoint cp = r.checkpoint();
    EXPECT_FALSE(cp.positionExact) << "a position reported in motion, before a reset that lost it";
    EXPECT_GE(cp.positionAgeS, resetAt - reportAt - 0.01) << "the age of the report, not of the last poll";
    EXPECT_LE(cp.positionAgeS, resetAt - reportAt + 0.05);
    const auto back = Checkpoint::fromJson(cp.toJson());
    ASSERT_TRUE(back);
    EXPECT_NEAR(back->positionAgeS, cp.positionAgeS, 1e-6);
    const ResumePlan plan = resumePlan(job, *back);
    EXPECT_GT(plan.possibleGapMm, job.profile.maxFeedMmPerMin / 60.0 * (resetAt - reportAt) - 1e-6)
        << "ahead by as far as the needle can have gone since the report";
    JobRunner resumed(job, plan);
    while (resumed.phase() != JobRunner::Phase::Finished) {
        ASSERT_NE(resumed.phase(), JobRunner::Phase::Faulted) << resumed.faultReason();
        if (resumed.phase() == JobRunner::Phase::WaitingForInk) resumed.continueWithInk();
        b.step(resumed);
    }
    const Coverage got = coverageOf(b);
    EXPECT_LT(got.total - got.unionLength(), 1e-3) << "a tattooing move was repeated";
    EXPECT_GE(got.unionLength(), ref.unionLength() - plan.possibleGapMm - 1e-3);
}

// An Idle report says where the needle was then: once job lines have gone out after it, that
// position is no longer exact.
TEST(GrblStreaming, AnIdlePositionIsInexactOnceLinesWentOutAfterIt) {
    const TattooJob job = makeJob(12, 8, 1, 3, 0.9);
    for (bool sendAfter : {false, true}) {
        JobRunner r(job);
        r.setTime(1.0);
        r.onReply(parseReply("<Idle|WPos:0.000,0.000,5.000|Bf:15,127|FS:0,0>"));
        r.continueWithInk();
        if (sendAfter) EXPECT_FALSE(r.pump().empty());
        r.setTime(1.2);
        r.fault("stopped by the operator");
        const Checkpoint cp = r.checkpoint();
        ASSERT_TRUE(cp.position);
        EXPECT_EQ(cp.positionExact, !sendAfter) << (sendAfter ? "lines sent after the report" : "nothing sent since");
        EXPECT_NEAR(cp.positionAgeS, 0.2, 1e-9);
    }
}

// The honest clock (issue 17): the estimate (core, GRBL's planner from its documentation) and
// the emulator running the whole job with its own planner kinematics (a second implementation)
// agree within 3 % per ink, streamed by the runner as at the machine.
TEST(GrblStreaming, TheEstimateAgreesWithTheEmulatorsPlannerWithinThreePercent) {
    const TattooJob job = makeJob(90, 60, 2, 5, 0.5);
    GrblEmulator::Options o;
    o.kinematics.on = true;
    const MachineProfile& p = job.profile;
    o.kinematics.maxRate[0] = o.kinematics.maxRate[1] = p.rapidMmPerMin;
    o.kinematics.maxRate[2] = p.zFeedMmPerMin;
    o.kinematics.accel[0] = o.kinematics.accel[1] = p.xyAccelMmPerS2;
    o.kinematics.accel[2] = p.zAccelMmPerS2;
    o.kinematics.junctionDeviation = p.junctionDeviationMm;
    Bench b(o);
    b.dt = 0.002;
    b.emu.boot();
    JobRunner r(job);
    b.step(r);
    for (std::size_t k = 0; k < job.inks.size(); ++k) {
        ASSERT_TRUE(b.runUntil(r, [&] { return r.phase() == JobRunner::Phase::WaitingForInk; }, 5)) << k;
        r.continueWithInk();
        const double before = b.emu.busySeconds();
        ASSERT_TRUE(b.runUntil(r, [&] { return r.phase() == JobRunner::Phase::WaitingForInk || r.phase() == JobRunner::Phase::Finished ||
                                               r.phase() == JobRunner::Phase::Faulted; }, 1e5));
        ASSERT_NE(r.phase(), JobRunner::Phase::Faulted) << r.faultReason();
        const double ran = b.emu.busySeconds() - before, estimated = job.inks[k].estimatedSeconds;
        std::printf("ink %s: estimate %.2f s, emulator %.2f s (%+.2f %%)\n", job.inks[k].id.c_str(), estimated, ran,
                    100 * (estimated - ran) / ran);
        EXPECT_NEAR(estimated, ran, 0.03 * ran) << "ink " << job.inks[k].id;
    }
    EXPECT_EQ(r.phase(), JobRunner::Phase::Finished);
}

namespace {
GrblEmulator::Options kinematicsOf(const MachineProfile& p) {
    GrblEmulator::Options o;
    o.kinematics.on = true;
    o.kinematics.maxRate[0] = o.kinematics.maxRate[1] = p.rapidMmPerMin;
    o.kinematics.maxRate[2] = p.zFeedMmPerMin;
    o.kinematics.accel[0] = o.kinematics.accel[1] = p.xyAccelMmPerS2;
    o.kinematics.accel[2] = p.zAccelMmPerS2;
    o.kinematics.junctionDeviation = p.junctionDeviationMm;
    return o;
}
} // namespace

// Issue 32: a board left at GRBL's stock Z ($112=600 mm/min, $122=50 mm/s², against the
// profile's 1800 and 1500) and as strict as the firmware elsewhere (a work offset, MPos-only
// reports). The job estimated from what its $$ and its first status report say, the travel from
// where it stands to the start and between the inks included, agrees with its simulated run of
// the whole job within 3 %; the profile's figure does not.
TEST(GrblStreaming, TheEstimateOnTheControllersOwnSettingsAgreesWithItsRunWithinThreePercent) {
    const TattooJob job = makeJob(40, 30, 2, 11, 0.6);
    GrblEmulator::Options o = kinematicsOf(job.profile);
    o.settings = {{112, 600}, {122, 50}};
    o.wco = {2.5, -1.25, 0.5};
    o.statusMask = 1;
    Bench b(o);
    b.dt = 0.002;
    // What the studio reads at connect: $$ and a status report.
    b.emu.receive("$$\n?");
    b.emu.tick(0.01);
    grbl::Settings settings;
    std::optional<std::array<double, 3>> wpos;
    for (const std::string& line : b.split.feed(b.emu.takeOutput())) {
        const grbl::Reply r = parseReply(line);
        if (r.kind == grbl::Reply::Kind::Setting) settings[r.settingNumber] = r.settingValue;
        if (r.kind == grbl::Reply::Kind::Status) {
            grbl::StatusTracker tracker; // MPos and WCO: the work position from both
            wpos = tracker.complete(r.status).wpos;
        }
    }
    ASSERT_EQ(settings.at(112), 600);
    ASSERT_EQ(settings.at(122), 50);
    ASSERT_TRUE(wpos);
    EXPECT_NEAR((*wpos)[2], -0.5, 1e-9) << "MPos 0 less the work offset";
    const grbl::ControllerEstimate e = grbl::estimateOnController(job, settings, *wpos);
    EXPECT_GT(e.travelToStartSeconds, 0.5) << "up 5.5 mm at 10 mm/s, then across";
    const double before = b.emu.busySeconds();
    JobRunner r(job);
    b.step(r);
    for (std::size_t k = 0; k < job.inks.size(); ++k) {
        ASSERT_TRUE(b.runUntil(r, [&] { return r.phase() == JobRunner::Phase::WaitingForInk; }, 5)) << k;
        r.continueWithInk();
        ASSERT_TRUE(b.runUntil(r, [&] { return r.phase() == JobRunner::Phase::WaitingForInk || r.phase() == JobRunner::Phase::Finished ||
                                               r.phase() == JobRunner::Phase::Faulted; }, 1e5));
        ASSERT_NE(r.phase(), JobRunner::Phase::Faulted) << r.faultReason();
    }
    EXPECT_EQ(r.phase(), JobRunner::Phase::Finished);
    const double ran = b.emu.busySeconds() - before;
    std::printf("stock GRBL Z: estimate %.2f s on the controller (profile %.2f s), emulator %.2f s (%+.2f %%)\n", e.controllerSeconds,
                e.profileSeconds, ran, 100 * (e.controllerSeconds - ran) / ran);
    EXPECT_NEAR(e.controllerSeconds, ran, 0.03 * ran);
    EXPECT_TRUE(e.differs());
    EXPECT_LT(e.profileSeconds, 0.8 * ran) << "the profile's rates are not this board's";
}

TEST(MachineTimeEstimate, EachLinesShareAddsUpAndTheFeedOverrideScalesWhatIsLeft) {
    // Two solid blocks 52 mm apart: runs along the rows, hovering within a block, the gap between
    // them at the safe height (G0).
    LiftoffMaps m;
    m.width = 300, m.height = 12, m.inkIds = {"K"}, m.inkNames = {"Black"};
    m.liftoffMm.assign(1, std::vector<float>(std::size_t(m.width) * m.height, NAN));
    for (int y = 0; y < m.height; ++y)
        for (int x = 0; x < m.width; ++x)
            if (x < 25 || x >= 275) m.liftoffMm[0][std::size_t(y) * m.width + x] = (x % 7 == 3) ? NAN : 1.3f;
    auto built = buildJob(m, MachineProfile{}, {m.width * 0.209, 5, 5}, {});
    ASSERT_TRUE(built.ok()) << built.error().message;
    const TattooJob& job = *built;
    const JobInk& ink = job.inks.front();
    std::vector<LineTime> per;
    const MachineTime t = estimateMachineTime(ink.gcode, job.profile, nullptr, 0.0, 15, &per);
    ASSERT_EQ(per.size(), ink.gcode.size());
    const MachineTime all = remainingTime(per, 0);
    EXPECT_NEAR(all.total(), t.total(), 1e-3);
    EXPECT_NEAR(all.tattooing, t.tattooing, 1e-3);
    EXPECT_NEAR(all.hovering, t.hovering, 1e-3);
    EXPECT_NEAR(all.z, t.z, 1e-3);
    EXPECT_NEAR(all.spinUp, t.spinUp, 1e-4);
    // From the middle: what is left and what was done add up.
    const std::size_t mid = per.size() / 2;
    double done = 0;
    for (std::size_t i = 0; i < mid; ++i) done += per[i].seconds;
    EXPECT_NEAR(done + remainingTime(per, mid).total(), t.total(), 1e-3);
    // At 50 % feed the tattooing (cruising along the rows) takes twice as long, the hovering
    // (mostly accelerating) longer but less than twice; rapids and the spin-up do not change.
    const MachineTime half = remainingTime(per, 0, 50, 100);
    EXPECT_GT(half.tattooing, 1.9 * t.tattooing);
    EXPECT_LE(half.tattooing, 2 * t.tattooing + 1e-3);
    EXPECT_GE(half.hovering, t.hovering - 1e-6); // short gaps never reach even half the hover feed
    EXPECT_LE(half.hovering, 2 * t.hovering + 1e-3);
    EXPECT_NEAR(half.travel, t.travel, 1e-3);
    EXPECT_NEAR(half.spinUp, t.spinUp, 1e-4);
    double rapid = 0;
    for (const LineTime& l : per) rapid += l.rapid ? l.seconds : 0.0;
    EXPECT_GT(rapid, 0.0);
    const MachineTime slowRapids = remainingTime(per, 0, 100, 50);
    EXPECT_NEAR(slowRapids.tattooing, t.tattooing, 1e-3);
    EXPECT_GT(slowRapids.total(), t.total() + 0.2 * rapid);
    EXPECT_LE(slowRapids.total(), t.total() + rapid + 1e-3);
}

TEST(GrblStreaming, UnderAFeedOverrideTheEstimateOfWhatIsLeftAgreesWithTheEmulatorWithinFivePercent) {
    // Halfway through an ink the operator turns the feed down to 60 %: the time left that the
    // worker shows (remainingTime at the override) against the emulator's planner running it.
    const TattooJob job = makeJob(60, 40, 1, 12, 0.5);
    Bench b(kinematicsOf(job.profile));
    b.dt = 0.002;
    b.emu.boot();
    JobRunner r(job);
    b.step(r);
    ASSERT_TRUE(b.runUntil(r, [&] { return r.phase() == JobRunner::Phase::WaitingForInk; }, 5));
    r.continueWithInk();
    std::vector<LineTime> per;
    estimateMachineTime(job.inks[0].gcode, job.profile, nullptr, 0.0, 15, &per);
    ASSERT_TRUE(b.runUntil(r, [&] { return r.linesExecuted() >= per.size() / 2; }, 1e4));
    for (int i = 0; i < 4; ++i) b.emu.receive(std::string(1, rt::kFeedOverrideMinus10));
    ASSERT_EQ(b.emu.overrides()[0], 60);
    const std::size_t from = r.linesExecuted();
    // The planner already holds up to 15 blocks planned at 100 %: GRBL replans them, so does the emulator.
    const double estimated = remainingTime(per, from, 60, 100).total();
    const double before = b.emu.busySeconds();
    ASSERT_TRUE(b.runUntil(r, [&] { return r.phase() == JobRunner::Phase::Finished || r.phase() == JobRunner::Phase::Faulted; }, 1e5));
    ASSERT_EQ(r.phase(), JobRunner::Phase::Finished) << r.faultReason();
    const double ran = b.emu.busySeconds() - before;
    std::printf("time left at 60 %% feed: estimate %.2f s, emulator %.2f s (%+.2f %%); at 100 %% it was %.2f s\n", estimated, ran,
                100 * (estimated - ran) / ran, remainingTime(per, from).total());
    EXPECT_NEAR(estimated, ran, 0.05 * ran);
    EXPECT_GT(ran, 1.3 * remainingTime(per, from).total()); // the override really slowed it
}

// Issue 31, item 13: through a whole pass the progress said "8 of 774 lines" and the time left
// stood still: both moved only as GRBL acknowledged lines, and a row is one long move. Here each
// row is one 8 s move: where the needle is along it (from the status reports' positions) moves
// the progress and the time left as the machine moves, and the time left is the emulator's own.
TEST(GrblStreaming, TheTimeLeftMovesAsTheNeedleMovesWithinALongRow) {
    auto job = skinscreen::testing::longRowJob(200, 4, 300, MachineProfile{}.gunSpinUpS);
    ASSERT_TRUE(job.ok()) << job.error().message;
    std::vector<LineTime> per;
    estimateMachineTime(job->inks[0].gcode, job->profile, nullptr, 0.0, 15, &per);
    double longest = 0;
    for (const LineTime& l : per) longest = std::max(longest, double(l.seconds));
    ASSERT_GT(longest, 6.0) << "a row is one long move";

    Bench b(kinematicsOf(job->profile));
    b.emu.boot();
    JobRunner r(*job);
    b.step(r);
    ASSERT_TRUE(b.runUntil(r, [&] { return r.phase() == JobRunner::Phase::WaitingForInk; }, 5));
    r.continueWithInk();
    struct Sample {
        double busy, along, left;
        std::size_t executed;
    };
    std::vector<Sample> samples;
    while (r.phase() == JobRunner::Phase::Streaming || r.phase() == JobRunner::Phase::Finishing) {
        b.runUntil(r, [&] { return r.phase() == JobRunner::Phase::Finished || r.phase() == JobRunner::Phase::Faulted; }, 0.5);
        samples.push_back({b.emu.busySeconds(), r.linesAlongPath(), remainingTimeAlong(per, r.linesAlongPath()).total(), r.linesExecuted()});
        ASSERT_LT(b.t, 600.0);
    }
    ASSERT_EQ(r.phase(), JobRunner::Phase::Finished) << r.faultReason();
    const double total = b.emu.busySeconds();
    int moving = 0, stillAcknowledged = 0, checked = 0;
    double worst = 0;
    for (std::size_t k = 1; k + 1 < samples.size(); ++k) {
        const Sample& a = samples[k - 1];
        const Sample& c = samples[k];
        if (c.busy - a.busy < 0.4) continue; // the machine stood (spin-up, the end)
        EXPECT_GE(c.along, a.along) << "never back";
        moving += c.along > a.along && c.left < a.left;
        stillAcknowledged += c.executed == a.executed && c.along > a.along;
        // The time left against what the emulator then still ran.
        if (c.left > 1.0) {
            worst = std::max(worst, std::abs(c.left - (total - c.busy)));
            ++checked;
        }
    }
    std::printf("%zu samples: the time left moved in %d, with the acknowledged lines standing still in %d; worst error %.2f s of %.1f s\n",
                samples.size(), moving, stillAcknowledged, worst, total);
    ASSERT_GT(checked, 20);
    EXPECT_GE(moving, checked * 9 / 10) << "the time left moves every half second";
    EXPECT_GT(stillAcknowledged, checked / 3) << "where the acknowledged lines alone stood still";
    EXPECT_LT(worst, std::max(1.0, 0.05 * total)) << "and it is the machine's own";
}

TEST(GrblStreaming, ADryRunInCheckModeParsesEveryLineMovesNothingAndNamesTheRefusedLine) {
    const TattooJob job = makeJob(20, 12, 2, 13, 0.6);
    std::size_t lines = 0;
    for (const JobInk& i : job.inks) lines += i.gcode.size();
    for (bool refuse : {false, true}) {
        Bench b;
        b.emu.boot();
        b.emu.takeOutput(); // the banner belongs to the connection, before the dry run
        CheckRunner c(job);
        // The emulator counts the G-code lines it processes (not comments): the 7th of ink 2.
        auto counted = [](const JobInk& ink) {
            return std::count_if(ink.gcode.begin(), ink.gcode.end(), [](const std::string& l) { return !parseGrblLine(l)->empty; });
        };
        std::size_t refusedLine = 0;
        for (int seen = 0; refusedLine < job.inks[1].gcode.size(); ++refusedLine)
            if (!parseGrblLine(job.inks[1].gcode[refusedLine])->empty && ++seen == 7) break;
        if (refuse) b.emu.inject({GrblEmulator::Fault::Kind::ErrorAt, long(counted(job.inks[0])) + 7, 33});
        double t = 0;
        while (c.active() && t < 60) {
            for (const std::string& l : c.pump()) b.emu.receive(l + "\n");
            if (std::fmod(t, 0.2) < 0.005) b.emu.receive("?");
            b.emu.tick(0.005);
            t += 0.005;
            for (const std::string& line : b.split.feed(b.emu.takeOutput())) {
                const Reply rep = parseReply(line);
                if (rep.kind == Reply::Kind::Status && c.phase() == CheckRunner::Phase::Streaming)
                    EXPECT_EQ(rep.status.state, MachineState::Check);
                c.onReply(rep);
            }
        }
        ASSERT_EQ(c.phase(), CheckRunner::Phase::Finished) << c.faultReason();
        EXPECT_EQ(c.linesChecked(), lines);
        EXPECT_TRUE(b.emu.executed().empty()) << "check mode moved the machine";
        EXPECT_FALSE(b.emu.gunOn());
        EXPECT_EQ(b.emu.state(), MachineState::Idle); // left check mode with a reset
        if (!refuse) {
            EXPECT_TRUE(c.refusals().empty());
        } else {
            ASSERT_EQ(c.refusals().size(), 1u);
            EXPECT_EQ(c.refusals()[0].ink, 1);
            EXPECT_EQ(c.refusals()[0].line, refusedLine);
            EXPECT_EQ(c.refusals()[0].code, 33);
            EXPECT_EQ(c.refusals()[0].text, job.inks[1].gcode[refusedLine]);
        }
    }
    // A controller that is not Idle does not enter check mode: the dry run says so.
    GrblEmulator::Options locked;
    locked.alarmLocked = true;
    Bench b(locked);
    CheckRunner c(job);
    for (int i = 0; i < 20 && c.active(); ++i) {
        for (const std::string& l : c.pump()) b.emu.receive(l + "\n");
        b.emu.tick(0.01);
        for (const std::string& line : b.split.feed(b.emu.takeOutput())) c.onReply(parseReply(line));
    }
    EXPECT_EQ(c.phase(), CheckRunner::Phase::Faulted);
    EXPECT_NE(c.faultReason().find("check mode"), std::string::npos) << c.faultReason();
}

TEST(GrblSettings, TheControllersSettingsBesideTheProfileSayWhatADisagreementDoes) {
    MachineProfile p;
    Settings s = {{11, 0.01}, {20, 1}, {30, 1000}, {32, 0}, {100, 250}, {101, 250}, {102, 100},
                  {110, 3000}, {111, 3000}, {112, 1800}, {120, 200}, {121, 200}, {122, 1500},
                  {130, 300}, {131, 180}, {132, 30}};
    auto all = compareSettings(s, p);
    ASSERT_EQ(all.size(), 16u);
    for (const auto& c : all) EXPECT_TRUE(c.ok) << "$" << c.number << ": " << c.note.english();
    s[112] = 120;  // GRBL's default Z rate: far below the profile's 1800 mm/min
    s[32] = 1;     // laser mode
    s[30] = 255;   // below the gun's S600
    s.erase(131);  // not reported
    all = compareSettings(s, p);
    std::map<int, SettingComparison> by;
    for (const auto& c : all) by[c.number] = c;
    EXPECT_FALSE(by[112].ok);
    EXPECT_NE(by[112].note.english().find("takes longer"), std::string::npos) << by[112].note.english();
    EXPECT_FALSE(by[32].ok);
    EXPECT_NE(by[32].note.english().find("laser mode"), std::string::npos);
    EXPECT_FALSE(by[30].ok);
    EXPECT_NE(by[30].note.english().find("S600"), std::string::npos) << by[30].note.english();
    EXPECT_FALSE(by[131].ok);
    EXPECT_FALSE(by[131].controller.has_value());
    EXPECT_TRUE(by[110].ok);
    EXPECT_EQ(settingName(112), "Z-axis maximum rate");
}

// The clock's property test: random designs, flat and over height maps (with a cartridge
// offset), each ink's estimate against the emulator's planner running it, within 3 %.
TEST(GrblStreaming, OnRandomDesignsFlatAndOverHeightMapsTheEstimateIsWithinThreePercentOfTheEmulator) {
    std::mt19937 rng(77);
    std::uniform_real_distribution<float> u(0, 1);
    double worst = 0;
    for (int trial = 0; trial < 4; ++trial) {
        const bool curved = trial % 2 == 1;
        LiftoffMaps m;
        m.width = 30 + int(u(rng) * 40), m.height = 20 + int(u(rng) * 20), m.inkIds = {"C", "K"}, m.inkNames = {"Cyan", "Black"};
        const float density = 0.2f + 0.6f * u(rng);
        for (int k = 0; k < 2; ++k) {
            std::vector<float> l(std::size_t(m.width) * m.height);
            for (float& v : l) v = u(rng) < density ? 0.5f + 0.4f * std::floor(u(rng) * 5) : NAN;
            m.liftoffMm.push_back(l);
        }
        MachineProfile p;
        p.cartridgeZOffsetMm = {{"K", 0.3}};
        HeightMap hm;
        JobOptions o;
        if (curved) {
            hm.nx = 8, hm.ny = 6, hm.dx = 3, hm.dy = 2.5, hm.source = "property test";
            const double ax = 0.2 + 0.3 * u(rng), ay = 0.2 + 0.3 * u(rng);
            for (int j = 0; j < hm.ny; ++j)
                for (int i = 0; i < hm.nx; ++i) hm.z.push_back(1.2 * std::sin(ax * i) * std::cos(ay * j));
            o.heightMap = &hm;
        }
        auto job = buildJob(m, p, {m.width * 0.209, 5, 5}, o);
        ASSERT_TRUE(job.ok()) << job.error().message;
        Bench b(kinematicsOf(job->profile));
        b.dt = 0.002;
        JobRunner r(*job);
        b.step(r);
        for (std::size_t k = 0; k < job->inks.size(); ++k) {
            ASSERT_TRUE(b.runUntil(r, [&] { return r.phase() == JobRunner::Phase::WaitingForInk; }, 5)) << k;
            r.continueWithInk();
            const double before = b.emu.busySeconds();
            ASSERT_TRUE(b.runUntil(r, [&] { return r.phase() == JobRunner::Phase::WaitingForInk || r.phase() == JobRunner::Phase::Finished ||
                                                   r.phase() == JobRunner::Phase::Faulted; }, 1e5));
            ASSERT_NE(r.phase(), JobRunner::Phase::Faulted) << r.faultReason();
            const double ran = b.emu.busySeconds() - before, estimated = job->inks[k].estimatedSeconds;
            worst = std::max(worst, std::abs(estimated - ran) / ran);
            EXPECT_NEAR(estimated, ran, 0.03 * ran) << "trial " << trial << (curved ? " (height map)" : " (flat)") << ", ink " << k;
        }
    }
    std::printf("worst estimate error over 8 inks: %.2f %%\n", 100 * worst);
}

// The soak test: one long job (three inks, about 60 000 lines) streamed to the emulator with a
// random fault every 1 500-5 000 lines (an error, an alarm, a controller reset, garbage bytes,
// silence, a stalled motor, the port vanishing), each followed by the stop and a resume from the
// checkpoint, as the studio does. At the end: every tattooing move ran exactly once (the path
// tattooed is the fault-free job's, less only the gaps inexact stops declared), no move left the
// bed or went below the shallowest liftoff, every checkpoint survives its JSON, and the
// segments' line ranges account for every line of every ink.
TEST(GrblStreaming, SoakTestRandomFaultsEveryFewThousandLinesAndEveryMoveRunsOnce) {
    const TattooJob job = makeJob(150, 90, 3, 21, 0.75, 1500);
    std::size_t total = 0;
    for (const JobInk& i : job.inks) total += i.gcode.size();
    ASSERT_GE(total, 50000u);
    Coverage ref;
    {
        Bench b;
        b.dt = 0.01;
        JobRunner r(job);
        while (r.phase() != JobRunner::Phase::Finished) {
            ASSERT_NE(r.phase(), JobRunner::Phase::Faulted) << r.faultReason();
            if (r.phase() == JobRunner::Phase::WaitingForInk) r.continueWithInk();
            b.step(r);
        }
        ref = coverageOf(b);
    }
    // Per ink and line, the length the line tattoos (gun on, a row move with the tip in the skin).
    struct RowMove { double y = 0, x0 = 0, x1 = 0; };
    std::vector<std::vector<RowMove>> moves(job.inks.size());
    std::vector<std::vector<double>> tattoos(job.inks.size());
    for (std::size_t k = 0; k < job.inks.size(); ++k) {
        GcodeInterpreter gi;
        for (const std::string& l : job.inks[k].gcode) {
            auto st = gi.execute(l);
            ASSERT_TRUE(st.ok()) << l;
            const bool tattooing = st->kind == GcodeStep::Kind::Linear && st->gun && std::abs(st->from[1] - st->to[1]) < 1e-9 &&
                                   std::max(st->from[2], st->to[2]) <= 2.4 + 2e-3;
            tattoos[k].push_back(tattooing ? std::abs(st->to[0] - st->from[0]) : 0.0);
            moves[k].push_back({st->to[1], std::min(st->from[0], st->to[0]), std::max(st->from[0], st->to[0])});
        }
    }
    double skippedTattooing = 0;
    using K = GrblEmulator::Fault::Kind;
    const K kinds[] = {K::ErrorAt, K::AlarmAt, K::ResetAt, K::GarbageAt, K::SilenceAt, K::FreezeAt, K::None /* port vanishes */};
    // SKINSCREEN_SOAK_SEED=N runs another fault sequence (by hand: for s in $(seq 1 50) ...).
    const char* seedText = std::getenv("SKINSCREEN_SOAK_SEED");
    std::mt19937 rng(seedText ? unsigned(std::strtoul(seedText, nullptr, 10)) : 20261217u);
    // Each kind three times, in a random order.
    std::vector<int> order;
    for (int rep = 0; rep < 3; ++rep)
        for (int k = 0; k < 7; ++k)
            order.push_back(k);
    std::shuffle(order.begin(), order.end(), rng);
    const char* names[] = {"error", "alarm", "reset", "garbage", "silence", "stall", "vanished port"};
    Bench b;
    b.dt = 0.01;
    double declaredGaps = 0, overlapBefore = 0;
    int faults = 0;
    std::map<int, int> byKind;
    // Per ink, the line ranges [from, executed) each segment ran.
    std::vector<std::vector<std::pair<std::size_t, std::size_t>>> ranges(job.inks.size());
    std::unique_ptr<JobRunner> r = std::make_unique<JobRunner>(job);
    std::size_t segmentFrom = 0;
    int segmentInk = 0;
    while (true) {
        const long at = b.emu.linesProcessed() + 1500 + long(rng() % 3500);
        const int kind = order[std::size_t(faults) % order.size()];
        const bool vanish = kinds[kind] == K::None;
        if (!vanish)
            b.emu.inject({kinds[kind], at, kinds[kind] == K::ErrorAt ? 22 : kinds[kind] == K::AlarmAt ? 1 : 0});
        bool vanishedOnce = false;
        int lastInk = r->ink();
        while (r->phase() != JobRunner::Phase::Faulted && r->phase() != JobRunner::Phase::Finished) {
            if (r->phase() == JobRunner::Phase::WaitingForInk) {
                if (r->ink() != lastInk) { // the previous ink ran to its end
                    ranges[std::size_t(lastInk)].emplace_back(segmentFrom, job.inks[std::size_t(lastInk)].gcode.size());
                    segmentFrom = 0;
                    lastInk = r->ink();
                }
                segmentInk = r->ink();
                r->continueWithInk();
            }
            if (vanish && !vanishedOnce && b.emu.linesProcessed() >= at) {
                b.vanished = vanishedOnce = true;
                r->fault("the serial port disappeared", true);
            }
            b.step(*r);
            ASSERT_LT(b.t, 1e6);
        }
        if (r->phase() == JobRunner::Phase::Finished) {
            ranges[std::size_t(r->ink())].emplace_back(segmentFrom, job.inks[std::size_t(r->ink())].gcode.size());
            b.emu.inject({});
            break;
        }
        ++faults;
        ++byKind[kind];
        {
            // What the last resume added to the overlap: G-code is written to the micrometre, so a
            // re-entry point can round up to 0.5 µm back along the row; more is a move run twice.
            const Coverage c = coverageOf(b);
            const double overlapNow = c.total - c.unionLength();
            EXPECT_LT(overlapNow - overlapBefore, 1e-3) << "the resume before fault " << faults << " repeated a tattooing move";
            overlapBefore = overlapNow;
            if (std::getenv("SKINSCREEN_DEBUG_SOAK"))
                std::printf("fault %d (%s) at line %ld: overlap so far %.4f mm\n", faults, names[kind], at, overlapNow);
        }
        if (vanish) {
            for (int i = 0; i < 2000; ++i) b.step(*r);
            b.vanished = false;
        }
        b.stop(*r);
        EXPECT_FALSE(b.emu.gunOn()) << "fault " << faults;
        EXPECT_GE(b.emu.workPosition()[2], job.profile.safeHeightMm - 1e-9) << "fault " << faults;
        const Checkpoint cp = r->checkpoint();
        const auto back = Checkpoint::fromJson(cp.toJson());
        ASSERT_TRUE(back) << "fault " << faults;
        EXPECT_EQ(back->executed, cp.executed);
        EXPECT_EQ(back->ink, cp.ink);
        const ResumePlan plan = resumePlan(job, *back);
        // The segment ran [segmentFrom, executed) of its ink; the resume starts no later than
        // one line past the executed count plus what an inexact stop skips ahead.
        ASSERT_EQ(cp.ink, segmentInk);
        ranges[std::size_t(cp.ink)].emplace_back(segmentFrom, cp.executed);
        declaredGaps += plan.possibleGapMm;
        // The lines the resume skips (the checkpoint's count is what GRBL surely finished; the
        // stop position says how much further it went): each skipped line's tattooing was done
        // before the stop, or lies within the gap the plan declares.
        if (plan.ink == cp.ink && plan.fromLine > cp.executed) {
            const Coverage before = coverageOf(b);
            double undone = 0;
            // The last one is the line in progress, which the preamble finishes from resumeAt.
            for (std::size_t i = cp.executed; i + 1 < plan.fromLine; ++i) {
                if (tattoos[std::size_t(cp.ink)][i] <= 0)
                    continue;
                const RowMove& m = moves[std::size_t(cp.ink)][i];
                auto it = before.rows.find(cp.ink * 100000000L + std::lround(m.y * 1000));
                std::vector<std::pair<double, double>> v = it == before.rows.end() ? decltype(v){} : it->second;
                std::sort(v.begin(), v.end());
                double done = 0, reach = m.x0;
                for (const auto& [a0, a1] : v) {
                    const double lo = std::max(a0, reach), hi = std::min(a1, m.x1);
                    if (hi > lo) { done += hi - lo; reach = hi; }
                }
                undone += (m.x1 - m.x0) - done;
                skippedTattooing += m.x1 - m.x0;
            }
            EXPECT_LE(undone, plan.possibleGapMm + 1e-3) << "fault " << faults << ": lines " << cp.executed << "-" << plan.fromLine;
            ranges[std::size_t(cp.ink)].emplace_back(cp.executed, plan.fromLine); // accounted for
        }
        segmentFrom = plan.fromLine;
        segmentInk = plan.ink;
        if (plan.ink != cp.ink) // the stop came at the very end of an ink
            ranges[std::size_t(cp.ink)].emplace_back(cp.executed, job.inks[std::size_t(cp.ink)].gcode.size());
        if (std::getenv("SKINSCREEN_DEBUG_SOAK"))
            std::printf("  checkpoint ink %d executed %zu exact %d -> resume line %zu gap %.3f at %.3f,%.3f,%.3f\n", cp.ink, cp.executed,
                        int(cp.positionExact), plan.fromLine, plan.possibleGapMm, plan.resumeAt[0], plan.resumeAt[1], plan.resumeAt[2]);
        if (std::getenv("SKINSCREEN_DEBUG_SOAK") && cp.position) {
            std::printf("  reported %.3f,%.3f,%.3f age %.3f s; pieces:", (*cp.position)[0], (*cp.position)[1], (*cp.position)[2], cp.positionAgeS);
            const auto& ex = b.emu.executed();
            for (std::size_t i = ex.size() > 8 ? ex.size() - 8 : 0; i < ex.size(); ++i)
                std::printf(" [%.3f,%.3f,%.3f g%d]", ex[i].b[0], ex[i].b[1], ex[i].b[2], int(ex[i].gun));
            std::printf("\n");
        }
        r = std::make_unique<JobRunner>(job, plan);
        ASSERT_LT(faults, 200) << "the job never finishes";
    }
    // Every move inside the bed, never below the shallowest liftoff (0.5 mm) nor above the safe
    // height (the first move starts where the gantry powered up, at Z 0).
    for (std::size_t i = 0; i < b.emu.executed().size(); ++i)
        for (int end = i == 0 ? 1 : 0; end < 2; ++end) {
            const auto& q = end ? b.emu.executed()[i].b : b.emu.executed()[i].a;
            SCOPED_TRACE("piece " + std::to_string(i) + (end ? " end" : " start"));
            ASSERT_GE(q[0], -1e-6);
            ASSERT_LE(q[0], job.profile.bedWidthMm + 1e-6);
            ASSERT_GE(q[1], -1e-6);
            ASSERT_LE(q[1], job.profile.bedHeightMm + 1e-6);
            ASSERT_GE(q[2], 0.5 - 1e-6);
            ASSERT_LE(q[2], job.profile.safeHeightMm + 1e-6);
        }
    const Coverage got = coverageOf(b);
    const double overlap = got.total - got.unionLength();
    std::printf("soak: %zu lines, %d faults (", total, faults);
    for (auto [k, n] : byKind) std::printf("%s%s x%d", k == byKind.begin()->first ? "" : ", ", names[k], n);
    std::printf("), %.0f s simulated; tattooed %.2f of %.2f mm, declared gaps %.2f mm, overlap %.4f mm\n", b.t,
                got.unionLength(), ref.unionLength(), declaredGaps, overlap);
    EXPECT_GE(faults, 10);
    EXPECT_EQ(byKind.size(), 7u) << "every kind of fault happened";
    EXPECT_LT(overlap - overlapBefore, 1e-3) << "the last resume repeated a tattooing move";
    EXPECT_LT(overlap, 1e-3 * faults) << "tattooing moves ran twice";
    EXPECT_LE(got.unionLength(), ref.unionLength() + 1e-3);
    EXPECT_GE(got.unionLength(), ref.unionLength() - declaredGaps - 1e-3);
    // The line ranges of the segments, run or skipped with their tattooing declared, cover every
    // line of every ink; where they overlap, the lines ran twice only as non-tattooing moves (the
    // overlap above is zero).
    std::printf("soak: the lines resumes skipped tattoo %.2f mm, done before their stops but for the declared gaps\n", skippedTattooing);
    for (std::size_t k = 0; k < job.inks.size(); ++k) {
        auto v = ranges[k];
        std::sort(v.begin(), v.end());
        std::size_t covered = 0;
        for (const auto& [a, e] : v) {
            EXPECT_LE(a, covered + 1) << "ink " << k << ": lines " << covered << "-" << a << " are not accounted for";
            covered = std::max(covered, e);
        }
        EXPECT_EQ(covered, job.inks[k].gcode.size()) << "ink " << k;
    }
}

// Issue 31: a finished job was resumed and tattooed a second time. A checkpoint says whether its
// job stopped, is being run from it, or finished; only a stopped one resumes.
TEST(Checkpoints, KeepTheirStatusAndOnlyAStoppedOneOfTheSameJobResumes) {
    const TattooJob job = makeJob(12, 8, 2, 3);
    Checkpoint cp;
    cp.ink = 1;
    cp.executed = cp.acknowledged = cp.sent = 5;
    cp.designSha1 = job.designSha1;
    cp.controller = "1.1h.20190825:";
    EXPECT_FALSE(resumeRefusal(job, cp, "1.1h.20190825:"));
    EXPECT_FALSE(resumeRefusal(job, cp)) << "a controller not known yet does not refuse";

    // Written before the status existed: a stopped job's checkpoint.
    std::string old = cp.toJson();
    const auto at = old.find(",\n \"status\": \"stopped\"");
    ASSERT_NE(at, std::string::npos) << old;
    old.erase(at, std::string(",\n \"status\": \"stopped\"").size());
    const auto legacy = Checkpoint::fromJson(old);
    ASSERT_TRUE(legacy) << old;
    EXPECT_EQ(legacy->status, Checkpoint::Status::Stopped);

    const Checkpoint finished = cp.marked(Checkpoint::Status::Finished, "2026-12-20T10:40:00Z");
    const auto back = Checkpoint::fromJson(finished.toJson());
    ASSERT_TRUE(back);
    EXPECT_EQ(back->status, Checkpoint::Status::Finished);
    EXPECT_EQ(back->statusTime, "2026-12-20T10:40:00Z");
    EXPECT_EQ(back->controller, cp.controller);
    const auto spent = resumeRefusal(job, *back);
    ASSERT_TRUE(spent);
    EXPECT_NE(spent->english().find("the job finished at 2026-12-20T10:40:00Z"), std::string::npos) << spent->english();

    const auto used = resumeRefusal(job, *Checkpoint::fromJson(cp.marked(Checkpoint::Status::Running, "2026-12-20T10:00:00Z").toJson()));
    ASSERT_TRUE(used);
    EXPECT_NE(used->english().find("did not stop cleanly"), std::string::npos) << used->english();

    std::string bad = cp.toJson();
    bad.replace(bad.find("\"stopped\""), 9, "\"paused\"");
    EXPECT_FALSE(Checkpoint::fromJson(bad)) << "an unknown status is not read as a stopped job";

    Checkpoint other = cp;
    other.designSha1 = "0000";
    ASSERT_TRUE(resumeRefusal(job, other));
    EXPECT_NE(resumeRefusal(job, other)->english().find("another job"), std::string::npos);
    Checkpoint noInk = cp;
    noInk.ink = 2;
    ASSERT_TRUE(resumeRefusal(job, noInk));
    EXPECT_EQ(resumeRefusal(job, noInk)->english(), "the checkpoint names ink 3, but the job has 2");
    Checkpoint past = cp;
    past.executed = past.acknowledged = job.inks[1].gcode.size() + 1;
    EXPECT_TRUE(resumeRefusal(job, past));
    const auto elsewhere = resumeRefusal(job, cp, "1.1f.20170801:");
    ASSERT_TRUE(elsewhere);
    EXPECT_NE(elsewhere->english().find("another controller"), std::string::npos) << elsewhere->english();
}

// A resume moves nothing until the operator has re-applied the ink; stopped again before that,
// its checkpoint is the one it came from (the interrupted move it would finish is not lost).
TEST(GrblStreaming, AResumeWaitsForTheInkAndSendsNothingBefore) {
    const TattooJob job = makeJob(30, 20, 2, 5);
    Bench b;
    JobRunner r(job);
    r.continueWithInk();
    ASSERT_TRUE(b.runUntil(r, [&] { return b.emu.linesProcessed() > 120; }, 600));
    r.fault("stopped by the operator");
    b.stop(r);
    const Checkpoint cp = r.checkpoint();
    const ResumePlan plan = resumePlan(job, cp);
    ASSERT_GT(plan.fromLine, 0u);

    JobRunner resumed(job, plan);
    EXPECT_EQ(resumed.phase(), JobRunner::Phase::WaitingForInk);
    EXPECT_TRUE(resumed.resuming());
    EXPECT_EQ(resumed.ink(), plan.ink);
    EXPECT_EQ(resumed.resumeLine(), plan.fromLine);
    EXPECT_TRUE(resumed.pump().empty()) << "nothing is sent before the ink is confirmed";
    EXPECT_EQ(resumed.linesDoneOverall(), plan.fromLine) << "progress starts where the job stopped";
    resumed.fault("the operator aborted at the ink prompt");
    const Checkpoint again = resumed.checkpoint();
    EXPECT_EQ(again.executed, cp.executed);
    EXPECT_EQ(again.acknowledged, cp.acknowledged);
    EXPECT_EQ(again.position, cp.position);
    EXPECT_EQ(again.status, Checkpoint::Status::Stopped);
    EXPECT_EQ(resumePlan(job, again).preamble, plan.preamble);

    JobRunner confirmed(job, plan);
    confirmed.continueWithInk();
    EXPECT_FALSE(confirmed.resuming());
    const auto first = confirmed.pump();
    ASSERT_FALSE(first.empty());
    EXPECT_EQ(first.front(), plan.preamble.front());
}
