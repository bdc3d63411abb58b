#include "grblworker.h"
#include "errortext.h"

#include <QSerialPort>
#include <QTimer>

#include <unistd.h>

#include <chrono>
#include <type_traits>

namespace skinscreen::ui {

namespace {
double steadySeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

grbl::Session::Options sessionOptions(const GrblWorker::Options& o) {
    grbl::Session::Options s;
    s.replyTimeoutS = o.replyTimeoutMs / 1000.0;
    s.connectTimeoutS = o.connectTimeoutMs / 1000.0;
    s.statusIntervalS = o.statusIntervalMs / 1000.0;
    s.drainQuietS = o.drainQuietMs / 1000.0;
    return s;
}

QString q(const std::string& s) { return QString::fromStdString(s); }
} // namespace

GrblWorker::GrblWorker(QObject* parent) : QObject(parent), m_session(steadySeconds, sessionOptions(Options{})) {
    qRegisterMetaType<std::shared_ptr<const TattooJob>>();
    qRegisterMetaType<MachineTime>();
    qRegisterMetaType<FrameShape>();
}

GrblWorker::~GrblWorker() = default;

void GrblWorker::setOptions(const Options& o) {
    m_options = o;
    m_session.setOptions(sessionOptions(o));
}

void GrblWorker::openPort(const QString& name, int baud) {
    closePort();
    m_lastPortError.clear();
    m_port = new QSerialPort(this);
    m_port->setPortName(name);
    m_port->setBaudRate(baud);
    m_port->setDataBits(QSerialPort::Data8);
    m_port->setParity(QSerialPort::NoParity);
    m_port->setStopBits(QSerialPort::OneStop);
    m_port->setFlowControl(QSerialPort::NoFlowControl);
    if (!m_port->open(QIODevice::ReadWrite)) {
        const QString why = tr("Cannot open %1: %2").arg(name, m_port->errorString());
        delete m_port;
        m_port = nullptr;
        emit disconnected(why);
        return;
    }
    connect(m_port, &QSerialPort::readyRead, this, &GrblWorker::onReadyRead);
    connect(m_port, &QSerialPort::errorOccurred, this, &GrblWorker::onError);
    if (!m_poll) {
        m_poll = new QTimer(this);
        connect(m_poll, &QTimer::timeout, this, &GrblWorker::onPoll);
    }
    m_session.opened(name.toStdString(), baud);
    flush();
}

void GrblWorker::closePort() {
    m_session.close(SKS_MSG_IN("skinscreen", "Disconnected."));
    flush();
}

void GrblWorker::onError() {
    if (!m_port) return;
    const auto e = m_port->error();
    if (e == QSerialPort::NoError || e == QSerialPort::TimeoutError) return;
    const QString why = m_port->errorString();
    if (why == m_lastPortError) return; // a failing port repeats itself; say it once
    m_lastPortError = why;
    // Gone: the cable pulled, the board powered off; no stop sequence is possible.
    const bool gone = e == QSerialPort::ResourceError || e == QSerialPort::DeviceNotFoundError || e == QSerialPort::PermissionError;
    m_session.portFailed(SKS_MSG_IN("skinscreen", "The serial port failed: %1").with(why.toStdString()), gone);
    flush();
}

void GrblWorker::onReadyRead() {
    if (!m_port) return;
    const QByteArray bytes = m_port->readAll();
    m_session.received(std::string_view(bytes.constData(), std::size_t(bytes.size())));
    flush();
}

void GrblWorker::onPoll() {
    m_session.tick();
    flush();
}

void GrblWorker::flush() {
    // Handling an event may make the session say more (a queued call runs between): until quiet.
    for (;;) {
        const std::string out = m_session.takeOutput();
        if (m_port && !out.empty()) m_port->write(out.data(), qint64(out.size()));
        const std::vector<grbl::Event> events = m_session.takeEvents();
        if (events.empty()) break;
        for (const grbl::Event& e : events) deliver(e);
    }
    if (m_port && m_poll) {
        const int interval = int(m_session.pollIntervalS() * 1000.0 + 0.5);
        if (!m_poll->isActive() || m_poll->interval() != interval) m_poll->start(interval);
    }
}

void GrblWorker::deliver(const grbl::Event& ev) {
    namespace e = grbl::event;
    std::visit([this](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, e::Connected>) emit connected(q(x.version), x.rxBuffer);
        else if constexpr (std::is_same_v<T, e::Disconnected>) {
            // The session has ended: the port closes, and the reason is said once.
            if (m_poll) m_poll->stop();
            if (m_port) {
                m_port->close();
                m_port->deleteLater();
                m_port = nullptr;
            }
            emit disconnected(translated(x.why));
        } else if constexpr (std::is_same_v<T, e::StateChanged>) emit stateChanged(q(x.state));
        else if constexpr (std::is_same_v<T, e::Position>) emit position(x.work[0], x.work[1], x.work[2]);
        else if constexpr (std::is_same_v<T, e::Progress>) emit progress(x.done, qint64(x.total), x.elapsedS, x.etaS, x.ink);
        else if constexpr (std::is_same_v<T, e::TimeLeft>) emit timeLeft(x.left);
        else if constexpr (std::is_same_v<T, e::Overrides>) emit overridesChanged(x.feed, x.rapid, x.gun);
        else if constexpr (std::is_same_v<T, e::DryRunFinished>) {
            QStringList refusals;
            for (const Message& m : x.refusals) refusals << translated(m);
            emit dryRunFinished(x.ok, qint64(x.checked), refusals, translated(x.reason));
        } else if constexpr (std::is_same_v<T, e::WaitingForInk>) emit waitingForInk(x.ink, q(x.name), translated(x.message));
        else if constexpr (std::is_same_v<T, e::JobFinished>) emit jobFinished();
        else if constexpr (std::is_same_v<T, e::JobStopped>) emit jobStopped(translated(x.reason), q(x.checkpointPath), x.possibleGapMm);
        else if constexpr (std::is_same_v<T, e::JobRefused>) emit jobRefused(translated(x.reason));
        else if constexpr (std::is_same_v<T, e::Note>) emit message(translated(x.text));
        else if constexpr (std::is_same_v<T, e::Log>) {
            const QString line = q(x.line);
            if (m_log.isOpen()) {
                m_log.write(line.toUtf8() + '\n');
                m_log.flush(); // written through line by line: a crash of the studio keeps every line sent
            }
            emit logLine(line);
        } else if constexpr (std::is_same_v<T, e::OpenLog>) {
            if (m_log.isOpen()) m_log.close();
            if (x.path.empty()) return;
            m_log.setFileName(q(x.path));
            if (m_log.open(QIODevice::Append | QIODevice::Text)) deliver(e::Log{x.header});
            else emit message(tr("Cannot write the job log %1: %2").arg(m_log.fileName(), m_log.errorString()));
        } else if constexpr (std::is_same_v<T, e::SyncLog>) {
            if (m_log.isOpen()) ::fsync(m_log.handle());
        } else if constexpr (std::is_same_v<T, e::ControllerSettings>) {
            QMap<int, double> settings;
            for (auto [n, v] : x.settings) settings.insert(n, v);
            emit controllerSettings(settings);
        } else if constexpr (std::is_same_v<T, e::WorkOffset>) emit workOffset(x.wco[0], x.wco[1], x.wco[2]);
        else if constexpr (std::is_same_v<T, e::Pins>) emit pinsChanged(q(x.text));
    }, ev);
}

