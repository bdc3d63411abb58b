// The real QSerialPort path: the worker on its thread, a pseudo-terminal, the GRBL emulator.
#include <designloader.h>
#include <grblworker.h>
#include <fabricationtask.h>
#include <machinepanel.h>
#include <preflightdialog.h>
#include <toolpathview.h>
#include <mainwindow.h>
#include <studiodocument.h>
#include <ptygrbl.h>

#include <skinscreen/fabrication/gcodeinterpreter.h>
#include <skinscreen/io/files.h>
#include <skinscreen/machine/jobrunner.h>
#include <skinscreen/project/project.h>

#include <QFile>
#include <QPushButton>
#include <QScopeGuard>
#include <QSettings>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>
#include <QTimer>
#include <QCheckBox>
#include <QElapsedTimer>
#include <QLocale>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include "rowjob.h"

#include <algorithm>
#include <cmath>
#include <random>

using namespace skinscreen;
using namespace skinscreen::ui;
using skinscreen::testing::PtyGrbl;
using skinscreen::testing::GrblEmulator;

namespace {

// Two inks, each pixel inked with probability `density` at one of five liftoffs (0.5–2.1 mm).
LiftoffMaps randomMaps(int w, int h, unsigned seed, float density, std::vector<std::string> ids,
                       std::vector<std::string> names) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0, 1);
    LiftoffMaps m;
    m.width = w;
    m.height = h;
    m.inkIds = std::move(ids);
    m.inkNames = std::move(names);
    for (std::size_t k = 0; k < m.inkIds.size(); ++k) {
        std::vector<float> l(std::size_t(w) * h);
        for (float& v : l) v = u(rng) < density ? 0.5f + 0.4f * std::floor(u(rng) * 5) : NAN;
        m.liftoffMm.push_back(l);
    }
    return m;
}

std::shared_ptr<const TattooJob> smallJob() {
    const LiftoffMaps m = randomMaps(30, 24, 4, 0.7f, {"C", "K"}, {"Cyan", "Black"});
    MachineProfile p;
    p.gunSpinUpS = 0.1;
    auto job = buildJob(m, p, {30 * 0.209, 5, 5}, {});
    EXPECT_TRUE(job.ok());
    return std::make_shared<const TattooJob>(*job);
}

// The panel connected to the emulator behind `pty`, confirming ink changes by itself.
::testing::AssertionResult connectPanel(MachinePanel& panel, PtyGrbl& pty) {
    panel.setAutoContinue(true);
    QSignalSpy connected(panel.connection().worker(), &GrblWorker::connected);
    panel.connectTo(QString::fromStdString(pty.devicePath()));
    if (!connected.wait(10000)) return ::testing::AssertionFailure() << "no connection to " << pty.devicePath();
    return ::testing::AssertionSuccess();
}

double tattooedLength(PtyGrbl& pty) {
    return pty.with([](GrblEmulator& e) {
        double L = 0;
        for (const auto& p : e.executed())
            // The needle in the skin: gun on and the tip within the largest liftoff (2.4 mm; these
            // jobs are flat, without cartridge offsets). Hovering is not tattooing.
            if (p.gun && !p.rapid && std::max(p.a[2], p.b[2]) <= 2.4 + 2e-3) L += std::hypot(p.b[0] - p.a[0], p.b[1] - p.a[1]);
        return L;
    });
}

bool connectTo(MachineConnection& mc, PtyGrbl& pty) {
    QSignalSpy spy(mc.worker(), &GrblWorker::connected);
    const QString dev = QString::fromStdString(pty.devicePath());
    mc.call([w = mc.worker(), dev] { w->openPort(dev, 115200); });
    return spy.wait(10000) && spy.takeFirst().at(1).toInt() == 127;
}

// Answers every ink pause at once, as an operator pressing Continue.
void autoContinue(MachineConnection& mc) {
    QObject::connect(mc.worker(), &GrblWorker::waitingForInk, mc.worker(), [&mc](int, const QString&, const QString&) {
        mc.call([w = mc.worker()] { w->continueWithInk(); });
    });
}

// Every machine test runs against the polite emulator and against one as strict as the GRBL 1.1h
// firmware (banner waiting on open, reset on open, $10=1, sparse WCO:/Ov:, a report interval).
class Board : public ::testing::TestWithParam<bool> {
protected:
    static GrblEmulator::Options options(GrblEmulator::Options base = {}) {
        if (!GetParam()) return base;
        GrblEmulator::Options o = GrblEmulator::Options::firmwareLike();
        o.maxTravelMm = base.maxTravelMm;
        o.settings = base.settings;
        o.pins = base.pins;
        return o;
    }
};
using MachineWorkerOn = Board;
using MachinePanelOn = Board;

} // namespace

INSTANTIATE_TEST_SUITE_P(Emulator, MachineWorkerOn, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& i) { return i.param ? "FirmwareLike" : "Polite"; });
INSTANTIATE_TEST_SUITE_P(Emulator, MachinePanelOn, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& i) { return i.param ? "FirmwareLike" : "Polite"; });

TEST_P(MachineWorkerOn, ConnectsAndStreamsAJobOverAPseudoTerminal) {
    PtyGrbl pty(200.0, options());
    ASSERT_TRUE(pty.ok());
    MachineConnection mc;
    ASSERT_TRUE(connectTo(mc, pty));
    auto job = smallJob();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("j.job.json"));
    autoContinue(mc);
    QSignalSpy done(mc.worker(), &GrblWorker::jobFinished);
    QSignalSpy prog(mc.worker(), &GrblWorker::progress);
    mc.call([w = mc.worker(), job, path] { w->startJob(job, path); });
    ASSERT_TRUE(done.wait(120000));
    EXPECT_FALSE(pty.with([](GrblEmulator& e) { return e.overflowed(); }));
    double expected = 0;
    for (const JobInk& i : job->inks) expected += i.tattooLengthMm;
    EXPECT_NEAR(tattooedLength(pty), expected, 1e-3 * expected);
    EXPECT_GT(prog.count(), 0);
    QFile log(path + QStringLiteral(".log"));
    ASSERT_TRUE(log.open(QIODevice::ReadOnly));
    const QByteArray text = log.readAll();
    EXPECT_TRUE(text.contains("> G21 G90 G94"));
    EXPECT_TRUE(text.contains("< ok"));
}

TEST_P(MachineWorkerOn, AnAlarmStopsSafelyAndTheCheckpointResumesWithoutRepeating) {
    PtyGrbl pty(100.0, options());
    ASSERT_TRUE(pty.ok());
    pty.with([](GrblEmulator& e) { e.inject({GrblEmulator::Fault::Kind::AlarmAt, 700, 1}); return 0; });
    MachineConnection mc;
    ASSERT_TRUE(connectTo(mc, pty));
    auto job = smallJob();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("j.job.json"));
    autoContinue(mc);
    QSignalSpy stopped(mc.worker(), &GrblWorker::jobStopped);
    mc.call([w = mc.worker(), job, path] { w->startJob(job, path); });
    ASSERT_TRUE(stopped.wait(60000));
    const QList<QVariant> args = stopped.takeFirst();
    EXPECT_TRUE(args.at(0).toString().contains(QStringLiteral("ALARM:1"))) << args.at(0).toString().toStdString();
    const QString cpPath = args.at(1).toString();
    ASSERT_FALSE(cpPath.isEmpty());
    // Safe: the gun is off and the needle up.
    EXPECT_FALSE(pty.with([](GrblEmulator& e) { return e.gunOn(); }));
    EXPECT_GE(pty.with([](GrblEmulator& e) { return e.workPosition()[2]; }), 5.0 - 1e-6);
    auto text = readTextFile(cpPath.toStdString());
    ASSERT_TRUE(text.ok());
    auto cp = grbl::Checkpoint::fromJson(*text);
    ASSERT_TRUE(cp);
    if (std::getenv("SKINSCREEN_DEBUG_RESUME")) {
        const auto plan = grbl::resumePlan(*job, *cp);
        std::printf("executed %zu acked %zu sent %zu exact %d pos %s from %zu gap %.3f\n", cp->executed, cp->acknowledged, cp->sent,
                    int(cp->positionExact), cp->position ? "yes" : "no", plan.fromLine, plan.possibleGapMm);
        if (cp->position) std::printf("pos %.3f %.3f %.3f age %.3f\n", (*cp->position)[0], (*cp->position)[1], (*cp->position)[2], cp->positionAgeS);
        for (const auto& l : plan.preamble) std::printf("  pre %s\n", l.c_str());
    }
    QSignalSpy done(mc.worker(), &GrblWorker::jobFinished);
    mc.call([w = mc.worker(), job, path, c = *cp] { w->resumeJob(job, path, c); });
    ASSERT_TRUE(done.wait(120000));
    double expected = 0;
    for (const JobInk& i : job->inks) expected += i.tattooLengthMm;
    // Nothing tattooed twice (a repeat would exceed the job); without an exact stop position the
    // resume may leave what it says it may (touch-up), never more.
    const double gap = grbl::resumePlan(*job, *cp).possibleGapMm;
    EXPECT_LE(tattooedLength(pty), expected + 1e-3 * expected + 1e-3);
    EXPECT_GE(tattooedLength(pty), expected - gap - 1e-3 * expected - 1e-3);
    std::printf("resumed: %.3f of %.3f mm tattooed, possible gap %.3f mm\n", tattooedLength(pty), expected, gap);
}

