#include <skinscreen/preview/tiledimage.h>

// Imath's half (OpenEXR's) is what OpenImageIO itself stores half floats as.
#include <Imath/half.h>

#include <algorithm>
#include <cmath>
#include <atomic>
#include <cstring>
#include <functional>

namespace skinscreen {

SampleDepth sampleDepthFor(int bits) { return bits <= 8 ? SampleDepth::UInt8 : bits <= 16 ? SampleDepth::UInt16 : SampleDepth::Half; }

SampleDepth sampleDepthFor(const ImageInfo& info) {
    if (info.sourceBitsPerChannel <= 0) return SampleDepth::Float32; // not from a file: kept as it is
    const bool converted = info.colourSource == ImageInfo::ColourSource::Embedded || info.colourSource == ImageInfo::ColourSource::Ocio;
    return sampleDepthFor(converted ? std::max(16, info.sourceBitsPerChannel) : info.sourceBitsPerChannel);
}

namespace {

int bytesPerSample(SampleDepth d) { return d == SampleDepth::UInt8 ? 1 : d == SampleDepth::Float32 ? 4 : 2; }

float clean(float v) { return std::isfinite(v) ? std::clamp(v, 0.f, 1.f) : 0.f; }

void encode(SampleDepth d, const float* src, std::uint8_t* dst, std::size_t samples) {
    switch (d) {
    case SampleDepth::UInt8:
        for (std::size_t i = 0; i < samples; ++i) dst[i] = std::uint8_t(clean(src[i]) * 255.f + 0.5f);
        return;
    case SampleDepth::UInt16: {
        auto* o = reinterpret_cast<std::uint16_t*>(dst);
        for (std::size_t i = 0; i < samples; ++i) o[i] = std::uint16_t(clean(src[i]) * 65535.f + 0.5f);
        return;
    }
    case SampleDepth::Half: {
        auto* o = reinterpret_cast<Imath::half*>(dst);
        for (std::size_t i = 0; i < samples; ++i) o[i] = Imath::half(clean(src[i]));
        return;
    }
    case SampleDepth::Float32: // the pixels as they are: lossless
        std::memcpy(dst, src, samples * sizeof(float));
        return;
    }
}

void decode(SampleDepth d, const std::uint8_t* src, float* dst, std::size_t samples) {
    switch (d) {
    case SampleDepth::UInt8:
        for (std::size_t i = 0; i < samples; ++i) dst[i] = src[i] * (1.f / 255.f);
        return;
    case SampleDepth::UInt16: {
        const auto* s = reinterpret_cast<const std::uint16_t*>(src);
        for (std::size_t i = 0; i < samples; ++i) dst[i] = s[i] * (1.f / 65535.f);
        return;
    }
    case SampleDepth::Half: {
        const auto* s = reinterpret_cast<const Imath::half*>(src);
        for (std::size_t i = 0; i < samples; ++i) dst[i] = float(s[i]);
        return;
    }
    case SampleDepth::Float32:
        std::memcpy(dst, src, samples * sizeof(float));
        return;
    }
}

} // namespace

PixelRect TiledImage::tileRect(int level, int tx, int ty) const {
    const int x = tx * kTileSize, y = ty * kTileSize;
    return {x, y, std::min(kTileSize, width(level) - x), std::min(kTileSize, height(level) - y)};
}

int TiledImage::levelForScale(double scale) const {
    int level = 0;
    // Level k has 2^-k of the pixels along each side: use it while its pixel still covers at
    // least one screen pixel.
    while (level + 1 < levels() && std::ldexp(1.0, level + 1) * scale <= 1.0 + 1e-9) ++level;
    return level;
}

const std::uint8_t* TiledImage::tileData(int level, int tx, int ty) const {
    const Level& l = m_levels[std::size_t(level)];
    return l.tiles[std::size_t(ty) * std::size_t(tilesX(level)) + std::size_t(tx)].data();
}

void TiledImage::storeTile(int level, int tx, int ty, const Image& pixels) {
    std::vector<std::uint8_t>& t = m_levels[std::size_t(level)].tiles[std::size_t(ty) * std::size_t(tilesX(level)) + std::size_t(tx)];
    t.resize(pixels.rgba.size() * std::size_t(bytesPerSample(m_depth)));
    encode(m_depth, pixels.rgba.data(), t.data(), pixels.rgba.size());
}

Image TiledImage::tileImage(int level, int tx, int ty) const {
    Image img;
    readTile(level, tx, ty, img);
    return img;
}

void TiledImage::readTile(int level, int tx, int ty, Image& img) const {
    const PixelRect r = tileRect(level, tx, ty);
    img.width = r.width;
    img.height = r.height;
    img.rgba.resize(std::size_t(r.width) * std::size_t(r.height) * 4);
    decode(m_depth, tileData(level, tx, ty), img.rgba.data(), img.rgba.size());
}

Image TiledImage::region(int level, const PixelRect& rect) const {
    Image out = Image::filled(std::max(0, rect.width), std::max(0, rect.height), 0, 0, 0, 0);
    if (!rect.empty()) decodeRect(level, rect, out);
    return out;
}

void TiledImage::decodeRect(int level, const PixelRect& rect, Image& out) const {
    const int bps = bytesPerSample(m_depth);
    for (int ty = std::max(0, rect.y / kTileSize); ty < tilesY(level) && ty * kTileSize < rect.y + rect.height; ++ty)
        for (int tx = std::max(0, rect.x / kTileSize); tx < tilesX(level) && tx * kTileSize < rect.x + rect.width; ++tx) {
            const PixelRect t = tileRect(level, tx, ty);
            const int x0 = std::max(t.x, rect.x), x1 = std::min(t.x + t.width, rect.x + rect.width);
            const int y0 = std::max(t.y, rect.y), y1 = std::min(t.y + t.height, rect.y + rect.height);
            const std::uint8_t* data = tileData(level, tx, ty);
            for (int y = y0; y < y1; ++y)
                decode(m_depth, data + (std::size_t(y - t.y) * std::size_t(t.width) + std::size_t(x0 - t.x)) * 4 * std::size_t(bps),
                       out.pixel(x0 - rect.x, y - rect.y), std::size_t(x1 - x0) * 4);
        }
}

std::size_t TiledImage::bytes() const {
    std::size_t n = 0;
    for (const Level& l : m_levels)
        for (const auto& t : l.tiles) n += t.size();
    return n;
}

// The tiling and the pyramid of fromImage and fromBands: level 0's rows come a band of one
// tile row at a time (from the whole image, or from a band the source fills); each coarser
// level is made from the one before's float pixels (so that rounding to the depth happens once a
// level, not once per halving), also a band of one tile row at a time: a level's floats live
// only as the band being tiled, never whole (a 48 MP design's level 1 alone was 192 MB of floats
// beside it while the studio tiled it).
class TiledImage::Builder {
public:
    Builder(int width, int height, SampleDepth depth, Executor& executor, const RunControl& run)
        : m_executor(executor), m_run(run), m_coarse(run.part(0.5, 1.0)) {
        t.m_depth = depth;
        if (width <= 0 || height <= 0) return;
        // The levels: each half the one before (rounded up), down to one tile.
        int w = width, h = height;
        for (;;) {
            t.m_levels.push_back({w, h, {}});
            if (w <= kTileSize && h <= kTileSize) break;
            w = (w + 1) / 2;
            h = (h + 1) / 2;
        }
        m_count = t.levels();
        for (int l = 0; l < m_count; ++l) t.m_levels[std::size_t(l)].tiles.resize(std::size_t(t.tilesX(l)) * std::size_t(t.tilesY(l)));
        m_bands.resize(std::size_t(m_count));
        for (int l = 1; l < m_count; ++l) {
            Band& b = m_bands[std::size_t(l)];
            b.rows.width = t.width(l);
            b.rows.height = kTileSize;
            b.rows.rgba.resize(std::size_t(t.width(l)) * kTileSize * 4);
        }
        if (m_count > 1) {
            m_level1.width = t.width(1);
            m_level1.rgba.resize(std::size_t(m_level1.width) * (kTileSize / 2) * 4);
        }
    }

