#pragma once
// Schedules the studio's preview for the document: the design as the document holds it, in tiles
// with its pyramid (core TiledImage, at the design's own depth), a quick 17³ look (for a skin whose
// gamut is not known yet a sketch on 13³, kSketchLutSize), then the 33³ (or 65³) table refined for
// the design, all on the studio's pool. What the canvas shows is made from tiles
// (TilePictures): the LUT applied for the level and the part the view shows, then, for the final
// table, every level-0 tile's statistics in the background. It listens to the document, cancels
// stale work at its next slice, keeps the per-skin gamut cache and the contexts, and hands the
// pictures to whoever shows them. Nothing here blocks the GUI thread, and no full-size image of
// the prediction is held.

#include "compareview.h"
#include "displaycolour.h"
#include "previewtask.h"
#include "tilepictures.h"

#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QImage>
#include <QObject>

#include <array>
#include <map>
#include <memory>
#include <tuple>
#include <vector>

namespace skinscreen::ui {

class StudioDocument;

class PreviewController : public QObject {
    Q_OBJECT
public:
    explicit PreviewController(StudioDocument* document, QObject* parent = nullptr);
    ~PreviewController() override;

    /// True until the shown full-resolution prediction matches the document.
    bool isRunning() const { return m_shownGeneration != m_generation; }
    /// The full-size preview's settings and table (refined for the design last previewed).
    std::shared_ptr<const PreviewContext> context() const { return m_ctx; }
    /// Whether context()'s table is baked (it can be exported).
    bool isBaked() const { return m_ctx && m_ctxBaked; }
    /// The shown prediction, its overlay and heat map as whole images the screen's way (made
    /// from the tiles when asked: for tests and exports; null before the first final preview).
    QImage predictedImage() const;
    QImage heatMapImage() const;
    QImage outOfGamutImage() const;
    /// The final preview's float planes, made from its tiles when asked (File ▸ Export ▸
    /// Preview, on the pool; tests), or null.
    std::shared_ptr<const PreviewImages> lastOutput() const;
    /// The final preview's pictures (its tiles), or null.
    std::shared_ptr<TilePictures> finalPictures() const { return m_finalPictures; }
    const PreviewStats& lastStats() const { return m_lastStats; }
    int proxyPreviewsShown() const { return m_proxyShown; }

    /// Stops the running work; a pending change is dropped too.
    void cancel();
    /// Computes and shows the preview again for what the document says (the monitor changed;
    /// the tables are reused).
    void redraw() { schedule(); }
    /// Waits for the pool's work to stop (window close).
    void shutdown();
    /// A view-sized proxy of a design (of the rows decoded so far while a file opens, or of a
    /// large design while it is being tiled): its look through the table now baked for the skin,
    /// shown as a first look (imagesReady, not final) when it is ready; the latest proxy wins, and
    /// none is shown once the design has changed.
    void previewProxy(std::shared_ptr<const Image> proxy);

signals:
    /// A first look or the final table's pictures: predicted, out-of-gamut overlay, heat map
    /// (tiles, made for what the view shows; `final`: the full table's, whose statistics follow).
    void imagesReady(const ViewImage& predicted, const ViewImage& overlay, const ViewImage& heat, bool final);
    /// The design itself in tiles (for the canvas's design pane).
    void designPictureReady(const ViewImage& design);
    /// The skin's (and the white sheet's) gamut is known for the current settings.
    void gamutsReady(std::shared_ptr<const GamutDescriptor> skin, const QString& skinName,
                     std::shared_ptr<const GamutDescriptor> white);
    void busyChanged(bool busy);
    void progressRange(int minimum, int maximum);
    void progressValue(int value);
    /// What the status line says (in words for people).
    void statusText(const QString& text);
    void finished();

private:
    enum class Stage { Idle, QuickBake, QuickLook, FullBake, ProxyLook, FullLook, Statistics };
    struct Key {
        QString substrateId;
        quint64 substrateRevision = 0;
        MappingStrategy strategy = MappingStrategy::Direct;
        quint64 deviceVersion = 0;
        int lutSize = 33;
        bool operator==(const Key&) const = default;
        bool operator<(const Key& o) const {
            return std::tie(substrateId, substrateRevision, strategy, deviceVersion, lutSize) <
                   std::tie(o.substrateId, o.substrateRevision, o.strategy, o.deviceVersion, o.lutSize);
        }
    };