TEST_P(MachineWorkerOn, AVanishedPortEndsTheJobWithACheckpoint) {
    PtyGrbl pty(100.0, options());
    ASSERT_TRUE(pty.ok());
    MachineConnection mc;
    ASSERT_TRUE(connectTo(mc, pty));
    auto job = smallJob();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("j.job.json"));
    autoContinue(mc);
    QSignalSpy stopped(mc.worker(), &GrblWorker::jobStopped);
    QSignalSpy gone(mc.worker(), &GrblWorker::disconnected);
    mc.call([w = mc.worker(), job, path] { w->startJob(job, path); });
    for (int i = 0; i < 200 && pty.with([](GrblEmulator& e) { return e.linesProcessed(); }) < 300; ++i) QTest::qWait(20);
    pty.vanish();
    ASSERT_TRUE(stopped.wait(20000));
    EXPECT_FALSE(stopped.takeFirst().at(1).toString().isEmpty());
    EXPECT_GE(gone.count() + (gone.wait(2000) ? 1 : 0), 1);
}

TEST_P(MachinePanelOn, TattooShowsThePreflightAndTheStopButtonWhileRunning) {
    PtyGrbl pty(200.0, options());
    ASSERT_TRUE(pty.ok());
    MachinePanel panel;
    panel.setAutoContinue(true);
    QSignalSpy connected(panel.connection().worker(), &GrblWorker::connected);
    panel.connectTo(QString::fromStdString(pty.devicePath()));
    ASSERT_TRUE(connected.wait(10000));
    auto job = smallJob();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("p.job.json"));
    ASSERT_TRUE(saveJobFile(path.toStdString(), *job).ok());
    ASSERT_TRUE(panel.loadJob(path));
    const QString pre = panel.preflightText();
    EXPECT_TRUE(pre.contains(QStringLiteral("Ink order: Cyan")));
    EXPECT_TRUE(pre.contains(QStringLiteral("flat, no height map")));
    EXPECT_TRUE(pre.contains(QStringLiteral("Design on the bed: X 5.0")));
    // Jogging with the keyboard: the move runs while the key is held and stops on release.
    panel.setFocusPolicy(Qt::StrongFocus);
    panel.setJogSpeed(0.1); // 50 mm would take 2.5 s here: the release comes first
    const double before = pty.with([](GrblEmulator& e) { return e.workPosition()[0]; });
    QTest::keyPress(&panel, Qt::Key_Right);
    for (int i = 0; i < 100 && pty.with([](GrblEmulator& e) { return e.state(); }) != grbl::MachineState::Jog; ++i) QTest::qWait(10);
    EXPECT_EQ(pty.with([](GrblEmulator& e) { return e.state(); }), grbl::MachineState::Jog);
    QTest::keyRelease(&panel, Qt::Key_Right);
    for (int i = 0; i < 100 && pty.with([](GrblEmulator& e) { return e.state(); }) != grbl::MachineState::Idle; ++i) QTest::qWait(10);
    EXPECT_EQ(pty.with([](GrblEmulator& e) { return e.state(); }), grbl::MachineState::Idle);
    const double jogged = pty.with([](GrblEmulator& e) { return e.workPosition()[0]; }) - before;
    EXPECT_GT(jogged, 0.0);
    EXPECT_LT(jogged, 50.0); // cancelled before the end of the 50 mm jog
    // The pad as Candle's and UGS's: Y+ above Y− (issue 31, item 12), and the Up key is Y+.
    panel.show();
    auto* yPlus = panel.findChild<QPushButton*>(QStringLiteral("jogYPlus"));
    auto* yMinus = panel.findChild<QPushButton*>(QStringLiteral("jogYMinus"));
    ASSERT_TRUE(yPlus && yMinus);
    EXPECT_LT(yPlus->mapTo(&panel, QPoint()).y(), yMinus->mapTo(&panel, QPoint()).y());
    const double y0 = pty.with([](GrblEmulator& e) { return e.workPosition()[1]; });
    QTest::keyPress(&panel, Qt::Key_Up);
    for (int i = 0; i < 100 && pty.with([](GrblEmulator& e) { return e.state(); }) != grbl::MachineState::Jog; ++i) QTest::qWait(10);
    QTest::qWait(30);
    QTest::keyRelease(&panel, Qt::Key_Up);
    for (int i = 0; i < 100 && pty.with([](GrblEmulator& e) { return e.state(); }) != grbl::MachineState::Idle; ++i) QTest::qWait(10);
    EXPECT_GT(pty.with([](GrblEmulator& e) { return e.workPosition()[1]; }), y0) << "Up jogs Y+";
    // Tattoo shows the pre-flight as a page with a checklist (issue 31, item 12: it was a dense
    // message box): Start only once every item is ticked; Cancel sends nothing.
    int shown = 0;
    bool startedDisabled = false, enabledWhenTicked = false;
    QString sections;
    const auto conn = QObject::connect(&panel, &MachinePanel::preflightShown, &panel, [&](PreflightDialog* d) {
        ++shown;
        sections = d->text();
        startedDisabled = !d->startButton()->isEnabled();
        QTimer::singleShot(0, d, [&, d] {
            d->tickAll();
            enabledWhenTicked = d->startButton()->isEnabled();
            d->reject();
        });
    });
    const std::size_t sentBefore = pty.with([](GrblEmulator& e) { return e.executed().size(); });
    panel.tattoo(true);
    QObject::disconnect(conn);
    EXPECT_EQ(shown, 1);
    EXPECT_TRUE(startedDisabled) << "nothing ticked: no start";
    EXPECT_TRUE(enabledWhenTicked);
    EXPECT_FALSE(panel.isRunning()) << "cancelled";
    EXPECT_EQ(pty.with([](GrblEmulator& e) { return e.executed().size(); }), sentBefore);
    for (const char* part : {"Controller", "covers X 5.0", "Cyan", "Tattooing", "flat, no height map", "Work zero is set on the skin surface",
                             "The first ink (Cyan) is in the cartridge"})
        EXPECT_TRUE(sections.contains(QString::fromUtf8(part))) << part << "\n" << sections.toStdString();
    QSignalSpy finished(&panel, &MachinePanel::finished);
    panel.tattoo(false);
    EXPECT_TRUE(panel.isRunning());
    EXPECT_TRUE(panel.stopButtonVisible());
    ASSERT_TRUE(finished.wait(120000));
    EXPECT_FALSE(panel.stopButtonVisible());
}

