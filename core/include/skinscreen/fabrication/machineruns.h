#pragma once
// Runs at the machine that tattoo nothing, for the operator to check a job before a needle
// touches the skin (what Candle, UGS, bCNC and LaserGRBL call frame and air/dry runs):
//
// - the *frame*: the outline of where the job tattoos (its bounding box, or the convex hull of
//   its tattooing moves) traced at the safe height with the gun off;
// - the *air run*: the whole job with the gun off and every Z at the safe height: the same XY
//   path at the same feeds, so the artist sees the route and its time.
//
// Both are TattooJobs of their own (checked by checkProgram like any job), so that the worker
// streams them with the same runner, stop sequence and safety checks. The third, the dry run in
// GRBL's check mode, streams the job itself (grbl::CheckRunner).

#include <skinscreen/fabrication/job.h>

#include <array>
#include <vector>

namespace skinscreen {

enum class FrameShape { BoundingBox, ConvexHull };

/// Where a job's needle touches the skin (work coordinates, mm): the ends of every tattooing
/// move (gun on, the tip within the liftoff limits above the surface) of every ink.
std::vector<std::array<double, 2>> tattooedPoints(const TattooJob& job);

/// The convex hull of points, counter-clockwise, without collinear points (Andrew's monotone
/// chain: 30 lines here against a geometry library for one polygon).
std::vector<std::array<double, 2>> convexHull(std::vector<std::array<double, 2>> points);

/// The frame of a job: one "ink" with no operator message that rises to the safe height, goes
/// to the outline with the gun off and traces it once, closed, at `feedMmPerMin` (slow enough to
/// watch where it lands; at most the profile's maximum feed). An error if the job tattoos nothing.
Result<TattooJob> frameJob(const TattooJob& job, FrameShape shape, double feedMmPerMin = 1200);

/// The job in the air: every ink's G-code with M3 (and its S word) and the spin-up dwells left
/// out and every Z at the safe height (above the highest surface point); the XY moves and feeds
/// as they were, the inks' operator messages kept. Its time is the job's route at the safe height.
Result<TattooJob> airRunJob(const TattooJob& job);

} // namespace skinscreen
