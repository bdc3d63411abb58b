#pragma once
// A design kept as the preview engine reads it: in tiles of 256 × 256 pixels at the design's own
// depth (8 or 16 bits a channel, half floats for float data: 4, 8 or 8 bytes a pixel against a
// float Image's 16), with a mip pyramid for zoomed-out views (each level half the one before,
// area-averaged with premultiplied alpha, as resampleArea does, down to one tile). Tiles are
// independent, so they are built, read and previewed on an Executor in any order.

#include <skinscreen/common/executor.h>
#include <skinscreen/io/image.h>

#include <cstdint>
#include <vector>

namespace skinscreen {

enum class SampleDepth { UInt8, UInt16, Half };
/// The depth that keeps what a file held: 8-bit files as 8 bits, 16-bit as 16, float as half.
SampleDepth sampleDepthFor(int sourceBitsPerChannel);

/// A rectangle of pixels of one level: [x, x + width) × [y, y + height).
struct PixelRect {
    int x = 0, y = 0, width = 0, height = 0;
    bool empty() const { return width <= 0 || height <= 0; }
    friend bool operator==(const PixelRect&, const PixelRect&) = default;
};

class TiledImage {
public:
    static constexpr int kTileSize = 256;

    TiledImage() = default;
    /// `image` in tiles at `depth`, with its pyramid. Cancelled: an empty image.
    static TiledImage fromImage(const Image& image, SampleDepth depth, Executor& executor = Executor::shared(),
                                const RunControl& run = {});

    bool empty() const { return m_levels.empty(); }
    SampleDepth depth() const { return m_depth; }
    int levels() const { return int(m_levels.size()); }
    int width(int level = 0) const { return m_levels[std::size_t(level)].width; }
    int height(int level = 0) const { return m_levels[std::size_t(level)].height; }
    int tilesX(int level = 0) const { return (width(level) + kTileSize - 1) / kTileSize; }
    int tilesY(int level = 0) const { return (height(level) + kTileSize - 1) / kTileSize; }
    /// The pixels tile (tx, ty) of `level` covers (the last row and column of tiles are cut).
    PixelRect tileRect(int level, int tx, int ty) const;
    /// The coarsest level whose pixels are still no larger than `scale` screen pixels would show
    /// (scale: screen pixels per design pixel; 1 or more: level 0).
    int levelForScale(double scale) const;

    /// Tile (tx, ty) of `level` as float RGBA (encoded sRGB 0–1, straight alpha).
    Image tileImage(int level, int tx, int ty) const;
    /// The same into `out`, reusing its buffer (a worker's scratch image).
    void readTile(int level, int tx, int ty, Image& out) const;
    /// A region of `level` as float RGBA, assembled from its tiles.
    Image region(int level, const PixelRect& rect) const;
    /// The whole of `level` (for tests and exports).
    Image toImage(int level = 0) const { return region(level, {0, 0, width(level), height(level)}); }

    /// Bytes held by every level's tiles.
    std::size_t bytes() const;

    /// The bytes of tile (tx, ty) of `level`: RGBA at depth(), row-major, tileRect's width a row.
    const std::uint8_t* tileData(int level, int tx, int ty) const;

private:
    struct Level {
        int width = 0, height = 0;
        std::vector<std::vector<std::uint8_t>> tiles; // row-major tiles, each RGBA at m_depth
    };
    void storeTile(int level, int tx, int ty, const Image& pixels);
    std::vector<Level> m_levels;
    SampleDepth m_depth = SampleDepth::UInt8;
};

} // namespace skinscreen