TEST_P(MachineWorkerOn, AHundredThousandLineJobOverThePtyNeverOverflowsTheBuffer) {
    // The real serial path with the emulated 128-byte buffer; simulated time runs 1000x.
    const LiftoffMaps m = randomMaps(260, 160, 11, 0.9f, {"C", "M"}, {"Cyan", "Magenta"});
    MachineProfile p;
    p.tattooFeedMmPerMin = 3000;
    p.gunSpinUpS = 0.05;
    auto built = buildJob(m, p, {m.width * 0.209, 5, 5}, {});
    ASSERT_TRUE(built.ok());
    auto job = std::make_shared<const TattooJob>(std::move(*built));
    std::size_t lines = 0;
    for (const JobInk& i : job->inks) lines += i.gcode.size();
    ASSERT_GE(lines, 100000u);
    PtyGrbl pty(1000.0, options());
    ASSERT_TRUE(pty.ok());
    MachineConnection mc;
    ASSERT_TRUE(connectTo(mc, pty));
    autoContinue(mc);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("big.job.json"));
    QSignalSpy done(mc.worker(), &GrblWorker::jobFinished);
    QSignalSpy stopped(mc.worker(), &GrblWorker::jobStopped);
    QElapsedTimer t;
    t.start();
    mc.call([w = mc.worker(), job, path] { w->startJob(job, path); });
    ASSERT_TRUE(done.wait(300000)) << (stopped.isEmpty() ? std::string("timeout") : stopped.first().at(0).toString().toStdString());
    EXPECT_FALSE(pty.with([](GrblEmulator& e) { return e.overflowed(); }));
    const int peak = pty.with([](GrblEmulator& e) { return e.peakRxBytes(); });
    EXPECT_LE(peak, 128);
    EXPECT_GE(peak, 100);
    double expected = 0;
    for (const JobInk& i : job->inks) expected += i.tattooLengthMm;
    EXPECT_NEAR(tattooedLength(pty), expected, 1e-3 * expected);
    std::printf("%zu lines over the pty in %.1f s, peak receive buffer %d bytes\n", lines, t.elapsed() / 1000.0, peak);
}

// What a real board does at connect (issue: 3 of 3 first connections failed): a banner already
// waiting when the port opens, a board that resets when the port opens (input lost while it
// reboots, then its banner), and a board locked in Alarm. Every connect succeeds, reads $$ and
// says when the controller is locked.
TEST(MachineWorker, ConnectsToStrictBoardsEveryTime) {
    struct Case {
        const char* name;
        GrblEmulator::Options options;
        int times;
    };
    GrblEmulator::Options queued, dtr, alarm;
    queued.bannerQueued = true;
    dtr.resetOnOpenS = 1.5;   // simulated seconds, like an Arduino's bootloader
    dtr.bannerQueued = true;  // and the last banner still waiting
    alarm.alarmLocked = true;
    const std::vector<Case> cases = {{"banner queued", queued, 100}, {"reset on open", dtr, 100}, {"alarm-locked", alarm, 100}};
    for (const Case& c : cases) {
        int ok = 0, lockedSaid = 0;
        for (int i = 0; i < c.times; ++i) {
            PtyGrbl pty(100.0, c.options);
            ASSERT_TRUE(pty.ok());
            MachineConnection mc;
            GrblWorker::Options wo;
            wo.drainQuietMs = 40; // the emulator runs 100x real time; a board's quiet moment is shorter here
            mc.call([w = mc.worker(), wo] { w->setOptions(wo); });
            QSignalSpy connected(mc.worker(), &GrblWorker::connected);
            QSignalSpy messages(mc.worker(), &GrblWorker::message);
            QSignalSpy gone(mc.worker(), &GrblWorker::disconnected);
            const QString dev = QString::fromStdString(pty.devicePath());
            mc.call([w = mc.worker(), dev] { w->openPort(dev, 115200); });
            if (connected.wait(10000)) ++ok;
            else ADD_FAILURE() << c.name << ": connect " << i << " failed: "
                               << (gone.isEmpty() ? std::string("(no reason)") : gone.first().at(0).toString().toStdString());
            QTest::qWait(30);
            for (const auto& m : messages)
                if (m.at(0).toString().contains(QStringLiteral("locked"))) ++lockedSaid;
            EXPECT_TRUE(gone.isEmpty()) << c.name;
            // The controller's settings were read.
            bool travel = false;
            QMetaObject::invokeMethod(mc.worker(), [w = mc.worker(), &travel] { travel = w->settings().count(130) == 1; },
                                      Qt::BlockingQueuedConnection);
            mc.call([w = mc.worker()] { w->closePort(); });
            QTest::qWait(5);
            EXPECT_TRUE(travel) << c.name << " " << i;
        }
        EXPECT_EQ(ok, c.times) << c.name;
        if (c.options.alarmLocked) EXPECT_GE(lockedSaid, c.times) << "every alarm-locked connect says so";
    }
}

// The pre-flight holds the controller check: a board whose $110 is slower than the profile's rapid
// rate is a timing note; one whose X travel ($130) the job leaves is refused before anything is
// sent. Active input pins (Pn:) are shown while they are active and cleared when released.
TEST_P(MachinePanelOn, PreflightChecksTheControllersSettingsAndShowsActivePins) {
    auto job = smallJob();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("p.job.json"));
    ASSERT_TRUE(saveJobFile(path.toStdString(), *job).ok());
    {
        GrblEmulator::Options base;
        base.settings = {{110, 1500}, {11, 0.002}};
        base.pins = "XD";
        PtyGrbl pty(200.0, options(base));
        ASSERT_TRUE(pty.ok());
        MachinePanel panel;
        panel.setAutoContinue(true);
        EXPECT_TRUE(panel.reviewJob().refusals.isEmpty());
        ASSERT_TRUE(panel.loadJob(path));
        EXPECT_TRUE(panel.preflightText().contains(QStringLiteral("not connected"))) << panel.preflightText().toStdString();
        QSignalSpy connected(panel.connection().worker(), &GrblWorker::connected);
        panel.connectTo(QString::fromStdString(pty.devicePath()));
        ASSERT_TRUE(connected.wait(10000));
        QTest::qWait(100);
        const MachinePanel::ControllerReview review = panel.reviewJob();
        EXPECT_TRUE(review.checked);
        EXPECT_TRUE(review.refusals.isEmpty()) << review.refusals.join(QStringLiteral("; ")).toStdString();
        const QString pre = panel.preflightText();
        EXPECT_TRUE(pre.contains(QStringLiteral("Controller notes (timing)"))) << pre.toStdString();
        EXPECT_TRUE(pre.contains(QStringLiteral("$110=1500"))) << pre.toStdString();
        EXPECT_TRUE(pre.contains(QStringLiteral("$11=0.002"))) << pre.toStdString();
        for (int i = 0; i < 100 && panel.pinsText().isEmpty(); ++i) QTest::qWait(10);
        EXPECT_EQ(panel.pinsText(), QStringLiteral("X limit, door"));
        pty.with([](GrblEmulator& e) { e.setPins(""); return 0; });
        for (int i = 0; i < 100 && !panel.pinsText().isEmpty(); ++i) QTest::qWait(10);
        EXPECT_TRUE(panel.pinsText().isEmpty()) << "released pins are cleared (GRBL leaves Pn: out)";
    }
    GrblEmulator::Options narrow;
    narrow.maxTravelMm = {8, 180, 30}; // the job reaches X 11.3
    PtyGrbl pty(200.0, options(narrow));
    ASSERT_TRUE(pty.ok());
    MachinePanel panel;
    panel.setAutoContinue(true);
    ASSERT_TRUE(panel.loadJob(path));
    QSignalSpy connected(panel.connection().worker(), &GrblWorker::connected);
    panel.connectTo(QString::fromStdString(pty.devicePath()));
    ASSERT_TRUE(connected.wait(10000));
    QTest::qWait(100);
    const QString pre = panel.preflightText();
    EXPECT_TRUE(pre.contains(QStringLiteral("This job will not run"))) << pre.toStdString();
    EXPECT_TRUE(pre.contains(QStringLiteral("$130"))) << pre.toStdString();
    QSignalSpy stopped(&panel, &MachinePanel::stopped);
    panel.tattoo(false);
    EXPECT_FALSE(panel.isRunning());
    ASSERT_EQ(stopped.count(), 1);
    EXPECT_TRUE(stopped.first().at(0).toString().contains(QStringLiteral("$130")));
    QTest::qWait(100);
    EXPECT_EQ(pty.with([](GrblEmulator& e) { return e.linesProcessed(); }), 0) << "nothing of the job was sent";
}

namespace {
// What the emulator executed from piece `from` on.
std::vector<GrblEmulator::Piece> piecesFrom(PtyGrbl& pty, std::size_t from) {
    return pty.with([from](GrblEmulator& e) {
        const auto& all = e.executed();
        return std::vector<GrblEmulator::Piece>(all.begin() + std::ptrdiff_t(std::min(from, all.size())), all.end());
    });
}
std::size_t pieceCount(PtyGrbl& pty) { return pty.with([](GrblEmulator& e) { return e.executed().size(); }); }
} // namespace

