#include <skinscreen/preview/tiledpreview.h>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace skinscreen {

TiledPreview::TiledPreview(std::shared_ptr<const PreviewContext> baked, std::shared_ptr<const TiledImage> design)
    : m_ctx(std::move(baked)), m_design(std::move(design)) {
    std::size_t n = 0;
    for (int l = 0; l < m_design->levels(); ++l) {
        m_offsets.push_back(n);
        n += std::size_t(m_design->tilesX(l)) * std::size_t(m_design->tilesY(l));
    }
    m_tiles.resize(n);
}

std::shared_ptr<PreviewTile> TiledPreview::compute(int level, int tx, int ty, unsigned planes) const {
    auto tile = std::make_shared<PreviewTile>();
    tile->rect = m_design->tileRect(level, tx, ty);
    const std::size_t n = std::size_t(tile->rect.width) * std::size_t(tile->rect.height);
    // Statistics count design pixels, so only level 0's are the design's.
    const bool statistics = (planes & TilePlanes::Statistics) && level == 0;
    if (m_design->depth() == SampleDepth::UInt8) {
        // 8-bit tiles straight from their bytes into the planes asked for (PreviewKernel8: the
        // same floats as below, about four times faster).
        const PreviewKernel8* kernel;
        {
            // A mutex, not std::call_once: libstdc++'s call_once keeps its callable in a
            // thread_local, which made the studio need the dynamic loader's __tls_get_addr.
            std::lock_guard lock(m_kernelMutex);
            if (!m_kernel) m_kernel = std::make_unique<const PreviewKernel8>(m_ctx->lut, m_ctx->pipeline->substrateLab());
            kernel = m_kernel.get();
        }
        if (planes & TilePlanes::Predicted) tile->predicted.resize(n * 4);
        if (planes & TilePlanes::DeltaE) tile->deltaE00.resize(n);
        if (planes & TilePlanes::Gamut) tile->outOfGamut.resize(n);
        PreviewStats stats;
        std::size_t outOfGamut = 0;
        kernel->apply(m_design->tileData(level, tx, ty), n, tile->predicted.empty() ? nullptr : tile->predicted.data(),
                        tile->deltaE00.empty() ? nullptr : tile->deltaE00.data(),
                        tile->outOfGamut.empty() ? nullptr : tile->outOfGamut.data(), stats, outOfGamut);
        if (statistics) {
            tile->stats = stats;
            tile->outOfGamutPixels = outOfGamut;
        }
    } else {
        Image src;
        PreviewImages out;
        m_design->readTile(level, tx, ty, src);
        out.predicted.width = src.width;
        out.predicted.height = src.height;
        out.predicted.rgba.resize(src.rgba.size()); // every pixel written by applyLutRows
        out.deltaE00.assign(n, 0.f); // written where ink is, 0 elsewhere
        out.outOfGamut.assign(n, 0);
        PreviewStats stats;
        applyLutRows(m_ctx->lut, m_ctx->pipeline->substrateLab(), src, 0, src.height, out, stats);
        if (planes & TilePlanes::Predicted) {
            tile->predicted.resize(n * 4);
            for (std::size_t i = 0; i < n * 4; ++i)
                tile->predicted[i] = std::uint8_t(std::clamp(out.predicted.rgba[i], 0.f, 1.f) * 255.f + 0.5f);
        }
        if (planes & TilePlanes::DeltaE) tile->deltaE00 = std::move(out.deltaE00);
        if (statistics) {
            tile->stats = stats;
            for (std::uint8_t v : out.outOfGamut) tile->outOfGamutPixels += v;
        }
        if (planes & TilePlanes::Gamut) tile->outOfGamut = std::move(out.outOfGamut);
    }
    tile->planes = planes & (level == 0 ? TilePlanes::All : TilePlanes::All & ~TilePlanes::Statistics);
    return tile;
}

bool TiledPreview::render(int level, const PixelRect& rect, unsigned planes, Executor& executor, const RunControl& run) {
    if (level < 0 || level >= m_design->levels() || rect.empty()) return !run.cancelled();
    if (level > 0) planes &= ~TilePlanes::Statistics;
    const int ts = TiledImage::kTileSize;
    struct Want { int tx, ty; double distance; };
    std::vector<Want> wanted;
    const double cx = rect.x + rect.width / 2.0, cy = rect.y + rect.height / 2.0;
    {
        std::lock_guard lock(m_mutex);
        for (int ty = std::max(0, rect.y / ts); ty < m_design->tilesY(level) && ty * ts < rect.y + rect.height; ++ty)
            for (int tx = std::max(0, rect.x / ts); tx < m_design->tilesX(level) && tx * ts < rect.x + rect.width; ++tx) {
                const auto& have = m_tiles[index(level, tx, ty)];
                if (have && (have->planes & planes) == planes) continue;
                wanted.push_back({tx, ty, std::hypot((tx + 0.5) * ts - cx, (ty + 0.5) * ts - cy)});
            }
    }
    // Nearest the centre of what is shown first: the executor's items are claimed in order.
    std::stable_sort(wanted.begin(), wanted.end(), [](const Want& a, const Want& b) { return a.distance < b.distance; });
    std::atomic<std::size_t> done{0};
    return executor.parallelFor(wanted.size(), [&](std::size_t k) {
        const Want& w = wanted[k];
        unsigned all = planes;
        {
            std::lock_guard lock(m_mutex);
            if (const auto& have = m_tiles[index(level, w.tx, w.ty)]) all |= have->planes; // keep what it had
        }
        std::shared_ptr<PreviewTile> tile = compute(level, w.tx, w.ty, all);
        {
            std::lock_guard lock(m_mutex);
            auto& slot = m_tiles[index(level, w.tx, w.ty)];
            if (slot && (slot->planes & ~tile->planes)) {
                // Another render gave the tile planes meanwhile (the statistics while the view
                // asked for the heat map): the same pixels' planes, kept with the new ones.
                if (!(tile->planes & TilePlanes::Predicted) && (slot->planes & TilePlanes::Predicted)) tile->predicted = slot->predicted;
                if (!(tile->planes & TilePlanes::DeltaE) && (slot->planes & TilePlanes::DeltaE)) tile->deltaE00 = slot->deltaE00;
                if (!(tile->planes & TilePlanes::Gamut) && (slot->planes & TilePlanes::Gamut)) tile->outOfGamut = slot->outOfGamut;
                if (!(tile->planes & TilePlanes::Statistics) && (slot->planes & TilePlanes::Statistics)) {
                    tile->stats = slot->stats;
                    tile->outOfGamutPixels = slot->outOfGamutPixels;
                }
                tile->planes |= slot->planes;
            }
            if (!slot || (slot->planes & tile->planes) != tile->planes) slot = std::move(tile);
        }
        run.report(double(++done) / double(wanted.size()));
    }, run);
}

