#include "previewcontroller.h"
#include "displaycolour.h"

#include "studiodocument.h"
#include "substratelistmodel.h"
#include "taskwatcher.h"

#include <QLocale>
#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace skinscreen::ui {

QString strategyDisplayName(MappingStrategy s) {
    switch (s) {
    case MappingStrategy::Direct: return QCoreApplication::translate("MainWindow", "Direct");
    case MappingStrategy::Adapted: return QCoreApplication::translate("MainWindow", "White-point adapted");
    case MappingStrategy::Morph: return QCoreApplication::translate("MainWindow", "Substrate morphing");
    case MappingStrategy::Sgck: return QCoreApplication::translate("MainWindow", "SGCK (CIE 156)");
    case MappingStrategy::Hpminde: return QCoreApplication::translate("MainWindow", "HPMINDE (CIE 156)");
    case MappingStrategy::None: return QCoreApplication::translate("MainWindow", "No mapping (separation only)");
    }
    return {};
}

PreviewController::PreviewController(StudioDocument* document, QObject* parent) : QObject(parent), m_doc(document) {
    connect(&m_bakeWatcher, &QFutureWatcherBase::progressRangeChanged, this, &PreviewController::progressRange);
    connect(&m_bakeWatcher, &QFutureWatcherBase::progressValueChanged, this, &PreviewController::progressValue);
    connect(&m_bakeWatcher, &QFutureWatcherBase::finished, this, &PreviewController::onBakeFinished);
    // The design as recoloured (Recolour panel) is what the preview shows.
    connect(document, &StudioDocument::effectiveDesignChanged, this, &PreviewController::onDesignChanged);
    connect(document, &StudioDocument::userSubstratesChanged, this, [this] { ++m_substrateRevision; });
    for (auto signal : {&StudioDocument::substrateChanged, &StudioDocument::strategyChanged, &StudioDocument::deviceChanged,
                        &StudioDocument::lutSizeChanged})
        connect(document, signal, this, &PreviewController::schedule);
    onDesignChanged();
}

PreviewController::~PreviewController() { shutdown(); }

void PreviewController::shutdown() {
    m_jobGeneration = m_generation;
    m_proxyLook.cancel();
    m_proxyLook.waitForFinished();
    m_prewarm.cancel();
    m_prewarm.waitForFinished();
    m_bake.cancel();
    m_bake.waitForFinished();
    for (const auto& p : {m_look, m_shownPictures, m_finalPictures, m_designPictures})
        if (p) p->stop();
}

namespace {
constexpr std::size_t kProxyFromPixels = 1'500'000;
constexpr std::size_t kQuickTables = 8; // quick tables kept (about 11 MB each)
} // namespace

void PreviewController::onDesignChanged() {
    m_design = m_doc->effectiveDesign();
    ++m_designSerial; // the look of a proxy of the rows decoded so far, if one is running, is not shown
    m_nextProxy.reset();
    schedule();
}

namespace {

// The prediction of a small image as the canvas shows it: predicted, out-of-gamut overlay, heat map.
std::array<ViewImage, 3> lookOf(const PreviewContext& ctx, const Image& design, const RunControl& run) {
    PreviewImages out;
    applyPreviewLut(ctx, design, out, studioExecutor(), run);
    if (run.cancelled()) return {};
    QImage predicted = toDisplayImage(out.predicted);
    QImage overlay = predicted;
    hatchOutOfGamut(overlay, out.outOfGamut.data());
    return {ViewImage{std::move(predicted), {}, {}}, ViewImage{std::move(overlay), {}, {}},
            ViewImage{toDisplayImage(heatMapImage(out, design)), {}, {}}};
}

} // namespace