// Before the needle: the frame traces the tattooed area's outline and the air run the job's route,
// both at the safe height with the gun off; the dry run streams every line in check mode and
// moves nothing, and names a line the controller refuses.
TEST_P(MachinePanelOn, FramesAirRunsAndDryRunsTheJobWithoutTheNeedleInTheSkin) {
    PtyGrbl pty(200.0, options());
    ASSERT_TRUE(pty.ok());
    MachinePanel panel;
    panel.setAutoContinue(true);
    QSignalSpy connected(panel.connection().worker(), &GrblWorker::connected);
    panel.connectTo(QString::fromStdString(pty.devicePath()));
    ASSERT_TRUE(connected.wait(10000));
    auto job = smallJob();
    panel.setJob(job, QString());
    const double safe = job->profile.safeHeightMm;
    QSignalSpy finished(&panel, &MachinePanel::finished);
    QSignalSpy stopped(&panel, &MachinePanel::stopped);

    // Frame: the bounding box of the tattooed points, gun off, at the safe height.
    const auto pts = tattooedPoints(*job);
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (const auto& q : pts) x0 = std::min(x0, q[0]), x1 = std::max(x1, q[0]), y0 = std::min(y0, q[1]), y1 = std::max(y1, q[1]);
    std::size_t from = pieceCount(pty);
    panel.frame(FrameShape::BoundingBox);
    EXPECT_TRUE(panel.isRunning());
    EXPECT_TRUE(panel.stopButtonVisible());
    EXPECT_FALSE(panel.console()->commandEnabled());
    ASSERT_TRUE(finished.wait(60000)) << (stopped.isEmpty() ? std::string() : stopped.first().at(0).toString().toStdString());
    double fx0 = 1e9, fx1 = -1e9, fy0 = 1e9, fy1 = -1e9;
    for (const auto& p : piecesFrom(pty, from)) {
        EXPECT_FALSE(p.gun);
        if (std::hypot(p.b[0] - p.a[0], p.b[1] - p.a[1]) < 1e-9) continue;
        EXPECT_NEAR(p.a[2], safe, 1e-6);
        EXPECT_NEAR(p.b[2], safe, 1e-6);
        fx0 = std::min(fx0, p.b[0]), fx1 = std::max(fx1, p.b[0]), fy0 = std::min(fy0, p.b[1]), fy1 = std::max(fy1, p.b[1]);
    }
    EXPECT_NEAR(fx0, x0, 1e-3);
    EXPECT_NEAR(fx1, x1, 1e-3);
    EXPECT_NEAR(fy0, y0, 1e-3);
    EXPECT_NEAR(fy1, y1, 1e-3);
    EXPECT_TRUE(panel.console()->commandEnabled());

    // Air run: the job's XY route, all of it, gun off at the safe height.
    double route = 0;
    for (const JobInk& ink : job->inks) {
        GcodeInterpreter gi;
        for (const std::string& l : ink.gcode)
            if (auto st = gi.execute(l); st && st->motion() && !std::isnan(st->from[0]) && !std::isnan(st->from[1]))
                route += std::hypot(st->to[0] - st->from[0], st->to[1] - st->from[1]);
    }
    from = pieceCount(pty);
    finished.clear();
    panel.airRun();
    ASSERT_TRUE(finished.wait(120000));
    double flown = 0;
    for (const auto& p : piecesFrom(pty, from)) {
        EXPECT_FALSE(p.gun);
        const double xy = std::hypot(p.b[0] - p.a[0], p.b[1] - p.a[1]);
        if (xy > 1e-9) EXPECT_NEAR(std::min(p.a[2], p.b[2]), safe, 1e-6);
        flown += xy;
    }
    // The route from the frame's last corner to the job's first point is the only addition.
    EXPECT_GE(flown, route - 1e-3);
    EXPECT_LE(flown, route + std::hypot(x1 - x0, y1 - y0) + 1e-3);

    // Dry run: every line in check mode, nothing moves. Its progress line is its own, not the
    // last run's (issue 31, item 12: it showed the frame's "9 of 9 lines").
    from = pieceCount(pty);
    finished.clear();
    QSignalSpy dryProgress(panel.connection().worker(), &GrblWorker::progress);
    QSignalSpy said(panel.connection().worker(), &GrblWorker::message);
    panel.dryRun();
    EXPECT_EQ(panel.progressText(), QStringLiteral("Starting…")) << "nothing of the air run's progress stays";
    ASSERT_TRUE(finished.wait(60000)) << panel.dryRunText().toStdString();
    if (!dryProgress.isEmpty()) EXPECT_TRUE(panel.progressText().startsWith(QStringLiteral("Dry run"))) << panel.progressText().toStdString();
    // GRBL's bare "[MSG:Enabled]" is said in words.
    QStringList messages;
    for (const QList<QVariant>& m : said) messages << m.at(0).toString();
    EXPECT_TRUE(messages.join(QLatin1Char('\n')).contains(QStringLiteral("check mode is on"))) << messages.join(QLatin1Char('|')).toStdString();
    EXPECT_FALSE(messages.contains(QStringLiteral("Enabled")));
    EXPECT_TRUE(panel.dryRunText().contains(QStringLiteral("accepted all"))) << panel.dryRunText().toStdString();
    EXPECT_EQ(pieceCount(pty), from);
    for (int i = 0; i < 100 && panel.stateText() != QLatin1String("Idle"); ++i) QTest::qWait(10);
    EXPECT_EQ(panel.stateText(), QStringLiteral("Idle"));
    // A line the controller refuses is named with GRBL's meaning of the error.
    pty.with([](GrblEmulator& e) {
        e.inject({GrblEmulator::Fault::Kind::ErrorAt, e.linesProcessed() + 12, 33});
        return 0;
    });
    stopped.clear();
    panel.dryRun();
    ASSERT_TRUE(stopped.wait(60000));
    EXPECT_TRUE(panel.dryRunText().contains(QStringLiteral("refused 1 of"))) << panel.dryRunText().toStdString();
    EXPECT_TRUE(panel.dryRunText().contains(QString::fromStdString(grbl::errorText(33)))) << panel.dryRunText().toStdString();
    EXPECT_EQ(pieceCount(pty), from);
}

// The feed override during a job: sent as GRBL's real-time bytes, reported back (Ov:), shown, and
// the time left follows it.
TEST_P(MachineWorkerOn, TheFeedOverrideIsShownAndTheTimeLeftFollowsIt) {
    GrblEmulator::Options set; // a controller set up as the profile: the override alone changes the clock
    set.settings = {{112, 1800}, {122, 1500}};
    PtyGrbl pty(4.0, options(set));
    ASSERT_TRUE(pty.ok());
    MachinePanel panel;
    ASSERT_TRUE(connectPanel(panel, pty));
    auto job = smallJob();
    panel.setJob(job, QString());
    QSignalSpy left(panel.connection().worker(), &GrblWorker::timeLeft);
    QSignalSpy ov(panel.connection().worker(), &GrblWorker::overridesChanged);
    const auto at = pty.with([](GrblEmulator& e) { return e.workPosition(); });
    panel.tattoo(false);
    ASSERT_TRUE(left.wait(10000));
    ASSERT_TRUE(left.wait(10000));
    const MachineTime before = left.last().at(0).value<MachineTime>();
    EXPECT_GT(before.tattooing, 10.0);
    // The time left is on the controller's rates, from where it stood.
    const grbl::Settings asProfile = {{110, 3000}, {111, 3000}, {112, 1800}, {120, 200}, {121, 200}, {122, 1500}, {11, 0.01}};
    EXPECT_LE(before.total(), grbl::jobTimeOnController(*job, asProfile, at).total() + 1e-6);
    EXPECT_TRUE(panel.timeLeftText().contains(QStringLiteral("tattooing"))) << panel.timeLeftText().toStdString();
    for (int i = 0; i < 5; ++i) panel.overrideFeed(-10);
    for (int i = 0; i < 200 && panel.feedOverride() != 50; ++i) QTest::qWait(10);
    EXPECT_EQ(panel.feedOverride(), 50);
    EXPECT_EQ(pty.with([](GrblEmulator& e) { return e.overrides()[0]; }), 50);
    EXPECT_GE(ov.count(), 1);
    left.clear();
    ASSERT_TRUE(left.wait(10000));
    const MachineTime after = left.last().at(0).value<MachineTime>();
    // Cruising along the rows at half the feed: the tattooing left nearly doubles (a second or two
    // of it ran in between).
    EXPECT_GT(after.tattooing, 1.6 * before.tattooing) << before.tattooing << " -> " << after.tattooing;
    EXPECT_LT(after.tattooing, 2.0 * before.tattooing + 1e-6);
    panel.overrideFeed(0);
    for (int i = 0; i < 200 && panel.feedOverride() != 100; ++i) QTest::qWait(10);
    EXPECT_EQ(panel.feedOverride(), 100);
    panel.overrideGun(10);
    for (int i = 0; i < 200 && panel.gunOverride() != 110; ++i) QTest::qWait(10);
    EXPECT_EQ(panel.gunOverride(), 110);
    QSignalSpy stopped(&panel, &MachinePanel::stopped);
    panel.connection().call([w = panel.connection().worker()] { w->stop(); });
    ASSERT_TRUE(stopped.wait(20000));
}

