// `skinscreen send`: stream a job to a GRBL controller from the command line.

#include "clisupport.h"

#include <fabricationtask.h>
#include <grblworker.h>

#include <skinscreen/io/files.h>

#include <QCoreApplication>
#include <QEventLoop>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSocketNotifier>
#include <QTimer>

#include <csignal>
#include <cstdio>
#include <iostream>
#include <unistd.h>

namespace skinscreen::app {
namespace {
volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void onSendInterrupt(int) { g_interrupted = 1; }
} // namespace

namespace {

// `send --estimate`: the handshake, $$ and status reports only; no line of the job is sent.
int estimateOnPort(const TattooJob& job, const QString& port, int baud, bool json) {
    ui::MachineConnection mc;
    ui::GrblWorker* w = mc.worker();
    QEventLoop loop;
    int exitCode = 1;
    bool ready = false, done = false;
    grbl::Settings settings;
    QString version;
    QObject::connect(w, &ui::GrblWorker::disconnected, &loop, [&](const QString& why) {
        if (done) return;
        err(QStringLiteral("%1\n").arg(why));
        loop.quit();
    });
    QObject::connect(w, &ui::GrblWorker::controllerSettings, &loop, [&](const QMap<int, double>& s) {
        settings.clear();
        for (auto it = s.begin(); it != s.end(); ++it) settings[it.key()] = it.value();
    });
    QObject::connect(w, &ui::GrblWorker::connected, &loop, [&](const QString& v, int) {
        version = v;
        ready = true;
    });
    QObject::connect(w, &ui::GrblWorker::position, &loop, [&](double x, double y, double z) {
        if (!ready || done) return;
        done = true;
        const std::array<double, 3> at{x, y, z};
        const grbl::ControllerEstimate e = grbl::estimateOnController(job, settings, at);
        if (json) {
            QJsonObject used;
            for (int n : {11, 110, 111, 112, 120, 121, 122})
                if (auto it = settings.find(n); it != settings.end()) used.insert(QStringLiteral("$%1").arg(n), it->second);
            const QJsonObject o{{QStringLiteral("estimated_seconds"), std::round(e.controllerSeconds * 100) / 100},
                                {QStringLiteral("profile_estimated_seconds"), std::round(e.profileSeconds * 100) / 100},
                                {QStringLiteral("travel_to_start_seconds"), std::round(e.travelToStartSeconds * 100) / 100},
                                {QStringLiteral("differs"), e.differs()},
                                {QStringLiteral("controller"), version},
                                {QStringLiteral("position_mm"), QJsonArray{x, y, z}},
                                {QStringLiteral("settings"), used},
                                {QStringLiteral("rates_used"),
                                 QJsonObject{{QStringLiteral("xy_rapid_mm_per_min"), e.used.rapidMmPerMin},
                                             {QStringLiteral("z_mm_per_min"), e.used.zFeedMmPerMin},
                                             {QStringLiteral("xy_accel_mm_per_s2"), e.used.xyAccelMmPerS2},
                                             {QStringLiteral("z_accel_mm_per_s2"), e.used.zAccelMmPerS2},
                                             {QStringLiteral("junction_deviation_mm"), e.used.junctionDeviationMm}}}};
            out(QString::fromUtf8(QJsonDocument(o).toJson()));
        } else {
            out(QStringLiteral("on this controller (GRBL %1): %2 (%3 s), of which %4 s from where it stands to the start\n")
                    .arg(version, ui::formatDuration(e.controllerSeconds), num(e.controllerSeconds, 1), num(e.travelToStartSeconds, 1)));
            out(QStringLiteral("by the machine profile: %1 (%2 s)%3\n")
                    .arg(ui::formatDuration(e.profileSeconds), num(e.profileSeconds, 1),
                         e.differs() ? QStringLiteral("; the controller's $110-$112, $120-$122 and $11 differ from the profile's "
                                                      "(write the profile's values from the Controller Settings tab, or with $N=V)")
                                     : QString()));
        }
        exitCode = 0;
        loop.quit();
    });
    QTimer timeout;
    timeout.setSingleShot(true);
    QObject::connect(&timeout, &QTimer::timeout, &loop, [&] {
        if (done) return;
        err(ready ? QStringLiteral("the controller on %1 reported no position; nothing was moved\n").arg(port)
                  : QStringLiteral("no answer from a GRBL controller on %1; nothing was moved\n").arg(port));
        loop.quit();
    });
    timeout.start(30000);
    mc.call([w, port, baud] { w->openPort(port, baud); });
    loop.exec();
    done = true;
    return exitCode;
}

} // namespace

namespace {

// A fresh start over a checkpoint of this job tattoos again what the job tattooed before: the
// reason to refuse it, naming the ways on, or nothing.
std::optional<QString> freshStartRefusal(const TattooJob& job, const QString& jobPath) {
    const std::string own = grbl::checkpointPathFor(jobPath.toStdString());
    const auto text = QFileInfo::exists(QString::fromStdString(own)) ? readTextFile(own, 1u << 20) : Result<std::string>(std::string());
    const auto cp = text && !text->empty() ? grbl::Checkpoint::fromJson(*text) : std::nullopt;
    if (!cp || cp->designSha1 != job.designSha1) return std::nullopt;
    const QString at = QString::fromStdString(own);
    if (cp->status == grbl::Checkpoint::Status::Stopped)
        return QStringLiteral("the job stopped at ink %1, line %2 (%3): continue it with --resume %3, or start it again "
                              "from its first line with --restart (what it tattooed is tattooed again); nothing was sent")
            .arg(cp->ink + 1).arg(cp->executed + 1).arg(at);
    return QStringLiteral("%1 (%2); start it again from its first line only with --restart (what it tattooed is tattooed "
                          "again); nothing was sent")
        .arg(QString::fromStdString(grbl::resumeRefusal(job, *cp)->english()), at);
}

// What `send` streams, and how, once every check before the port opened has passed.
struct SendRun {
    std::shared_ptr<const TattooJob> job;
    QString jobPath, port, checkpointPath;
    int baud = 115200;
    MachineProfile allowed;
    std::optional<grbl::Checkpoint> checkpoint;
    std::optional<FrameShape> frame;
    bool air = false, check = false, autoYes = false;
};

// Connects, runs the job (or its frame, air run, dry run or resume) through the GRBL worker with
// a progress line and ink prompts, and stops safely on Ctrl-C. The exit code.
int streamJob(const SendRun& r) {
    const auto& shared = r.job;
    const QString& jobPath = r.jobPath;
    const auto& frame = r.frame;
    const bool air = r.air, check = r.check, autoYes = r.autoYes;
    ui::MachineConnection mc;
    ui::GrblWorker* w = mc.worker();
    QEventLoop loop;
    int exitCode = 0;
    QObject::connect(w, &ui::GrblWorker::disconnected, &loop, [&](const QString& why) {
        err(QStringLiteral("\n%1\n").arg(why));
        exitCode = 1;
        loop.quit();
    });
    QObject::connect(w, &ui::GrblWorker::message, &loop, [](const QString& m) { err(QStringLiteral("\n%1\n").arg(m)); });
    // Issue 32: the job's time on this controller's rates, from where it stands, once, beside
    // the profile's where they differ (the progress line's ETA is on the controller's rates too).
    grbl::Settings controller;
    bool estimateSaid = false;
    QObject::connect(w, &ui::GrblWorker::controllerSettings, &loop, [&](const QMap<int, double>& s) {
        controller.clear();
        for (auto it = s.begin(); it != s.end(); ++it) controller[it.key()] = it.value();
    });
    QObject::connect(w, &ui::GrblWorker::position, &loop, [&](double x, double y, double z) {
        if (estimateSaid || controller.empty() || frame || air || check) return;
        estimateSaid = true;
        const grbl::ControllerEstimate e = grbl::estimateOnController(*shared, controller, std::array<double, 3>{x, y, z});
        if (e.differs())
            err(QStringLiteral("this job takes about %1 on this controller; the machine profile says %2\n")
                    .arg(ui::formatDuration(e.controllerSeconds), ui::formatDuration(e.profileSeconds)));
    });
    QObject::connect(w, &ui::GrblWorker::connected, &loop, [&](const QString& version, int rx) {
        err(QStringLiteral("connected: GRBL %1, %2-byte receive buffer\n").arg(version).arg(rx));
        if (r.checkpoint)
            mc.call([w, shared, jobPath, c = *r.checkpoint, cpPath = r.checkpointPath] {
                w->resumeJob(shared, jobPath, c, cpPath);
            });
        else if (frame)
            mc.call([w, shared, f = *frame] { w->frame(shared, f); });
        else if (air)
            mc.call([w, shared] { w->airRun(shared); });
        else if (check)
            mc.call([w, shared] { w->dryRun(shared); });
        else
            mc.call([w, shared, jobPath] { w->startJob(shared, jobPath); });
    });
    QObject::connect(w, &ui::GrblWorker::waitingForInk, &loop, [&](int ink, const QString& name, const QString& msg) {
        err(QStringLiteral("\nink %1 of %2 (%3): %4\n").arg(ink + 1).arg(shared->inks.size()).arg(name, msg));
        if (!autoYes) {
            err(QStringLiteral("Press Enter to continue, Ctrl-C to stop. "));
            std::string line;
            std::getline(std::cin, line);
            if (g_interrupted || !std::cin) {
                mc.call([w] { w->stop(); });
                return;
            }
        }
        mc.call([w] { w->continueWithInk(); });
    });
    QObject::connect(w, &ui::GrblWorker::progress, &loop, [&](double done, qint64 total, double elapsed, double eta, int ink) {
        err(QStringLiteral("\r%1 %  line %2/%3  ink %4  %5 s elapsed  ETA %6 s   ")
                .arg(total ? 100.0 * done / double(total) : 0.0, 5, 'f', 1).arg(qint64(done)).arg(total).arg(ink + 1)
                .arg(elapsed, 0, 'f', 0).arg(eta, 0, 'f', 0));
    });
    QObject::connect(w, &ui::GrblWorker::jobRefused, &loop, [&](const QString& reason) {
        err(QStringLiteral("\n%1; nothing was sent\n").arg(reason));
        exitCode = 1;
        loop.quit();
    });
    QObject::connect(w, &ui::GrblWorker::jobFinished, &loop, [&] {
        err(frame ? QStringLiteral("\nframe traced\n") : air ? QStringLiteral("\nair run finished\n") : QStringLiteral("\njob finished\n"));
        loop.quit();
    });
    QObject::connect(w, &ui::GrblWorker::dryRunFinished, &loop,
                     [&](bool ok, qint64 checked, const QStringList& refusals, const QString& reason) {
        if (!ok) err(QStringLiteral("\ndry run stopped after %1 lines: %2\n").arg(checked).arg(reason));
        else err(QStringLiteral("\ndry run: %1 lines checked in check mode, %2 refused\n").arg(checked).arg(refusals.size()));
        for (const QString& r : refusals) err(QStringLiteral("  %1\n").arg(r));
        exitCode = ok && refusals.isEmpty() ? 0 : 1;
        loop.quit();
    });
    QObject::connect(w, &ui::GrblWorker::jobStopped, &loop, [&](const QString& reason, const QString& cp, double gap) {
        err(QStringLiteral("\nstopped: %1\n").arg(reason));
        if (!cp.isEmpty())
            err(QStringLiteral("checkpoint: %1 (resume with --resume %1)%2\n")
                    .arg(cp, gap > 0 ? QStringLiteral("; up to %1 mm of the path may need a touch-up").arg(gap, 0, 'f', 2) : QString()));
        exitCode = 1;
        loop.quit();
    });
    // Ctrl-C: hold and stop through the worker (the signal handler only sets a flag).
    g_interrupted = 0;
    auto previous = std::signal(SIGINT, onSendInterrupt);
    QTimer sigPoll;
    QObject::connect(&sigPoll, &QTimer::timeout, &loop, [&] {
        if (g_interrupted == 1) {
            g_interrupted = 2;
            err(QStringLiteral("\ninterrupted: holding the feed and stopping...\n"));
            mc.call([w] { w->stop(); });
        }
    });
    sigPoll.start(50);
    mc.call([w, allowed = r.allowed] { w->setMachineProfile(allowed); });
    mc.call([w, port = r.port, baud = r.baud] { w->openPort(port, baud); });
    loop.exec();
    std::signal(SIGINT, previous);
    return exitCode;
}


} // namespace

int cmdSend(const QStringList& args) {
    QCommandLineParser p;
    p.addPositionalArgument(QStringLiteral("JOB"), QStringLiteral("A job file from 'skinscreen gcode'."));
    p.addOption({QStringLiteral("port"), QStringLiteral("Serial port of the GRBL controller, e.g. /dev/ttyUSB0."), QStringLiteral("DEV")});
    p.addOption({QStringLiteral("baud"), QStringLiteral("Baud rate (default 115200)."), QStringLiteral("N"), QStringLiteral("115200")});
    p.addOption({QStringLiteral("resume"), QStringLiteral("Continue from the checkpoint written when the job stopped: waits for Enter to re-apply the ink first. A checkpoint is used once: a finished job's is refused."), QStringLiteral("CHECKPOINT")});
    p.addOption({QStringLiteral("profile"), QStringLiteral("The machine profile in use (default: the studio's default); the job is checked against it, whatever profile the job file carries."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("frame"), QStringLiteral("Do not tattoo: trace the outline of where the job tattoos at the safe height with the gun off ('box' its bounding box, 'hull' its convex hull)."), QStringLiteral("box|hull")});
    p.addOption({QStringLiteral("air"), QStringLiteral("Do not tattoo: run the whole job at the safe height with the gun off (the route and its time).")});
    p.addOption({QStringLiteral("check"), QStringLiteral("Do not tattoo: stream the job in GRBL's check mode ($C); the controller parses every line and nothing moves. Exits 1 if it refuses a line.")});
    p.addOption({QStringLiteral("restart"), QStringLiteral("Tattoo the job from its first line although it has a checkpoint (it stopped, died or finished before): what it tattooed is tattooed again.")});
    p.addOption({QStringLiteral("yes"), QStringLiteral("Do not wait for Enter at the ink changes (the inks are already applied; for tests).")});
    p.addOption({QStringLiteral("estimate"), QStringLiteral("Do not tattoo: connect, read the controller's settings ($$) and position, move nothing, and print how long the job takes on this controller (its $110-$112, $120-$122 and $11, the travel from where it stands to the start included) beside the machine profile's figure.")});
    p.addOption({QStringLiteral("json"), QStringLiteral("With --estimate: print the estimate as JSON (estimated_seconds on this controller, profile_estimated_seconds, travel_to_start_seconds, the position and the settings used).")});
    int code = 0;
    if (!parse(p, args, QStringLiteral("Streams a tattoo job to a GRBL 1.1 controller ink by ink with a progress line. "
                                       "At each ink change it waits for Enter. Ctrl-C holds the feed and stops safely "
                                       "(hold, reset, needle up) and writes a checkpoint. Exits 1 on an error, alarm or "
                                       "stop."), code))
        return code;
    if (p.positionalArguments().size() != 1 || !p.isSet(QStringLiteral("port")))
        return fail(QStringLiteral("send needs JOB and --port DEV"));
    const QString jobPath = p.positionalArguments().front();
    auto job = loadJobFile(jobPath.toStdString());
    if (!job) return fail(job.error());
    bool ok = false;
    const int baud = p.value(QStringLiteral("baud")).toInt(&ok);
    if (!ok || baud <= 0) return fail(QStringLiteral("--baud takes a positive number"));
    std::optional<grbl::Checkpoint> checkpoint;
    if (p.isSet(QStringLiteral("resume"))) {
        auto text = readTextFile(p.value(QStringLiteral("resume")).toStdString(), 1u << 20);
        if (!text) return fail(text.error());
        checkpoint = grbl::Checkpoint::fromJson(*text);
        if (!checkpoint) return fail(QStringLiteral("'%1' is not a Skin-Screen checkpoint").arg(p.value(QStringLiteral("resume"))));
        // Before the port opens: a finished job's checkpoint, or one a run has used, moves nothing.
        if (const auto why = grbl::resumeRefusal(*job, *checkpoint))
            return fail(QStringLiteral("%1: %2; nothing was sent").arg(p.value(QStringLiteral("resume")), QString::fromStdString(why->english())));
        // A copy made elsewhere is spent once the job's own checkpoint is (finished or used).
        if (const auto why = grbl::spentCheckpointRefusal(*job, {grbl::checkpointPathFor(jobPath.toStdString())}))
            return fail(QStringLiteral("%1: %2; nothing was sent").arg(QString::fromStdString(grbl::checkpointPathFor(jobPath.toStdString())),
                                                                        QString::fromStdString(why->english())));
    }
    if (p.isSet(QStringLiteral("json")) && !p.isSet(QStringLiteral("estimate"))) return fail(QStringLiteral("--json goes with --estimate"));
    if (p.isSet(QStringLiteral("estimate"))) {
        for (const char* other : {"resume", "frame", "air", "check", "restart"})
            if (p.isSet(QString::fromLatin1(other))) return fail(QStringLiteral("--estimate moves nothing: it excludes --%1").arg(QLatin1String(other)));
        return estimateOnPort(*job, p.value(QStringLiteral("port")), baud, p.isSet(QStringLiteral("json")));
    }
    const bool tattooing = !p.isSet(QStringLiteral("resume")) && !p.isSet(QStringLiteral("frame")) && !p.isSet(QStringLiteral("air")) &&
                           !p.isSet(QStringLiteral("check"));
    if (tattooing && !p.isSet(QStringLiteral("restart")))
        if (const auto why = freshStartRefusal(*job, jobPath)) return fail(*why);
    const bool air = p.isSet(QStringLiteral("air")), check = p.isSet(QStringLiteral("check"));
    std::optional<FrameShape> frame;
    if (p.isSet(QStringLiteral("frame"))) {
        const QString f = p.value(QStringLiteral("frame"));
        if (f == QLatin1String("box")) frame = FrameShape::BoundingBox;
        else if (f == QLatin1String("hull")) frame = FrameShape::ConvexHull;
        else return fail(QStringLiteral("--frame takes 'box' or 'hull'"));
    }
    if (int(frame.has_value()) + int(air) + int(check) + int(p.isSet(QStringLiteral("resume"))) + int(p.isSet(QStringLiteral("restart"))) > 1)
        return fail(QStringLiteral("--frame, --air, --check, --resume and --restart exclude each other"));
    MachineProfile allowed;
    if (p.isSet(QStringLiteral("profile"))) {
        auto prof = loadMachineProfileFile(p.value(QStringLiteral("profile")).toStdString());
        if (!prof) return fail(prof.error());
        allowed = *prof;
    }
    // Before the port opens: an edited job's own profile must not widen what this machine allows.
    if (Status s = checkJobWithin(*job, allowed); !s)
        return fail(QStringLiteral("%1: %2; nothing was sent").arg(jobPath, QString::fromStdString(s.error().message)));
    SendRun run;
    run.job = std::make_shared<const TattooJob>(std::move(*job));
    run.jobPath = jobPath;
    run.port = p.value(QStringLiteral("port"));
    run.baud = baud;
    run.allowed = allowed;
    run.checkpoint = checkpoint;
    run.checkpointPath = p.value(QStringLiteral("resume"));
    run.frame = frame;
    run.air = air;
    run.check = check;
    run.autoYes = p.isSet(QStringLiteral("yes"));
    return streamJob(run);
}

} // namespace skinscreen::app
