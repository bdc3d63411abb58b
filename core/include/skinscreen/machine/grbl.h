#pragma once
// The GRBL 1.1 protocol, byte level and without Qt: what the controller says (replies, status
// reports, messages, settings, build info, the start-up banner), the machine state it implies,
// and a character-counting streamer that keeps the controller's receive buffer full without ever
// overflowing it (the scheme of GRBL's own stream.py, Candle and Universal Gcode Sender).

#include <skinscreen/fabrication/timeestimate.h>
#include <skinscreen/fabrication/job.h>

#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace skinscreen::grbl {

/// GRBL's real-time commands: single bytes, sent out of band (never counted in the buffer).
namespace rt {
inline constexpr char kStatus = '?';
inline constexpr char kFeedHold = '!';
inline constexpr char kCycleStart = '~';
inline constexpr char kSoftReset = 0x18;
inline constexpr char kSafetyDoor = static_cast<char>(0x84);
inline constexpr char kJogCancel = static_cast<char>(0x85);
inline constexpr char kFeedOverrideReset = static_cast<char>(0x90);
inline constexpr char kFeedOverridePlus10 = static_cast<char>(0x91);
inline constexpr char kFeedOverrideMinus10 = static_cast<char>(0x92);
inline constexpr char kFeedOverridePlus1 = static_cast<char>(0x93);
inline constexpr char kFeedOverrideMinus1 = static_cast<char>(0x94);
inline constexpr char kRapidOverrideReset = static_cast<char>(0x95); ///< 100 %
inline constexpr char kRapidOverrideMedium = static_cast<char>(0x96); ///< 50 %
inline constexpr char kRapidOverrideLow = static_cast<char>(0x97);    ///< 25 %
inline constexpr char kSpindleOverrideReset = static_cast<char>(0x99);
inline constexpr char kSpindleOverridePlus10 = static_cast<char>(0x9A);
inline constexpr char kSpindleOverrideMinus10 = static_cast<char>(0x9B);
inline constexpr char kSpindleOverridePlus1 = static_cast<char>(0x9C);
inline constexpr char kSpindleOverrideMinus1 = static_cast<char>(0x9D);
inline constexpr char kSpindleStop = static_cast<char>(0x9E);
} // namespace rt

enum class MachineState { Disconnected, Unknown, Idle, Run, Hold, Jog, Alarm, Door, Check, Home, Sleep };
std::string toString(MachineState s);
std::optional<MachineState> parseMachineState(std::string_view name);

/// The human text of GRBL 1.1's error:N and ALARM:N codes (from its documentation).
std::string errorText(int code);
std::string alarmText(int code);

struct StatusReport {
    MachineState state = MachineState::Unknown;
    int subState = -1;                       ///< Hold:0/1, Door:0-3, -1 if absent
    std::optional<std::array<double, 3>> mpos, wpos, wco;
    std::optional<int> plannerBlocksFree, rxBytesFree; ///< Bf:
    std::optional<double> feed, spindle;      ///< FS: or F:
    std::optional<std::array<int, 3>> overrides; ///< Ov:
    std::string pins;                         ///< Pn:
    std::optional<long> lineNumber;           ///< Ln:
    std::string accessories;                  ///< A:
};

/// GRBL sends the work offset (WCO:) and the overrides (Ov:) only every 10-30 reports, and
/// either MPos or WPos as $10 says: this keeps the last of each and completes every report with
/// them, so that each report gives a work position (`wpos`) once an offset is known. `Pn:` is
/// the other way round: GRBL leaves it out when no pin is active, so an absent `Pn:` means "no
/// pin", never "as before", and is not carried over.
///
/// Given the time a report arrived, it also measures the interval the firmware actually keeps
/// (a board may answer `?` more slowly than it is asked: a busy main loop, a USB bridge).
class StatusTracker {
public:
    StatusReport complete(StatusReport report, std::optional<double> arrivedAtS = std::nullopt);
    const std::optional<std::array<double, 3>>& wco() const { return m_wco; }
    const std::optional<std::array<int, 3>>& overrides() const { return m_overrides; }
    /// The median of the last intervals between reports (seconds); nullopt before three reports.
    std::optional<double> reportIntervalS() const;
    void clear() { m_wco.reset(), m_overrides.reset(), m_arrivals.clear(); }

private:
    std::optional<std::array<double, 3>> m_wco;
    std::optional<std::array<int, 3>> m_overrides;
    std::deque<double> m_arrivals; // the last few report times
};