void PreviewController::previewProxy(std::shared_ptr<const Image> proxy) {
    // The table of the skin now chosen: the full one if baked, else the quick one once baked.
    const std::shared_ptr<const PreviewContext> ctx = m_ctxBaked && m_ctxKey == currentKey() ? m_ctx : nullptr;
    if (!ctx || !proxy) return; // nothing baked yet: the design's own tiles come soon after it opens
    if (m_proxyLook.isRunning()) {
        m_nextProxy = std::move(proxy);
        return;
    }
    m_proxyLook = BackgroundTask<std::array<ViewImage, 3>>::start(
        [ctx, proxy](const RunControl& run) { return lookOf(*ctx, *proxy, run); });
    whenFinished(this, m_proxyLook, [this, serial = m_designSerial](std::array<ViewImage, 3> look) {
        if (serial != m_designSerial) return; // the design opened (or another came) meanwhile
        if (!look[0].isNull()) {
            ++m_proxyShown;
            emit imagesReady(look[0], look[1], look[2], false);
        }
        if (auto next = std::exchange(m_nextProxy, nullptr)) previewProxy(std::move(next));
    });
}

bool PreviewController::busy() const {
    // Not the tasks' own state: a task that has finished on the pool while its watcher's
    // finished() is still queued counts as running. Starting a job then would let that stale
    // notification act on the new job's stage (an unbaked table was applied: a crash).
    return m_stage != Stage::Idle;
}

PreviewController::Key PreviewController::currentKey() const {
    return {m_doc->substrateId(), m_substrateRevision, m_doc->strategy(), m_doc->deviceVersion(), m_doc->lutSize()};
}

TilePictures::View PreviewController::currentView() const {
    // What the canvas last showed of a design of this size; else the whole design at about a
    // window's size.
    if (m_shownPictures && m_tiled && m_shownPictures->design().width() == m_tiled->width() &&
        m_shownPictures->design().height() == m_tiled->height())
        return m_shownPictures->lastView();
    TilePictures::View v;
    if (m_tiled) v.scale = std::min(1.0, 1024.0 / std::max(m_tiled->width(), m_tiled->height()));
    return v;
}

void PreviewController::schedule() {
    if (!m_design) return;
    ++m_generation;
    m_prewarm.cancel(); // the artist's change comes first
    switch (m_stage) {
    case Stage::Idle: startJob(); return;
    case Stage::QuickBake:
    case Stage::FullBake: m_bake.cancel(); return; // at its next slice; finished() starts the new work
    case Stage::QuickLook:
    case Stage::ProxyLook:
    case Stage::FullLook:
    case Stage::Statistics:
        stopLooks(); // within a tile
        startJob();
        return;
    }
}

void PreviewController::stopLooks() {
    if (m_look) m_look->stop();
    m_look.reset();
    // The shown pictures still serve the canvas (zoom, pan) until new ones replace them.
    if (m_shownPictures) m_shownPictures->stopStatistics();
}

