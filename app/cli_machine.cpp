// `skinscreen send`: stream a job to a GRBL controller from the command line.

#include "clisupport.h"


#include <skinscreen/fabrication/timeestimate.h>
#include <skinscreen/io/files.h>
#include <skinscreen/machine/session.h>

#include <QCoreApplication>
#include <QEventLoop>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSerialPort>
#include <QSocketNotifier>
#include <QTimer>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <unistd.h>

namespace skinscreen::app {
namespace {
volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void onSendInterrupt(int) { g_interrupted = 1; }
} // namespace

namespace {

double steadySeconds() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// The CLI's serial pump: the port on the CLI's own event loop, its bytes to and from the core's
// GRBL session (core/machine/session.h: all of the protocol), the session's events to `onEvent`.
// The studio's pump is ui/machine's GrblWorker, on a thread of its own; here one thread is
// enough, since nothing blocks the loop (the ink prompt reads stdin through a notifier).
class SerialSession {
public:
    explicit SerialSession(std::function<void(const grbl::Event&)> onEvent) : m_session(steadySeconds), m_onEvent(std::move(onEvent)) {
        QObject::connect(&m_port, &QSerialPort::readyRead, [this] {
            const QByteArray bytes = m_port.readAll();
            m_session.received(std::string_view(bytes.constData(), std::size_t(bytes.size())));
            flush();
        });
        QObject::connect(&m_port, &QSerialPort::errorOccurred, [this](QSerialPort::SerialPortError e) {
            if (e == QSerialPort::NoError || e == QSerialPort::TimeoutError || !m_port.isOpen()) return;
            const bool gone = e == QSerialPort::ResourceError || e == QSerialPort::DeviceNotFoundError || e == QSerialPort::PermissionError;
            m_session.portFailed(SKS_MSG_IN("skinscreen", "The serial port failed: %1").with(m_port.errorString().toStdString()), gone);
            flush();
        });
        QObject::connect(&m_poll, &QTimer::timeout, [this] {
            m_session.tick();
            flush();
        });
    }
    ~SerialSession() {
        // The run is over for whoever listened: the port closes without a word.
        m_onEvent = [](const grbl::Event&) {};
        m_session.close(SKS_MSG_IN("skinscreen", "Disconnected."));
        flush();
    }
    grbl::Session& session() { return m_session; }

    /// Opens the port (8N1, no flow control) and starts the connect; false and `why` if it cannot.
    bool open(const QString& name, int baud, QString* why) {
        m_port.setPortName(name);
        m_port.setBaudRate(baud);
        m_port.setDataBits(QSerialPort::Data8);
        m_port.setParity(QSerialPort::NoParity);
        m_port.setStopBits(QSerialPort::OneStop);
        m_port.setFlowControl(QSerialPort::NoFlowControl);
        if (!m_port.open(QIODevice::ReadWrite)) {
            *why = QStringLiteral("Cannot open %1: %2").arg(name, m_port.errorString());
            return false;
        }
        m_session.opened(name.toStdString(), baud);
        flush();
        return true;
    }
    /// Writes what the session wants written and hands its events on (until it is quiet: a
    /// handler may call the session again).
    void flush() {
        for (;;) {
            const std::string out = m_session.takeOutput();
            if (m_port.isOpen() && !out.empty()) m_port.write(out.data(), qint64(out.size()));
            const std::vector<grbl::Event> events = m_session.takeEvents();
            if (events.empty()) break;
            for (const grbl::Event& e : events) {
                if (std::holds_alternative<grbl::event::Disconnected>(e)) {
                    m_poll.stop();
                    m_port.close();
                }
                m_onEvent(e);
            }
        }
        const int interval = int(m_session.pollIntervalS() * 1000.0 + 0.5);
        if (m_port.isOpen() && (!m_poll.isActive() || m_poll.interval() != interval)) m_poll.start(interval);
    }

private:
    QSerialPort m_port;
    QTimer m_poll;
    grbl::Session m_session;
    std::function<void(const grbl::Event&)> m_onEvent;
};

QString qsay(const Message& m) { return QString::fromStdString(m.english()); }

// The two figures of `send --estimate`, as text or JSON.
void printEstimate(const TattooJob& job, const grbl::Settings& settings, const QString& version, const std::array<double, 3>& at,
                   bool json) {
    const auto [x, y, z] = at;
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
                .arg(version, duration(e.controllerSeconds), num(e.controllerSeconds, 1), num(e.travelToStartSeconds, 1)));
        out(QStringLiteral("by the machine profile: %1 (%2 s)%3\n")
                .arg(duration(e.profileSeconds), num(e.profileSeconds, 1),
                     e.differs() ? QStringLiteral("; the controller's $110-$112, $120-$122 and $11 differ from the profile's "
                                                  "(write the profile's values from the Controller Settings tab, or with $N=V)")
                                 : QString()));
    }
}

