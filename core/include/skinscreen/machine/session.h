#pragma once
// The GRBL session: everything the studio and `skinscreen send` do with a controller on a serial
// line, as a state machine without I/O (the shape of JobRunner, one level up). Bytes and clock
// ticks go in, bytes to write and events come out; the caller owns the port (ui/machine's
// GrblWorker on a QSerialPort, the CLI's pump, the tests' emulator without a thread).
//
//   connect:  the port opens → drain until the line is quiet → soft reset → banner → $$ → $I →
//             ready (status polled every statusIntervalS), up to three resets before giving up
//   run:      a job (JobRunner), its frame or air run, a dry run in check mode (CheckRunner), a
//             resume from a checkpoint; each checked against the machine profile and the
//             controller's settings before its first line
//   stop:     on every fault or request: feed hold → soft reset → locate → unlock and raise the
//             needle → a checkpoint to resume from
//   manual:   jogs, homing, unlock, work zero, console lines, reading and writing settings
//
// The session writes the run's checkpoints itself (io/files: atomically); the run's log it
// hands out as lines (Log) with the file to append them to (OpenLog), for the caller to write.

#include <skinscreen/common/message.h>
#include <skinscreen/fabrication/job.h>
#include <skinscreen/fabrication/machineruns.h>
#include <skinscreen/fabrication/timeestimate.h>
#include <skinscreen/machine/grbl.h>
#include <skinscreen/machine/jobrunner.h>

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace skinscreen::grbl {

/// What a session tells its caller, in the order it happened.
namespace event {
struct Connected { std::string version; int rxBuffer = 0; };
/// The port is to be closed (the session is closed already): the reason, once.
struct Disconnected { Message why; };
struct StateChanged { std::string state; }; ///< "Idle", "Hold:0", …
struct Position { std::array<double, 3> work{}; };
/// `done`: lines run over all inks, fractional within the move the needle is on.
struct Progress { double done = 0; std::size_t total = 0; double elapsedS = 0, etaS = 0; int ink = 0; };
/// What is left of the run by what the machine does (GRBL's planner, the overrides in force).
struct TimeLeft { MachineTime left; };
struct Overrides { int feed = 100, rapid = 100, gun = 100; };
/// A dry run ended: `ok` when the controller took it to the end (refusals or none).
struct DryRunFinished { bool ok = false; std::size_t checked = 0; std::vector<Message> refusals; Message reason; };
struct WaitingForInk { int ink = 0; std::string name; Message message; };
struct JobFinished {};
struct JobStopped { Message reason; std::string checkpointPath; double possibleGapMm = 0; };
/// The job was not started (nothing of it was sent).
struct JobRefused { Message reason; };
/// Something for the operator.
struct Note { Message text; };
/// A line of the run's log ("    12.345 > G1 X…"), for the log file and the console.
struct Log { std::string line; };
/// Log lines go to this file from now on (appended; empty: to none). The caller writes
/// `header` (Log) after opening it, or says that it cannot (Note).
struct OpenLog { std::string path; std::string header; };
/// The log must be on the disk now, with the checkpoint just written.
struct SyncLog {};
/// The controller's $$ settings: read at connect, and again after a $$ or a settings write.
struct ControllerSettings { Settings settings; };
struct WorkOffset { std::array<double, 3> wco{}; }; ///< WCO:, when it changes
struct Pins { std::string text; };                 ///< the active input pins ("X limit, door"), "" none; on change
} // namespace event

using Event = std::variant<event::Connected, event::Disconnected, event::StateChanged, event::Position, event::Progress,
                           event::TimeLeft, event::Overrides, event::DryRunFinished, event::WaitingForInk,
                           event::JobFinished, event::JobStopped, event::JobRefused, event::Note, event::Log,
                           event::OpenLog, event::SyncLog, event::ControllerSettings, event::WorkOffset, event::Pins>;

struct SessionOptions {
    double replyTimeoutS = 3.0;   ///< no byte at all for this long while active: a fault
    double connectTimeoutS = 4.0; ///< the banner after the reset
    double statusIntervalS = 0.2; ///< 5 Hz
    double drainQuietS = 0.25;    ///< after opening: the line quiet this long before the reset
};

class Session {
public:
    using Options = SessionOptions;
    /// `clock`: seconds, monotonic (the caller's; the tests' simulated one).
    explicit Session(std::function<double()> clock, Options options = {});
    ~Session();
    void setOptions(const Options& o) { m_options = o; }
    const Options& options() const { return m_options; }

    // ---- the port side ------------------------------------------------------------------------
    /// The port `name` is open: drain it, then reset the controller and configure.
    void opened(std::string name, int baud);
    /// Bytes from the controller.
    void received(std::string_view bytes);
    /// The clock moved: call it every pollIntervalS().
    void tick();
    /// How often tick() is wanted now (closely while connecting, at the status interval after).
    double pollIntervalS() const;
    /// The port failed. `gone` (cable pulled, board off): no stop sequence is possible, the
    /// session closes (Disconnected); otherwise it is said (Note) and the session goes on.
    void portFailed(const Message& why, bool gone);
    /// Closes the session (Disconnected with `why`, once): a running job stops with its checkpoint.
    void close(const Message& why);
    bool isOpen() const { return m_link != Link::Closed; }
    bool isReady() const { return m_link == Link::Ready; }
    /// The bytes to write, in order, since the last call.
    std::string takeOutput() { return std::exchange(m_out, {}); }
    std::vector<Event> takeEvents() { return std::exchange(m_events, {}); }

    // ---- what the operator does ---------------------------------------------------------------
    /// The machine profile in use: a job is checked against it (not only against the profile
    /// the job file carries) and against the controller's settings before its first line.
    void setMachineProfile(const MachineProfile& profile) { m_allowed = profile; }
    /// `jobPath` names the files written beside it (log, checkpoint); empty: none.
    void startJob(std::shared_ptr<const TattooJob> job, std::string jobPath);
    /// Traces the job's outline (frameJob) at the safe height with the gun off.
    void frame(std::shared_ptr<const TattooJob> job, FrameShape shape);
    /// The whole job in the air (airRunJob): gun off, at the safe height, no ink pauses.
    void airRun(std::shared_ptr<const TattooJob> job);
    /// The job through GRBL's check mode ($C): every line parsed by the controller, nothing moves.
    void dryRun(std::shared_ptr<const TattooJob> job);
    /// Continues a stopped job from `checkpoint` (read from `checkpointPath`, which may lie
    /// elsewhere than beside the job): refused, with nothing sent, unless it is a stopped
    /// checkpoint of this job on this controller (resumeRefusal) that no file says is spent.
    /// The resume waits for the ink like a start; the checkpoint is marked used at once, and
    /// spent when the job finishes, so that no second resume can tattoo it again.
    void resumeJob(std::shared_ptr<const TattooJob> job, std::string jobPath, const Checkpoint& checkpoint,
                   std::string checkpointPath = {});
    void continueWithInk();
    /// GRBL's real-time overrides: `step` +10, -10, +1, -1, or 0 for 100 %.
    void overrideFeed(int step);
    void overrideGun(int step);
    void overrideRapid(int percent); ///< 100, 50 or 25 %
    void feedHold();
    void cycleStart();
    void stop();          ///< hold, reset, raise the needle; checkpoint
    void emergencyStop(); ///< reset at once (then the needle is raised once unlocked)
    void jog(double dx, double dy, double dz, double feedMmPerMin);
    void jogCancel();
    void home() { sendLine("$H"); }
    void unlock() { sendLine("$X"); }
    void setWorkZero() { sendLine("G10 L20 P1 X0 Y0 Z0"); }
    void sendLine(const std::string& line); ///< a manual command (not while a job runs)
    /// Reads the controller's settings again ($$); ControllerSettings follows.
    void readSettings();
    /// Writes settings ("$20=1", …) one at a time, each after the last one's reply (GRBL stops
    /// its serial interrupt while it writes EEPROM and may lose what arrives meanwhile), then
    /// reads them all back ($$). A refused one is said (error:N) and the rest still written.
    void writeSettings(const std::vector<std::string>& lines);

    // ---- what it knows ------------------------------------------------------------------------
    const Settings& settings() const { return m_settings; }
    MachineState state() const { return m_state; }
    /// A job, a frame, an air run or a dry run is running.
    bool jobActive() const;
    const std::optional<std::array<double, 3>>& workPosition() const { return m_lastWpos; }

private:
    enum class Link { Closed, Draining, WaitingForBanner, Configuring, Ready };
    enum class Stop { None, Holding, Resetting, Locating, Raising };

    void emitEvent(Event e) { m_events.push_back(std::move(e)); }
    void note(Message m) { emitEvent(event::Note{std::move(m)}); }
    void refuse(Message m) { emitEvent(event::JobRefused{std::move(m)}); }
    void log(std::string_view dir, const std::string& text);
    std::string stamp() const;
    void write(std::string_view bytes, bool logged = true);
    void writeRealtime(char c, bool logged = true) { write(std::string_view(&c, 1), logged); }
    void writeLine(const std::string& line) { write(line + "\n"); }
    double now() const { return m_clock(); }

    void handleLine(const std::string& line);
    bool handleConfiguring(const Reply& r);
    bool handleManualReply(const Reply& r);
    void handleRunnerReply(const Reply& r);
    void onStatus(const StatusReport& report);
    void onMessage(const Reply& r);
    void tickConnecting(double silent);
    void reportProgress();
    void emitSettings() { emitEvent(event::ControllerSettings{m_settings}); }

    bool runnerActive() const;
    bool admitJob(const TattooJob& job);
    bool readyToStart(std::function<void()> retry);
    void startRun(std::shared_ptr<const TattooJob> job, std::string jobPath, bool autoInks);
    void openLog(const std::string& jobPath);
    void prepareClock();
    MachineTime left() const;
    void pumpJob();
    void pumpCheck();
    void failDryRun(const Message& why);
    void finishDryRun();

    void faultJob(const Message& reason, bool mayHaveContinued);
    void beginStopSequence();
    void stopSequenceStep(const Reply* reply);
    void finishStop();
    void dropPort(); // the port is gone or closed: the session ends
    bool writeCheckpoints(Checkpoint cp, Message* error);
    void spendCheckpoints();

    std::function<double()> m_clock;
    Options m_options;
    std::string m_out;
    std::vector<Event> m_events;
    std::string m_portName;
    double m_start = 0, m_lastByte = 0, m_jobStart = 0, m_drainStart = 0, m_stopStart = 0;
    LineSplitter m_splitter;
    std::size_t m_garbageSeen = 0;
    Link m_link = Link::Closed;
    int m_connectAttempts = 0;
    int m_rxBuffer = 127, m_planner = 15;
    Settings m_settings;                           // $$ at connect
    std::optional<std::array<double, 3>> m_wco;     // the last WCO: reported
    std::string m_pins;                             // the last Pn: ("" none)
    bool m_intervalSaid = false;                    // a slow report interval is said once a connection
    StatusTracker m_tracker;
    std::optional<std::array<double, 3>> m_lastWpos; // the last reported work position
    MachineProfile m_allowed;                       // the machine profile in use
    std::string m_version;
    std::string m_controllerId;              // $I's [VER:…]: the firmware's version and the board's build info
    std::vector<std::string> m_checkpointPaths; // the run's checkpoint files (beside the job, and the one resumed from)
    MachineState m_state = MachineState::Disconnected;
    std::shared_ptr<const TattooJob> m_job;
    std::unique_ptr<JobRunner> m_runner;
    std::function<void()> m_pendingStart; // a run asked for before the first status report
    bool m_autoInks = false;              // a frame or an air run: no ink pauses
    std::vector<std::vector<LineTime>> m_lineTimes; // per ink of m_job: each line's share
    std::array<int, 3> m_overrides{100, 100, 100};  // feed, rapid, spindle (%)
    std::unique_ptr<CheckRunner> m_check;           // a dry run in check mode
    std::shared_ptr<const TattooJob> m_checkJob;
    Stop m_stop = Stop::None;
    Message m_stopReason;
    int m_configReplies = 0;
    int m_manualInFlight = 0;
    bool m_readingSettings = false;          // a $$ after connecting: its $N=v lines replace m_settings
    std::vector<std::string> m_settingWrites; // writeSettings: the lines still to send
    std::string m_settingWriting;             // the one whose reply is awaited
};

} // namespace skinscreen::grbl
