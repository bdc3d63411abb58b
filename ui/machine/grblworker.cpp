#include "grblworker.h"
#include "errortext.h"

#include <skinscreen/io/files.h>

#include <QLocale>
#include <QRegularExpression>
#include <QDateTime>
#include <QFileInfo>
#include <QSerialPort>
#include <QTimer>

#include <unistd.h>

#include <algorithm>
#include <utility>

namespace skinscreen::ui {

namespace {
// After the port opens: the line must be quiet this long before the soft reset, or the drain
// ends after the maximum (a board printing at a wrong baud).
constexpr qint64 kDrainMaxMs = 2500;
constexpr int kConnectPollMs = 25; // while connecting: the drain and the banner are watched closely
constexpr int kConnectAttempts = 3; // soft resets before a connect gives up
} // namespace

// When a checkpoint was used or spent, for the operator and the log (UTC, ISO 8601).
static std::string utcNow() { return QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString(); }

using grbl::JobRunner;
using grbl::MachineState;
using grbl::Reply;

GrblWorker::GrblWorker(QObject* parent) : QObject(parent) {
    qRegisterMetaType<std::shared_ptr<const TattooJob>>();
    qRegisterMetaType<MachineTime>();
    qRegisterMetaType<FrameShape>();
    m_clock.start();
}

GrblWorker::~GrblWorker() = default;

bool GrblWorker::runnerActive() const {
    return m_runner && m_runner->phase() != JobRunner::Phase::Finished && m_runner->phase() != JobRunner::Phase::Faulted;
}

bool GrblWorker::jobActive() const {
    return (m_runner && m_runner->phase() != JobRunner::Phase::Finished && m_runner->phase() != JobRunner::Phase::Faulted) ||
           (m_check && m_check->active());
}

void GrblWorker::logText(const QString& dir, const QString& text) {
    const QString line = QStringLiteral("%1 %2 %3").arg(m_clock.elapsed() / 1000.0, 10, 'f', 3).arg(dir, text);
    if (m_log.isOpen()) {
        m_log.write(line.toUtf8() + '\n');
        m_log.flush(); // written through line by line: a crash of the studio keeps every line sent
    }
    emit logLine(line);
}

void GrblWorker::openLog(const QString& jobPath) {
    if (m_log.isOpen()) m_log.close();
    if (jobPath.isEmpty()) return;
    m_log.setFileName(jobPath + QStringLiteral(".log"));
    if (m_log.open(QIODevice::Append | QIODevice::Text))
        logText(QStringLiteral("#"), QStringLiteral("job %1 started %2").arg(QFileInfo(jobPath).fileName(),
                                                                           QDateTime::currentDateTime().toString(Qt::ISODate)));
    else
        emit message(tr("Cannot write the job log %1: %2").arg(m_log.fileName(), m_log.errorString()));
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
    m_poll->start(kConnectPollMs);
    m_splitter.clear();
    m_garbageSeen = m_splitter.garbageBytes();
    m_link = Link::Draining;
    m_connectAttempts = 0;
    m_lastByte.start();
    m_drainClock.start();
    logText(QStringLiteral("#"), QStringLiteral("port %1 opened at %2 baud; waiting for the line to be quiet").arg(name).arg(baud));
}

void GrblWorker::closePortBecause(const QString& why) {
    if (m_poll) m_poll->stop();
    m_pendingStart = nullptr; // a run waiting for the first status does not start on another connection
    if (m_port) {
        if (runnerActive()) {
            m_runner->fault("the port was closed during the job", true);
            finishStop();
        }
        failDryRun(tr("The port was closed during the dry run."));
        m_port->close();
        delete m_port;
        m_port = nullptr;
        m_link = Link::Closed;
        m_state = MachineState::Disconnected;
        emit stateChanged(QString::fromStdString(grbl::toString(m_state)));
        emit disconnected(why);
    }
}

void GrblWorker::write(const QByteArray& bytes, bool log) {
    if (!m_port || !m_port->isOpen()) return;
    m_port->write(bytes);
    if (log) {
        QString shown;
        // A line's own newline is not shown; every other control byte (real-time commands) is.
        const QByteArray text = bytes.endsWith('\n') && bytes.size() > 1 ? bytes.chopped(1) : bytes;
        for (char c : text) {
            const unsigned char u = static_cast<unsigned char>(c);
            shown += (u < 32 || u >= 127) ? QStringLiteral("<0x%1>").arg(u, 2, 16, QLatin1Char('0')) : QString(QLatin1Char(c));
        }
        logText(QStringLiteral(">"), shown.trimmed());
    }
}

void GrblWorker::writeLine(const std::string& line) {
    write(QByteArray::fromStdString(line + "\n"));
}

void GrblWorker::onError() {
    if (!m_port) return;
    const auto e = m_port->error();
    if (e == QSerialPort::NoError || e == QSerialPort::TimeoutError) return;
    const QString why = tr("The serial port failed: %1").arg(m_port->errorString());
    if (why == m_lastPortError) return; // a failing port repeats itself; say it once
    m_lastPortError = why;
    if (e == QSerialPort::ResourceError || e == QSerialPort::DeviceNotFoundError || e == QSerialPort::PermissionError) {
        // The port is gone (cable pulled, board powered off): no stop sequence is possible.
        if (runnerActive()) m_runner->fault(why.toStdString(), true);
        failDryRun(why);
        m_poll->stop();
        m_port->close();
        m_port->deleteLater();
        m_port = nullptr;
        m_link = Link::Closed;
        m_state = MachineState::Disconnected;
        emit stateChanged(QString::fromStdString(grbl::toString(m_state)));
        if (m_runner && m_runner->phase() == JobRunner::Phase::Faulted) {
            m_stopReason = why;
            finishStop();
        }
        emit disconnected(why);
    } else {
        emit message(why);
    }
}

void GrblWorker::onReadyRead() {
    const QByteArray bytes = m_port->readAll();
    m_lastByte.restart();
    if (m_link == Link::Draining) { // before our reset: nothing here answers us
        logText(QStringLiteral("<"), tr("(%1 bytes before the reset, dropped)").arg(bytes.size()));
        return;
    }
    for (const std::string& line : m_splitter.feed(std::string_view(bytes.constData(), std::size_t(bytes.size()))))
        handleLine(line);
    if (m_splitter.garbageBytes() != m_garbageSeen) {
        const std::size_t n = m_splitter.garbageBytes() - m_garbageSeen;
        m_garbageSeen = m_splitter.garbageBytes();
        logText(QStringLiteral("<"), tr("(%1 unreadable bytes)").arg(n));
        failDryRun(tr("Unreadable bytes from the controller: the serial line is garbled."));
        if (runnerActive() && m_stop == Stop::None)
            faultJob(tr("%1 unreadable bytes from the controller: the serial line is garbled (cable, baud rate, "
                        "another program on the port?)").arg(n), false);
    }
    pumpJob();
}

void GrblWorker::onPoll() {
    if (!m_port) return;
    const qint64 silent = m_lastByte.elapsed();
    if (m_link == Link::Draining) {
        // Quiet for a moment (or long enough: a board that keeps talking at a wrong baud): reset.
        if (silent >= m_options.drainQuietMs || m_drainClock.elapsed() >= kDrainMaxMs) {
            m_splitter.clear();
            m_garbageSeen = m_splitter.garbageBytes();
            m_link = Link::WaitingForBanner;
            m_lastByte.restart();
            // A soft reset: a known state and a banner, whether or not the board reset on opening.
            write(QByteArray(1, grbl::rt::kSoftReset));
        }
        return;
    }
    if (m_link == Link::WaitingForBanner || m_link == Link::Configuring) {
        if (silent > m_options.connectTimeoutMs && ++m_connectAttempts < kConnectAttempts) {
            emit message(tr("No answer from the controller on %1 (attempt %2 of %3); resetting it again.")
                             .arg(m_port->portName()).arg(m_connectAttempts).arg(kConnectAttempts));
            m_link = Link::WaitingForBanner;
            m_lastByte.restart();
            write(QByteArray(1, grbl::rt::kSoftReset));
            return;
        }
        if (silent > m_options.connectTimeoutMs) {
            const QString why = tr("No GRBL controller answered on %1 (no start-up banner); check the port and the baud rate.")
                                    .arg(m_port->portName());
            closePortBecause(why);
        }
        return;
    }
    if (m_link != Link::Ready) return;
    write(QByteArray(1, grbl::rt::kStatus), false);
    if (m_stop != Stop::None) {
        stopSequenceStep(nullptr);
        return;
    }
    if (silent > m_options.replyTimeoutMs && m_check && m_check->active())
        failDryRun(tr("The controller sent nothing for %1 s.").arg(QLocale().toString(silent / 1000.0, 'f', 1)));
    if (silent > m_options.replyTimeoutMs && runnerActive())
        faultJob(tr("The controller sent nothing for %1 s.").arg(QLocale().toString(silent / 1000.0, 'f', 1)), true);
    if (m_runner && m_runner->phase() == JobRunner::Phase::Streaming) {
        // The ETA from GRBL's planner over what is left (not extrapolated from the lines done:
        // the lines differ in length by a thousand times), with the overrides in force.
        const double elapsed = m_jobClock.elapsed() / 1000.0;
        // Where the needle is along the path (not only the lines GRBL has acknowledged), so that
        // the bar and the time left move within a long row too.
        const double done = m_runner->linesAlongPathOverall();
        const auto total = qint64(m_runner->linesOverall());
        const MachineTime l = left();
        emit progress(done, total, elapsed, l.total(), m_runner->ink());
        emit timeLeft(l);
    } else if (m_check && m_check->active()) {
        emit progress(double(m_check->linesChecked()), qint64(m_check->linesTotal()), m_jobClock.elapsed() / 1000.0, 0.0, 0);
    }
    pumpJob();
}

// A status report: the state, the work offset and position, GRBL's overrides, the active pins,
// and how often the controller reports (said once when far slower than asked).
void GrblWorker::onStatus(const grbl::StatusReport& report) {
    if (report.state != m_state) {
        m_state = report.state;
        emit stateChanged(QString::fromStdString(grbl::toString(m_state)) +
                          (report.subState >= 0 ? QStringLiteral(":%1").arg(report.subState) : QString()));
    }
    const grbl::StatusReport s = m_tracker.complete(report, m_clock.elapsed() / 1000.0);
    if (s.wco && s.wco != m_wco) {
        m_wco = s.wco;
        emit workOffset((*s.wco)[0], (*s.wco)[1], (*s.wco)[2]);
    }
    if (s.wpos) {
        m_lastWpos = s.wpos;
        emit position((*s.wpos)[0], (*s.wpos)[1], (*s.wpos)[2]);
    }
    if (s.overrides && *s.overrides != m_overrides) {
        m_overrides = *s.overrides;
        emit overridesChanged(m_overrides[0], m_overrides[1], m_overrides[2]);
    }
    if (s.pins != m_pins) { // GRBL omits Pn: when no pin is active: absent means released
        m_pins = s.pins;
        emit pinsChanged(QString::fromStdString(grbl::pinsText(m_pins)));
    }
    if (const auto interval = m_tracker.reportIntervalS();
        interval && !m_intervalSaid && *interval > 2.5 * m_options.statusIntervalMs / 1000.0) {
        m_intervalSaid = true;
        emit message(tr("The controller reports its status every %1 s, not every %2 s as asked; positions and stall "
                        "detection allow for it.")
                         .arg(QLocale().toString(*interval, 'f', 2)).arg(QLocale().toString(m_options.statusIntervalMs / 1000.0, 'f', 2)));
    }
}

void GrblWorker::handleLine(const std::string& line) {
    const Reply r = grbl::parseReply(line);
    if (r.kind != Reply::Kind::Status) logText(QStringLiteral("<"), QString::fromStdString(line));
    if (m_runner) m_runner->setTime(m_clock.elapsed() / 1000.0);
    switch (r.kind) {
    case Reply::Kind::Welcome:
        m_version = QString::fromStdString(r.text);
        // A banner while configuring: the board reset (it does when the port opens, and a banner
        // may already have been waiting): what was sent went to a resetting board; ask again.
        if (m_link == Link::WaitingForBanner || m_link == Link::Configuring) {
            if (m_link == Link::Configuring) logText(QStringLiteral("#"), QStringLiteral("the controller reset while connecting; asking again"));
            m_link = Link::Configuring;
            m_configReplies = 0;
            m_settings.clear();
            m_wco.reset();
            m_lastWpos.reset();
            m_tracker.clear();
            m_controllerId.clear();
            writeLine("$$");
            writeLine("$I");
            return;
        }
        break;
    case Reply::Kind::Setting:
        if (m_link == Link::Configuring || m_readingSettings) m_settings[r.settingNumber] = r.settingValue;
        break;
    case Reply::Kind::Version:
        if (m_link == Link::Configuring) m_controllerId = r.text;
        break;
    case Reply::Kind::BuildOption:
        if (r.rxBufferBytes > 16) m_rxBuffer = r.rxBufferBytes - 1;
        if (r.plannerBlocks > 0) m_planner = r.plannerBlocks;
        break;
    case Reply::Kind::Status: {
        onStatus(r.status);
        if (m_pendingStart) std::exchange(m_pendingStart, nullptr)();
        break;
    }
    case Reply::Kind::Alarm:
        emit message(tr("ALARM:%1 — %2").arg(r.code).arg(QString::fromStdString(r.text)));
        break;
    case Reply::Kind::Message:
        if (r.text.find("to unlock") != std::string::npos)
            emit message(tr("The controller is locked in an alarm state: home it (Home, $H) or unlock it (Unlock, $X) "
                            "before a job, after checking that nothing is in the way."));
        // GRBL says only "Enabled" or "Disabled" when its check mode ($C) is switched: the words
        // alone meant nothing in the panel's log.
        else if (r.text == "Enabled")
            emit message(tr("The controller's check mode is on ($C): it parses lines without moving."));
        else if (r.text == "Disabled")
            emit message(tr("The controller's check mode is off: it moves again (GRBL resets itself as it leaves it)."));
        else
            emit message(QString::fromStdString(r.text));
        break;
    default: break;
    }
    if (m_link == Link::Configuring && (r.kind == Reply::Kind::Ok || r.kind == Reply::Kind::Error)) {
        if (++m_configReplies == 2) {
            m_link = Link::Ready;
            m_intervalSaid = false;
            m_pins.clear();
            QMap<int, double> settings;
            for (auto [n, v] : m_settings) settings.insert(n, v);
            emit controllerSettings(settings);
            m_poll->start(m_options.statusIntervalMs);
            m_state = MachineState::Unknown;
            write(QByteArray(1, grbl::rt::kStatus), false);
            emit connected(m_version, m_rxBuffer);
        }
        return;
    }
    if (m_check && m_check->active()) {
        m_check->onReply(r);
        if (m_check->active()) pumpCheck();
        else finishDryRun();
        return;
    }
    const bool streaming = m_runner && (m_runner->phase() == JobRunner::Phase::Streaming || m_runner->phase() == JobRunner::Phase::Finishing);
    if ((r.kind == Reply::Kind::Ok || r.kind == Reply::Kind::Error) && m_manualInFlight > 0 && !streaming) {
        --m_manualInFlight;
        if (m_readingSettings) {
            m_readingSettings = false;
            QMap<int, double> settings;
            for (auto [n, v] : m_settings) settings.insert(n, v);
            emit controllerSettings(settings);
        }
        if (!m_settingWriting.isEmpty()) {
            if (r.kind == Reply::Kind::Error)
                emit message(tr("The controller refused %1: error:%2 — %3").arg(m_settingWriting).arg(r.code).arg(QString::fromStdString(r.text)));
            else
                emit message(tr("Written: %1").arg(m_settingWriting));
            m_settingWriting.clear();
            if (m_stop == Stop::None) {
                if (!m_settingWrites.isEmpty()) {
                    m_settingWriting = m_settingWrites.takeFirst();
                    ++m_manualInFlight;
                    writeLine(m_settingWriting.toStdString());
                } else {
                    readSettings(); // the table shows what the controller holds now
                }
            } else {
                m_settingWrites.clear();
            }
        } else if (r.kind == Reply::Kind::Error) {
            emit message(tr("error:%1 — %2").arg(r.code).arg(QString::fromStdString(r.text)));
        }
        if (m_stop != Stop::None) stopSequenceStep(&r);
        return;
    }
    if (m_runner) {
        const auto before = m_runner->phase();
        m_runner->onReply(r);
        const auto after = m_runner->phase();
        if (after == JobRunner::Phase::Faulted && m_stop == Stop::None && before != JobRunner::Phase::Faulted)
            faultJob(translated(m_runner->faultMessage()), false);
        else if (after == JobRunner::Phase::WaitingForInk && before != after && m_autoInks) {
            m_runner->continueWithInk(); // a frame or an air run: nothing to apply
        } else if (after == JobRunner::Phase::WaitingForInk && before != after) {
            const JobInk& ink = m_job->inks[std::size_t(m_runner->ink())];
            emit waitingForInk(m_runner->ink(), QString::fromStdString(ink.name), QString::fromStdString(ink.operatorMessage));
        } else if (after == JobRunner::Phase::Finished && before != after) {
            const auto total = qint64(m_runner->linesOverall());
            emit progress(double(total), total, m_jobClock.elapsed() / 1000.0, 0.0, m_runner->ink()); // 100 %: the last line ran
            logText(QStringLiteral("#"), QStringLiteral("job finished"));
            spendCheckpoints();
            emit jobFinished();
        }
    }
    if (m_stop != Stop::None) stopSequenceStep(&r);
}

void GrblWorker::pumpJob() {
    if (m_check && m_check->active()) {
        pumpCheck();
        return;
    }
    if (!m_runner || m_link != Link::Ready || m_stop != Stop::None) return;
    for (const std::string& l : m_runner->pump()) writeLine(l);
}

void GrblWorker::pumpCheck() {
    if (!m_check || m_link != Link::Ready) return;
    for (const std::string& l : m_check->pump()) writeLine(l);
}

void GrblWorker::startJob(std::shared_ptr<const TattooJob> job, const QString& jobPath) { startRun(std::move(job), jobPath, false); }

void GrblWorker::frame(std::shared_ptr<const TattooJob> job, FrameShape shape) {
    auto f = frameJob(*job, shape);
    if (!f) {
        emit jobRefused(tr("No frame: %1").arg(errorText(f.error())));
        return;
    }
    startRun(std::make_shared<const TattooJob>(std::move(*f)), QString(), true);
}

void GrblWorker::airRun(std::shared_ptr<const TattooJob> job) {
    auto a = airRunJob(*job);
    if (!a) {
        emit jobRefused(tr("No air run: %1").arg(errorText(a.error())));
        return;
    }
    startRun(std::make_shared<const TattooJob>(std::move(*a)), QString(), true);
}

bool GrblWorker::readyToStart(std::function<void()> retry) {
    if (m_link != Link::Ready) {
        emit jobRefused(tr("Connect to the machine first."));
        return false;
    }
    if (jobActive()) {
        emit jobRefused(tr("A job is already running."));
        return false;
    }
    if (m_state == MachineState::Unknown || m_state == MachineState::Disconnected) {
        // Just connected: start once the first status report says what the machine is doing.
        m_pendingStart = std::move(retry);
        write(QByteArray(1, grbl::rt::kStatus), false);
        return false;
    }
    return true;
}

void GrblWorker::dryRun(std::shared_ptr<const TattooJob> job) {
    if (!readyToStart([this, job] { dryRun(job); })) return;
    if (m_state != MachineState::Idle) {
        emit jobRefused(tr("The machine is %1; it must be Idle for a dry run (unlock or home it).")
                            .arg(QString::fromStdString(grbl::toString(m_state))));
        return;
    }
    // The job is checked here as for a real run: a dry run of a job that may not run is pointless.
    if (!admitJob(*job)) return;
    m_checkJob = std::move(job);
    m_check = std::make_unique<grbl::CheckRunner>(*m_checkJob, m_rxBuffer);
    m_jobClock.start();
    logText(QStringLiteral("#"), QStringLiteral("dry run in check mode ($C): %1 lines").arg(m_check->linesTotal()));
    pumpCheck();
}

void GrblWorker::failDryRun(const QString& why) {
    if (!m_check || !m_check->active()) return;
    m_check->fault(why.toStdString());
    finishDryRun();
}

void GrblWorker::finishDryRun() {
    QStringList refusals;
    for (const grbl::CheckRunner::Refusal& f : m_check->refusals())
        refusals << tr("ink %1, line %2 '%3': error:%4 — %5")
                        .arg(f.ink + 1).arg(f.line + 1).arg(QString::fromStdString(f.text)).arg(f.code)
                        .arg(QString::fromStdString(grbl::errorText(f.code)));
    const bool ok = m_check->phase() == grbl::CheckRunner::Phase::Finished;
    const QString reason = translated(m_check->faultMessage());
    logText(QStringLiteral("#"), QStringLiteral("dry run %1: %2 of %3 lines checked, %4 refused %5")
                                     .arg(ok ? QStringLiteral("finished") : QStringLiteral("failed"))
                                     .arg(m_check->linesChecked()).arg(m_check->linesTotal()).arg(refusals.size()).arg(reason));
    emit dryRunFinished(ok, qint64(m_check->linesChecked()), refusals, reason);
}

void GrblWorker::overrideFeed(int step) {
    const char c = step == 0 ? grbl::rt::kFeedOverrideReset : step >= 10 ? grbl::rt::kFeedOverridePlus10
                 : step <= -10 ? grbl::rt::kFeedOverrideMinus10 : step > 0 ? grbl::rt::kFeedOverridePlus1 : grbl::rt::kFeedOverrideMinus1;
    write(QByteArray(1, c));
}

void GrblWorker::overrideGun(int step) {
    const char c = step == 0 ? grbl::rt::kSpindleOverrideReset : step >= 10 ? grbl::rt::kSpindleOverridePlus10
                 : step <= -10 ? grbl::rt::kSpindleOverrideMinus10 : step > 0 ? grbl::rt::kSpindleOverridePlus1
                                                                             : grbl::rt::kSpindleOverrideMinus1;
    write(QByteArray(1, c));
}

void GrblWorker::overrideRapid(int percent) {
    write(QByteArray(1, percent <= 25 ? grbl::rt::kRapidOverrideLow : percent <= 50 ? grbl::rt::kRapidOverrideMedium
                                                                                    : grbl::rt::kRapidOverrideReset));
}

void GrblWorker::prepareClock() {
    // Issue 32: the time left on this controller's rates ($110-$112, $120-$122, $11, read at
    // connect), each ink from where the one before leaves the needle, the first from where the
    // machine stands now (the travel to the start included).
    m_lineTimes.clear();
    const HeightMap* hm = m_job->heightMap ? &*m_job->heightMap : nullptr;
    const MachineProfile onController = grbl::profileOnController(m_job->profile, m_settings);
    std::optional<std::array<double, 3>> at = m_lastWpos;
    for (const JobInk& ink : m_job->inks) {
        std::vector<LineTime> t;
        estimateMachineTime(ink.gcode, onController, hm, inkCartridgeOffset(*m_job, ink), m_planner, &t, at ? &*at : nullptr);
        m_lineTimes.push_back(std::move(t));
        if (auto end = programEndPosition(ink.gcode)) at = end;
    }
}

MachineTime GrblWorker::left() const {
    MachineTime t;
    if (!m_runner || m_lineTimes.size() != m_job->inks.size()) return t;
    const int ink = m_runner->ink();
    for (std::size_t k = std::size_t(std::max(0, ink)); k < m_lineTimes.size(); ++k)
        t += remainingTimeAlong(m_lineTimes[k], int(k) == ink ? m_runner->linesAlongPath() : 0.0, m_overrides[0], m_overrides[1]);
    return t;
}

void GrblWorker::startRun(std::shared_ptr<const TattooJob> job, const QString& jobPath, bool autoInks) {
    if (!readyToStart([this, job, jobPath, autoInks] { startRun(job, jobPath, autoInks); })) return;
    if (m_state != MachineState::Idle) {
        emit jobRefused(tr("The machine is %1; it must be Idle to start (unlock or home it).").arg(QString::fromStdString(grbl::toString(m_state))));
        return;
    }
    if (!admitJob(*job)) return;
    m_job = std::move(job);
    m_jobPath = jobPath;
    m_checkpointPaths.clear();
    if (!autoInks && !jobPath.isEmpty()) m_checkpointPaths << QString::fromStdString(grbl::checkpointPathFor(jobPath.toStdString()));
    openLog(jobPath);
    m_runner = std::make_unique<JobRunner>(*m_job, m_rxBuffer, m_planner);
    // A checkpoint left from an earlier stop is spent by a new start: resuming it later would
    // tattoo again what this run tattoos.
    if (QString why; !writeCheckpoints(m_runner->checkpoint().marked(grbl::Checkpoint::Status::Running, utcNow()), &why)) {
        m_runner.reset();
        emit jobRefused(tr("The job was not started: the checkpoint beside it cannot be written (%1).").arg(why));
        return;
    }
    m_autoInks = autoInks;
    m_check.reset();
    prepareClock();
    m_jobClock.start();
    if (autoInks) {
        logText(QStringLiteral("#"), QStringLiteral("%1: %2 lines, gun off").arg(QString::fromStdString(m_job->strategy)).arg(m_runner->linesOverall()));
        m_runner->continueWithInk();
        pumpJob();
        return;
    }
    const JobInk& ink = m_job->inks.front();
    emit waitingForInk(0, QString::fromStdString(ink.name), QString::fromStdString(ink.operatorMessage));
}

void GrblWorker::resumeJob(std::shared_ptr<const TattooJob> job, const QString& jobPath, const grbl::Checkpoint& cp,
                           const QString& checkpointPath) {
    if (m_link != Link::Ready || jobActive()) {
        emit jobRefused(tr("Connect to an idle machine to resume."));
        return;
    }
    if (const auto why = grbl::resumeRefusal(*job, cp, m_controllerId)) {
        emit jobRefused(tr("Not resumed: %1. Nothing was sent.").arg(translated(*why)));
        return;
    }
    // The files say more than the copy given: a finished or used one spends it.
    if (const auto why = grbl::spentCheckpointRefusal(
            *job, {jobPath.isEmpty() ? std::string() : grbl::checkpointPathFor(jobPath.toStdString()), checkpointPath.toStdString()})) {
        emit jobRefused(tr("Not resumed: %1. Nothing was sent.").arg(translated(*why)));
        return;
    }
    if (!admitJob(*job)) return;
    m_job = std::move(job);
    m_jobPath = jobPath;
    m_checkpointPaths.clear();
    for (const QString& p : {jobPath.isEmpty() ? QString() : QString::fromStdString(grbl::checkpointPathFor(jobPath.toStdString())), checkpointPath})
        if (!p.isEmpty() && std::none_of(m_checkpointPaths.begin(), m_checkpointPaths.end(), [&](const QString& q) {
                return QFileInfo(q).absoluteFilePath() == QFileInfo(p).absoluteFilePath();
            }))
            m_checkpointPaths << p;
    // Used from now on: if this run dies without a clean stop, no later resume starts from here.
    if (QString why; !writeCheckpoints(cp.marked(grbl::Checkpoint::Status::Running, utcNow()), &why)) {
        emit jobRefused(tr("Not resumed: the checkpoint cannot be marked as used (%1). Nothing was sent.").arg(why));
        return;
    }
    openLog(jobPath);
    const grbl::ResumePlan plan = grbl::resumePlan(*m_job, cp);
    logText(QStringLiteral("#"), QStringLiteral("resuming ink %1 at line %2 (possible gap %3 mm)")
                                     .arg(plan.ink).arg(plan.fromLine).arg(QLocale::c().toString(plan.possibleGapMm, 'f', 3)));
    m_runner = std::make_unique<JobRunner>(*m_job, plan, m_rxBuffer, m_planner);
    m_autoInks = false;
    m_check.reset();
    prepareClock();
    m_jobClock.start();
    // Nothing moves before the operator has re-applied the ink and confirmed (continueWithInk).
    const JobInk& ink = m_job->inks[std::size_t(plan.ink)];
    emit waitingForInk(plan.ink, QString::fromStdString(ink.name),
                       tr("Resuming %1 at line %2 of %3. Re-apply the ink if the gun was cleaned or changed. %4")
                           .arg(QString::fromStdString(ink.name))
                           .arg(QLocale().toString(qulonglong(plan.fromLine + 1)))
                           .arg(QLocale().toString(qulonglong(ink.gcode.size())))
                           .arg(QString::fromStdString(ink.operatorMessage)));
}

bool GrblWorker::writeCheckpoints(grbl::Checkpoint cp, QString* error) {
    if (cp.controller.empty()) cp.controller = m_controllerId;
    const std::string text = cp.toJson();
    bool ok = true;
    for (const QString& path : m_checkpointPaths)
        if (Status s = writeFileAtomically(path.toStdString(), text); !s) {
            if (error) *error = errorText(s.error());
            ok = false;
        }
    return ok;
}

void GrblWorker::spendCheckpoints() {
    if (m_checkpointPaths.isEmpty() || !m_runner) return;
    if (QString why; !writeCheckpoints(m_runner->checkpoint().marked(grbl::Checkpoint::Status::Finished, utcNow()), &why)) {
        // It must not stay resumable: remove what cannot be rewritten.
        for (const QString& path : std::as_const(m_checkpointPaths))
            if (QFileInfo::exists(path) && !QFile::remove(path))
                emit message(tr("The job finished, but its checkpoint %1 cannot be marked as spent (%2): delete it, "
                                "so that nobody resumes the finished job.")
                                 .arg(path, why));
    }
    logText(QStringLiteral("#"), QStringLiteral("checkpoint spent: %1").arg(m_checkpointPaths.join(QStringLiteral(", "))));
    m_checkpointPaths.clear();
}

bool GrblWorker::admitJob(const TattooJob& job) {
    if (Status s = checkJobWithin(job, m_allowed); !s) {
        emit jobRefused(tr("The job was not started: %1").arg(errorText(s.error())));
        return false;
    }
    const grbl::ControllerCheck c = grbl::checkJobAgainstController(job, m_settings, m_wco);
    if (!c.ok()) {
        QStringList why;
        for (const Message& r : c.refusals) why << translated(r);
        emit jobRefused(tr("The job was not started: %1").arg(why.join(QStringLiteral("; "))));
        return false;
    }
    for (const Message& w : c.warnings) emit message(tr("Note: %1").arg(translated(w)));
    return true;
}

void GrblWorker::continueWithInk() {
    if (!m_runner || m_runner->phase() != JobRunner::Phase::WaitingForInk) return;
    m_runner->continueWithInk();
    pumpJob();
}

void GrblWorker::feedHold() { write(QByteArray(1, grbl::rt::kFeedHold)); }
void GrblWorker::cycleStart() { write(QByteArray(1, grbl::rt::kCycleStart)); }

void GrblWorker::stop() {
    if (m_check && m_check->active()) {
        // A dry run moves nothing: a soft reset ends check mode at once.
        m_check->fault("stopped by the operator");
        write(QByteArray(1, grbl::rt::kSoftReset));
        finishDryRun();
        return;
    }
    if (jobActive()) {
        m_runner->fault("stopped by the operator");
        faultJob(tr("Stopped by the operator."), false);
    } else if (m_port) {
        m_stopReason.clear();
        beginStopSequence();
    }
}

void GrblWorker::emergencyStop() {
    // Reset at once: GRBL stops the motors and the spindle output immediately.
    write(QByteArray(1, grbl::rt::kSoftReset));
    failDryRun(tr("Emergency stop."));
    if (runnerActive()) m_runner->fault("emergency stop");
    m_stopReason = tr("Emergency stop.");
    m_stop = Stop::Resetting;
    m_stopClock.start();
}

void GrblWorker::faultJob(const QString& reason, bool mayHaveContinued) {
    if (m_runner) m_runner->fault(reason.toStdString(), mayHaveContinued);
    m_stopReason = reason;
    logText(QStringLiteral("#"), QStringLiteral("fault: ") + reason);
    if (m_port && m_link == Link::Ready) beginStopSequence();
    else finishStop();
}

void GrblWorker::beginStopSequence() {
    write(QByteArray(1, grbl::rt::kFeedHold));
    write(QByteArray(1, grbl::rt::kStatus), false);
    m_stop = Stop::Holding;
    m_stopClock.start();
}

void GrblWorker::stopSequenceStep(const Reply* r) {
    switch (m_stop) {
    case Stop::None: return;
    case Stop::Holding: {
        const bool stopped = r && r->kind == Reply::Kind::Status &&
                             ((r->status.state == MachineState::Hold && r->status.subState == 0) ||
                              r->status.state == MachineState::Idle || r->status.state == MachineState::Alarm);
        if (stopped || m_stopClock.elapsed() > 2000) {
            write(QByteArray(1, grbl::rt::kSoftReset)); // the planner is dropped; the needle stays where it is
            m_stop = Stop::Resetting;
            m_stopClock.restart();
        }
        return;
    }
    case Stop::Resetting:
        if ((r && r->kind == Reply::Kind::Welcome) || m_stopClock.elapsed() > 2500) {
            // Ask where the needle is before anything moves again (the checkpoint takes it).
            write(QByteArray(1, grbl::rt::kStatus), false);
            m_stop = Stop::Locating;
            m_stopClock.restart();
        }
        return;
    case Stop::Locating:
        if ((r && r->kind == Reply::Kind::Status) || m_stopClock.elapsed() > 1000) {
            const double safeZ = m_job ? (m_job->heightMap ? m_job->heightMap->maxZ() : 0.0) + m_job->profile.safeHeightMm
                                       : MachineProfile{}.safeHeightMm;
            m_manualInFlight += 3;
            for (const std::string& l : {std::string("$X"), std::string("G21 G90"), grbl::raiseLine(safeZ)}) writeLine(l);
            m_stop = Stop::Raising;
            m_stopClock.restart();
        }
        return;
    case Stop::Raising:
        if (m_manualInFlight <= 0 || m_stopClock.elapsed() > 3000) {
            m_manualInFlight = 0;
            finishStop();
        }
        return;
    }
}

void GrblWorker::finishStop() {
    m_stop = Stop::None;
    // A stop after the job ended (Esc, Stop, a lost port) stopped no job: its checkpoint, spent
    // or written already, must not be rewritten as one to resume.
    if (!m_runner || !m_job || m_runner->phase() == JobRunner::Phase::Finished || m_checkpointPaths.isEmpty()) {
        emit jobStopped(m_stopReason, QString(), 0);
        return;
    }
    const grbl::Checkpoint cp = m_runner->checkpoint();
    QString path;
    if (QString why; writeCheckpoints(cp, &why)) path = m_checkpointPaths.front();
    else emit message(tr("Cannot save the checkpoint: %1").arg(why));
    m_checkpointPaths.clear(); // written once: a second stop stops no job
    const double gap = grbl::resumePlan(*m_job, cp).possibleGapMm;
    logText(QStringLiteral("#"), QStringLiteral("stopped at ink %1, line %2 executed, %3 acknowledged; checkpoint %4")
                                     .arg(cp.ink).arg(cp.executed).arg(cp.acknowledged).arg(path));
    if (m_log.isOpen()) ::fsync(m_log.handle()); // the log is on the disk with its checkpoint
    emit jobStopped(m_stopReason, path, gap);
}

void GrblWorker::jog(double dx, double dy, double dz, double feed) {
    if (jobActive() || m_link != Link::Ready) return;
    ++m_manualInFlight;
    writeLine(grbl::jogLine(dx, dy, dz, feed));
}

void GrblWorker::jogCancel() { write(QByteArray(1, grbl::rt::kJogCancel)); }

void GrblWorker::sendLine(const QString& line) {
    if (jobActive() || m_link != Link::Ready) {
        emit message(tr("Not now: a job is running or the machine is not connected."));
        return;
    }
    if (line.trimmed() == QLatin1String("$$")) {
        readSettings(); // the settings view follows what the operator read
        return;
    }
    ++m_manualInFlight;
    writeLine(line.toStdString());
}

void GrblWorker::readSettings() {
    if (jobActive() || m_link != Link::Ready) {
        emit message(tr("Not now: a job is running or the machine is not connected."));
        return;
    }
    m_settings.clear();
    m_readingSettings = true;
    ++m_manualInFlight;
    writeLine("$$");
}

void GrblWorker::writeSettings(const QStringList& lines) {
    if (jobActive() || m_link != Link::Ready || !m_settingWriting.isEmpty()) {
        emit message(tr("Not now: a job is running, settings are being written, or the machine is not connected."));
        return;
    }
    for (const QString& l : lines)
        if (!QRegularExpression(QStringLiteral("^\\$\\d{1,3}=-?\\d+(\\.\\d+)?$")).match(l).hasMatch()) {
            emit message(tr("Not a setting: '%1' (expected $N=value)").arg(l));
            return;
        }
    if (lines.isEmpty()) return;
    m_settingWrites = lines;
    m_settingWriting = m_settingWrites.takeFirst();
    ++m_manualInFlight;
    writeLine(m_settingWriting.toStdString());
}

void GrblWorker::home() { sendLine(QStringLiteral("$H")); }
void GrblWorker::unlock() { sendLine(QStringLiteral("$X")); }
void GrblWorker::setWorkZero() { sendLine(QStringLiteral("G10 L20 P1 X0 Y0 Z0")); }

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
