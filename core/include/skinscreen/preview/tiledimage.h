#pragma once
// A design kept as the preview engine reads it: in tiles of 256 × 256 pixels at the design's own
// depth (8 or 16 bits a channel, half floats for float data: 4, 8 or 8 bytes a pixel against a
// float Image's 16), with a mip pyramid for zoomed-out views (each level half the one before,
// area-averaged with premultiplied alpha, as resampleArea does, down to one tile). Tiles are
// independent, so they are built, read and previewed on an Executor in any order.

#include <skinscreen/common/executor.h>
#include <skinscreen/io/image.h>

#include <cstdint>
#include <functional>
#include <vector>

namespace skinscreen {

/// A tile's samples: 8 or 16 bits, half floats, or the float pixels themselves (Float32: a
/// lossless tiling of any Image, for the CLI's results that must stay byte for byte).
enum class SampleDepth { UInt8, UInt16, Half, Float32 };
/// The depth that keeps what a file held: 8-bit files as 8 bits, 16-bit as 16, float as half.
SampleDepth sampleDepthFor(int sourceBitsPerChannel);
/// The same for what the loader made of a file: an 8-bit file whose colours were converted (an
/// embedded ICC profile, an OpenColorIO input space) holds values between the 8-bit steps, kept
/// in 16 bits; an image not from a file (no bits given: made in memory) is kept as its floats.
SampleDepth sampleDepthFor(const ImageInfo& info);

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
    /// Fills `band` (the image's width wide, `rows` rows high) with rows [y0, y0 + rows) of the
    /// image being made; false to stop (a cancel, an error).
    using BandSource = std::function<bool(int y0, int rows, Image& band)>;
    /// A `width` × `height` image made a band of one tile row at a time by `source`, top to
    /// bottom, tiled and pyramided as it comes: the whole image is never held as floats (a
    /// recoloured 48 MP design, a decoding file). Stopped or cancelled: an empty image.
    static TiledImage fromBands(int width, int height, SampleDepth depth, const BandSource& source,
                                Executor& executor = Executor::shared(), const RunControl& run = {});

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
    /// What downscaleToFit(toImage(), longSide) is for, from the pyramid: the level just larger
    /// than `longSide` area-averaged to the size downscaleToFit gives (the whole level 0 when it
    /// already fits). A view-sized proxy of a large design without its every pixel as floats.
    Image fitted(int longSide) const;
    /// Pixel (x, y) of `level` as float RGBA into out[0..3].
    void readPixel(int level, int x, int y, float* out) const;
    /// Rows [y0, y0 + rows) of level 0 into `out` (the image's width wide), reusing its buffer.
    void readRows(int y0, int rows, Image& out) const;
    std::size_t pixelCount() const { return empty() ? 0 : std::size_t(width()) * std::size_t(height()); }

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
    /// Decodes the part of `rect` inside `level` into `out` (already rect's size; what lies
    /// outside the level is left as it is): region's and readRows' one loop over the tiles.
    void decodeRect(int level, const PixelRect& rect, Image& out) const;
    class Builder; // fromImage's and fromBands' tiling and pyramid (tiledimage.cpp)
    std::vector<Level> m_levels;
    SampleDepth m_depth = SampleDepth::UInt8;
};

/// saveImage of level 0, written a band of rows at a time through ImageWriter (the same bytes):
/// the image is never held whole as floats. Progress is reported a band at a time; cancelled, it
/// fails (Cancelled) and leaves no file (ImageWriter's temporary file is removed).
Status saveTiledImage(const std::string& path, const TiledImage& image, int bitsPerChannel = 8, const RunControl& run = {});

/// Level 0 of a TiledImage a row at a time as float RGBA, for code that walks a design row by
/// row with a reach of a few rows either way (the palette's fit): each band of one tile row is
/// decoded when first asked for, and the last two are kept (64 MB for a row 8,000 pixels wide). A
/// row's pointer stays valid until a third band has been read after its own was last read.
class TiledRows {
public:
    explicit TiledRows(const TiledImage& image) : m_image(image) {}
    const float* row(int y);
    const float* pixel(int x, int y) { return row(y) + std::size_t(x) * 4; }

private:
    struct Band {
        int ty = -1;
        std::uint64_t used = 0;
        Image rows;
    };
    const TiledImage& m_image;
    Band m_bands[2];
    std::uint64_t m_clock = 0;
};

} // namespace skinscreen