void PreviewController::startJob() {
    m_jobGeneration = m_generation;
    const Key key = currentKey();
    emit busyChanged(true);
    if (m_tiled != m_design) adoptDesign();
    if (m_ctx && key == m_ctxKey && m_ctxBaked) { // only the design changed
        if (m_large) // a first look through the table as it is, refined for the last design
            startLook(m_ctx, Stage::ProxyLook);
        else if (m_ctx->focusTiles != m_design)
            startRefocus();
        else
            startLook(m_ctx, Stage::FullLook);
        return;
    }
    const Substrate& substrate = m_doc->substrate();
    const Device& device = m_doc->device();
    m_ctx = PreviewContext::create(device, substrate, m_doc->strategy(), m_doc->lutSize());
    m_quickCtx = PreviewContext::create(device, substrate, m_doc->strategy(), 17);
    m_ctx->focusTiles = m_design; // refined where the design's colours are
    m_quickCtx->focusTiles = m_design;
    m_quickCtx->focusLevel = m_focusLevel; // a coarse level's for a large design
    if (auto it = m_gamutCache.find({key.deviceVersion, key.substrateId, key.substrateRevision}); it != m_gamutCache.end())
        m_quickCtx->skinGamut = it->second;
    if (m_whiteGamut && m_whiteDevice == key.deviceVersion) m_quickCtx->whiteGamut = m_whiteGamut;
    m_ctxKey = key;
    m_ctxBaked = false;
    emit statusText(tr("Preparing %1 on %2…").arg(strategyDisplayName(m_doc->strategy()), QString::fromStdString(substrate.name)));
    Key quick = key;
    quick.lutSize = 17;
    if (auto it = m_quickTables.find(quick); it != m_quickTables.end()) { // baked before: the first look at once
        m_quickCtx = it->second;
        adoptQuickTable();
        startLook(m_quickCtx, Stage::QuickLook);
        return;
    }
    // A skin whose gamut is not known yet (0.15-0.25 s to build with its table): a sketch first, from a
    // tenth of its mixtures, then the full table builds the gamut (GamutSamplingOptions::sketch).
    m_sketch = !m_quickCtx->skinGamut;
    if (m_sketch) { // on a coarser grid too (kSketchLutSize): the gamut is most of its time
        auto sketch = PreviewContext::create(device, substrate, m_doc->strategy(), kSketchLutSize);
        sketch->focusTiles = m_design;
        sketch->whiteGamut = m_quickCtx->whiteGamut;
        m_quickCtx = std::move(sketch);
    }
    m_quickCtx->sketch = m_sketch;
    if (m_sketch && m_quickCtx->whiteGamut) m_ctx->whiteGamut = m_quickCtx->whiteGamut;
    m_stage = Stage::QuickBake;
    // The old look stops making tiles while the new one bakes: on two cores its zooms' tiles
    // took half the CPU of the sketch the artist waits for.
    if (m_shownPictures) m_shownPictures->setPaused(true);
    m_bake = startLutBake(m_quickCtx);
    m_bakeWatcher.setFuture(m_bake.future());
}

void PreviewController::adoptGamuts(const PreviewContext& ctx) {
    m_whiteGamut = ctx.whiteGamut;
    m_whiteDevice = m_ctxKey.deviceVersion;
    m_gamutCache[{m_ctxKey.deviceVersion, m_ctxKey.substrateId, m_ctxKey.substrateRevision}] = ctx.pipeline->sharedGamut();
    emit gamutsReady(ctx.pipeline->sharedGamut(), QString::fromStdString(ctx.substrate.name), ctx.whiteGamut);
}

void PreviewController::adoptQuickTable() {
    // Share what the quick bake built with the full one and with later settings.
    m_ctx->pipeline = m_quickCtx->pipeline;
    m_ctx->skinGamut = m_quickCtx->skinGamut;
    m_ctx->whiteGamut = m_quickCtx->whiteGamut;
    Key quick = m_ctxKey;
    quick.lutSize = 17;
    rememberQuickTable(quick, m_quickCtx);
    adoptGamuts(*m_ctx);
}

void PreviewController::rememberQuickTable(const Key& key, std::shared_ptr<PreviewContext> ctx) {
    // The latest few: the skins visited and their neighbours.
    std::erase_if(m_quickOrder, [&](const Key& k) { return k == key; });
    m_quickOrder.push_back(key);
    m_quickTables[key] = std::move(ctx);
    while (m_quickOrder.size() > kQuickTables) {
        m_quickTables.erase(m_quickOrder.front());
        m_quickOrder.erase(m_quickOrder.begin());
    }
}