bool TiledPreview::renderAll(unsigned planes, Executor& executor, const RunControl& run) {
    for (int l = 0; l < m_design->levels(); ++l) {
        const RunControl part = run.part(double(l) / m_design->levels(), double(l + 1) / m_design->levels());
        if (!render(l, {0, 0, m_design->width(l), m_design->height(l)}, planes, executor, part)) return false;
    }
    return true;
}

std::shared_ptr<const PreviewTile> TiledPreview::tile(int level, int tx, int ty, unsigned planes) const {
    std::lock_guard lock(m_mutex);
    const auto& t = m_tiles[index(level, tx, ty)];
    return t && (t->planes & planes) == planes ? t : nullptr;
}

bool TiledPreview::complete(int level, const PixelRect& rect, unsigned planes) const {
    const int ts = TiledImage::kTileSize;
    std::lock_guard lock(m_mutex);
    for (int ty = std::max(0, rect.y / ts); ty < m_design->tilesY(level) && ty * ts < rect.y + rect.height; ++ty)
        for (int tx = std::max(0, rect.x / ts); tx < m_design->tilesX(level) && tx * ts < rect.x + rect.width; ++tx) {
            const auto& t = m_tiles[index(level, tx, ty)];
            if (!t || (t->planes & planes) != planes) return false;
        }
    return true;
}

PreviewStats TiledPreview::statistics() const {
    // Merged in tile order: the same sums whichever thread finished first.
    PreviewStats s;
    std::lock_guard lock(m_mutex);
    const std::size_t level0 = m_offsets.size() > 1 ? m_offsets[1] : m_tiles.size();
    for (std::size_t i = 0; i < level0; ++i)
        if (m_tiles[i] && (m_tiles[i]->planes & TilePlanes::Statistics)) s.merge(m_tiles[i]->stats);
    return s;
}

std::size_t TiledPreview::outOfGamutPixels() const {
    std::size_t n = 0;
    std::lock_guard lock(m_mutex);
    const std::size_t level0 = m_offsets.size() > 1 ? m_offsets[1] : m_tiles.size();
    for (std::size_t i = 0; i < level0; ++i)
        if (m_tiles[i] && (m_tiles[i]->planes & TilePlanes::Statistics)) n += m_tiles[i]->outOfGamutPixels;
    return n;
}

bool TiledPreview::statisticsComplete() const { return complete(0, {0, 0, m_design->width(), m_design->height()}, TilePlanes::Statistics); }

PreviewImages TiledPreview::region(int level, const PixelRect& rect, unsigned planes, Executor& executor) {
    render(level, rect, planes, executor);
    PreviewImages out = PreviewImages::allocate(rect.width, rect.height);
    const int ts = TiledImage::kTileSize;
    for (int ty = std::max(0, rect.y / ts); ty < m_design->tilesY(level) && ty * ts < rect.y + rect.height; ++ty)
        for (int tx = std::max(0, rect.x / ts); tx < m_design->tilesX(level) && tx * ts < rect.x + rect.width; ++tx) {
            const auto t = tile(level, tx, ty, planes & ~TilePlanes::Statistics);
            if (!t) continue;
            const PixelRect& r = t->rect;
            for (int y = std::max(r.y, rect.y); y < std::min(r.y + r.height, rect.y + rect.height); ++y)
                for (int x = std::max(r.x, rect.x); x < std::min(r.x + r.width, rect.x + rect.width); ++x) {
                    const std::size_t s = std::size_t(y - r.y) * std::size_t(r.width) + std::size_t(x - r.x);
                    const std::size_t d = std::size_t(y - rect.y) * std::size_t(rect.width) + std::size_t(x - rect.x);
                    if (!t->predicted.empty())
                        for (int c = 0; c < 4; ++c) out.predicted.rgba[d * 4 + c] = t->predicted[s * 4 + c] * (1.f / 255.f);
                    if (!t->deltaE00.empty()) out.deltaE00[d] = t->deltaE00[s];
                    if (!t->outOfGamut.empty()) out.outOfGamut[d] = t->outOfGamut[s];
                }
        }
    return out;
}

std::size_t TiledPreview::bytes() const {
    std::lock_guard lock(m_mutex);
    std::size_t n = 0;
    for (const auto& t : m_tiles)
        if (t) n += t->predicted.size() + t->deltaE00.size() * sizeof(float) + t->outOfGamut.size();
    return n;
}

} // namespace skinscreen
