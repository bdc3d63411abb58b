#pragma once
// What the machine need not do (issue 32): a separated design's liftoff maps asked for moves the
// skin does not show. Anti-aliased edges change the liftoff pixel by pixel (each change a Z move
// that stops the gantry), faint fringe pixels and an ink's trace under a darker one (the cyan,
// magenta and yellow under an outline's black) each cost a run onto and off the skin, and a gap
// of a pixel or two between two runs costs a lift and a plunge. Here each of those is changed
// only where the pixel's predicted colour (Kubelka–Munk on the skin, Eq. 3, the concentrations
// of §4) stays within a tolerance of the separation's own:
//
// - an ink's whole run on a row is dropped, or its ends trimmed, where the colour without it
//   stays within the tolerance;
// - a gap of a few pixels between two runs of an ink is tattooed at the largest liftoff (one
//   run, no lift) where the colour with that faint ink stays within it;
// - along a run, neighbouring liftoffs are set to one where every pixel stays within it (no
//   height change).
//
// Every liftoff stays within the machine's limits: the safety envelope is the planner's as before.

#include <skinscreen/fabrication/fabrication.h>

#include <cstddef>
#include <vector>

namespace skinscreen {

struct LiftoffMergeOptions {
    /// The most any pixel's predicted colour may move, ΔE00 against the separation's own
    /// (all changes to the pixel together). 0 leaves the maps as separated.
    double toleranceDeltaE00 = 1.0;
    /// Gaps of at most this many pixels between two runs of an ink on a row may be bridged.
    int maxBridgePixels = 4;
};

struct LiftoffMergeStats {
    std::size_t droppedPixels = 0;  ///< ink pixels no longer tattooed (whole runs and trimmed ends)
    std::size_t bridgedPixels = 0;  ///< gap pixels tattooed at the largest liftoff
    std::size_t levelledPixels = 0; ///< pixels whose liftoff was set to a neighbour's
    std::size_t runsBefore = 0, runsAfter = 0;          ///< runs of all inks on all rows
    std::size_t changesBefore = 0, changesAfter = 0;    ///< liftoff changes along runs
    double meanDeltaE00 = 0, maxDeltaE00 = 0;           ///< over the pixels with ink, before or after
};

/// Changes `maps` in place as above; the maps' inks are the device's (matched by id; others are
/// left alone). `concentrations`, when given (one plane per ink of the maps, NaN where off), is
/// kept in step. Liftoffs are read as the planner writes them, to the profile's Z step.
LiftoffMergeStats mergeLiftoffsForMachine(LiftoffMaps& maps, const Device& device, const Substrate& substrate,
                                          const MachineProfile& profile, const LiftoffMergeOptions& options = {},
                                          std::vector<std::vector<float>>* concentrations = nullptr);

} // namespace skinscreen
