#pragma once
// An honest clock: how long GRBL 1.1 takes to run a program, from its planner as documented
// (grbl/planner.c): per block a trapezoid limited by the axes' accelerations, entry speeds from
// the junction deviation ($11) and the block's and its neighbour's nominal speeds, lookahead over
// the planner's block buffer (the last buffered block must be able to stop), the buffer emptied
// before a spindle change, a dwell and a pause; dwells take their time. Per-axis maximum rates:
// X and Y the rapid rate, Z the profile's Z feed.

#include <skinscreen/common/message.h>
#include <skinscreen/fabrication/fabrication.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace skinscreen {

/// Machine time of a program by what the machine is doing (seconds).
struct MachineTime {
    double tattooing = 0; ///< gun on, the tip within the liftoff limits, moving along a row
    double hovering = 0;  ///< gun on, crossing a gap at the hover height
    double travel = 0;    ///< gun off, moving in X and Y (at the safe height)
    double z = 0;         ///< moves that are (almost) only Z: onto and off the skin, up and down
    double spinUp = 0;    ///< the dwell after the gun is switched on
    double dwell = 0;     ///< other dwells
    int pauses = 0;       ///< operator pauses (M0): the operator's time, not in total()
    double tattooLengthMm = 0, hoverLengthMm = 0, travelLengthMm = 0;
    double total() const { return tattooing + hovering + travel + z + spinUp + dwell; }
    MachineTime& operator+=(const MachineTime& o);
};

/// One line's share of a program's machine time: what it makes the machine do and for how long.
struct LineTime {
    enum class What : std::uint8_t { Nothing, Tattooing, Hovering, Travel, Z, SpinUp, Dwell };
    float seconds = 0;
    What what = What::Nothing;
    bool rapid = false; ///< a G0: GRBL's rapid override scales it, the feed override does not
    /// A move's trapezoid as planned: length (mm), nominal speed, the axes' limit along it,
    /// entry and exit speed (mm/s) and acceleration (mm/s²), to replan it under an override.
    float length = 0, nominal = 0, rate = 0, entry = 0, exit = 0, accel = 0;
};

/// A duration for people, rounded to the second: "42 s", "17 min", "1 h 5 min" (to translate:
/// ui/common/errortext.h; the CLI prints the English).
Message durationText(double seconds);

/// `plannerBlocks`: GRBL 1.1's buffer holds 16 blocks, 15 usable. With `perLine`, each line's
/// share too (one entry per line; the shares add up to the total). `start`: where the needle
/// stands before the first line (work coordinates); without it the program's first moves start
/// from an unknown position and are not timed until its position is known.
MachineTime estimateMachineTime(const std::vector<std::string>& lines, const MachineProfile& profile,
                                const HeightMap* heightMap, double cartridgeOffsetMm, int plannerBlocks = 15,
                                std::vector<LineTime>* perLine = nullptr, const std::array<double, 3>* start = nullptr);

/// What is left of a program from line `from` on (the lines' shares from estimateMachineTime),
/// with GRBL's overrides in percent: the feed override (10-200) scales every G1's nominal speed
/// (within the axes' rates), the rapid override (25, 50, 100) every G0's, as GRBL replans them
/// (plan_update_velocity_profile_parameters); each move's trapezoid is recomputed at its new
/// nominal speed with its planned entry and exit speeds (no faster than it); dwells keep their
/// time. Short moves limited by acceleration barely change, long cruises scale with 1/override.
MachineTime remainingTime(const std::vector<LineTime>& perLine, std::size_t from, double feedOverridePct = 100,
                          double rapidOverridePct = 100);
/// The same from a fractional line (`along` = i + t: t of line i has run, as
/// JobRunner::linesAlongPath() says): line i's share counts for 1 − t.
MachineTime remainingTimeAlong(const std::vector<LineTime>& perLine, double along, double feedOverridePct = 100,
                               double rapidOverridePct = 100);

} // namespace skinscreen
