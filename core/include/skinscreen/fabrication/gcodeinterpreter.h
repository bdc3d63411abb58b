#pragma once
// One G-code interpreter for the GRBL 1.1 dialect the studio writes: the modal state (motion
// mode, units, distance mode, feed, gun) and, line by line, what each line makes the machine do.
// The safety check (checkProgram) and the replay of a job into its liftoff maps (cover-ups) read
// G-code through it, so that a move is understood the same way everywhere.
//
// Order within a line follows GRBL (and RS274/NGC): feed and spindle words, then M3/M5, then a
// dwell, then units and distance mode, then the motion. A line with a motion mode but no axis
// word sets the mode only.

#include <skinscreen/common/result.h>

#include <limits>
#include <string>
#include <string_view>

namespace skinscreen {

struct GcodeState {
    static constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
    double x = kUnknown, y = kUnknown, z = kUnknown; ///< work coordinates (mm); unknown until commanded
    double feed = kUnknown;                          ///< mm/min
    double spindle = 0;                              ///< the last S word
    enum class Motion { None, Rapid, Linear, Probe } motion = Motion::None;
    bool millimetres = false; ///< G21 seen (GRBL's default, but jobs state it)
    bool absolute = false;    ///< G90 seen; false before any distance mode and after G91
    bool incremental = false; ///< G91 in force
    bool gun = false;         ///< M3 in force
};

/// What one line did.
struct GcodeStep {
    enum class Kind { None, Rapid, Linear, Probe, Dwell, Pause } kind = Kind::None;
    double from[3] = {GcodeState::kUnknown, GcodeState::kUnknown, GcodeState::kUnknown};
    double to[3] = {GcodeState::kUnknown, GcodeState::kUnknown, GcodeState::kUnknown};
    double feed = 0;         ///< mm/min of a Linear or Probe move
    double seconds = 0;      ///< of a Dwell
    bool gun = false;        ///< the gun during this step
    bool pause = false;      ///< M0 on this line (after its motion, if any)
    bool spindleChange = false; ///< M3 or M5 on this line (GRBL empties its planner first)
    std::string message;     ///< a (MSG, …) comment
    bool motion() const { return kind == Kind::Rapid || kind == Kind::Linear || kind == Kind::Probe; }
    /// Whether the move changes X or Y (an unknown start counts as a change).
    bool movesXY() const;
};

struct GcodeLine; // gcode.h: the words of a line as parseGrblLine reads them

class GcodeInterpreter {
public:
    /// Starts knowing nothing (a program must set its units, mode and position itself).
    GcodeInterpreter() = default;
    explicit GcodeInterpreter(const GcodeState& state) : m_state(state) {}
    /// The parser state of GRBL 1.1 after power-on or a reset: G0 G21 G90, gun off, no feed
    /// (GRBL's gc_init; a G1 before an F is error:22). The position stays unknown.
    static GcodeState grblPowerOn();

    /// Interprets one line (parseGrblLine's rules); an error leaves the state unchanged and says
    /// what GRBL would refuse (a G1 without a feed rate, a motion without a motion mode).
    Result<GcodeStep> execute(std::string_view line);
    /// The same for a line already read by parseGrblLine (a caller that looks at the words
    /// itself, as checkProgram does, reads each line once).
    Result<GcodeStep> execute(const GcodeLine& parsed);
    const GcodeState& state() const { return m_state; }
    /// The number GRBL 1.1 answers the last refused line with (error:N): 22 a G1 without a feed
    /// rate, 2 a bad number, 20 an unsupported or invalid command (the rest); 0 after a success.
    int refusalCode() const { return m_refusal; }
    /// Where the machine is, when something other than the program moved it (a jog, homing, a
    /// new work zero): the next incremental move starts here.
    void setPosition(double x, double y, double z) { m_state.x = x, m_state.y = y, m_state.z = z; }

private:
    Result<GcodeStep> run(const GcodeLine& parsed);
    GcodeState m_state;
    int m_refusal = 0;
};

} // namespace skinscreen
