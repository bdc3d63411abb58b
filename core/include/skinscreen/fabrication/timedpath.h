#pragma once
// A job's path as the machine runs it, for the toolpath view and the live tool position: per
// ink, each move in work X and Y with what the machine does along it (tattooing, hovering,
// travel; a move only in Z is a point here) and when it starts and ends on the planner's clock
// (estimateMachineTime's per-line shares, so a scrubbed time is where GRBL would be).

#include <skinscreen/fabrication/job.h>
#include <skinscreen/fabrication/timeestimate.h>

#include <array>
#include <cstddef>
#include <vector>

namespace skinscreen {

struct TimedMove {
    std::array<double, 2> from{0, 0}, to{0, 0}; ///< work X, Y (mm)
    LineTime::What what = LineTime::What::Nothing;
    double start = 0, end = 0; ///< seconds from the ink's start
    std::size_t line = 0;      ///< the ink's G-code line
};

struct TimedInkPath {
    std::vector<TimedMove> moves; ///< in time order
    double seconds = 0;              ///< the ink's machine time (planner)
    /// The length of the moves doing `what` (mm).
    double length(LineTime::What what) const;
    /// Where the needle is (X, Y) `t` seconds after the ink's start: along the move under way,
    /// else where the last move ended (during a dwell or a move only in Z).
    std::array<double, 2> positionAt(double t) const;
};

/// The path of every ink of a job (`plannerBlocks` as estimateMachineTime).
std::vector<TimedInkPath> timedPathOf(const TattooJob& job, int plannerBlocks = 15);

} // namespace skinscreen
