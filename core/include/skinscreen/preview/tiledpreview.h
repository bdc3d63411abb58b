#pragma once
// The preview of a tiled design: the baked LUT applied per tile, on demand, at the level the view
// shows (TiledImage's pyramid) and only for what it shows, the visible tiles first; each tile's
// prediction kept as 8-bit sRGB, its ΔE00 and out-of-gamut planes only when asked for (the heat
// map and the problem marks), its statistics gathered with it. Computed tiles are kept; a tile
// asked for again with more planes is computed again with all of them.
//
//   TiledPreview preview(ctx, design);
//   preview.render(level, visibleRect, TilePlanes::Predicted, executor, run); // what the view shows
//   preview.render(0, everything, TilePlanes::Statistics, executor, run);     // then the rest
//
// Thread-safe: render() may run on several threads (a tile two of them want at once may be
// computed twice, to the same pixels), and tiles are handed out as shared pointers that stay
// valid when a later render replaces them.

#include <skinscreen/preview/previewengine.h>
#include <skinscreen/preview/tiledimage.h>

#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

namespace skinscreen {

namespace TilePlanes {
inline constexpr unsigned Predicted = 1;  ///< the prediction, 8-bit sRGB RGBA
inline constexpr unsigned DeltaE = 2;     ///< ΔE00 per pixel (0 where no ink)
inline constexpr unsigned Gamut = 4;      ///< 1 where the design colour cannot show
inline constexpr unsigned Statistics = 8; ///< the tile's PreviewStats (level 0 only)
inline constexpr unsigned All = 15;
} // namespace TilePlanes

struct PreviewTile {
    PixelRect rect;                        ///< in its level's pixels
    unsigned planes = 0;                   ///< what it holds (TilePlanes)
    std::vector<std::uint8_t> predicted;   ///< RGBA8, encoded sRGB, opaque (the skin where no ink)
    std::vector<float> deltaE00;
    std::vector<std::uint8_t> outOfGamut;
    PreviewStats stats;
    std::size_t outOfGamutPixels = 0;      ///< with the statistics: pixels that cannot show
};

class TiledPreview {
public:
    TiledPreview(std::shared_ptr<const PreviewContext> baked, std::shared_ptr<const TiledImage> design);

    const TiledImage& design() const { return *m_design; }
    const PreviewContext& context() const { return *m_ctx; }

    /// Computes the tiles of `level` that meet `rect` (that level's pixels) with `planes`, those
    /// nearest the rectangle's centre first. False if cancelled (the tiles done are kept, none
    /// half-written).
    bool render(int level, const PixelRect& rect, unsigned planes, Executor& executor = Executor::shared(),
                const RunControl& run = {});
    /// Every tile of every level with `planes` (the background's work after the visible ones).
    bool renderAll(unsigned planes, Executor& executor = Executor::shared(), const RunControl& run = {});

    /// Tile (tx, ty) of `level` if it holds `planes`, else null.
    std::shared_ptr<const PreviewTile> tile(int level, int tx, int ty, unsigned planes = TilePlanes::Predicted) const;
    /// Whether every tile of `level` meeting `rect` holds `planes`.
    bool complete(int level, const PixelRect& rect, unsigned planes) const;

    /// The statistics of the whole design: complete once every level-0 tile has them.
    PreviewStats statistics() const;
    bool statisticsComplete() const;
    /// Of the design's pixels, how many cannot show (complete with the statistics).
    std::size_t outOfGamutPixels() const;

    /// A region of `level` assembled from its tiles (the prediction as float RGBA, and the
    /// planes asked for), computing what is missing: what the CLI writes, and the tests compare.
    PreviewImages region(int level, const PixelRect& rect, unsigned planes = TilePlanes::Predicted | TilePlanes::DeltaE | TilePlanes::Gamut,
                         Executor& executor = Executor::shared());

    /// Bytes held by the computed tiles.
    std::size_t bytes() const;

private:
    std::shared_ptr<PreviewTile> compute(int level, int tx, int ty, unsigned planes) const;
    std::size_t index(int level, int tx, int ty) const { return m_offsets[std::size_t(level)] + std::size_t(ty) * std::size_t(m_design->tilesX(level)) + std::size_t(tx); }

    std::shared_ptr<const PreviewContext> m_ctx;
    std::shared_ptr<const TiledImage> m_design;
    std::vector<std::size_t> m_offsets; // first tile index of each level
    mutable std::mutex m_kernelMutex;
    mutable std::unique_ptr<const PreviewKernel8> m_kernel; // 8-bit designs' tiles, built for the first
    mutable std::mutex m_mutex;
    std::vector<std::shared_ptr<const PreviewTile>> m_tiles;
};

} // namespace skinscreen
