#pragma once
// The studio's serial pump: a QObject living on its own QThread that creates and owns the
// QSerialPort and moves bytes between it and the core's GRBL session (core/machine/session.h),
// which holds all of the protocol: the connect handshake, the settings check, status tracking,
// the runs, the stop and resume sequences. The GUI talks to it only through queued slots and
// signals (MachineConnection wraps that); the pump turns the session's events into those
// signals and writes the run's log next to the job.

#include <skinscreen/fabrication/job.h>
#include <skinscreen/fabrication/machineruns.h>
#include <skinscreen/fabrication/timeestimate.h>
#include <skinscreen/machine/session.h>

#include <QFile>
#include <QMap>
#include <QObject>
#include <QString>
#include <QThread>

#include <functional>
#include <memory>
#include <optional>

class QSerialPort;
class QTimer;

namespace skinscreen::ui {

class GrblWorker : public QObject {
    Q_OBJECT
public:
    explicit GrblWorker(QObject* parent = nullptr);
    ~GrblWorker() override;

    struct Options {
        int replyTimeoutMs = 3000;   ///< no byte at all for this long while active: a fault
        int connectTimeoutMs = 4000; ///< the banner after the reset
        int statusIntervalMs = 200;  ///< 5 Hz
        int drainQuietMs = 250;      ///< after opening: the line quiet this long before the reset
    };
    void setOptions(const Options& o);
    /// The controller's settings as read with $$ at connect.
    const grbl::Settings& settings() const { return m_session.settings(); }

public slots:
    /// The machine profile in use: a job is checked against it (not only against the profile
    /// the job file carries) and against the controller's settings before its first line.
    void setMachineProfile(const skinscreen::MachineProfile& profile) { m_session.setMachineProfile(profile); }
    void openPort(const QString& name, int baud);
    void closePort();
    /// `jobPath` names the files written beside it (log, checkpoint).
    void startJob(std::shared_ptr<const skinscreen::TattooJob> job, const QString& jobPath);
    /// Traces the job's outline (frameJob) at the safe height with the gun off.
    void frame(std::shared_ptr<const skinscreen::TattooJob> job, skinscreen::FrameShape shape);
    /// The whole job in the air (airRunJob): gun off, at the safe height, no ink pauses.
    void airRun(std::shared_ptr<const skinscreen::TattooJob> job);
    /// The job through GRBL's check mode ($C): every line parsed by the controller, nothing
    /// moves; dryRunFinished says what it refused.
    void dryRun(std::shared_ptr<const skinscreen::TattooJob> job);
    /// GRBL's real-time overrides: `step` +10, -10, +1, -1, or 0 for 100 %.
    void overrideFeed(int step);
    void overrideGun(int step);
    /// 100, 50 or 25 %.
    void overrideRapid(int percent);
    /// Continues a stopped job from `checkpoint` (read from `checkpointPath`, which may lie
    /// elsewhere than beside the job): refused, with nothing sent, unless it is a stopped
    /// checkpoint of this job on this controller (grbl::resumeRefusal). The resume waits for the
    /// ink like a start (waitingForInk names where it continues); the checkpoint is marked used
    /// at once, and spent when the job finishes, so that no second resume can tattoo it again.
    void resumeJob(std::shared_ptr<const skinscreen::TattooJob> job, const QString& jobPath,
                   const skinscreen::grbl::Checkpoint& checkpoint, const QString& checkpointPath = QString());
    // The operator's commands, as grbl::Session's of the same names.
    void continueWithInk();
    void feedHold();
    void cycleStart();
    void stop();
    void emergencyStop();
    void jog(double dx, double dy, double dz, double feedMmPerMin);
    void jogCancel();
    void home() { sendLine(QStringLiteral("$H")); }
    void unlock() { sendLine(QStringLiteral("$X")); }
    void setWorkZero() { sendLine(QStringLiteral("G10 L20 P1 X0 Y0 Z0")); }
    void sendLine(const QString& line); ///< a manual command (not while a job runs)
    /// Reads the controller's settings again ($$); controllerSettings follows.
    void readSettings();
    /// Writes settings ("$20=1", …) one at a time and reads them back (grbl::Session::writeSettings).
    void writeSettings(const QStringList& lines);

signals:
    void connected(const QString& version, int rxBuffer);
    void disconnected(const QString& why);
    void stateChanged(const QString& state);
    void position(double x, double y, double z);
    /// `done`: lines run over all inks, fractional within the move the needle is on.
    void progress(double done, qint64 total, double elapsedS, double etaS, int ink);
    /// What is left of the run by what the machine does (GRBL's planner, the overrides in force).
    void timeLeft(const skinscreen::MachineTime& left);
    /// GRBL's overrides (Ov:) when they change: feed, rapid and spindle (gun) in percent.
    void overridesChanged(int feed, int rapid, int gun);
    /// A dry run ended: `ok` when the controller took it to the end (refusals or none).
    void dryRunFinished(bool ok, qint64 checked, const QStringList& refusals, const QString& reason);
    void waitingForInk(int ink, const QString& name, const QString& message);
    void jobFinished();
    void jobStopped(const QString& reason, const QString& checkpointPath, double possibleGapMm);
    /// The job was not started (nothing of it was sent): the reason, for the operator.
    void jobRefused(const QString& reason);
    void message(const QString& text);
    void logLine(const QString& line);
    /// The controller's $$ settings, read at connect (for the pre-flight's controller check).
    void controllerSettings(const QMap<int, double>& settings);
    /// The work offset (WCO:) when it changes.
    void workOffset(double x, double y, double z);
    /// The active input pins for the operator ("X limit, door"), empty when none; on change.
    void pinsChanged(const QString& pins);

private:
    void onReadyRead();
    void onError();
    void onPoll();
    /// Writes what the session wants written and turns its events into signals.
    void flush();
    /// Does `f` with the session, then flushes.
    template <typename F> void act(F f) {
        f(m_session);
        flush();
    }
    void deliver(const grbl::Event& e);

    Options m_options;
    QSerialPort* m_port = nullptr;
    QTimer* m_poll = nullptr;
    grbl::Session m_session;
    QString m_lastPortError; // each port failure is reported once
    QFile m_log;
};

/// Owns the worker's thread; the GUI's handle on the machine. Calls are queued to the worker.
class MachineConnection : public QObject {
    Q_OBJECT
public:
    explicit MachineConnection(QObject* parent = nullptr);
    ~MachineConnection() override;
    GrblWorker* worker() const { return m_worker; }
    /// Runs `f` on the worker's thread.
    template <typename F> void call(F f) { QMetaObject::invokeMethod(m_worker, std::move(f), Qt::QueuedConnection); }

private:
    QThread m_thread;
    GrblWorker* m_worker;
};

} // namespace skinscreen::ui

Q_DECLARE_METATYPE(std::shared_ptr<const skinscreen::TattooJob>)
Q_DECLARE_METATYPE(skinscreen::MachineTime)
Q_DECLARE_METATYPE(skinscreen::FrameShape)
