#pragma once
// The predicted appearance of a design on a substrate (method §9, "Preview"): every pixel is
// separated on the substrate (Eq. 8) and its concentrations predicted again (Eq. 1–3), so the
// output shows what the healed tattoo would look like. The core starts no threads: callers
// split the rows (the UI and CLI use QtConcurrent) and merge the statistics.

#include <skinscreen/io/image.h>
#include <skinscreen/separation/separator.h>

#include <atomic>
#include <cstddef>

namespace skinscreen {

/// ΔE00 between intended and predicted colour over the pixels that carry ink (alpha ≥ 0.5).
struct PreviewStats {
    std::size_t pixels = 0;
    double sumDeltaE00 = 0;
    double sumSquaredDeltaE00 = 0;
    double maxDeltaE00 = 0;
    std::size_t solves = 0; ///< distinct colours separated

    void merge(const PreviewStats& other);
    double meanDeltaE00() const { return pixels ? sumDeltaE00 / pixels : 0.0; }
    double stdDeltaE00() const;
};

class PreviewRenderer {
public:
    explicit PreviewRenderer(const Separator& separator) : m_separator(separator) {}

    /// Renders rows [y0, y1) of `design` into `out`, which must already be design-sized.
    /// Transparent pixels show the bare substrate; partial alpha scales the ink (coverage).
    /// Returns false if `cancel` became true before the rows were done.
    bool renderRows(const Image& design, Image& out, int y0, int y1, PreviewStats& stats,
                    const std::atomic<bool>* cancel = nullptr) const;

    /// The whole image on the calling thread.
    Result<Image> render(const Image& design, PreviewStats* stats = nullptr,
                         const std::atomic<bool>* cancel = nullptr) const;

    const Separator& separator() const { return m_separator; }

private:
    const Separator& m_separator;
};

} // namespace skinscreen
