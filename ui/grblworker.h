#pragma once
// The machine driver: a QObject living on its own QThread that creates and owns the QSerialPort,
// driven by readyRead / errorOccurred / timers. The GUI (and `skinscreen send`) talk to it only
// through queued slots and signals (MachineConnection wraps that). It connects (soft reset →
// banner → $$ → $I → ready), polls status at 5 Hz, streams jobs with the core JobRunner, pauses
// between inks, jogs, homes, unlocks, zeroes, and on every fault stops safely (feed hold, then
// reset, then raise the needle) and writes a checkpoint to resume from. Every line sent and
// received goes to a log next to the job.

#include <skinscreen/fabrication/job.h>
#include <skinscreen/machine/jobrunner.h>

#include <QElapsedTimer>
#include <QFile>
#include <QObject>
#include <QString>
#include <QThread>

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
    };
    void setOptions(const Options& o) { m_options = o; }

public slots:
    void openPort(const QString& name, int baud);
    void closePort();
    /// `jobPath` names the files written beside it (log, checkpoint).
    void startJob(std::shared_ptr<const skinscreen::TattooJob> job, const QString& jobPath);
    void resumeJob(std::shared_ptr<const skinscreen::TattooJob> job, const QString& jobPath,
                   const skinscreen::grbl::Checkpoint& checkpoint);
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

signals:
    void connected(const QString& version, int rxBuffer);
    void disconnected(const QString& why);
    void stateChanged(const QString& state);
    void position(double x, double y, double z);
    void progress(qint64 done, qint64 total, double elapsedS, double etaS, int ink);
    void waitingForInk(int ink, const QString& name, const QString& message);
    void jobFinished();
    void jobStopped(const QString& reason, const QString& checkpointPath, double possibleGapMm);
    void message(const QString& text);
    void logLine(const QString& line);

private:
    void onReadyRead();
    void onError();
    void onPoll();
    void handleLine(const std::string& line);
    void write(const QByteArray& bytes, bool log = true);
    void writeLine(const std::string& line);
    void pumpJob();
    void faultJob(const QString& reason, bool mayHaveContinued);
    void beginStopSequence();
    void stopSequenceStep(const grbl::Reply* reply);
    void finishStop();
    void openLog(const QString& jobPath);
    void logText(const QString& dir, const QString& text);
    bool jobActive() const;

    Options m_options;
    QSerialPort* m_port = nullptr;
    QTimer* m_poll = nullptr;
    QElapsedTimer m_clock, m_lastByte, m_jobClock;
    grbl::LineSplitter m_splitter;
    std::size_t m_garbageSeen = 0;
    enum class Link { Closed, WaitingForBanner, Configuring, Ready } m_link = Link::Closed;
    int m_rxBuffer = 127, m_planner = 15;
    QString m_version;
    grbl::MachineState m_state = grbl::MachineState::Disconnected;
    std::shared_ptr<const TattooJob> m_job;
    std::unique_ptr<grbl::JobRunner> m_runner;
    QString m_jobPath;
    std::shared_ptr<const TattooJob> m_pendingJob;
    QString m_pendingPath;
    QFile m_log;
    // The stop sequence after a fault or on request.
    enum class Stop { None, Holding, Resetting, Locating, Raising } m_stop = Stop::None;
    QString m_stopReason;
    bool m_mayHaveContinued = false;
    QElapsedTimer m_stopClock;
    int m_configReplies = 0;
    int m_manualInFlight = 0;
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