// Set Work Zero said nothing (issue 31, item 12): it now says what it did, and the work
// position then reads zero.
TEST_P(MachinePanelOn, SetWorkZeroSaysWhatItDidAndThePositionReadsZero) {
    PtyGrbl pty(50.0, options());
    ASSERT_TRUE(pty.ok());
    MachinePanel panel;
    QSignalSpy connected(panel.connection().worker(), &GrblWorker::connected);
    panel.connectTo(QString::fromStdString(pty.devicePath()));
    ASSERT_TRUE(connected.wait(10000));
    auto* zero = panel.findChild<QPushButton*>(QStringLiteral("setWorkZeroButton"));
    ASSERT_NE(zero, nullptr);
    QSignalSpy moved(panel.connection().worker(), &GrblWorker::position);
    zero->click();
    EXPECT_TRUE(panel.logText().contains(QStringLiteral("Work zero set"))) << panel.logText().toStdString();
    const QString zeros = QStringLiteral("X %1  Y %1  Z %1").arg(QLocale().toString(0.0, 'f', 3));
    // A controller that sends its work offset only every few reports (GRBL: 10 to 30) shows it late.
    for (int i = 0; i < 500 && panel.positionText() != zeros; ++i) QTest::qWait(20);
    EXPECT_EQ(panel.positionText(), zeros);
}

// Issue 31, item 13: the progress and the time left moved only as GRBL acknowledged lines, so
// they stood still through a pass whose rows are single long moves. Over the pseudo-terminal, at
// twice real time, a row of one 8 s move: the bar and the time left move with the needle.
TEST_P(MachinePanelOn, TheBarAndTheTimeLeftMoveWithinALongRow) {
    PtyGrbl pty(2.0, options());
    ASSERT_TRUE(pty.ok());
    MachinePanel panel;
    panel.setAutoContinue(true);
    QSignalSpy connected(panel.connection().worker(), &GrblWorker::connected);
    panel.connectTo(QString::fromStdString(pty.devicePath()));
    ASSERT_TRUE(connected.wait(10000));
    auto built = skinscreen::testing::longRowJob(200, 3, 300, 0.1);
    ASSERT_TRUE(built.ok());
    auto job = std::make_shared<const TattooJob>(*built);
    panel.setJob(job, QString());
    QSignalSpy prog(panel.connection().worker(), &GrblWorker::progress);
    panel.tattoo(false);
    // Half a row in: a few seconds of reports along one move.
    ASSERT_TRUE(prog.wait(10000));
    QTest::qWait(1500);
    prog.clear();
    QTest::qWait(2000);
    ASSERT_GT(prog.count(), 5);
    int moved = 0, sameLine = 0;
    for (int i = 1; i < prog.count(); ++i) {
        const double d0 = prog.at(i - 1).at(0).toDouble(), d1 = prog.at(i).at(0).toDouble();
        const double e0 = prog.at(i - 1).at(3).toDouble(), e1 = prog.at(i).at(3).toDouble();
        EXPECT_GE(d1, d0);
        moved += d1 > d0 && e1 < e0;
        sameLine += qint64(d1) == qint64(d0);
    }
    std::printf("%lld reports: %d moved the bar and the time left, %d within one line\n", qint64(prog.count()), moved, sameLine);
    // The live tool position on the job's path (issue 31, item 12): the cross is where the
    // controller says the needle is, on a move of the ink.
    ToolpathView* view = panel.toolpathView();
    ASSERT_TRUE(view->toolPosition());
    ASSERT_FALSE(view->paths().empty()) << "computed long since";
    const QPointF at = *view->toolPosition();
    double nearest = 1e9;
    for (const TimedMove& m : view->paths()[0].moves) {
        const QPointF a(m.from[0], m.from[1]), b(m.to[0], m.to[1]), d = b - a;
        const double len2 = QPointF::dotProduct(d, d);
        const double t = len2 > 0 ? std::clamp(QPointF::dotProduct(at - a, d) / len2, 0.0, 1.0) : 0.0;
        const QPointF q = a + t * d;
        nearest = std::min(nearest, std::hypot(at.x() - q.x(), at.y() - q.y()));
    }
    EXPECT_LT(nearest, 0.05) << "the cross stands on the path";
    EXPECT_GE(moved, (prog.count() - 1) * 3 / 4) << "the time left moves as the needle does";
    EXPECT_GE(sameLine, 1) << "within one line too";
    QSignalSpy stopped(&panel, &MachinePanel::stopped);
    panel.connection().call([w = panel.connection().worker()] { w->stop(); });
    ASSERT_TRUE(stopped.wait(20000));
}

// The console: every line sent and received, filterable, GRBL's error numbers in words, a command
// sent by hand; the controller's $$ beside the profile, disagreements marked.
TEST_P(MachinePanelOn, TheConsoleFiltersExplainsAndSendsCommandsAndTheSettingsSitBesideTheProfile) {
    PtyGrbl pty(200.0, options());
    ASSERT_TRUE(pty.ok());
    MachinePanel panel;
    panel.setAutoContinue(true);
    panel.setMachineProfile(MachineProfile{});
    QSignalSpy connected(panel.connection().worker(), &GrblWorker::connected);
    panel.connectTo(QString::fromStdString(pty.devicePath()));
    ASSERT_TRUE(connected.wait(10000));
    QTest::qWait(100);
    MachineConsole* c = panel.console();
    auto any = [&](const QString& needle) {
        const QStringList l = c->shownLines();
        return std::any_of(l.begin(), l.end(), [&](const QString& s) { return s.contains(needle); });
    };
    EXPECT_TRUE(any(QStringLiteral("> $$")));
    EXPECT_TRUE(any(QStringLiteral("< $112=")));
    EXPECT_TRUE(c->commandEnabled());
    // A G1 without a feed rate: GRBL's error:22, said in words.
    c->submit(QStringLiteral("G1 X1"));
    for (int i = 0; i < 200 && !any(QStringLiteral("error:22")); ++i) QTest::qWait(10);
    EXPECT_TRUE(any(QStringLiteral("error:22  — ") + QString::fromStdString(grbl::errorText(22))));
    EXPECT_EQ(MachineConsole::explained(QStringLiteral("ALARM:2")),
              QStringLiteral("ALARM:2  — ") + QString::fromStdString(grbl::alarmText(2)));
    c->setFilter(QStringLiteral("error"));
    ASSERT_FALSE(c->shownLines().isEmpty());
    for (const QString& l : c->shownLines()) EXPECT_TRUE(l.contains(QStringLiteral("error"), Qt::CaseInsensitive)) << l.toStdString();
    c->setFilter(QString());
    c->setShown(true, false, false);
    ASSERT_FALSE(c->shownLines().isEmpty());
    for (const QString& l : c->shownLines()) EXPECT_TRUE(l.contains(QStringLiteral(" > "))) << l.toStdString();
    c->setShown(true, true, true);
    // The emulator's $112=120 and $122=50 (GRBL's defaults) are far below the profile's Z, and
    // its soft limits are off.
    ControllerSettingsView* sv = panel.settingsView();
    EXPECT_EQ(sv->disagreements(), 3);
    bool z = false;
    for (int r = 0; r < sv->table()->rowCount(); ++r)
        if (sv->table()->item(r, 0)->text() == QLatin1String("$112")) {
            z = true;
            EXPECT_EQ(sv->table()->item(r, 2)->text(), QStringLiteral("120 mm/min"));
            EXPECT_EQ(sv->table()->item(r, 3)->text(), QStringLiteral("at least 1800 mm/min"));
            EXPECT_TRUE(sv->table()->item(r, 4)->text().contains(QStringLiteral("takes longer")));
        }
    EXPECT_TRUE(z);
    // $$ by hand reads the settings again: a board whose Z was set up in the meantime agrees.
    pty.with([](GrblEmulator& e) {
        e.setSetting(112, 1800);
        e.setSetting(122, 1500);
        e.setSetting(20, 1);
        return 0;
    });
    QSignalSpy settings(panel.connection().worker(), &GrblWorker::controllerSettings);
    c->submit(QStringLiteral("$$"));
    // The worker's signal may come before wait() starts (it is emitted on the worker's thread).
    ASSERT_TRUE(settings.count() > 0 || settings.wait(5000)) << c->shownLines().join(QLatin1Char('\n')).toStdString();
    QTest::qWait(20);
    EXPECT_EQ(sv->disagreements(), 0);
}