void GrblWorker::startJob(std::shared_ptr<const TattooJob> job, const QString& jobPath) {
    m_session.startJob(std::move(job), jobPath.toStdString());
    flush();
}

void GrblWorker::frame(std::shared_ptr<const TattooJob> job, FrameShape shape) {
    m_session.frame(std::move(job), shape);
    flush();
}

void GrblWorker::airRun(std::shared_ptr<const TattooJob> job) {
    m_session.airRun(std::move(job));
    flush();
}

void GrblWorker::dryRun(std::shared_ptr<const TattooJob> job) {
    m_session.dryRun(std::move(job));
    flush();
}

void GrblWorker::resumeJob(std::shared_ptr<const TattooJob> job, const QString& jobPath, const grbl::Checkpoint& cp,
                           const QString& checkpointPath) {
    m_session.resumeJob(std::move(job), jobPath.toStdString(), cp, checkpointPath.toStdString());
    flush();
}

void GrblWorker::writeSettings(const QStringList& lines) {
    std::vector<std::string> l;
    for (const QString& s : lines) l.push_back(s.toStdString());
    m_session.writeSettings(l);
    flush();
}

// The rest is the session's, and what it writes goes out at once.
void GrblWorker::continueWithInk() { act([&](grbl::Session& s) { s.continueWithInk(); }); }
void GrblWorker::overrideFeed(int step) { act([&](grbl::Session& s) { s.overrideFeed(step); }); }
void GrblWorker::overrideGun(int step) { act([&](grbl::Session& s) { s.overrideGun(step); }); }
void GrblWorker::overrideRapid(int percent) { act([&](grbl::Session& s) { s.overrideRapid(percent); }); }
void GrblWorker::feedHold() { act([&](grbl::Session& s) { s.feedHold(); }); }
void GrblWorker::cycleStart() { act([&](grbl::Session& s) { s.cycleStart(); }); }
void GrblWorker::stop() { act([&](grbl::Session& s) { s.stop(); }); }
void GrblWorker::emergencyStop() { act([&](grbl::Session& s) { s.emergencyStop(); }); }
void GrblWorker::jog(double dx, double dy, double dz, double feed) { act([&](grbl::Session& s) { s.jog(dx, dy, dz, feed); }); }
void GrblWorker::jogCancel() { act([&](grbl::Session& s) { s.jogCancel(); }); }
void GrblWorker::readSettings() { act([&](grbl::Session& s) { s.readSettings(); }); }
void GrblWorker::sendLine(const QString& line) { act([&](grbl::Session& s) { s.sendLine(line.toStdString()); }); }

MachineConnection::MachineConnection(QObject* parent) : QObject(parent), m_worker(new GrblWorker) {
    m_thread.setObjectName(QStringLiteral("grbl"));
    m_worker->moveToThread(&m_thread);
    connect(&m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
    m_thread.start();
}

MachineConnection::~MachineConnection() {
    QMetaObject::invokeMethod(m_worker, &GrblWorker::closePort, Qt::BlockingQueuedConnection);
    m_thread.quit();
    m_thread.wait();
}

} // namespace skinscreen::ui
