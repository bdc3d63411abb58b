// The GRBL session (core/machine/session) driven without a thread or a port: its bytes go
// straight into the emulator and the emulator's back, on a simulated clock. The same scenarios
// run through the studio's serial pump over a pseudo-terminal in tests/ui/machine_test.cpp.
#include "grblemulator.h"
#include "localeguard.h"

#include <skinscreen/fabrication/job.h>
#include <skinscreen/io/files.h>
#include <skinscreen/machine/session.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <functional>
#include <random>
#include <regex>

using namespace skinscreen;
using namespace skinscreen::grbl;
using skinscreen::testing::GrblEmulator;
namespace fs = std::filesystem;

namespace {

std::shared_ptr<const TattooJob> twoInkJob() {
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> u(0, 1);
    LiftoffMaps m;
    m.width = 30;
    m.height = 24;
    m.inkIds = {"C", "K"};
    m.inkNames = {"Cyan", "Black"};
    for (int k = 0; k < 2; ++k) {
        std::vector<float> l(std::size_t(m.width) * m.height);
        for (float& v : l) v = u(rng) < 0.7f ? 0.5f + 0.4f * std::floor(u(rng) * 5) : NAN;
        m.liftoffMm.push_back(l);
    }
    MachineProfile p;
    p.gunSpinUpS = 0.1;
    auto job = buildJob(m, p, {30 * 0.209, 5, 5}, {});
    EXPECT_TRUE(job.ok());
    return std::make_shared<const TattooJob>(*job);
}

double expectedLength(const TattooJob& job) {
    double L = 0;
    for (const JobInk& i : job.inks) L += i.tattooLengthMm;
    return L;
}

// The session and a board on one simulated clock; the operator confirms every ink at once.
struct Rig {
    explicit Rig(GrblEmulator::Options o) : emu(o), session([this] { return t; }) {}

    double t = 0, nextTick = 0;
    GrblEmulator emu;
    Session session;
    std::vector<Event> events;
    bool connectedToBoard = true; // false: the session's bytes go nowhere, nothing answers
    bool autoContinue = true;

    template <typename T> std::vector<T> all() const {
        std::vector<T> r;
        for (const Event& e : events)
            if (const T* x = std::get_if<T>(&e)) r.push_back(*x);
        return r;
    }
    template <typename T> bool saw() const { return !all<T>().empty(); }

    void collect() {
        for (Event& e : session.takeEvents()) {
            if (autoContinue && std::holds_alternative<event::WaitingForInk>(e)) session.continueWithInk();
            events.push_back(std::move(e));
        }
    }
    // Runs until `done` or `seconds` of simulated time have passed; true when done.
    bool runUntil(const std::function<bool()>& done, double seconds) {
        const double end = t + seconds;
        while (t < end) {
            collect();
            if (done()) return true;
            const std::string out = session.takeOutput();
            if (connectedToBoard && !out.empty()) emu.receive(out);
            emu.tick(0.005);
            t += 0.005;
            const std::string in = emu.takeOutput();
            if (connectedToBoard && !in.empty()) session.received(in);
            if (t >= nextTick) {
                session.tick();
                nextTick = t + session.pollIntervalS();
            }
        }
        collect();
        return done();
    }
    bool connect() {
        session.opened("emulated", 115200);
        return runUntil([&] { return saw<event::Connected>(); }, 20);
    }
    double tattooedLength() const {
        double L = 0;
        for (const auto& p : emu.executed())
            // The needle in the skin: gun on and the tip within the largest liftoff (2.4 mm).
            if (p.gun && !p.rapid && std::max(p.a[2], p.b[2]) <= 2.4 + 2e-3) L += std::hypot(p.b[0] - p.a[0], p.b[1] - p.a[1]);
        return L;
    }
};

struct TempDir {
    TempDir() : path(fs::temp_directory_path() / ("skinscreen-session-" + std::to_string(std::random_device{}()))) {
        fs::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    fs::path path;
};

Checkpoint readCheckpoint(const std::string& path) {
    auto text = readTextFile(path);
    EXPECT_TRUE(text.ok()) << path;
    auto cp = text.ok() ? Checkpoint::fromJson(*text) : std::nullopt;
    EXPECT_TRUE(cp.has_value()) << path;
    return cp.value_or(Checkpoint{});
}

class GrblSessionOn : public ::testing::TestWithParam<bool> {
protected:
    GrblEmulator::Options board() const { return GetParam() ? GrblEmulator::Options::firmwareLike() : GrblEmulator::Options{}; }
};

} // namespace

INSTANTIATE_TEST_SUITE_P(Emulator, GrblSessionOn, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& i) { return i.param ? "FirmwareLike" : "Polite"; });

