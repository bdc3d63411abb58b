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

namespace {

int bytesPerSample(SampleDepth d) { return d == SampleDepth::UInt8 ? 1 : 2; }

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
    }
}

// Pixel (x, y) of a level half the size of `src`: the 2 × 2 (at an odd edge 2 × 1 or 1 × 1)
// pixels under it, averaged with premultiplied alpha (transparent pixels do not darken).
void halve(const Image& src, int x, int y, float* out) {
    double acc[4] = {0, 0, 0, 0};
    int n = 0;
    for (int j = 2 * y; j < std::min(src.height, 2 * y + 2); ++j)
        for (int i = 2 * x; i < std::min(src.width, 2 * x + 2); ++i) {
            const float* p = src.pixel(i, j);
            const double a = clean(p[3]); // non-finite values count as transparent black
            for (int c = 0; c < 3; ++c) acc[c] += a * clean(p[c]);
            acc[3] += a;
            ++n;
        }
    for (int c = 0; c < 3; ++c) out[c] = acc[3] > 0 ? float(acc[c] / acc[3]) : 0.f;
    out[3] = n ? float(acc[3] / n) : 0.f;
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
    if (rect.empty()) return out;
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
    return out;
}

std::size_t TiledImage::bytes() const {
    std::size_t n = 0;
    for (const Level& l : m_levels)
        for (const auto& t : l.tiles) n += t.size();
    return n;
}

TiledImage TiledImage::fromImage(const Image& image, SampleDepth depth, Executor& executor, const RunControl& run) {
    TiledImage t;
    t.m_depth = depth;
    if (image.empty()) return t;
    // The levels: each half the one before (rounded up), down to one tile.
    int w = image.width, h = image.height;
    for (;;) {
        t.m_levels.push_back({w, h, {}});
        if (w <= kTileSize && h <= kTileSize) break;
        w = (w + 1) / 2;
        h = (h + 1) / 2;
    }
    const int levels = t.levels();
    for (int l = 0; l < levels; ++l)
        t.m_levels[std::size_t(l)].tiles.resize(std::size_t(t.tilesX(l)) * std::size_t(t.tilesY(l)));
    // Tile row `ty` of `level` from `rows`, whose row 0 is the level's row `y0`, in parallel.
    auto storeTileRow = [&](int level, const Image& rows, int y0, int ty, const RunControl& step) {
        return executor.parallelFor(std::size_t(t.tilesX(level)), [&](std::size_t k) {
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
    };
    // Each coarser level is made from the one before's float pixels (so that rounding to the
    // depth happens once a level, not once per halving), a band of one tile row at a time: a
    // level's floats live only as the band being tiled, never whole (a 48 MP design's level 1
    // alone was 192 MB of floats beside it while the studio tiled it).
    struct Band {
        Image rows; // kTileSize rows of its level; `filled` of them hold rows [first, first + filled)
        int filled = 0, first = 0;
    };
    std::vector<Band> bands(static_cast<std::size_t>(levels));
    for (int l = 1; l < levels; ++l) {
        Band& b = bands[std::size_t(l)];
        b.rows.width = t.width(l);
        b.rows.height = kTileSize;
        b.rows.rgba.resize(std::size_t(t.width(l)) * kTileSize * 4);
    }
    const RunControl coarse = run.part(0.5, 1.0);
    // Takes the next row of `level` (level ≥ 1): into its band, its pair halved into the next level.
    std::function<bool(int, const float*)> push = [&](int level, const float* row) {
        Band& b = bands[std::size_t(level)];
        const int lw = t.width(level);
        std::memcpy(b.rows.pixel(0, b.filled), row, std::size_t(lw) * 4 * sizeof(float));
        ++b.filled;
        const int y = b.first + b.filled - 1;
        const bool last = y == t.height(level) - 1;
        if (level + 1 < levels && (y % 2 == 1 || last)) {
            Image pair; // rows y - 1 and y (or y alone at an odd end)
            pair.width = lw;
            pair.height = y % 2 == 1 ? 2 : 1;
            const float* from = b.rows.pixel(0, b.filled - pair.height);
            pair.rgba.assign(from, from + std::size_t(lw) * std::size_t(pair.height) * 4);
            std::vector<float> next(std::size_t(t.width(level + 1)) * 4);
            for (int x = 0; x < t.width(level + 1); ++x) halve(pair, x, 0, next.data() + std::size_t(x) * 4);
            if (!push(level + 1, next.data())) return false;
        }
        if (b.filled == kTileSize || last) {
            if (!storeTileRow(level, b.rows, b.first, b.first / kTileSize, coarse)) return false;
            b.first += b.filled;
            b.filled = 0;
        }
        return !coarse.cancelled();
    };
    // Level 0's tiles straight from the image (no copy of it), a row of tiles at a time, and
    // level 1's rows under them halved from it in parallel.
    Image level1;
    if (levels > 1) {
        level1.width = t.width(1);
        level1.rgba.resize(std::size_t(level1.width) * (kTileSize / 2) * 4);
    }
    for (int y0 = 0; y0 < image.height; y0 += kTileSize) {
        const int rows = std::min(kTileSize, image.height - y0);
        if (!storeTileRow(0, image, 0, y0 / kTileSize, run)) return TiledImage{};
        if (levels > 1) {
            const int y1first = y0 / 2, y1rows = (rows + 1) / 2;
            level1.height = y1rows;
            if (!executor.parallelFor(std::size_t(y1rows), [&](std::size_t j) {
                    for (int x = 0; x < level1.width; ++x) halve(image, x, y1first + int(j), level1.pixel(x, int(j)));
                }, run))
                return TiledImage{};
            for (int j = 0; j < y1rows; ++j)
                if (!push(1, level1.pixel(0, j))) return TiledImage{};
        }
        run.report(double(std::min(image.height, y0 + kTileSize)) / image.height);
    }
    return t;
}

} // namespace skinscreen
