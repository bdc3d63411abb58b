#pragma once
// The machine driver: a QObject living on its own QThread that creates and owns the QSerialPort,
// driven by readyRead / errorOccurred / timers. The GUI (and `skinscreen send`) talk to it only
// through queued slots and signals (MachineConnection wraps that). It connects (soft reset →
// banner → $$ → $I → ready), polls status at 5 Hz, streams jobs with the core JobRunner, pauses
// between inks, jogs, homes, unlocks, zeroes, and on every fault stops safely (feed hold, then
// reset, then raise the needle) and writes a checkpoint to resume from. Every line sent and
// received goes to a log next to the job.

#include <skinscreen/fabrication/job.h>
#include <skinscreen/fabrication/machineruns.h>
#include <skinscreen/fabrication/timeestimate.h>
#include <skinscreen/machine/jobrunner.h>

#include <QElapsedTimer>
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
    void setOptions(const Options& o) { m_options = o; }
    /// The controller's settings as read with $$ at connect.
    const grbl::Settings& settings() const { return m_settings; }

public slots:
    /// The machine profile in use: a job is checked against it (not only against the profile
    /// the job file carries) and against the controller's settings before its first line.
    void setMachineProfile(const skinscreen::MachineProfile& profile) { m_allowed = profile; }
    void openPort(const QString& name, int baud);
    void closePort() { closePortBecause(tr("Disconnected.")); }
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
    void continueWithInk();
    void feedHold();
    void cycleStart();
    void stop();          ///< hold, reset, raise the needle; checkpoint
    void emergencyStop(); ///< reset at once (then the needle is raised once unlocked)
    void jog(double dx, double dy, double dz, double feedMmPerMin);
    void jogCancel();
    void home();
    void unlock();
    void setWorkZero();
    void sendLine(const QString& line); ///< a manual command (not while a job runs)
    /// Reads the controller's settings again ($$); controllerSettings follows.
    void readSettings();
    /// Writes settings ("$20=1", …) one at a time, each after the last one's reply (GRBL stops
    /// its serial interrupt while it writes EEPROM and may lose what arrives meanwhile), then
    /// reads them all back ($$). A refused one is said (error:N) and the rest still written.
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
    void handleLine(const std::string& line);
    void onStatus(const grbl::StatusReport& report);
    /// The job against the profile in use and the controller's settings; false (and jobRefused)
    /// when it must not run. Warnings go out as messages.
    bool admitJob(const TattooJob& job);
    /// Closes the port and says why, once (the reason, not a bare "Disconnected." before it).
    void closePortBecause(const QString& why);
    void write(const QByteArray& bytes, bool log = true);
    void writeLine(const std::string& line);
    void pumpJob();
    void faultJob(const QString& reason, bool mayHaveContinued);
    void beginStopSequence();
    void stopSequenceStep(const grbl::Reply* reply);
    void finishStop();
    /// Writes `cp` (with this controller's identity) to every checkpoint file of the run; false
    /// (and the reason in `error`) if one could not be written.
    bool writeCheckpoints(grbl::Checkpoint cp, QString* error);
    /// The run's end: its checkpoints are spent.
    void spendCheckpoints();
    void openLog(const QString& jobPath);
    void logText(const QString& dir, const QString& text);
    bool jobActive() const;    ///< a job, a frame, an air run or a dry run is running
    bool runnerActive() const; ///< a job, a frame or an air run (the JobRunner) is running
    void failDryRun(const QString& why);
    void startRun(std::shared_ptr<const TattooJob> job, const QString& jobPath, bool autoInks);
    /// Connected, no job running and the machine's state known; otherwise says why (jobRefused),
    /// or keeps `retry` for the first status report after connecting. False: do not start now.
    bool readyToStart(std::function<void()> retry);
    void prepareClock(); // the per-line machine time of the job just started
    MachineTime left() const;
    void pumpCheck();
    void finishDryRun();

    Options m_options;
    QSerialPort* m_port = nullptr;
    QTimer* m_poll = nullptr;
    QElapsedTimer m_clock, m_lastByte, m_jobClock;
    grbl::LineSplitter m_splitter;
    std::size_t m_garbageSeen = 0;
    QString m_lastPortError; // each port failure is reported once
    // Draining: after the port opens, whatever arrives (a banner already queued, a board's own
    // reset banner, garbage at a wrong baud) is read and dropped until the line is quiet; only
    // then the soft reset whose banner starts the configuration.
    enum class Link { Closed, Draining, WaitingForBanner, Configuring, Ready } m_link = Link::Closed;
    QElapsedTimer m_drainClock;
    int m_connectAttempts = 0;
    int m_rxBuffer = 127, m_planner = 15;
    grbl::Settings m_settings;                 // $$ at connect
    std::optional<std::array<double, 3>> m_wco; // the last WCO: reported
    std::string m_pins;                         // the last Pn: ("" none)
    bool m_intervalSaid = false;                // a slow report interval is said once a connection
    grbl::StatusTracker m_tracker;
    std::optional<std::array<double, 3>> m_lastWpos; // the last reported work position
    MachineProfile m_allowed;                  // the machine profile in use
    QString m_version;
    std::string m_controllerId;    // $I's [VER:…]: the firmware's version and the board's build info
    QStringList m_checkpointPaths; // the run's checkpoint files (beside the job, and the one resumed from)
    grbl::MachineState m_state = grbl::MachineState::Disconnected;
    std::shared_ptr<const TattooJob> m_job;
    std::unique_ptr<grbl::JobRunner> m_runner;
    QString m_jobPath;
    std::function<void()> m_pendingStart; // a run asked for before the first status report
    bool m_autoInks = false;                       // a frame or an air run: no ink pauses
    std::vector<std::vector<LineTime>> m_lineTimes; // per ink of m_job: each line's share
    std::array<int, 3> m_overrides{100, 100, 100};  // feed, rapid, spindle (%)
    std::unique_ptr<grbl::CheckRunner> m_check;     // a dry run in check mode
    std::shared_ptr<const TattooJob> m_checkJob;
    QFile m_log;
    // The stop sequence after a fault or on request.
    enum class Stop { None, Holding, Resetting, Locating, Raising } m_stop = Stop::None;
    QString m_stopReason;
    bool m_mayHaveContinued = false;
    QElapsedTimer m_stopClock;
    int m_configReplies = 0;
    int m_manualInFlight = 0;
    bool m_readingSettings = false; // a $$ after connecting: its $N=v lines replace m_settings
    QStringList m_settingWrites;    // writeSettings: the lines still to send
    QString m_settingWriting;       // the one whose reply is awaited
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
