#pragma once
// A job whose rows are single long moves: one ink (black), every pixel at one liftoff, so each
// row of the zig-zag is one move of the design's width (issue 31, item 13: the progress and the
// time left within a row).

#include <skinscreen/fabrication/job.h>

#include <cstddef>
#include <vector>

namespace skinscreen::testing {

inline Result<TattooJob> longRowJob(int width, int rows, double feedMmPerMin, double gunSpinUpS) {
    LiftoffMaps m;
    m.width = width;
    m.height = rows;
    m.inkIds = {"K"};
    m.inkNames = {"Black"};
    m.liftoffMm = {std::vector<float>(std::size_t(width) * std::size_t(rows), 1.3f)};
    MachineProfile p;
    p.tattooFeedMmPerMin = feedMmPerMin;
    p.gunSpinUpS = gunSpinUpS;
    return buildJob(m, p, {width * 0.209, 5, 5}, {});
}

} // namespace skinscreen::testing
