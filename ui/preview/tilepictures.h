#pragma once
// What the studio's canvas draws of a design at real artwork sizes: the design and, once a table
// is baked, its prediction, its out-of-gamut overlay and its ΔE00 heat map, all from the tiles of
// core's preview engine (TiledImage, TiledPreview) and never as a full-size image. The canvas
// says what it shows (ViewTiles::want); one worker on the studio's pool makes the tiles missing
// there (the LUT applied at the view's level, nearest its centre first) with their monitor
// transform, and then, for the final preview, the statistics of every level-0 tile in the
// background, a few tiles at a time so that a new view is served between them. tilesReady()
// asks the canvas to repaint; firstViewReady() says the view first asked for is whole.
//
//   auto pics = TilePictures::create(design, ctx, /*statistics*/ true, view);
//   connect(pics.get(), &TilePictures::statisticsReady, …);
//   m_view->setPrediction(pics->picture(Kind::Predicted), pics->picture(Kind::Overlay), pics->picture(Kind::Heat));

#include "compareview.h"

#include <skinscreen/common/runcontrol.h>
#include <skinscreen/preview/tiledpreview.h>

#include <QFuture>
#include <QImage>
#include <QObject>

#include <array>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace skinscreen::ui {

/// The out-of-gamut overlay's hatching, in place: the pixels `outOfGamut` marks (row-major,
/// `image`'s size) made magenta on every other 4-pixel diagonal band, counted from (x0, y0), where
/// `image` sits in its level. One pattern for tiles and whole images alike.
void hatchOutOfGamut(QImage& image, const std::uint8_t* outOfGamut, int x0 = 0, int y0 = 0);

class TilePictures : public QObject, public std::enable_shared_from_this<TilePictures> {
    Q_OBJECT
public:
    enum class Kind { Design, Predicted, Overlay, Heat };
    /// What a view shows: `rect` of the design (level 0's pixels) at `scale` screen pixels per
    /// design pixel, in `kind`.
    struct View {
        Kind kind = Kind::Predicted;
        double scale = 1.0;
        QRectF rect;
    };

    /// The pictures of `design` (the design alone when `ctx` is null; else its prediction through
    /// the baked `ctx`), the worker started for `first`. Deleted on its own thread (deleteLater)
    /// when the last holder lets go; the worker is stopped first.
    static std::shared_ptr<TilePictures> create(std::shared_ptr<const TiledImage> design,
                                                std::shared_ptr<const PreviewContext> ctx, bool statistics,
                                                const View& first);
    ~TilePictures() override;

    ViewImage picture(Kind kind);
    const TiledImage& design() const { return *m_design; }
    std::shared_ptr<const PreviewContext> context() const { return m_ctx; }

    /// The canvas shows `view` (GUI thread; cheap when nothing is missing there).
    void want(const View& view);
    /// The view the canvas last said it shows (or the first).
    View lastView() const;

    bool statisticsComplete() const;
    PreviewStats statistics() const;
    /// Of the design's pixels, how many cannot show on this skin (complete with the statistics).
    std::size_t outOfGamutPixels() const;

    /// The whole of level 0, computing what is missing (on the calling thread and the pool): for
    /// File ▸ Export ▸ Preview and the tests; the float planes of the prediction.
    PreviewImages output() const;
    /// The whole of level 0 of `kind` as the screen shows it (tests, exports).
    QImage assemble(Kind kind) const;

    /// Stops the worker (at its next tile) and waits for it.
    void stop();
    /// No more statistics (the pictures still serve the canvas).
    void stopStatistics();
    /// Paused, the worker makes no tile (it stops within the tile it is making) and the canvas
    /// draws what is made, coarser tiles where one is missing: a skin's new look is being baked
    /// and the old look's tiles would take half its CPU (a zoom after the change asked for
    /// dozens). Resumed, what the canvas asked for meanwhile is made.
    void setPaused(bool paused);

signals:
    /// Some tiles of what the view shows were made: repaint.
    void tilesReady();
    /// The first view asked for is whole (every tile of it made at its level).
    void firstViewReady();
    /// Every level-0 tile's statistics are in (the final preview's numbers).
    void statisticsReady();
    /// How far the statistics are, 0–1000.
    void statisticsProgress(int permille);

private:
    TilePictures(std::shared_ptr<const TiledImage> design, std::shared_ptr<const PreviewContext> ctx, bool statistics);
    class Facade;
    struct Request {
        View view;
        int level = 0;
        PixelRect rect; // in that level's pixels
    };
    Request requestFor(const View& view) const;
    bool ready(const Request& r) const; // every tile of it has its display tile
    void startWorker();
    void work(const RunControl& run);
    bool serve(const Request& r, const RunControl& run);
    QImage makeDisplayTile(Kind kind, int level, int tx, int ty) const;
    std::size_t index(int level, int tx, int ty) const;
    static unsigned planesFor(Kind kind);

    std::shared_ptr<const TiledImage> m_design;
    std::shared_ptr<const PreviewContext> m_ctx;
    std::shared_ptr<TiledPreview> m_preview; // null for the design alone
    bool m_statistics = false;
    std::vector<std::size_t> m_offsets;

    mutable std::mutex m_mutex; // guards what follows
    std::array<std::vector<QImage>, 4> m_display; // per kind, per tile of every level
    std::optional<Request> m_pending;
    View m_lastView;
    bool m_running = false;
    std::atomic<bool> m_paused{false};
    bool m_firstViewSent = false;
    bool m_statisticsSent = false;
    int m_nextStatisticsRow = 0; // of level 0's tiles
    RunControl m_run;
    QFuture<void> m_worker;
};

} // namespace skinscreen::ui