    /// Level 0's rows [y0, y0 + rows) (rows: a tile row's, fewer at the end), read from `src`
    /// whose row 0 is level 0's row `srcY0` (no copy of them); level 1's rows under them halved
    /// in parallel and pushed down the pyramid.
    bool addBand(const Image& src, int srcY0, int y0, int rows) {
        if (!storeTileRow(0, src, srcY0, y0 / kTileSize, m_run)) return false;
        if (m_count > 1) {
            const int y1first = y0 / 2, y1rows = (rows + 1) / 2;
            m_level1.height = y1rows;
            if (!m_executor.parallelFor(std::size_t(y1rows), [&](std::size_t j) {
                    for (int x = 0; x < m_level1.width; ++x) halve(src, x, y1first + int(j), srcY0, m_level1.pixel(x, int(j)));
                }, m_run))
                return false;
            for (int j = 0; j < y1rows; ++j)
                if (!push(1, m_level1.pixel(0, j))) return false;
        }
        m_run.report(double(std::min(t.height(), y0 + kTileSize)) / t.height());
        return true;
    }

    TiledImage finish() { return std::move(t); }

private:
    struct Band {
        Image rows; // kTileSize rows of its level; `filled` of them hold rows [first, first + filled)
        int filled = 0, first = 0;
    };