TEST_P(GrblSessionOn, ConnectsStreamsEveryInkOnceAndSpendsTheCheckpoint) {
    Rig rig(board());
    ASSERT_TRUE(rig.connect());
    EXPECT_EQ(rig.all<event::Connected>().front().rxBuffer, 127);
    ASSERT_TRUE(rig.saw<event::ControllerSettings>());
    EXPECT_FALSE(rig.all<event::ControllerSettings>().front().settings.empty());
    EXPECT_TRUE(rig.session.isReady());

    const auto job = twoInkJob();
    TempDir dir;
    const std::string path = (dir.path / "j.job.json").string();
    rig.session.startJob(job, path);
    ASSERT_TRUE(rig.runUntil([&] { return rig.saw<event::JobFinished>() || rig.saw<event::JobStopped>(); }, 600));
    ASSERT_TRUE(rig.saw<event::JobFinished>()) << (rig.saw<event::JobStopped>() ? rig.all<event::JobStopped>()[0].reason.english() : "");
    EXPECT_EQ(rig.all<event::WaitingForInk>().size(), 2u); // one pause per ink
    EXPECT_FALSE(rig.emu.overflowed());
    EXPECT_NEAR(rig.tattooedLength(), expectedLength(*job), 1e-3 * expectedLength(*job));
    // The last progress is the whole job; the log was opened beside it and said the end.
    const auto progress = rig.all<event::Progress>();
    ASSERT_FALSE(progress.empty());
    EXPECT_DOUBLE_EQ(progress.back().done, double(progress.back().total));
    ASSERT_TRUE(rig.saw<event::OpenLog>());
    EXPECT_EQ(rig.all<event::OpenLog>().front().path, path + ".log");
    const auto logs = rig.all<event::Log>();
    EXPECT_TRUE(std::any_of(logs.begin(), logs.end(), [](const event::Log& l) { return l.line.find("# job finished") != std::string::npos; }));
    // Spent: a finished job is never resumed.
    const Checkpoint cp = readCheckpoint(checkpointPathFor(path));
    EXPECT_EQ(cp.status, Checkpoint::Status::Finished);
}