void PreviewController::prewarm() {
    if (m_stage != Stage::Idle || m_prewarm.isRunning() || !m_design) return;
    // The skins next to the current one in the list (the artist steps through a scale's shades),
    // two each way: each table holds its skin's gamut samples (about 11 MB), so not every skin.
    const SubstrateListModel* skins = m_doc->substrateModel();
    const int current = skins->rowOf(m_doc->substrateId());
    if (current < 0) return;
    for (int step : {0, 1, -1, 2, -2}) { // the current skin's own after a sketch
        const int row = current + step;
        if (row < 0 || row >= skins->rowCount()) continue;
        const Substrate& substrate = skins->substrate(row);
        const Key key{QString::fromStdString(substrate.id), m_substrateRevision, m_doc->strategy(), m_doc->deviceVersion(), 17};
        if (m_quickTables.count(key)) continue;
        auto ctx = PreviewContext::create(m_doc->device(), substrate, m_doc->strategy(), 17);
        ctx->focusTiles = m_design;
        ctx->focusLevel = m_focusLevel;
        if (auto it = m_gamutCache.find({key.deviceVersion, key.substrateId, key.substrateRevision}); it != m_gamutCache.end())
            ctx->skinGamut = it->second;
        if (m_whiteGamut && m_whiteDevice == key.deviceVersion) ctx->whiteGamut = m_whiteGamut;
        m_prewarm = startLutBake(ctx); // nice'd like all the pool's work; cancelled by any change
        whenFinished(this, m_prewarm, [this, ctx, key](bool baked) {
            if (!baked || key.deviceVersion != m_doc->deviceVersion() || key.strategy != m_doc->strategy()) return;
            rememberQuickTable(key, ctx);
            m_gamutCache[{key.deviceVersion, key.substrateId, key.substrateRevision}] = ctx->pipeline->sharedGamut();
            prewarm(); // the next skin, if the studio is still idle
        });
        return;
    }
}

void PreviewController::adoptDesign() {
    // The document keeps the design in tiles at its own depth with its pyramid (tiled where it
    // was opened, on the pool): the pictures read them as they are.
    m_tiled = m_design;
    // A large design's quick table is refined for a coarse level of it (read from its tiles
    // in the bake, on the pool: made whole here it was 12 MB of fresh floats, 27 ms of the GUI
    // thread's page faults at 48 MP).
    m_large = m_tiled->pixelCount() > kProxyFromPixels;
    m_focusLevel = 0;
    if (m_large)
        while (m_focusLevel + 1 < m_tiled->levels() && std::max(m_tiled->width(m_focusLevel), m_tiled->height(m_focusLevel)) > 1024)
            ++m_focusLevel;
    TilePictures::View view = currentView();
    view.kind = TilePictures::Kind::Design;
    if (m_designPictures) m_designPictures->stop();
    m_designPictures = TilePictures::create(m_tiled, nullptr, false, view);
    emit designPictureReady(m_designPictures->picture(TilePictures::Kind::Design));
}

void PreviewController::startRefocus() {
    m_ctx = refocusedContext(*m_ctx, m_design);
    m_stage = Stage::FullBake;
    m_bake = startLutBake(m_ctx);
    m_bakeWatcher.setFuture(m_bake.future());
}

void PreviewController::startLook(std::shared_ptr<const PreviewContext> ctx, Stage stage) {
    m_stage = stage;
    const bool final = stage == Stage::FullLook;
    m_look = TilePictures::create(m_tiled, std::move(ctx), final, currentView());
    TilePictures* pictures = m_look.get();
    connect(pictures, &TilePictures::firstViewReady, this, [this, pictures] { onFirstView(pictures); });
    if (!final) return;
    connect(pictures, &TilePictures::statisticsReady, this, [this, pictures] { onStatistics(pictures); });
    connect(pictures, &TilePictures::statisticsProgress, this, [this, pictures](int permille) {
        if (pictures == m_shownPictures.get() && m_stage == Stage::Statistics) emit progressValue(permille);
    });
}

void PreviewController::stopped() {
    if (m_shownPictures) m_shownPictures->setPaused(false); // the look stays: it serves the canvas again
    emit busyChanged(false);
    m_stage = Stage::Idle;
    m_shownGeneration = m_generation; // the user chose to stop; nothing more is coming
    emit statusText(tr("Preview cancelled."));
}

