#pragma once
// Schedules the studio's preview for the document: a quick 17³ look, then the 33³ (or 65³) table
// refined for the design, then the full-resolution apply (a view-sized proxy first for large
// designs), all on Qt's pool through previewtask. It listens to the document, cancels stale work
// at its next slice, keeps the per-skin gamut cache and the contexts, and hands finished images
// to whoever shows them. Nothing here blocks the GUI thread.

#include "compareview.h"
#include "displaycolour.h"
#include "previewtask.h"

#include <QFutureWatcher>
#include <QImage>
#include <QObject>

#include <map>
#include <memory>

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
    const QImage& predictedImage() const { return m_predictedImage; }
    const QImage& heatMapImage() const { return m_heatImage; }
    const QImage& outOfGamutImage() const { return m_overlayImage; }
    /// The last full-resolution output (float images, out-of-gamut mask, ΔE00 per pixel).
    std::shared_ptr<const PreviewImages> lastOutput() const { return m_lastOutput; }
    const PreviewStats& lastStats() const { return m_lastStats; }
    /// The view-sized proxy of a large design, or null.
    std::shared_ptr<const Image> proxy() const { return m_proxy; }
    int proxyPreviewsShown() const { return m_proxyShown; }

    /// Stops the running work; a pending change is dropped too.
    void cancel();
    /// Computes and shows the preview again for what the document says (the monitor changed;
    /// the tables are reused).
    void redraw() { schedule(); }
    /// Waits for the pool's work to stop (window close).
    void shutdown();

signals:
    /// A first look or the final image: predicted, out-of-gamut overlay, heat map (converted
    /// for display on the pool, with view-sized copies of large images).
    void imagesReady(const ViewImage& predicted, const ViewImage& overlay, const ViewImage& heat, bool final);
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
    enum class Stage { Idle, Proxy, QuickBake, QuickApply, FullBake, ProxyApply, FullApply };
    // An apply's output made ready for display, off the GUI thread.
    struct Display {
        ViewImage predicted, overlay, heat;
        bool final = false;
        quint64 generation = 0;
        std::shared_ptr<const PreviewImages> output;
        PreviewStats stats;
        QString status;
    };
    using ProxyResult = std::pair<std::shared_ptr<const Image>, std::shared_ptr<const Image>>; // (design, its proxy)
    struct Key {
        QString substrateId;
        quint64 substrateRevision = 0;
        MappingStrategy strategy = MappingStrategy::Direct;
        quint64 deviceVersion = 0;
        int lutSize = 33;
        bool operator==(const Key&) const = default;
    };

    void onDesignChanged();
    void schedule();
    void startJob();
    void startRefocus();
    void startApply(std::shared_ptr<PreviewContext> ctx, bool onProxy, Stage stage);
    void onBakeFinished();
    void onApplyFinished();
    void onProxyFinished();
    void onDisplayReady();
    void stopped();
    bool busy() const;
    Key currentKey() const;

    StudioDocument* m_doc;
    std::shared_ptr<const Image> m_design;
    std::shared_ptr<const Image> m_proxy;
    std::shared_ptr<const Image> m_proxyOf; // the design m_proxy was made from
    QFutureWatcher<ProxyResult> m_proxyWatcher;
    QFutureWatcher<Display> m_displayWatcher;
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
    PreviewJob m_job;
    QFutureWatcher<PreviewStats> m_applyWatcher;
    quint64 m_generation = 0;      // bumped on every change that needs a new preview
    quint64 m_shownGeneration = 0; // the generation the shown full preview was computed for
    quint64 m_jobGeneration = 0;   // the generation the running (or last) work computes
    PreviewStats m_lastStats;
    std::shared_ptr<const PreviewImages> m_lastOutput;
    QImage m_predictedImage, m_heatImage, m_overlayImage;
    int m_proxyShown = 0;
};

/// The studio's name for a strategy, translated.
QString strategyDisplayName(MappingStrategy strategy);

} // namespace skinscreen::ui