// Issue 32: the job's time on the controller in use beside the profile's. GRBL's stock Z
// ($112=120 mm/min, $122=50 mm/s², the emulator's) is far below the profile's 1800 and 1500:
// every run's ends take longer, and the panel says by how much; once the controller agrees,
// one figure again.
TEST_P(MachinePanelOn, TheJobsTimeOnThisControllerStandsBesideTheProfiles) {
    PtyGrbl pty(200.0, options());
    ASSERT_TRUE(pty.ok());
    MachinePanel panel;
    panel.setAutoContinue(true);
    QSignalSpy connected(panel.connection().worker(), &GrblWorker::connected);
    QSignalSpy settings(panel.connection().worker(), &GrblWorker::controllerSettings);
    auto job = smallJob();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("t.job.json"));
    ASSERT_TRUE(saveJobFile(path.toStdString(), *job).ok());
    ASSERT_TRUE(panel.loadJob(path));
    EXPECT_TRUE(panel.controllerEstimateText().isEmpty()) << "not connected: the profile's figure alone";
    panel.connectTo(QString::fromStdString(pty.devicePath()));
    ASSERT_TRUE(connected.wait(10000));
    ASSERT_TRUE(settings.count() > 0 || settings.wait(5000));
    QTest::qWait(20);
    const grbl::Settings stock = {{110, 3000}, {111, 3000}, {112, 120}, {120, 200}, {121, 200}, {122, 50}, {11, 0.01}};
    for (int i = 0; i < 100 && !panel.positionText().contains(QLatin1Char('0')); ++i) QTest::qWait(20);
    QTest::qWait(100);
    const auto at = pty.with([](GrblEmulator& e) { return e.workPosition(); });
    const grbl::ControllerEstimate e = grbl::estimateOnController(*job, stock, at);
    const double here = e.controllerSeconds, profile = e.profileSeconds;
    EXPECT_GT(e.travelToStartSeconds, 0.1) << "from where the machine stands";
    EXPECT_NEAR(here, grbl::jobTimeOnController(*job, stock, at).total(), 1e-9);
    std::printf("small job: %.1f s on stock GRBL Z, %.1f s by the profile\n", here, profile);
    EXPECT_GT(here, profile * 1.2) << "the slow Z costs time at every run's ends";
    const MachineProfile onIt = grbl::profileOnController(job->profile, stock);
    EXPECT_DOUBLE_EQ(onIt.zFeedMmPerMin, 120);
    EXPECT_DOUBLE_EQ(onIt.zAccelMmPerS2, 50);
    EXPECT_DOUBLE_EQ(onIt.xyAccelMmPerS2, 200);
    const QString text = panel.controllerEstimateText();
    EXPECT_TRUE(text.contains(QStringLiteral("on this controller"))) << text.toStdString();
    EXPECT_TRUE(text.contains(formatDuration(here))) << text.toStdString();
    EXPECT_TRUE(text.contains(formatDuration(profile))) << text.toStdString();
    EXPECT_TRUE(panel.jobText().contains(text)) << panel.jobText().toStdString();
    // The controller set up as the profile: one figure again.
    pty.with([](GrblEmulator& e) {
        e.setSetting(112, 1800);
        e.setSetting(122, 1500);
        return 0;
    });
    settings.clear();
    panel.console()->submit(QStringLiteral("$$"));
    ASSERT_TRUE(settings.count() > 0 || settings.wait(5000));
    QTest::qWait(20);
    EXPECT_TRUE(panel.controllerEstimateText().isEmpty()) << panel.controllerEstimateText().toStdString();
    EXPECT_TRUE(panel.jobText().contains(QStringLiteral("about"))) << panel.jobText().toStdString();
}

// Issue 32: the worker's ETA (the time left, and the progress line's ETA) is on the connected
// controller's rates from where the machine stands, not on the profile's: on GRBL's stock Z the
// first figure the artist sees is the controller's estimate, far above the profile's.
TEST_P(MachineWorkerOn, TheTimeLeftIsOnTheControllersRates) {
    PtyGrbl pty(4.0, options());
    ASSERT_TRUE(pty.ok());
    MachinePanel panel;
    ASSERT_TRUE(connectPanel(panel, pty));
    auto job = smallJob();
    panel.setJob(job, QString());
    QTest::qWait(300); // a status report or two: the position
    const auto at = pty.with([](GrblEmulator& e) { return e.workPosition(); });
    QSignalSpy left(panel.connection().worker(), &GrblWorker::timeLeft);
    QSignalSpy prog(panel.connection().worker(), &GrblWorker::progress);
    panel.tattoo(false);
    ASSERT_TRUE(left.wait(10000));
    const MachineTime first = left.first().at(0).value<MachineTime>();
    const grbl::Settings stock = {{110, 3000}, {111, 3000}, {112, 120}, {120, 200}, {121, 200}, {122, 50}, {11, 0.01}};
    const double here = grbl::jobTimeOnController(*job, stock, at).total();
    std::printf("time left at the start: %.1f s; on this controller %.1f s; the profile %.1f s\n", first.total(), here,
                job->estimatedSeconds());
    EXPECT_NEAR(first.total(), here, 0.02 * here) << "a report or two into the job";
    EXPECT_GT(first.total(), 1.2 * job->estimatedSeconds());
    ASSERT_GE(prog.count(), 1);
    EXPECT_NEAR(prog.first().at(3).toDouble(), first.total(), 0.02 * here) << "the progress line's ETA is the same clock";
    QSignalSpy stopped(&panel, &MachinePanel::stopped);
    panel.connection().call([w = panel.connection().worker()] { w->stop(); });
    ASSERT_TRUE(stopped.wait(20000));
}

// Issue 31, item 12 (and 32): what the Controller Settings tab flags can be set from it. The
// profile's values are written one at a time, each change listed first; the steps per mm and the
// travel are never written; a setting GRBL refuses ($20=1 without homing) is said and the rest
// still written; the table is read back.
TEST_P(MachinePanelOn, TheControllerSettingsTabWritesTheProfilesValues) {
    PtyGrbl pty(200.0, options());
    ASSERT_TRUE(pty.ok());
    MachinePanel panel;
    panel.setAutoContinue(true);
    panel.setMachineProfile(MachineProfile{});
    QSignalSpy connected(panel.connection().worker(), &GrblWorker::connected);
    QSignalSpy settings(panel.connection().worker(), &GrblWorker::controllerSettings);
    panel.connectTo(QString::fromStdString(pty.devicePath()));
    ASSERT_TRUE(connected.wait(10000));
    ASSERT_TRUE(settings.count() > 0 || settings.wait(5000));
    QTest::qWait(50);
    ControllerSettingsView* sv = panel.settingsView();
    EXPECT_EQ(sv->disagreements(), 3);
    const QStringList writes = sv->proposedWrites();
    ASSERT_EQ(writes.size(), 3) << writes.join(QLatin1Char('\n')).toStdString();
    EXPECT_TRUE(writes.join(QLatin1Char('\n')).contains(QStringLiteral("$20 Soft limits enable: 0 → 1")));
    EXPECT_TRUE(writes.join(QLatin1Char('\n')).contains(QStringLiteral("$112 Z-axis maximum rate: 120 → 1800")));
    EXPECT_TRUE(sv->findChild<QPushButton*>(QStringLiteral("writeProfileValues"))->isEnabled());
    // Without homing, GRBL refuses soft limits: said, and the rates are still written.
    settings.clear();
    sv->writeProfileValues(false);
    for (int i = 0; i < 500 && settings.isEmpty(); ++i) QTest::qWait(10);
    ASSERT_FALSE(settings.isEmpty()) << "read back after writing";
    QTest::qWait(20);
    EXPECT_EQ(sv->disagreements(), 1) << "only $20 is left";
    EXPECT_TRUE(panel.logText().contains(QStringLiteral("refused $20=1: error:10"))) << panel.logText().toStdString();
    EXPECT_TRUE(panel.logText().contains(QStringLiteral("Written: $112=1800"))) << panel.logText().toStdString();
    // With homing on, soft limits go on too and everything agrees; nothing is left to write.
    pty.with([](GrblEmulator& e) {
        e.setSetting(22, 1);
        return 0;
    });
    settings.clear();
    sv->writeProfileValues(false);
    for (int i = 0; i < 500 && settings.isEmpty(); ++i) QTest::qWait(10);
    ASSERT_FALSE(settings.isEmpty());
    QTest::qWait(20);
    EXPECT_EQ(sv->disagreements(), 0);
    EXPECT_TRUE(sv->proposedWrites().isEmpty());
    EXPECT_FALSE(sv->findChild<QPushButton*>(QStringLiteral("writeProfileValues"))->isEnabled());
    // Steps per mm and travel are the machine's own: a disagreeing $100 is flagged, never written.
    const grbl::Settings coarse = {{100, 10}, {130, 5}, {20, 0}};
    const auto fixes = grbl::settingWritesFor(coarse, MachineProfile{});
    ASSERT_FALSE(fixes.empty());
    EXPECT_TRUE(std::any_of(fixes.begin(), fixes.end(), [](const grbl::SettingWrite& w) { return w.line == "$20=1"; }));
    EXPECT_TRUE(std::none_of(fixes.begin(), fixes.end(), [](const grbl::SettingWrite& w) { return w.number == 100 || w.number >= 130; }));
}