TEST_P(GrblSessionOn, AnAlarmStopsSafelyTheResumeRepeatsNothingAndASecondResumeIsRefused) {
    Rig rig(board());
    ASSERT_TRUE(rig.connect());
    rig.emu.inject({GrblEmulator::Fault::Kind::AlarmAt, 700, 1});
    const auto job = twoInkJob();
    TempDir dir;
    const std::string path = (dir.path / "j.job.json").string();
    rig.session.startJob(job, path);
    ASSERT_TRUE(rig.runUntil([&] { return rig.saw<event::JobStopped>(); }, 600));
    const event::JobStopped stopped = rig.all<event::JobStopped>().front();
    EXPECT_NE(stopped.reason.english().find("ALARM:1"), std::string::npos) << stopped.reason.english();
    ASSERT_EQ(stopped.checkpointPath, checkpointPathFor(path));
    // The stop sequence: the gun off and the needle raised to the safe height (the raise was
    // acknowledged; let the board finish it), the log synced to disk.
    EXPECT_FALSE(rig.emu.gunOn());
    ASSERT_TRUE(rig.runUntil([&] { return !rig.emu.busy(); }, 10));
    EXPECT_GE(rig.emu.workPosition()[2], job->profile.safeHeightMm - 1e-6);
    EXPECT_TRUE(rig.saw<event::SyncLog>());
    const Checkpoint cp = readCheckpoint(stopped.checkpointPath);
    ASSERT_EQ(cp.status, Checkpoint::Status::Stopped);

    rig.events.clear();
    rig.session.resumeJob(job, path, cp);
    ASSERT_TRUE(rig.runUntil([&] { return rig.saw<event::JobFinished>() || rig.saw<event::JobStopped>() || rig.saw<event::JobRefused>(); }, 600));
    ASSERT_TRUE(rig.saw<event::JobFinished>());
    const double expected = expectedLength(*job), gap = resumePlan(*job, cp).possibleGapMm;
    EXPECT_LE(rig.tattooedLength(), expected + 1e-3 * expected + 1e-3); // a repeat would exceed the job
    EXPECT_GE(rig.tattooedLength(), expected - gap - 1e-3 * expected - 1e-3);

    // The same checkpoint again (a copy kept in memory, as the panel holds it): refused, and not
    // one byte of G-code goes out.
    rig.events.clear();
    const std::size_t before = rig.emu.received().size();
    rig.session.resumeJob(job, path, cp);
    rig.runUntil([] { return false; }, 1.0);
    ASSERT_TRUE(rig.saw<event::JobRefused>());
    EXPECT_NE(rig.all<event::JobRefused>().front().reason.english().find("Not resumed"), std::string::npos);
    const std::string after = rig.emu.received().substr(before);
    EXPECT_TRUE(std::all_of(after.begin(), after.end(), [](char c) { return c == rt::kStatus; })) << after;
}

TEST_P(GrblSessionOn, APortGoneMidJobEndsTheSessionWithACheckpointThatAssumesTheBoardWentOn) {
    Rig rig(board());
    ASSERT_TRUE(rig.connect());
    const auto job = twoInkJob();
    TempDir dir;
    const std::string path = (dir.path / "j.job.json").string();
    rig.session.startJob(job, path);
    ASSERT_TRUE(rig.runUntil([&] { return rig.emu.linesProcessed() > 300; }, 600));
    rig.connectedToBoard = false;
    rig.session.portFailed(Message("device unplugged"), true);
    rig.collect();
    ASSERT_TRUE(rig.saw<event::JobStopped>());
    ASSERT_TRUE(rig.saw<event::Disconnected>());
    EXPECT_FALSE(rig.session.isOpen());
    const Checkpoint cp = readCheckpoint(rig.all<event::JobStopped>().front().checkpointPath);
    EXPECT_EQ(cp.status, Checkpoint::Status::Stopped);
    EXPECT_TRUE(cp.mayHaveContinued);
    // What the board had acknowledged counts as done: the resume starts after all of it.
    EXPECT_GE(resumePlan(*job, cp).fromLine, cp.acknowledged);
}

TEST(GrblSession, ABoardThatNeverAnswersIsResetThreeTimesAndThenGivenUpWithAReason) {
    Rig rig(GrblEmulator::Options{});
    rig.connectedToBoard = false;
    rig.session.opened("/dev/ttyUSB7", 115200);
    ASSERT_TRUE(rig.runUntil([&] { return rig.saw<event::Disconnected>(); }, 30));
    const std::string why = rig.all<event::Disconnected>().front().why.english();
    EXPECT_NE(why.find("No GRBL controller answered on /dev/ttyUSB7"), std::string::npos) << why;
    EXPECT_EQ(rig.all<event::Note>().size(), 2u); // "attempt 1 of 3", "attempt 2 of 3"
    const auto logs = rig.all<event::Log>();
    EXPECT_EQ(std::count_if(logs.begin(), logs.end(), [](const event::Log& l) { return l.line.find("> <0x18>") != std::string::npos; }), 3);
    EXPECT_FALSE(rig.session.isOpen());
    // Closed: nothing more goes out and a job is refused with a reason.
    rig.session.takeOutput();
    rig.events.clear();
    rig.session.startJob(twoInkJob(), {});
    rig.collect();
    EXPECT_TRUE(rig.session.takeOutput().empty());
    ASSERT_TRUE(rig.saw<event::JobRefused>());
    EXPECT_EQ(rig.all<event::JobRefused>().front().reason.english(), "Connect to the machine first.");
}