/// The active input pins of a `Pn:` field for the operator ("X limit, door"); empty for none.
std::string pinsText(std::string_view pins);

/// What one line from the controller is.
struct Reply {
    enum class Kind { Ok, Error, Alarm, Status, Message, Probe, ParserState, Setting, BuildOption, Version,
                      Welcome, Feedback, Unknown };
    Kind kind = Kind::Unknown;
    int code = 0;              ///< error:N, ALARM:N
    std::string text;          ///< the message, the GC: words, the banner's version, the raw line
    StatusReport status;
    int settingNumber = -1;    ///< $N=value
    double settingValue = 0;
    std::array<double, 3> probe{};
    bool probeOk = false;
    int plannerBlocks = -1, rxBufferBytes = -1; ///< from [OPT:…,blocks,rx]
};

/// Parses a line (without its line ending). Never fails: what it cannot read is Kind::Unknown
/// with the raw text, so that garbage bytes are reported, not fatal.
Reply parseReply(std::string_view line);

/// Splits an incoming byte stream into lines; \r, \n and \r\n end a line; bytes that are not
/// printable ASCII are counted as garbage and dropped.
class LineSplitter {
public:
    std::vector<std::string> feed(std::string_view bytes);
    std::size_t garbageBytes() const { return m_garbage; }
    void clear() { m_partial.clear(); }

private:
    std::string m_partial;
    std::size_t m_garbage = 0;
};

/// The lines the studio sends by itself, outside a job's G-code (numbers in the C locale,
/// whatever the desktop's): a rapid raise to machine height `zMm`, and a relative jog.
std::string raiseLine(double zMm);
std::string jogLine(double dxMm, double dyMm, double dzMm, double feedMmPerMin);

/// Whether a line writes GRBL's EEPROM ($x=, $N, $RST, $I=, G10 L2/L20, G28.1, G30.1) and so
/// must be sent alone, after everything before it is acknowledged (GRBL's documentation: EEPROM
/// writes stall the serial receive).
bool writesEeprom(std::string_view line);

/// Character-counting flow control. Lines are queued; `next()` hands out the next line whenever
/// it fits into what is left of the receive buffer (its length + 1 for the newline); every `ok`
/// or `error` releases the oldest in-flight line.
class Streamer {
public:
    /// GRBL's serial receive buffer is 128 bytes by default (127 usable); [OPT:…] reports it.
    explicit Streamer(int rxBufferBytes = 127) : m_capacity(rxBufferBytes) {}

    void setCapacity(int bytes) { m_capacity = bytes; }
    int capacity() const { return m_capacity; }
    /// Adds lines (each with an id the caller uses to track it, e.g. its job line index).
    void enqueue(std::string line, long id);
    /// The next line to write now, if it fits (and no EEPROM write is pending); it moves to the
    /// in-flight list.
    std::optional<std::pair<std::string, long>> next();
    /// An ok or error arrived: the oldest in-flight line is done; returns its id (nullopt if
    /// nothing was in flight: an unexpected reply).
    std::optional<long> acknowledge();
    void clear(); ///< drops queued and in-flight lines (after a reset)
    int bytesInFlight() const { return m_inFlightBytes; }
    std::size_t linesInFlight() const { return m_inFlight.size(); }
    std::size_t queued() const { return m_queue.size(); }
    bool idle() const { return m_queue.empty() && m_inFlight.empty(); }
    /// The most bytes ever in flight: must never exceed the capacity.
    int peakBytesInFlight() const { return m_peak; }

private:
    struct Item {
        std::string line;
        long id;
    };
    int m_capacity;
    std::deque<Item> m_queue;
    std::deque<std::pair<long, int>> m_inFlight; // id, bytes
    int m_inFlightBytes = 0;
    int m_peak = 0;
    bool m_eepromPending = false;
};

/// Settings read with $$.
using Settings = std::map<int, double>;