void PreviewController::onBakeFinished() {
    if (m_jobGeneration != m_generation) {
        startJob();
        return;
    }
    if (m_bake.cancelRequested() || !m_bake.result()) {
        stopped();
        return;
    }
    if (m_stage == Stage::QuickBake) {
        if (!m_sketch) adoptQuickTable(); // a sketch's table and gamuts are for its first look only
        startLook(m_quickCtx, Stage::QuickLook);
        return;
    }
    if (m_sketch) { // the full table built the skin's gamut
        m_sketch = false;
        adoptGamuts(*m_ctx);
    }
    m_ctxBaked = true;
    startLook(m_ctx, Stage::FullLook);
}

void PreviewController::onFirstView(TilePictures* pictures) {
    if (!m_look || pictures != m_look.get()) return; // stopped meanwhile
    m_shownPictures = std::move(m_look);
    const bool final = m_stage == Stage::FullLook;
    emit imagesReady(m_shownPictures->picture(TilePictures::Kind::Predicted), m_shownPictures->picture(TilePictures::Kind::Overlay),
                     m_shownPictures->picture(TilePictures::Kind::Heat), final);
    if (!final) {
        ++m_proxyShown; // a first look: the 17³ table (or the sketch), or the table of the design before
        if (m_stage == Stage::QuickLook) {
            m_stage = Stage::FullBake;
            m_bake = startLutBake(m_ctx);
            m_bakeWatcher.setFuture(m_bake.future());
        } else if (m_ctxBaked && m_ctx->focusTiles != m_design) {
            startRefocus();
        } else {
            startLook(m_ctx, Stage::FullLook);
        }
        return;
    }
    m_stage = Stage::Statistics; // every level-0 tile in the background, then onStatistics
    emit progressRange(0, 1000);
    emit progressValue(0);
}

void PreviewController::onStatistics(TilePictures* pictures) {
    if (m_stage != Stage::Statistics || pictures != m_shownPictures.get()) return;
    m_stage = Stage::Idle;
    m_finalPictures = m_shownPictures;
    m_shownGeneration = m_jobGeneration;
    m_lastStats = pictures->statistics();
    const PreviewStats& stats = m_lastStats;
    const std::size_t oog = pictures->outOfGamutPixels();
    const auto& ctx = *pictures->context();
    emit busyChanged(false);
    emit statusText(tr("%1 on %2: ΔE00 mean %3, std %4, max %5; %6 % of the inked area is outside this skin's gamut")
                        .arg(strategyDisplayName(ctx.strategy), QString::fromStdString(ctx.substrate.name))
                        .arg(QLocale().toString(stats.meanDeltaE00(), 'f', 2))
                        .arg(QLocale().toString(stats.stdDeltaE00(), 'f', 2))
                        .arg(QLocale().toString(stats.maxDeltaE00, 'f', 2))
                        .arg(QLocale().toString(stats.pixels ? 100.0 * double(oog) / double(stats.pixels) : 0.0, 'f', 1)));
    emit finished();
    prewarm();
}

void PreviewController::cancel() {
    m_jobGeneration = m_generation; // a pending change is cancelled too
    m_bake.cancel();
    switch (m_stage) {
    case Stage::QuickLook:
    case Stage::ProxyLook:
    case Stage::FullLook:
    case Stage::Statistics:
        stopLooks();
        stopped();
        break;
    default: break; // a task's finished() says it stopped
    }
}

QImage PreviewController::predictedImage() const {
    return m_finalPictures ? m_finalPictures->assemble(TilePictures::Kind::Predicted) : QImage();
}

QImage PreviewController::heatMapImage() const {
    return m_finalPictures ? m_finalPictures->assemble(TilePictures::Kind::Heat) : QImage();
}

QImage PreviewController::outOfGamutImage() const {
    return m_finalPictures ? m_finalPictures->assemble(TilePictures::Kind::Overlay) : QImage();
}

std::shared_ptr<const PreviewImages> PreviewController::lastOutput() const {
    return m_finalPictures ? std::make_shared<const PreviewImages>(m_finalPictures->output()) : nullptr;
}

} // namespace skinscreen::ui