namespace {
grbl::Checkpoint checkpointAt(const QString& path) {
    auto text = readTextFile(path.toStdString());
    EXPECT_TRUE(text.ok()) << path.toStdString();
    auto cp = text ? grbl::Checkpoint::fromJson(*text) : std::nullopt;
    EXPECT_TRUE(cp) << path.toStdString();
    return cp ? *cp : grbl::Checkpoint{};
}
long linesOf(PtyGrbl& pty) { return pty.with([](GrblEmulator& e) { return e.linesProcessed(); }); }
} // namespace

// Issue 31, the second resume: a resume waits for the ink before it moves; once the job has
// finished its checkpoint is spent, and resuming it again (even from a copy held in memory or
// made elsewhere) is refused with nothing sent.
TEST_P(MachineWorkerOn, AResumeWaitsForTheInkAndAFinishedJobIsNeverResumedAgain) {
    PtyGrbl pty(200.0, options());
    ASSERT_TRUE(pty.ok());
    MachineConnection mc;
    ASSERT_TRUE(connectTo(mc, pty));
    auto job = smallJob();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("j.job.json"));
    bool answerInks = true;
    QObject::connect(mc.worker(), &GrblWorker::waitingForInk, mc.worker(), [&](int, const QString&, const QString&) {
        if (answerInks) mc.call([w = mc.worker()] { w->continueWithInk(); });
    });
    QSignalSpy stopped(mc.worker(), &GrblWorker::jobStopped);
    mc.call([w = mc.worker(), job, path] { w->startJob(job, path); });
    for (int i = 0; i < 1000 && linesOf(pty) < 300; ++i) QTest::qWait(10);
    mc.call([w = mc.worker()] { w->stop(); });
    ASSERT_TRUE(stopped.wait(20000));
    const QString cpPath = stopped.takeFirst().at(1).toString();
    ASSERT_EQ(cpPath, path + QStringLiteral(".checkpoint.json"));
    const grbl::Checkpoint cp = checkpointAt(cpPath);
    EXPECT_EQ(cp.status, grbl::Checkpoint::Status::Stopped);
    EXPECT_EQ(cp.controller, "1.1h.20190825:");
    const QString copy = dir.filePath(QStringLiteral("copy.checkpoint.json"));
    ASSERT_TRUE(QFile::copy(cpPath, copy));

    // The resume asks for the ink again and sends nothing until it is confirmed.
    answerInks = false;
    QSignalSpy ink(mc.worker(), &GrblWorker::waitingForInk);
    const long before = linesOf(pty);
    mc.call([w = mc.worker(), job, path, cp, cpPath] { w->resumeJob(job, path, cp, cpPath); });
    ASSERT_TRUE(ink.count() > 0 || ink.wait(5000));
    EXPECT_TRUE(ink.first().at(2).toString().contains(QStringLiteral("Resuming"))) << ink.first().at(2).toString().toStdString();
    QTest::qWait(400);
    EXPECT_EQ(linesOf(pty), before) << "a resume moved before the ink was confirmed";
    EXPECT_EQ(checkpointAt(cpPath).status, grbl::Checkpoint::Status::Running) << "a checkpoint in use cannot be resumed twice";
    QSignalSpy done(mc.worker(), &GrblWorker::jobFinished);
    answerInks = true;
    mc.call([w = mc.worker()] { w->continueWithInk(); });
    ASSERT_TRUE(done.wait(120000));
    const grbl::Checkpoint spent = checkpointAt(cpPath);
    EXPECT_EQ(spent.status, grbl::Checkpoint::Status::Finished);
    EXPECT_FALSE(spent.statusTime.empty());

    // Resume again: from the stale copy in memory, from the file, from a copy elsewhere.
    QSignalSpy refused(mc.worker(), &GrblWorker::jobRefused);
    const long after = linesOf(pty);
    const std::size_t pieces = pieceCount(pty);
    for (const QString& from : {cpPath, QString(), copy}) {
        mc.call([w = mc.worker(), job, path, cp, from] { w->resumeJob(job, path, cp, from); });
        // The worker's signal may come before wait() starts (it is emitted on the worker's thread).
        ASSERT_TRUE(refused.count() > 0 || refused.wait(5000));
        const QString why = refused.takeFirst().at(0).toString();
        EXPECT_TRUE(why.contains(QStringLiteral("finished"))) << why.toStdString();
        EXPECT_TRUE(why.contains(QStringLiteral("Nothing was sent"))) << why.toStdString();
    }
    QTest::qWait(300);
    EXPECT_EQ(linesOf(pty), after);
    EXPECT_EQ(pieceCount(pty), pieces);
    // A stop after the end (Esc, Stop) writes no checkpoint to resume.
    mc.call([w = mc.worker()] { w->stop(); });
    ASSERT_TRUE(stopped.count() > 0 || stopped.wait(10000));
    EXPECT_TRUE(stopped.takeFirst().at(1).toString().isEmpty());
    EXPECT_EQ(checkpointAt(cpPath).status, grbl::Checkpoint::Status::Finished);
}

// The same in the panel: Tattoo, Stop, Resume to the end; Resume is then disabled and says why,
// and pressed anyway it sends nothing.
TEST_P(MachinePanelOn, ResumeIsOfferedOnlyForAStoppedJobAndNeverAgainOnceItFinished) {
    PtyGrbl pty(200.0, options());
    ASSERT_TRUE(pty.ok());
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("p.job.json"));
    auto job = smallJob();
    ASSERT_TRUE(saveJobFile(path.toStdString(), *job).ok());
    MachinePanel panel;
    panel.setAutoContinue(true);
    ASSERT_TRUE(panel.loadJob(path));
    auto* resume = panel.findChild<QPushButton*>(QStringLiteral("resumeButton"));
    auto* stop = panel.findChild<QPushButton*>(QStringLiteral("stopButton"));
    ASSERT_TRUE(resume && stop);
    EXPECT_FALSE(resume->isEnabled());
    QSignalSpy connected(panel.connection().worker(), &GrblWorker::connected);
    panel.connectTo(QString::fromStdString(pty.devicePath()));
    ASSERT_TRUE(connected.wait(10000));
    QTest::qWait(50);
    EXPECT_FALSE(panel.canResume()) << "nothing has stopped yet";
    QSignalSpy stopped(&panel, &MachinePanel::stopped);
    QSignalSpy finished(&panel, &MachinePanel::finished);
    panel.tattoo(false);
    for (int i = 0; i < 1000 && linesOf(pty) < 300; ++i) QTest::qWait(10);
    stop->click();
    ASSERT_TRUE(stopped.wait(20000));
    QTest::qWait(50);
    EXPECT_TRUE(resume->isEnabled()) << resume->toolTip().toStdString();
    QSignalSpy ink(panel.connection().worker(), &GrblWorker::waitingForInk);
    resume->click();
    ASSERT_TRUE(finished.wait(120000));
    EXPECT_GE(ink.count(), 1) << "the resume asked for the ink again";
    EXPECT_FALSE(resume->isEnabled());
    EXPECT_TRUE(resume->toolTip().contains(QStringLiteral("finished"))) << resume->toolTip().toStdString();
    // Pressed anyway (a shortcut, a stale button): refused, nothing sent.
    const long after = linesOf(pty);
    stopped.clear();
    panel.resumeFromCheckpoint();
    ASSERT_EQ(stopped.count(), 1);
    EXPECT_TRUE(stopped.first().at(0).toString().contains(QStringLiteral("finished"))) << stopped.first().at(0).toString().toStdString();
    EXPECT_FALSE(panel.isRunning());
    QTest::qWait(300);
    EXPECT_EQ(linesOf(pty), after);
    // Reopened later, the finished job offers no Resume either.
    MachinePanel reopened;
    ASSERT_TRUE(reopened.loadJob(path));
    EXPECT_FALSE(reopened.canResume());
}