// `send --estimate`: the handshake, $$ and status reports only; no line of the job is sent.
int estimateOnPort(const TattooJob& job, const QString& port, int baud, bool json) {
    namespace ev = grbl::event;
    QEventLoop loop;
    int exitCode = 1;
    bool ready = false, done = false;
    grbl::Settings settings;
    QString version;
    SerialSession serial([&](const grbl::Event& event) {
        if (const auto* d = std::get_if<ev::Disconnected>(&event)) {
            if (done) return;
            err(QStringLiteral("%1\n").arg(qsay(d->why)));
            loop.quit();
        } else if (const auto* s = std::get_if<ev::ControllerSettings>(&event)) {
            settings = s->settings;
        } else if (const auto* c = std::get_if<ev::Connected>(&event)) {
            version = QString::fromStdString(c->version);
            ready = true;
        } else if (const auto* p = std::get_if<ev::Position>(&event)) {
            if (!ready || done) return;
            done = true;
            printEstimate(job, settings, version, p->work, json);
            exitCode = 0;
            loop.quit();
        }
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
    if (QString why; !serial.open(port, baud, &why)) {
        err(why + QLatin1Char('\n'));
        return 1;
    }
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

// Connects, runs the job (or its frame, air run, dry run or resume) through the GRBL session with
// a progress line and ink prompts, and stops safely on Ctrl-C. The exit code.
int streamJob(const SendRun& r) {
    namespace ev = grbl::event;
    const auto& shared = r.job;
    const auto& frame = r.frame;
    const bool air = r.air, check = r.check;
    QEventLoop loop;
    int exitCode = 0;
    // Issue 32: the job's time on this controller's rates, from where it stands, once, beside
    // the profile's where they differ (the progress line's ETA is on the controller's rates too).
    grbl::Settings controller;
    bool estimateSaid = false;
    // The ink prompt: Enter is read when it comes, the session polling meanwhile.
    QSocketNotifier enter(STDIN_FILENO, QSocketNotifier::Read);
    enter.setEnabled(false);
    std::unique_ptr<SerialSession> serial;
    const auto start = [&](grbl::Session& s) {
        if (r.checkpoint) s.resumeJob(shared, r.jobPath.toStdString(), *r.checkpoint, r.checkpointPath.toStdString());
        else if (frame) s.frame(shared, *frame);
        else if (air) s.airRun(shared);
        else if (check) s.dryRun(shared);
        else s.startJob(shared, r.jobPath.toStdString());
    };
    const auto finish = [&](int code) {
        exitCode = code;
        loop.quit();
    };
    // The run's log beside the job, written through line by line (a killed send keeps every line).
    QFile log;
    const auto onEvent = [&](const grbl::Event& event) {
        grbl::Session& s = serial->session();
        if (const auto* d = std::get_if<ev::Disconnected>(&event)) {
            err(QStringLiteral("\n%1\n").arg(qsay(d->why)));
            finish(1);
        } else if (const auto* n = std::get_if<ev::Note>(&event)) {
            err(QStringLiteral("\n%1\n").arg(qsay(n->text)));
        } else if (const auto* c = std::get_if<ev::ControllerSettings>(&event)) {
            controller = c->settings;
        } else if (const auto* p = std::get_if<ev::Position>(&event)) {
            if (estimateSaid || controller.empty() || frame || air || check) return;
            estimateSaid = true;
            const grbl::ControllerEstimate e = grbl::estimateOnController(*shared, controller, p->work);
            if (e.differs())
                err(QStringLiteral("this job takes about %1 on this controller; the machine profile says %2\n")
                        .arg(duration(e.controllerSeconds), duration(e.profileSeconds)));
        } else if (const auto* c = std::get_if<ev::Connected>(&event)) {
            err(QStringLiteral("connected: GRBL %1, %2-byte receive buffer\n").arg(QString::fromStdString(c->version)).arg(c->rxBuffer));
            start(s);
        } else if (const auto* w = std::get_if<ev::WaitingForInk>(&event)) {
            err(QStringLiteral("\nink %1 of %2 (%3): %4\n").arg(w->ink + 1).arg(shared->inks.size())
                    .arg(QString::fromStdString(w->name), qsay(w->message)));
            if (r.autoYes) {
                s.continueWithInk();
                return;
            }
            err(QStringLiteral("Press Enter to continue, Ctrl-C to stop. "));
            enter.setEnabled(true);
        } else if (const auto* g = std::get_if<ev::Progress>(&event)) {
            err(QStringLiteral("\r%1 %  line %2/%3  ink %4  %5 s elapsed  ETA %6 s   ")
                    .arg(g->total ? 100.0 * g->done / double(g->total) : 0.0, 5, 'f', 1).arg(qint64(g->done)).arg(g->total)
                    .arg(g->ink + 1).arg(g->elapsedS, 0, 'f', 0).arg(g->etaS, 0, 'f', 0));
        } else if (const auto* f = std::get_if<ev::JobRefused>(&event)) {
            err(QStringLiteral("\n%1; nothing was sent\n").arg(qsay(f->reason)));
            finish(1);
        } else if (std::holds_alternative<ev::JobFinished>(event)) {
            err(frame ? QStringLiteral("\nframe traced\n") : air ? QStringLiteral("\nair run finished\n") : QStringLiteral("\njob finished\n"));
            finish(exitCode);
        } else if (const auto* d = std::get_if<ev::DryRunFinished>(&event)) {
            if (!d->ok) err(QStringLiteral("\ndry run stopped after %1 lines: %2\n").arg(d->checked).arg(qsay(d->reason)));
            else err(QStringLiteral("\ndry run: %1 lines checked in check mode, %2 refused\n").arg(d->checked).arg(d->refusals.size()));
            for (const Message& m : d->refusals) err(QStringLiteral("  %1\n").arg(qsay(m)));
            finish(d->ok && d->refusals.empty() ? 0 : 1);
        } else if (const auto* st = std::get_if<ev::JobStopped>(&event)) {
            err(QStringLiteral("\nstopped: %1\n").arg(qsay(st->reason)));
            if (!st->checkpointPath.empty())
                err(QStringLiteral("checkpoint: %1 (resume with --resume %1)%2\n")
                        .arg(QString::fromStdString(st->checkpointPath),
                             st->possibleGapMm > 0 ? QStringLiteral("; up to %1 mm of the path may need a touch-up").arg(st->possibleGapMm, 0, 'f', 2)
                                                   : QString()));
            finish(1);
        } else if (const auto* o = std::get_if<ev::OpenLog>(&event)) {
            log.close();
            if (o->path.empty()) return;
            log.setFileName(QString::fromStdString(o->path));
            if (log.open(QIODevice::Append | QIODevice::Text)) {
                log.write(QByteArray::fromStdString(o->header) + '\n');
                log.flush();
            } else {
                err(QStringLiteral("\nCannot write the job log %1: %2\n").arg(log.fileName(), log.errorString()));
            }
        } else if (const auto* l = std::get_if<ev::Log>(&event)) {
            if (log.isOpen()) {
                log.write(QByteArray::fromStdString(l->line) + '\n');
                log.flush();
            }
        } else if (std::holds_alternative<ev::SyncLog>(event)) {
            if (log.isOpen()) ::fsync(log.handle());
        }
    };
    serial = std::make_unique<SerialSession>(onEvent);
    QObject::connect(&enter, &QSocketNotifier::activated, &loop, [&] {
        enter.setEnabled(false);
        std::string line;
        std::getline(std::cin, line);
        if (g_interrupted || !std::cin) serial->session().stop();
        else serial->session().continueWithInk();
        serial->flush();
    });
    // Ctrl-C: hold and stop through the session (the signal handler only sets a flag).
    g_interrupted = 0;
    auto previous = std::signal(SIGINT, onSendInterrupt);
    QTimer sigPoll;
    QObject::connect(&sigPoll, &QTimer::timeout, &loop, [&] {
        if (g_interrupted == 1) {
            g_interrupted = 2;
            err(QStringLiteral("\ninterrupted: holding the feed and stopping...\n"));
            enter.setEnabled(false);
            serial->session().stop();
            serial->flush();
        }
    });
    sigPoll.start(50);
    serial->session().setMachineProfile(r.allowed);
    if (QString why; !serial->open(r.port, r.baud, &why)) {
        std::signal(SIGINT, previous);
        err(QStringLiteral("\n%1\n").arg(why));
        return 1;
    }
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
