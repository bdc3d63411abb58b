#pragma once
// Streams a tattoo job to a GRBL 1.1 controller, ink by ink, and knows at every moment how far
// it got: which lines the controller acknowledged, which have surely been executed, where the
// needle is. On any fault it stops in a checkpoint from which `resumePlan` continues without
// repeating a tattooing move. No I/O and no Qt: the caller moves the bytes (ui/GrblWorker, the
// tests' emulator).

#include <skinscreen/fabrication/job.h>
#include <skinscreen/machine/grbl.h>

#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace skinscreen::grbl {

/// Where a stopped job stands. A checkpoint is used once: the run that starts from it marks it
/// Running (a run that then dies without stopping cleanly leaves it so, and it cannot be resumed:
/// where the needle got to is unknown), a stop writes a new Stopped one, and the end of the job
/// marks it Finished. Only a Stopped checkpoint resumes (`resumeRefusal`).
struct Checkpoint {
    enum class Status { Stopped, Running, Finished };
    Status status = Status::Stopped;
    std::string statusTime;        ///< when it became Running or Finished (UTC, ISO 8601), for the operator
    std::string controller;        ///< the controller it ran on (GRBL's version and build info), if known
    int ink = 0;                   ///< index into job.inks
    std::size_t acknowledged = 0;  ///< lines of that ink the controller acknowledged
    std::size_t executed = 0;      ///< lines surely executed (acknowledged and out of the planner)
    std::size_t sent = 0;          ///< lines written to the controller (some perhaps unacknowledged)
    std::optional<std::size_t> refused; ///< a line the controller answered with error:N (not executed)
    std::optional<std::array<double, 3>> position; ///< the last reported work position
    bool positionExact = false;    ///< reported after the motion had stopped (hold complete, idle)
    double positionAgeS = 0;       ///< how old the report was when the job stopped
    bool gunOn = false;            ///< gun state at `executed`
    /// The controller may have gone on executing what it had acknowledged (port lost, silent).
    bool mayHaveContinued = false;
    std::string reason;            ///< what stopped it, for the operator
    std::string designSha1;        ///< the job it belongs to

    std::string toJson() const;
    static std::optional<Checkpoint> fromJson(std::string_view text);
    /// The same checkpoint, marked as used by a run that started, or spent by the job's end, at
    /// `isoTime` (UTC).
    Checkpoint marked(Status s, std::string isoTime) const;
};

/// Why `checkpoint` cannot resume `job` on the controller `controller` (its version and build
/// info as the connection reported them; empty if not known yet), or nullopt when it can: the job
/// finished, a run from it did not stop cleanly, it belongs to another job or another controller,
/// or it names an ink or a line the job does not have. English template, to translate in the UI.
std::optional<Message> resumeRefusal(const TattooJob& job, const Checkpoint& checkpoint, std::string_view controller = {});

/// The checkpoint file kept beside a job file: `JOB.checkpoint.json`.
std::string checkpointPathFor(const std::string& jobPath);
/// The files say more than a copy held in memory or made elsewhere: if one of `paths` (that
/// exists and belongs to `job`; the job's own checkpoint and the one named, say) is finished or
/// used, every copy is spent, and this says why.
std::optional<Message> spentCheckpointRefusal(const TattooJob& job, const std::vector<std::string>& paths);

/// How to continue a job from a checkpoint: first `preamble` (units, coordinates, gun off, safe
/// height, travel to the resume point, gun on and re-plunge if it was tattooing, the remaining
/// part of an interrupted move), then the ink's lines from `fromLine`.
struct ResumePlan {
    int ink = 0;
    std::vector<std::string> preamble;
    std::size_t fromLine = 0;
    /// Without an exact stop position the resume point is moved ahead along the path by as far as
    /// the needle can have travelled since the last report, so that nothing is tattooed twice;
    /// this much of the path may be left untattooed (touch it up), 0 when the stop was exact.
    double possibleGapMm = 0;
    std::array<double, 3> resumeAt{}; ///< where the needle re-enters
    Checkpoint from;                  ///< the checkpoint it continues (it stands while the resume waits for the ink)
};
ResumePlan resumePlan(const TattooJob& job, const Checkpoint& checkpoint);

class JobRunner {
public:
    enum class Phase { Streaming, WaitingForInk, Finishing, Finished, Faulted };

    /// From the start, or (with a plan) from a checkpoint. A resume, like a start, waits for the
    /// operator to (re-)apply the ink (Phase::WaitingForInk; `resuming()` says it is one), and
    /// only then streams the plan's preamble and the rest of the ink.
    explicit JobRunner(const TattooJob& job, int rxBufferBytes = 127, int plannerBlocks = 15);
    JobRunner(const TattooJob& job, const ResumePlan& plan, int rxBufferBytes = 127, int plannerBlocks = 15);

    Phase phase() const { return m_phase; }
    int ink() const { return m_ink; }
    /// The operator message for the ink that is waiting (Phase::WaitingForInk).
    const std::string& inkMessage() const;
    /// The operator has applied the ink: stream it (from the resume point, for a resume).
    void continueWithInk();
    /// A resume that waits for its ink: nothing has been sent yet.
    bool resuming() const { return m_pendingResume.has_value(); }
    /// The line of the current ink the job continues from (0 but for a resume).
    std::size_t resumeLine() const { return m_fromLine; }