    // Pixel (x, y) of the level below `src` (whose row 0 is its level's row srcY0): the 2 × 2
    // (at an odd edge 2 × 1 or 1 × 1) pixels under it, averaged with premultiplied alpha
    // (transparent pixels do not darken), as resampleArea does.
    static void halve(const Image& src, int x, int y, int srcY0, float* out) {
        double acc[4] = {0, 0, 0, 0};
        int n = 0;
        const int rowsEnd = srcY0 + src.height;
        for (int j = 2 * y; j < std::min(rowsEnd, 2 * y + 2); ++j)
            for (int i = 2 * x; i < std::min(src.width, 2 * x + 2); ++i) {
                const float* p = src.pixel(i, j - srcY0);
                const double a = clean(p[3]); // non-finite values count as transparent black
                for (int c = 0; c < 3; ++c) acc[c] += a * clean(p[c]);
                acc[3] += a;
                ++n;
            }
        for (int c = 0; c < 3; ++c) out[c] = acc[3] > 0 ? float(acc[c] / acc[3]) : 0.f;
        out[3] = n ? float(acc[3] / n) : 0.f;
    }

    // Tile row `ty` of `level` from `rows`, whose row 0 is the level's row `y0`, in parallel.
    bool storeTileRow(int level, const Image& rows, int y0, int ty, const RunControl& step) {
        return m_executor.parallelFor(std::size_t(t.tilesX(level)), [&](std::size_t k) {
            const PixelRect r = t.tileRect(level, int(k), ty);
            Image tile;
            tile.width = r.width;
            tile.height = r.height;
            tile.rgba.resize(std::size_t(r.width) * std::size_t(r.height) * 4);
            for (int row = 0; row < r.height; ++row)
                std::memcpy(tile.pixel(0, row), rows.pixel(r.x, r.y - y0 + row), std::size_t(r.width) * 4 * sizeof(float));
            // Non-finite or out-of-range values are stored as encode() cleans them.
            t.storeTile(level, int(k), ty, tile);
        }, step);
    }

    // Takes the next row of `level` (level ≥ 1): into its band, its pair halved into the next level.
    bool push(int level, const float* row) {
        Band& b = m_bands[std::size_t(level)];
        const int lw = t.width(level);
        std::memcpy(b.rows.pixel(0, b.filled), row, std::size_t(lw) * 4 * sizeof(float));
        ++b.filled;
        const int y = b.first + b.filled - 1;
        const bool last = y == t.height(level) - 1;
        if (level + 1 < m_count && (y % 2 == 1 || last)) {
            Image pair; // rows y - 1 and y (or y alone at an odd end)
            pair.width = lw;
            pair.height = y % 2 == 1 ? 2 : 1;
            const float* from = b.rows.pixel(0, b.filled - pair.height);
            pair.rgba.assign(from, from + std::size_t(lw) * std::size_t(pair.height) * 4);
            std::vector<float> next(std::size_t(t.width(level + 1)) * 4);
            for (int x = 0; x < t.width(level + 1); ++x) halve(pair, x, 0, 0, next.data() + std::size_t(x) * 4);
            if (!push(level + 1, next.data())) return false;
        }
        if (b.filled == kTileSize || last) {
            if (!storeTileRow(level, b.rows, b.first, b.first / kTileSize, m_coarse)) return false;
            b.first += b.filled;
            b.filled = 0;
        }
        return !m_coarse.cancelled();
    }

