#pragma once
// Statistics of a preview: ΔE00 between intended and predicted colour over the pixels that
// carry ink (alpha ≥ 0.5) — the paper's skin-replication report (method §9).

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace skinscreen {

struct PreviewStats {
    std::size_t pixels = 0;
    double sumDeltaE00 = 0;
    double sumSquaredDeltaE00 = 0;
    double maxDeltaE00 = 0;

    void merge(const PreviewStats& o) {
        pixels += o.pixels;
        sumDeltaE00 += o.sumDeltaE00;
        sumSquaredDeltaE00 += o.sumSquaredDeltaE00;
        maxDeltaE00 = std::max(maxDeltaE00, o.maxDeltaE00);
    }
    double meanDeltaE00() const { return pixels ? sumDeltaE00 / pixels : 0.0; }
    double stdDeltaE00() const {
        if (pixels == 0)
            return 0.0;
        const double m = meanDeltaE00();
        return std::sqrt(std::max(0.0, sumSquaredDeltaE00 / pixels - m * m));
    }
};

} // namespace skinscreen