TEST(GrblSession, SettingsAreWrittenOneAtATimeThenReadBackAndABadLineIsRefusedBeforeAnyIsSent) {
    Rig rig(GrblEmulator::Options{});
    ASSERT_TRUE(rig.connect());
    rig.events.clear();
    rig.session.writeSettings({"$110=2500", "$20=one"});
    rig.collect();
    ASSERT_TRUE(rig.saw<event::Note>());
    EXPECT_NE(rig.all<event::Note>().front().text.english().find("Not a setting: '$20=one'"), std::string::npos);
    EXPECT_EQ(rig.session.takeOutput().find('$'), std::string::npos);

    rig.events.clear();
    const std::size_t before = rig.emu.received().size();
    rig.session.writeSettings({"$110=2500", "$112=700"});
    ASSERT_TRUE(rig.runUntil([&] { return rig.saw<event::ControllerSettings>(); }, 5));
    const std::string sent = rig.emu.received().substr(before);
    const auto a = sent.find("$110=2500\n"), b = sent.find("$112=700\n"), c = sent.find("$$\n");
    ASSERT_NE(a, std::string::npos);
    ASSERT_NE(b, std::string::npos);
    ASSERT_NE(c, std::string::npos);
    EXPECT_LT(a, b);
    EXPECT_LT(b, c);
    const Settings s = rig.all<event::ControllerSettings>().back().settings;
    EXPECT_DOUBLE_EQ(s.at(110), 2500);
    EXPECT_DOUBLE_EQ(s.at(112), 700);
    EXPECT_DOUBLE_EQ(rig.session.settings().at(110), 2500);
}

TEST(GrblSession, ItsLogAndCheckpointNumbersAreTheSameUnderACommaLocale) {
    // The session writes numbers into the run's log (the time of each line, the resume's
    // possible gap) and into checkpoints: C-locale digits whatever the desktop's locale.
    for (const char* name : skinscreen::test::kCommaLocales) {
        skinscreen::test::LocaleGuard locale(name);
        if (!locale.ok()) GTEST_SKIP() << name << " is not installed (packaging/install-deps.sh generates it)";
        Rig rig(GrblEmulator::Options{});
        ASSERT_TRUE(rig.connect());
        rig.emu.inject({GrblEmulator::Fault::Kind::AlarmAt, 300, 1});
        const auto job = twoInkJob();
        TempDir dir;
        const std::string path = (dir.path / "j.job.json").string();
        rig.session.startJob(job, path);
        ASSERT_TRUE(rig.runUntil([&] { return rig.saw<event::JobStopped>(); }, 600));
        const Checkpoint cp = readCheckpoint(rig.all<event::JobStopped>().front().checkpointPath);
        rig.session.resumeJob(job, path, cp);
        rig.collect();
        bool sawGap = false;
        for (const event::Log& l : rig.all<event::Log>()) {
            EXPECT_TRUE(std::isdigit(static_cast<unsigned char>(l.line[7])) && l.line[6] == '.') << name << ": " << l.line;
            // A line written to the controller: no decimal comma in it (a comment may hold a comma).
            if (l.line.find(" > G") != std::string::npos) EXPECT_FALSE(std::regex_search(l.line, std::regex(R"(\d,\d)"))) << name << ": " << l.line;
            if (l.line.find("possible gap ") != std::string::npos) {
                sawGap = true;
                const std::string gap = l.line.substr(l.line.find("possible gap ") + 13);
                EXPECT_NE(gap.find('.'), std::string::npos) << name << ": " << l.line;
            }
        }
        EXPECT_TRUE(sawGap);
        const auto text = readTextFile(checkpointPathFor(path));
        ASSERT_TRUE(text.ok());
        EXPECT_EQ(text->find(": -0,"), std::string::npos);
        ASSERT_TRUE(Checkpoint::fromJson(*text).has_value()) << name;
    }
}