    TiledImage t;
    Executor& m_executor;
    const RunControl& m_run;
    const RunControl m_coarse;
    int m_count = 0;
    std::vector<Band> m_bands;
    Image m_level1;
};

TiledImage TiledImage::fromImage(const Image& image, SampleDepth depth, Executor& executor, const RunControl& run) {
    Builder b(image.width, image.height, depth, executor, run);
    if (image.empty()) return b.finish();
    for (int y0 = 0; y0 < image.height; y0 += kTileSize)
        if (!b.addBand(image, 0, y0, std::min(kTileSize, image.height - y0))) return TiledImage{};
    return b.finish();
}

TiledImage TiledImage::fromBands(int width, int height, SampleDepth depth, const BandSource& source, Executor& executor,
                                 const RunControl& run) {
    Builder b(width, height, depth, executor, run);
    if (width <= 0 || height <= 0) return b.finish();
    Image band;
    band.width = width;
    for (int y0 = 0; y0 < height; y0 += kTileSize) {
        const int rows = std::min(kTileSize, height - y0);
        band.height = rows;
        band.rgba.resize(std::size_t(width) * std::size_t(rows) * 4);
        if (run.cancelled() || !source(y0, rows, band) || !b.addBand(band, y0, y0, rows)) return TiledImage{};
    }
    return b.finish();
}

Image TiledImage::fitted(int longSide) const {
    if (empty()) return {};
    const int maxSide = std::max(width(), height());
    if (maxSide <= longSide || longSide < 1) return toImage(0);
    int level = 0; // the coarsest level still at least longSide along its long side
    while (level + 1 < levels() && std::max(width(level + 1), height(level + 1)) >= longSide) ++level;
    const double s = double(longSide) / maxSide; // downscaleToFit's size, of level 0
    const int w = std::max(1, int(std::lround(width() * s))), h = std::max(1, int(std::lround(height() * s)));
    const Image l = toImage(level);
    return l.width == w && l.height == h ? l : resampleArea(l, w, h);
}

void TiledImage::readPixel(int level, int x, int y, float* out) const {
    const int tx = x / kTileSize, ty = y / kTileSize;
    const PixelRect t = tileRect(level, tx, ty);
    decode(m_depth, tileData(level, tx, ty) + (std::size_t(y - t.y) * std::size_t(t.width) + std::size_t(x - t.x)) * 4 * std::size_t(bytesPerSample(m_depth)),
           out, 4);
}

void TiledImage::readRows(int y0, int rows, Image& out) const {
    out.width = width();
    out.height = rows;
    out.rgba.resize(std::size_t(out.width) * std::size_t(rows) * 4); // every pixel decoded over: not zeroed
    decodeRect(0, {0, y0, out.width, rows}, out);
}

Status saveTiledImage(const std::string& path, const TiledImage& image, int bitsPerChannel, const RunControl& run) {
    if (image.empty()) return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "there is no image to write"));
    auto writer = ImageWriter::open(path, image.width(), image.height(), bitsPerChannel);
    if (!writer) return writer.error();
    Image band;
    for (int y0 = 0; y0 < image.height(); y0 += TiledImage::kTileSize) {
        // Not committed: the writer's destructor removes its temporary file.
        if (run.cancelled()) return makeError(ErrorCode::Cancelled, SKS_MSG_IN("skinscreen", "the image was not written: cancelled"));
        image.readRows(y0, std::min(TiledImage::kTileSize, image.height() - y0), band);
        if (Status s = (*writer)->writeRows(band); !s) return s;
        run.report(double(y0 + band.height) / image.height());
    }
    return (*writer)->commit();
}

const float* TiledRows::row(int y) {
    const int ty = y / TiledImage::kTileSize;
    Band* slot = nullptr;
    for (Band& b : m_bands)
        if (b.ty == ty) slot = &b;
    if (!slot) { // the band used longest ago makes room
        slot = &m_bands[0];
        for (Band& b : m_bands)
            if (b.used < slot->used) slot = &b;
        const PixelRect r = m_image.tileRect(0, 0, ty);
        m_image.readRows(r.y, r.height, slot->rows);
        slot->ty = ty;
    }
    slot->used = ++m_clock;
    return slot->rows.pixel(0, y - ty * TiledImage::kTileSize);
}

} // namespace skinscreen