TEST(MainWindowJobs, AJobOpenedAsAFileGoesToTheMachinePanelAndABrokenOneChangesNothing) {
    // What a double click on a job (application/x-skinscreen-job) does: skinscreen-studio FILE.
    QTemporaryDir dir;
    MainWindow w;
    const auto job = smallJob();
    const QString path = dir.filePath(QStringLiteral("fish.job.json"));
    ASSERT_TRUE(saveJobFile(path.toStdString(), *job).ok());
    const QString plain = dir.filePath(QStringLiteral("any-name.json"));
    ASSERT_TRUE(QFile::copy(path, plain));
    EXPECT_TRUE(isJobFile(path));
    EXPECT_TRUE(isJobFile(plain));
    ASSERT_TRUE(w.openFile(plain));
    EXPECT_TRUE(w.machinePanel()->preflightText().contains(QStringLiteral("Ink order: Cyan")));
    const QString before = w.machinePanel()->preflightText();

    // A job cut short: refused with the reason, the loaded job and the design stay.
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    f.close();
    const QString cut = dir.filePath(QStringLiteral("cut.job.json"));
    QFile c(cut);
    ASSERT_TRUE(c.open(QIODevice::WriteOnly));
    c.write(bytes.left(bytes.size() / 2));
    c.close();
    EXPECT_TRUE(isJobFile(cut));
    const std::string design = projectToJson(w.document()->toProject());
    EXPECT_FALSE(w.openFile(cut));
    EXPECT_EQ(w.machinePanel()->preflightText(), before);
    EXPECT_EQ(projectToJson(w.document()->toProject()), design);

    // Other JSON is not a job (and not a design either).
    const QString other = dir.filePath(QStringLiteral("other.json"));
    QFile o(other);
    ASSERT_TRUE(o.open(QIODevice::WriteOnly));
    o.write("{\"name\": \"not a job\"}\n");
    o.close();
    EXPECT_FALSE(isJobFile(other));
    EXPECT_FALSE(w.openFile(other));
    EXPECT_EQ(projectToJson(w.document()->toProject()), design);
}

// Issue 31, item 5: the serial port was not remembered; the panel offers the one that connected.
TEST(MachinePanelSettings, ThePortThatConnectedIsOfferedNextTime) {
    // Settings of its own: other tests' panels connect to their own pseudo-terminals meanwhile.
    const QString app = QCoreApplication::applicationName();
    QCoreApplication::setApplicationName(app + QStringLiteral("-port"));
    const auto restoreName = qScopeGuard([&] { QCoreApplication::setApplicationName(app); });
    QSettings().remove(QStringLiteral("machine"));
    PtyGrbl pty(200.0, {});
    ASSERT_TRUE(pty.ok());
    const QString dev = QString::fromStdString(pty.devicePath());
    {
        MachinePanel panel;
        QSignalSpy connected(panel.connection().worker(), &GrblWorker::connected);
        panel.connectTo(dev, 115200);
        ASSERT_TRUE(connected.count() > 0 || connected.wait(10000));
        QTest::qWait(20);
    }
    MachinePanel next;
    EXPECT_EQ(next.portText(), dev);
    QSettings().remove(QStringLiteral("machine"));
}

// A job the controller refuses cannot be started from the pre-flight, whatever is ticked.
TEST(PreflightDialog, ARefusedJobCannotStartAndEveryItemMustBeTicked) {
    auto job = smallJob();
    PreflightDialog refused(*job, QStringLiteral("fish"), {{QStringLiteral("the job reaches X 300 mm, beyond the controller's travel")}, {}, true}, QString());
    refused.tickAll();
    EXPECT_FALSE(refused.canStart());
    EXPECT_FALSE(refused.startButton()->isEnabled());
    EXPECT_TRUE(refused.text().contains(QStringLiteral("This job will not run")));
    PreflightDialog fine(*job, QStringLiteral("fish"), {{}, {}, false}, QString());
    ASSERT_EQ(fine.checklist().size(), 3);
    for (int k = 0; k < 3; ++k) {
        EXPECT_FALSE(fine.canStart()) << k << " ticked";
        fine.checklist()[k]->setChecked(true);
    }
    EXPECT_TRUE(fine.canStart());
    EXPECT_TRUE(fine.text().contains(QStringLiteral("Not connected")));
}

// The toolpath view (issue 31, item 11): the job's moves per ink, a scrubber on the planner's
// clock, the live position drawn where it is.
TEST(ToolpathView, ShowsThePathScrubsItsTimeAndDrawsTheToolWhereItIs) {
    auto built = skinscreen::testing::longRowJob(60, 5, 300, 0.2);
    ASSERT_TRUE(built.ok());
    auto job = std::make_shared<const TattooJob>(*built);
    ToolpathView view;
    view.resize(400, 300);
    view.show();
    QSignalSpy ready(&view, &ToolpathView::pathsReady);
    view.setJob(job);
    EXPECT_TRUE(view.isComputing()) << "on the pool";
    ASSERT_TRUE(ready.count() > 0 || ready.wait(10000));
    ASSERT_EQ(view.paths().size(), 1u);
    const TimedInkPath& p = view.paths()[0];
    EXPECT_GT(p.length(LineTime::What::Tattooing), 0.0);
    view.setScrub(0);
    EXPECT_EQ(view.scrubPosition(), QPointF(p.moves.front().from[0], p.moves.front().from[1]));
    view.setScrub(1);
    EXPECT_EQ(view.scrubPosition(), QPointF(p.moves.back().to[0], p.moves.back().to[1]));
    EXPECT_TRUE(view.scrubText().contains(QStringLiteral("Black"))) << view.scrubText().toStdString();
    // The design's corners map inside the canvas, Y down.
    const Placement& pl = job->placement;
    const QPointF tl = view.toCanvas({pl.xMm, pl.yMm}), br = view.toCanvas({pl.xMm + pl.widthMm, pl.yMm + job->heightMm});
    EXPECT_TRUE(view.canvas()->rect().contains(tl.toPoint()));
    EXPECT_TRUE(view.canvas()->rect().contains(br.toPoint()));
    EXPECT_LT(tl.y(), br.y()) << "Y runs down, as down the design's rows";
    // The tool: a red cross at its place.
    const QPointF tool(pl.xMm + pl.widthMm / 2, pl.yMm + job->heightMm / 2);
    view.setToolPosition(tool);
    const QImage shot = view.canvas()->grab().toImage();
    if (const QByteArray keep = qgetenv("SKINSCREEN_KEEP_SHOT"); !keep.isEmpty()) shot.save(QString::fromLocal8Bit(keep));
    const QPoint c = view.toCanvas(tool).toPoint();
    const QColor seen = shot.pixelColor(c + QPoint(4, 0));
    EXPECT_GT(seen.red(), 180) << "red at the cross";
    EXPECT_LT(seen.green(), 90);
    view.setToolPosition(std::nullopt);
    const QColor after = view.canvas()->grab().toImage().pixelColor(c + QPoint(4, 0));
    EXPECT_FALSE(after.red() > 180 && after.green() < 90) << "gone when hidden";
}
