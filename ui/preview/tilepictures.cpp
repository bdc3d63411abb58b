#include "tilepictures.h"

#include "displaycolour.h"
#include "previewtask.h"
#include "studiopool.h"

#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>

namespace skinscreen::ui {

// One kind of the pictures as the canvas reads it. It holds the pictures alive (the canvas may
// keep showing them after the controller has moved on to newer ones).
class TilePictures::Facade : public ViewTiles {
public:
    Facade(std::shared_ptr<TilePictures> owner, Kind kind) : m_owner(std::move(owner)), m_kind(kind) {}
    int levels() const override { return m_owner->m_design->levels(); }
    QSize levelSize(int level) const override { return {m_owner->m_design->width(level), m_owner->m_design->height(level)}; }
    int levelForScale(double scale) const override { return m_owner->m_design->levelForScale(scale); }
    QImage tile(int level, int tx, int ty) const override {
        std::lock_guard lock(m_owner->m_mutex);
        return m_owner->m_display[std::size_t(m_kind)][m_owner->index(level, tx, ty)];
    }
    void want(double scale, const QRectF& rect) const override { m_owner->want({m_kind, scale, rect}); }

private:
    std::shared_ptr<TilePictures> m_owner;
    Kind m_kind;
};

std::shared_ptr<TilePictures> TilePictures::create(std::shared_ptr<const TiledImage> design, std::shared_ptr<const PreviewContext> ctx,
                                                   bool statistics, const View& first) {
    // deleteLater: the last holder may let go inside a paint or a queued call of its own.
    std::shared_ptr<TilePictures> p(new TilePictures(std::move(design), std::move(ctx), statistics),
                                    [](TilePictures* t) { t->deleteLater(); });
    p->m_lastView = first;
    p->want(first);
    return p;
}

TilePictures::TilePictures(std::shared_ptr<const TiledImage> design, std::shared_ptr<const PreviewContext> ctx, bool statistics)
    : m_design(std::move(design)), m_ctx(std::move(ctx)), m_statistics(statistics && m_ctx) {
    if (m_ctx) m_preview = std::make_shared<TiledPreview>(m_ctx, m_design);
    std::size_t n = 0;
    for (int l = 0; l < m_design->levels(); ++l) {
        m_offsets.push_back(n);
        n += std::size_t(m_design->tilesX(l)) * std::size_t(m_design->tilesY(l));
    }
    for (auto& d : m_display) d.resize(n);
}

TilePictures::~TilePictures() { stop(); }

void TilePictures::stop() {
    m_run.cancel();
    QFuture<void> worker;
    {
        std::lock_guard lock(m_mutex);
        worker = m_worker;
    }
    worker.waitForFinished();
}

void TilePictures::setPaused(bool paused) {
    std::lock_guard lock(m_mutex);
    m_paused = paused;
    const bool statisticsLeft = m_statistics && m_nextStatisticsRow < m_design->tilesY(0);
    if (!paused && (m_pending || statisticsLeft)) startWorker();
}

void TilePictures::stopStatistics() {
    std::lock_guard lock(m_mutex);
    m_statistics = false;
}

std::size_t TilePictures::index(int level, int tx, int ty) const {
    return m_offsets[std::size_t(level)] + std::size_t(ty) * std::size_t(m_design->tilesX(level)) + std::size_t(tx);
}

unsigned TilePictures::planesFor(Kind kind) {
    switch (kind) {
    case Kind::Design: return 0;
    case Kind::Predicted: return TilePlanes::Predicted;
    case Kind::Overlay: return TilePlanes::Predicted | TilePlanes::Gamut;
    case Kind::Heat: return TilePlanes::DeltaE;
    }
    return TilePlanes::Predicted;
}

ViewImage TilePictures::picture(Kind kind) {
    if (kind != Kind::Design && !m_preview) return {};
    return ViewImage::ofTiles(std::make_shared<Facade>(shared_from_this(), kind));
}

TilePictures::Request TilePictures::requestFor(const View& view) const {
    Request r;
    r.view = view;
    r.level = m_design->levelForScale(view.scale);
    const double fx = double(m_design->width(r.level)) / m_design->width(), fy = double(m_design->height(r.level)) / m_design->height();
    const QRectF wanted = view.rect.isValid() ? view.rect : QRectF(0, 0, m_design->width(), m_design->height());
    const int x0 = std::clamp(int(std::floor(wanted.left() * fx)), 0, m_design->width(r.level));
    const int y0 = std::clamp(int(std::floor(wanted.top() * fy)), 0, m_design->height(r.level));
    const int x1 = std::clamp(int(std::ceil(wanted.right() * fx)), 0, m_design->width(r.level));
    const int y1 = std::clamp(int(std::ceil(wanted.bottom() * fy)), 0, m_design->height(r.level));
    r.rect = {x0, y0, x1 - x0, y1 - y0};
    return r;
}

bool TilePictures::ready(const Request& r) const {
    const int ts = TiledImage::kTileSize;
    const auto& shown = m_display[std::size_t(r.view.kind)];
    const int top = m_design->levels() - 1;
    for (int t = 0; t < m_design->tilesX(top) * m_design->tilesY(top); ++t)
        if (shown[m_offsets[std::size_t(top)] + std::size_t(t)].isNull()) return false;
    for (int ty = r.rect.y / ts; ty * ts < r.rect.y + r.rect.height; ++ty)
        for (int tx = r.rect.x / ts; tx * ts < r.rect.x + r.rect.width; ++tx)
            if (shown[index(r.level, tx, ty)].isNull()) return false;
    return true;
}

void TilePictures::want(const View& view) {
    const Request r = requestFor(view);
    std::lock_guard lock(m_mutex);
    m_lastView = view;
    if (r.rect.empty() || ready(r)) return;
    m_pending = r;
    startWorker();
}

TilePictures::View TilePictures::lastView() const {
    std::lock_guard lock(m_mutex);
    return m_lastView;
}

void TilePictures::startWorker() { // under m_mutex
    if (m_running || m_run.cancelled() || m_paused) return;
    m_running = true;
    // `this` outlives the worker: the destructor stops it and waits.
    m_worker = QtConcurrent::run(studioPool(), [this] {
        yieldToTheGuiThread();
        work(m_run);
    });
}

void TilePictures::work(const RunControl& run) {
    const int ts = TiledImage::kTileSize;
    for (;;) {
        std::optional<Request> r;
        {
            std::lock_guard lock(m_mutex);
            if (m_paused) { // setPaused(false) starts it again
                m_running = false;
                return;
            }
            r = std::exchange(m_pending, std::nullopt);
            const bool statisticsLeft = m_statistics && m_nextStatisticsRow < m_design->tilesY(0);
            if (run.cancelled() || (!r && !statisticsLeft)) {
                m_running = false;
                return;
            }
        }
        if (r) { // what the view shows comes first
            if (!serve(*r, run)) continue; // cancelled: the loop's check ends it
            QMetaObject::invokeMethod(this, &TilePictures::tilesReady, Qt::QueuedConnection);
            std::lock_guard lock(m_mutex);
            if (!std::exchange(m_firstViewSent, true)) QMetaObject::invokeMethod(this, &TilePictures::firstViewReady, Qt::QueuedConnection);
            continue;
        }
        // Then the statistics, a row of level-0 tiles at a time (a new view waits at most for one).
        const int row = m_nextStatisticsRow;
        if (!m_preview->render(0, {0, row * ts, m_design->width(), ts}, TilePlanes::Statistics, studioExecutor(), run)) continue;
        std::lock_guard lock(m_mutex);
        m_nextStatisticsRow = row + 1;
        const int permille = int(1000.0 * m_nextStatisticsRow / m_design->tilesY(0));
        QMetaObject::invokeMethod(this, [this, permille] { emit statisticsProgress(permille); }, Qt::QueuedConnection);
        if (m_nextStatisticsRow == m_design->tilesY(0) && !std::exchange(m_statisticsSent, true))
            QMetaObject::invokeMethod(this, &TilePictures::statisticsReady, Qt::QueuedConnection);
    }
}

bool TilePictures::serve(const Request& r, const RunControl& run) {
    // The coarsest level whole first (the canvas draws from it wherever a tile is still missing),
    // then the view's tiles nearest its centre first, each made for the screen as soon as it is
    // predicted, the canvas told every few tiles.
    const int top = m_design->levels() - 1;
    const int ts = TiledImage::kTileSize;
    const unsigned planes = planesFor(r.view.kind);
    struct Wanted { int level, tx, ty; double distance; };
    std::vector<Wanted> wanted;
    {
        std::lock_guard lock(m_mutex);
        const auto& shown = m_display[std::size_t(r.view.kind)];
        for (int ty = 0; ty < m_design->tilesY(top); ++ty)
            for (int tx = 0; tx < m_design->tilesX(top); ++tx)
                if (shown[index(top, tx, ty)].isNull()) wanted.push_back({top, tx, ty, -1});
        const double cx = r.rect.x + r.rect.width / 2.0, cy = r.rect.y + r.rect.height / 2.0;
        if (r.level != top)
            for (int ty = r.rect.y / ts; ty * ts < r.rect.y + r.rect.height; ++ty)
                for (int tx = r.rect.x / ts; tx * ts < r.rect.x + r.rect.width; ++tx)
                    if (shown[index(r.level, tx, ty)].isNull())
                        wanted.push_back({r.level, tx, ty, std::hypot((tx + 0.5) * ts - cx, (ty + 0.5) * ts - cy)});
    }
    std::stable_sort(wanted.begin(), wanted.end(), [](const Wanted& a, const Wanted& b) { return a.distance < b.distance; });
    std::atomic<int> done{0};
    const bool served = studioExecutor().parallelFor(wanted.size(), [&](std::size_t k) {
        if (m_paused.load(std::memory_order_relaxed)) return; // the rest when resumed
        const Wanted& w = wanted[k];
        if (m_preview && !m_preview->render(w.level, m_design->tileRect(w.level, w.tx, w.ty), planes, studioExecutor(), run)) // one tile: on this thread
            return;
        QImage shown = makeDisplayTile(r.view.kind, w.level, w.tx, w.ty); // with the monitor transform, kept
        if (shown.isNull()) return;
        {
            std::lock_guard lock(m_mutex);
            m_display[std::size_t(r.view.kind)][index(w.level, w.tx, w.ty)] = std::move(shown);
        }
        if (++done % 8 == 0) QMetaObject::invokeMethod(this, &TilePictures::tilesReady, Qt::QueuedConnection);
    }, run);
    if (m_paused) { // what is left of it is asked for again when resumed (unless the canvas asked anew)
        std::lock_guard lock(m_mutex);
        if (!m_pending) m_pending = r;
        return false;
    }
    return served;
}

void hatchOutOfGamut(QImage& image, const std::uint8_t* outOfGamut, int x0, int y0) {
    image = image.convertToFormat(QImage::Format_RGBA8888);
    for (int y = 0; y < image.height(); ++y) {
        uchar* line = image.scanLine(y);
        for (int x = 0; x < image.width(); ++x)
            if (outOfGamut[std::size_t(y) * std::size_t(image.width()) + std::size_t(x)] && ((x0 + x + y0 + y) / 4) % 2 == 0) {
                line[x * 4 + 0] = 255;
                line[x * 4 + 1] = 0;
                line[x * 4 + 2] = 255;
            }
    }
}

namespace {

// The tile's 8-bit sRGB prediction as a QImage over the tile's own bytes (no copy: the image
// keeps the tile).
QImage predictedImage(const std::shared_ptr<const PreviewTile>& tile) {
    auto* keep = new std::shared_ptr<const PreviewTile>(tile);
    return QImage(tile->predicted.data(), tile->rect.width, tile->rect.height, tile->rect.width * 4, QImage::Format_RGBA8888,
                  [](void* p) { delete static_cast<std::shared_ptr<const PreviewTile>*>(p); }, keep);
}

} // namespace

QImage TilePictures::makeDisplayTile(Kind kind, int level, int tx, int ty) const {
    switch (kind) {
    case Kind::Design: return toDisplayImage(m_design->tileImage(level, tx, ty));
    case Kind::Predicted: {
        const auto tile = m_preview->tile(level, tx, ty, TilePlanes::Predicted);
        return tile ? toDisplay(predictedImage(tile)) : QImage();
    }
    case Kind::Overlay: {
        // The prediction with the colours that cannot show hatched (magenta, every other 4-pixel
        // diagonal band of the level's pixels), as the whole-image overlay was.
        const auto tile = m_preview->tile(level, tx, ty, TilePlanes::Predicted | TilePlanes::Gamut);
        if (!tile) return {};
        QImage out = toDisplay(predictedImage(tile)).convertToFormat(QImage::Format_RGBA8888);
        hatchOutOfGamut(out, tile->outOfGamut.data(), tile->rect.x, tile->rect.y);
        return out;
    }
    case Kind::Heat: {
        const auto tile = m_preview->tile(level, tx, ty, TilePlanes::DeltaE);
        if (!tile) return {};
        const Image design = m_design->tileImage(level, tx, ty); // its alpha says where ink is
        return toDisplayImage(heatMapRows(tile->deltaE00, design, 0, design.height));
    }
    }
    return {};
}

bool TilePictures::statisticsComplete() const { return m_preview && m_preview->statisticsComplete(); }

PreviewStats TilePictures::statistics() const { return m_preview ? m_preview->statistics() : PreviewStats{}; }

std::size_t TilePictures::outOfGamutPixels() const { return m_preview ? m_preview->outOfGamutPixels() : 0; }

PreviewImages TilePictures::output() const {
    if (!m_preview) return {};
    return m_preview->region(0, {0, 0, m_design->width(), m_design->height()},
                             TilePlanes::Predicted | TilePlanes::DeltaE | TilePlanes::Gamut, studioExecutor());
}

QImage TilePictures::assemble(Kind kind) const {
    const int w = m_design->width(), h = m_design->height(), ts = TiledImage::kTileSize;
    if (m_preview) m_preview->render(0, {0, 0, w, h}, planesFor(kind), studioExecutor());
    QImage out(w, h, QImage::Format_RGBA8888);
    out.fill(Qt::transparent);
    for (int ty = 0; ty < m_design->tilesY(0); ++ty)
        for (int tx = 0; tx < m_design->tilesX(0); ++tx) {
            QImage t;
            {
                std::lock_guard lock(m_mutex);
                t = m_display[std::size_t(kind)][index(0, tx, ty)];
            }
            if (t.isNull()) t = makeDisplayTile(kind, 0, tx, ty);
            t = t.convertToFormat(QImage::Format_RGBA8888);
            for (int y = 0; y < t.height(); ++y)
                std::memcpy(out.scanLine(ty * ts + y) + std::size_t(tx) * ts * 4, t.constScanLine(y), std::size_t(t.width()) * 4);
        }
    return out;
}

} // namespace skinscreen::ui