    void onDesignChanged();
    void schedule();
    void startJob();
    void startRefocus();
    void startLook(std::shared_ptr<const PreviewContext> ctx, Stage stage);
    void adoptDesign();
    void onBakeFinished();
    void onFirstView(TilePictures* pictures);
    void onStatistics(TilePictures* pictures);
    void stopLooks();
    void adoptQuickTable();
    void prewarm();
    void rememberQuickTable(const Key& key, std::shared_ptr<PreviewContext> ctx);
    void adoptGamuts(const PreviewContext& ctx); // kept for the next contexts, shown in the gamut panel
    void stopped();
    bool busy() const;
    Key currentKey() const;
    TilePictures::View currentView() const;

    StudioDocument* m_doc;
    std::shared_ptr<const TiledImage> m_design; // the document's, in tiles at its own depth
    std::shared_ptr<const TiledImage> m_tiled;  // the design the pictures are of
    bool m_large = false;  // a first look at a new design through the last table (large designs)
    int m_focusLevel = 0;  // the level the quick tables are refined for (a coarse one for large designs)
    std::shared_ptr<TilePictures> m_designPictures;
    std::shared_ptr<TilePictures> m_look;          // the pictures being made (their first view)
    std::shared_ptr<TilePictures> m_shownPictures; // the pictures the canvas was last given
    std::shared_ptr<TilePictures> m_finalPictures; // the last full table's, once its statistics are in
    quint64 m_substrateRevision = 0; // bumped when the user's skins change
    std::shared_ptr<PreviewContext> m_ctx, m_quickCtx;
    Key m_ctxKey;
    bool m_ctxBaked = false;
    Stage m_stage = Stage::Idle;
    // Gamut descriptors by (device version, skin id, skin revision), shared by every strategy.
    std::map<std::tuple<quint64, QString, quint64>, std::shared_ptr<const GamutDescriptor>> m_gamutCache;
    std::shared_ptr<const GamutDescriptor> m_whiteGamut;
    quint64 m_whiteDevice = ~quint64(0);
    BackgroundTask<bool> m_bake; // true when it ran to the end
    QFutureWatcher<bool> m_bakeWatcher;
    quint64 m_generation = 0;      // bumped on every change that needs a new preview
    quint64 m_shownGeneration = 0; // the generation the shown full preview was computed for
    quint64 m_jobGeneration = 0;   // the generation the running (or last) work computes
    PreviewStats m_lastStats;
    int m_proxyShown = 0;
    // The look of a proxy (the rows of a design still decoding): one at a time, the latest next.
    BackgroundTask<std::array<ViewImage, 3>> m_proxyLook;
    std::shared_ptr<const Image> m_nextProxy;
    quint64 m_designSerial = 0; // bumped when the document's design changes: a proxy's late look is dropped
    // Quick (17³) tables of the skins, by key (lutSize 17; a sketch is never kept): the one a skin change finds here is
    // shown at once. The skins visited, and the current one's neighbours in the list, baked in
    // the background while the studio is idle.
    std::map<Key, std::shared_ptr<PreviewContext>> m_quickTables;
    std::vector<Key> m_quickOrder; // oldest first
    BackgroundTask<bool> m_prewarm;
    bool m_sketch = false; // the quick table is a sketch: the skin's gamut was not known
};

/// The studio's name for a strategy, translated.
QString strategyDisplayName(MappingStrategy strategy);

} // namespace skinscreen::ui