/// What the controller's own settings say about a job, before its first line is sent.
struct ControllerCheck {
    std::vector<Message> refusals; ///< the job cannot run on this controller as set up
    std::vector<Message> warnings; ///< it can, but the time estimate assumed other values
    bool ok() const { return refusals.empty(); }
};

/// The job's extent against the controller's travel ($130–$132; with the work offset `wco` when
/// known, machine position = work position + WCO, and |machine position| ≤ max travel), soft
/// limits ($20), and the rates ($110–$112), accelerations ($120–$122), junction deviation ($11)
/// and resolution ($100–$102) against the machine profile the estimate assumed. Settings the
/// controller did not report are warnings.
ControllerCheck checkJobAgainstController(const TattooJob& job, const Settings& settings,
                                          const std::optional<std::array<double, 3>>& wco = std::nullopt);

/// GRBL 1.1's name of setting $N (from its documentation), "" if unknown.
std::string settingName(int number);

/// One controller setting beside the machine profile's value it must agree with.
struct SettingComparison {
    int number = 0;
    std::string name, unit;
    std::optional<double> controller; ///< as read with $$ (nullopt: not reported)
    double profile = 0;               ///< what the profile needs
    enum class Need { AtLeast, Equal } need = Need::AtLeast;
    enum class Effect { Timing, Resolution, Travel, Safety } effect = Effect::Timing;
    bool ok = true;                   ///< reported and agreeing
    Message note;                     ///< what a disagreement does (empty when ok; to translate: ui/common/errortext.h)
};
/// The settings that matter to the studio's jobs, in $-number order: junction deviation, soft
/// limits, the gun's spindle range and laser mode, steps/mm, rates, accelerations and travel.
std::vector<SettingComparison> compareSettings(const Settings& settings, const MachineProfile& profile);

/// The machine profile as this controller will run it: its rates ($110–$112: G0 at the slower of
/// X and Y, Z at $112), accelerations ($120–$122) and junction deviation ($11) in place of the
/// profile's, the rest as the profile has it (settings it did not report too).
MachineProfile profileOnController(const MachineProfile& profile, const Settings& settings);
/// The job's machine time on this controller (GRBL's planner with profileOnController), all
/// inks, each from where the one before left the needle (estimateJobTime), and from `position`
/// (work coordinates, where the machine stands) when given: what the job will take here.
MachineTime jobTimeOnController(const TattooJob& job, const Settings& settings,
                                const std::optional<std::array<double, 3>>& position = std::nullopt);

/// Both figures of a job at the machine (issue 32), computed the same way (inks chained, the
/// travel from where the machine stands when known), differing only in the rates they use.
struct ControllerEstimate {
    double controllerSeconds = 0; ///< with the controller's $110-$112, $120-$122, $11
    double profileSeconds = 0;    ///< with the machine profile's
    double travelToStartSeconds = 0; ///< of controllerSeconds: from the position to the first row
    MachineProfile used;          ///< the profile with the controller's values in place
    /// Whether the two figures differ enough to show both (more than 5 %, at least a second).
    bool differs() const;
};
ControllerEstimate estimateOnController(const TattooJob& job, const Settings& settings,
                                        const std::optional<std::array<double, 3>>& position = std::nullopt);

/// A setting the studio offers to write into the controller: the profile's value where the
/// controller disagrees with it.
struct SettingWrite {
    int number = 0;
    std::optional<double> from; ///< the controller's value now (nullopt: not reported)
    double to = 0;
    std::string line;           ///< "$20=1", in GRBL's own number format (C locale)
};
/// The writes that make the controller agree with the profile: soft limits on ($20=1), laser mode
/// off ($32=0), the gun's spindle range ($30), junction deviation ($11), rates ($110–$112) and
/// accelerations ($120–$122). Never the steps per mm ($100–$102) nor the travel ($130–$132): those
/// are the machine's own hardware, measured on it; the profile must follow them, not the reverse.
/// Only settings the controller reported. Empty when not connected or when everything agrees.
std::vector<SettingWrite> settingWritesFor(const Settings& settings, const MachineProfile& profile);

} // namespace skinscreen::grbl