    /// Lines to write now (each followed by '\n' on the wire).
    std::vector<std::string> pump();
    /// A line from the controller. Faults (error, alarm, an unexpected banner, an unexpected ok)
    /// move to Phase::Faulted with a reason.
    void onReply(const Reply& reply);
    /// Marks a fault from outside (port gone, timeout, operator stop). When the controller may
    /// have gone on running what it had (a vanished port, a silent controller), pass
    /// `assumeAcknowledgedExecuted`: a resume then never repeats any of it.
    void fault(const Message& reason, bool assumeAcknowledgedExecuted = false);
    /// The caller's clock (seconds, monotonic): status reports are time-stamped with it, so a
    /// checkpoint knows how old its position is.
    void setTime(double seconds) { m_now = seconds; }

    Checkpoint checkpoint() const;
    std::size_t linesAcknowledged() const { return m_acked; }
    /// Lines of the current ink surely executed (acknowledged and out of the planner).
    std::size_t linesExecuted() const { return m_executed; }
    /// Where the needle is along the current ink's program, in lines: i + t when the last status
    /// report put it t of the way along line i's move (among the lines that may be running: from
    /// the first not surely executed to the last acknowledged). Never less than linesExecuted()
    /// and never going back, so progress and the time left move as the machine moves, within a
    /// row that is one line of a minute as well as over short lines.
    double linesAlongPath() const { return std::max(double(m_executed), m_along); }
    std::size_t linesTotal() const;
    std::size_t linesDoneOverall() const; ///< over all inks, for progress
    /// linesAlongPath() over all inks (the inks before the current one whole), for progress.
    double linesAlongPathOverall() const { return double(m_doneBefore) + linesAlongPath(); }
    std::size_t linesOverall() const;
    const std::string& faultReason() const { return m_reason; } ///< in English (logs, checkpoints)
    const Message& faultMessage() const { return m_reasonMessage; } ///< to translate (ui/common/errortext.h)
    const Streamer& streamer() const { return m_streamer; }
    /// The interval between status reports the controller keeps (measured), if known.
    std::optional<double> reportIntervalS() const { return m_tracker.reportIntervalS(); }
    /// How long the position may stand still in Run before it is a stall.
    double stallAllowanceS() const;

private:
    void startInk(int ink, std::size_t fromLine, const std::vector<std::string>& preamble);
    void updateExecuted();
    void locate(const std::array<double, 3>& workPosition);

    std::optional<ResumePlan> m_pendingResume; // a resume not yet confirmed by the operator

    const TattooJob& m_job;
    Streamer m_streamer;
    int m_plannerBlocks;
    Phase m_phase = Phase::WaitingForInk;
    int m_ink = 0;
    std::size_t m_acked = 0;          // ink lines acknowledged (line index + 1)
    std::size_t m_executed = 0;
    std::size_t m_preambleLeft = 0;   // preamble lines not yet acknowledged
    std::size_t m_fromLine = 0;
    std::deque<long> m_ackedMotion;   // the latest acknowledged motion lines (planner depth)
    std::vector<std::uint8_t> m_flags; // per ink line: 1 motion, 2 synchronising, 4 skipped
    std::vector<std::array<double, 3>> m_ends; // per ink line: the work position after it (NaN: unknown)
    double m_along = 0;                        // linesAlongPath() from the last report
    std::size_t m_sent = 0;
    std::optional<std::size_t> m_refused;
    std::optional<std::array<double, 3>> m_position;
    bool m_positionExact = false;
    bool m_sentSinceReport = false;  // lines went out after the last report with a position
    MachineState m_reportState = MachineState::Unknown; // the state that report gave
    bool m_assumeAcked = false;
    bool m_sentAny = false;
    bool m_frozen = false; // after a reset: the checkpoint no longer changes
    bool m_positionLost = false, m_awaitPostResetStatus = false;
    std::optional<StatusReport> m_lastStatus;
    StatusTracker m_tracker;
    // Stall detection: in Run the position must change within this long (a dwell in the job
    // adds its own length), or the controller is stuck though it still answers.
    std::optional<std::array<double, 3>> m_lastMovePosition;
    double m_lastMoveTime = 0;
    double m_now = 0, m_statusTime = 0, m_faultTime = 0;
    std::string m_reason;
    Message m_reasonMessage;
    std::size_t m_doneBefore = 0;
};

/// A dry run on the controller itself: GRBL's check mode ($C) parses every line of every ink
/// and answers ok or error:N without moving, switching the gun or dwelling. It enters check
/// mode, streams all the job's lines (character counting, no ink pauses), collects each refused
/// line, and leaves check mode (GRBL then resets itself: its banner ends the run).
class CheckRunner {
public:
    enum class Phase { Entering, Streaming, Leaving, Finished, Faulted };
    struct Refusal {
        int ink = 0;
        std::size_t line = 0; ///< 0-based in that ink's G-code
        int code = 0;
        std::string text;     ///< the line
    };

    explicit CheckRunner(const TattooJob& job, int rxBufferBytes = 127);
    Phase phase() const { return m_phase; }
    std::vector<std::string> pump();
    void onReply(const Reply& reply);
    void fault(const Message& reason);
    const std::vector<Refusal>& refusals() const { return m_refusals; }
    std::size_t linesChecked() const { return m_checked; }
    std::size_t linesTotal() const { return m_total; }
    const std::string& faultReason() const { return m_reason; } ///< in English (logs, checkpoints)
    const Message& faultMessage() const { return m_reasonMessage; } ///< to translate (ui/common/errortext.h)
    bool active() const { return m_phase != Phase::Finished && m_phase != Phase::Faulted; }

private:
    const TattooJob& m_job;
    Streamer m_streamer;
    Phase m_phase = Phase::Entering;
    bool m_commandSent = false, m_leaveAcked = false;
    std::size_t m_checked = 0, m_total = 0;
    std::vector<Refusal> m_refusals;
    std::string m_reason;
    Message m_reasonMessage;
};

} // namespace skinscreen::grbl
