#include "previewcontroller.h"
#include "displaycolour.h"

#include "studiodocument.h"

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

namespace {

QImage overlayImage(const QImage& predicted, const PreviewImages& images) {
    QImage out = predicted.convertToFormat(QImage::Format_RGBA8888);
    for (int y = 0; y < out.height(); ++y) {
        uchar* line = out.scanLine(y);
        for (int x = 0; x < out.width(); ++x)
            if (images.outOfGamut[static_cast<std::size_t>(y) * out.width() + x] && ((x + y) / 4) % 2 == 0) {
                line[x * 4 + 0] = 255;
                line[x * 4 + 1] = 0;
                line[x * 4 + 2] = 255;
            }
    }
    return out;
}

} // namespace

PreviewController::PreviewController(StudioDocument* document, QObject* parent) : QObject(parent), m_doc(document) {
    for (auto* w : {static_cast<QFutureWatcherBase*>(&m_bakeWatcher), static_cast<QFutureWatcherBase*>(&m_applyWatcher)}) {
        connect(w, &QFutureWatcherBase::progressRangeChanged, this, &PreviewController::progressRange);
        connect(w, &QFutureWatcherBase::progressValueChanged, this, &PreviewController::progressValue);
    }
    connect(&m_bakeWatcher, &QFutureWatcherBase::finished, this, &PreviewController::onBakeFinished);
    connect(&m_applyWatcher, &QFutureWatcherBase::finished, this, &PreviewController::onApplyFinished);
    connect(&m_proxyWatcher, &QFutureWatcherBase::finished, this, &PreviewController::onProxyFinished);
    connect(&m_displayWatcher, &QFutureWatcherBase::finished, this, &PreviewController::onDisplayReady);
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
    m_bake.cancel();
    m_job.task.cancel();
    m_bake.waitForFinished();
    m_job.task.waitForFinished();
    m_proxyWatcher.waitForFinished();
    m_displayWatcher.waitForFinished();
}

namespace {
constexpr std::size_t kProxyFromPixels = 1'500'000;
} // namespace

void PreviewController::onDesignChanged() {
    m_design = m_doc->effectiveDesign();
    // Large designs get a view-sized proxy shown first (made on the pool), then the full resolution.
    if (!m_design || m_design->pixelCount() <= kProxyFromPixels) m_proxy = m_proxyOf = nullptr;
    schedule();
}

bool PreviewController::busy() const {
    // Not the tasks' own state: a task that has finished on the pool while its watcher's
    // finished() is still queued counts as running. Starting a job then would let that stale
    // notification act on the new job's stage (an unbaked table was applied: a crash).
    return m_stage != Stage::Idle;
}

void PreviewController::onProxyFinished() {
    const ProxyResult r = m_proxyWatcher.result();
    if (r.first == m_design) {
        m_proxyOf = r.first;
        m_proxy = r.second;
    }
    startJob(); // for whatever the document now says
}

PreviewController::Key PreviewController::currentKey() const {
    return {m_doc->substrateId(), m_substrateRevision, m_doc->strategy(), m_doc->deviceVersion(), m_doc->lutSize()};
}

void PreviewController::schedule() {
    if (!m_design) return;
    ++m_generation;
    if (busy()) { // the running work stops at its next slice; finished() starts the new one
        m_bake.cancel();
        m_job.task.cancel();
    } else {
        startJob();
    }
}

void PreviewController::startJob() {
    m_jobGeneration = m_generation;
    const Key key = currentKey();
    emit busyChanged(true);
    if (m_design->pixelCount() > kProxyFromPixels && m_proxyOf != m_design) {
        m_stage = Stage::Proxy;
        m_proxyWatcher.setFuture(BackgroundTask<ProxyResult>::start([d = m_design](const RunControl&) {
            return ProxyResult{d, std::make_shared<const Image>(downscaleToFit(*d, 1024))};
        }).future());
        return;
    }
    if (m_ctx && key == m_ctxKey && m_ctxBaked) { // only the design changed
        if (m_proxy) // a first look through the table as it is, refined for the last design
            startApply(m_ctx, true, Stage::ProxyApply);
        else if (m_ctx->focus != m_design)
            startRefocus();
        else
            startApply(m_ctx, false, Stage::FullApply);
        return;
    }
    const Substrate& substrate = m_doc->substrate();
    const Device& device = m_doc->device();
    m_ctx = PreviewContext::create(device, substrate, m_doc->strategy(), m_doc->lutSize());
    m_quickCtx = PreviewContext::create(device, substrate, m_doc->strategy(), 17);
    m_ctx->focus = m_design;                          // refined where the design's colours are
    m_quickCtx->focus = m_proxy ? m_proxy : m_design; // what the first look is applied to
    if (auto it = m_gamutCache.find({key.deviceVersion, key.substrateId, key.substrateRevision}); it != m_gamutCache.end())
        m_quickCtx->skinGamut = it->second;
    if (m_whiteGamut && m_whiteDevice == key.deviceVersion) m_quickCtx->whiteGamut = m_whiteGamut;
    m_ctxKey = key;
    m_ctxBaked = false;
    emit statusText(tr("Preparing %1 on %2…").arg(strategyDisplayName(m_doc->strategy()), QString::fromStdString(substrate.name)));
    m_stage = Stage::QuickBake;
    m_bake = startLutBake(m_quickCtx);
    m_bakeWatcher.setFuture(m_bake.future());
}

void PreviewController::startRefocus() {
    m_ctx = refocusedContext(*m_ctx, m_design);
    m_stage = Stage::FullBake;
    m_bake = startLutBake(m_ctx);
    m_bakeWatcher.setFuture(m_bake.future());
}

void PreviewController::startApply(std::shared_ptr<PreviewContext> ctx, bool onProxy, Stage stage) {
    m_stage = stage;
    m_job = startLutApply(std::move(ctx), onProxy ? m_proxy : m_design);
    m_applyWatcher.setFuture(m_job.task.future());
}

void PreviewController::stopped() {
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
        // Share what the quick bake built with the full one and with later settings.
        m_ctx->pipeline = m_quickCtx->pipeline;
        m_ctx->skinGamut = m_quickCtx->skinGamut;
        m_ctx->whiteGamut = m_quickCtx->whiteGamut;
        m_whiteGamut = m_quickCtx->whiteGamut;
        m_whiteDevice = m_ctxKey.deviceVersion;
        m_gamutCache[{m_ctxKey.deviceVersion, m_ctxKey.substrateId, m_ctxKey.substrateRevision}] =
            m_quickCtx->pipeline->sharedGamut();
        std::shared_ptr<const GamutDescriptor> skin(m_ctx, &m_ctx->pipeline->gamut());
        emit gamutsReady(skin, QString::fromStdString(m_ctx->substrate.name), m_ctx->whiteGamut);
        startApply(m_quickCtx, m_proxy != nullptr, Stage::QuickApply);
        return;
    }
    m_ctxBaked = true;
    startApply(m_ctx, false, Stage::FullApply);
}

void PreviewController::onApplyFinished() {
    if (m_jobGeneration != m_generation) {
        startJob();
        return;
    }
    if (m_job.task.cancelRequested()) {
        stopped();
        return;
    }
    const bool final = !(m_stage == Stage::QuickApply || m_stage == Stage::ProxyApply);
    // The images for display are made on the pool; onDisplayReady shows them.
    m_displayWatcher.setFuture(BackgroundTask<Display>::start(
        [output = std::shared_ptr<const PreviewImages>(m_job.output), design = m_job.design, final,
         generation = m_jobGeneration, stats = m_job.task.result(), strategy = m_job.context->strategy,
         skin = m_job.context->substrate.name](const RunControl&) {
            Display d;
            d.final = final;
            d.generation = generation;
            d.output = output;
            d.stats = stats;
            const QImage predicted = toDisplayImage(output->predicted);
            d.heat = ViewImage::of(toDisplayImage(skinscreen::heatMapImage(*output, *design)));
            d.overlay = ViewImage::of(overlayImage(predicted, *output));
            d.predicted = ViewImage::of(predicted);
            std::size_t oog = 0;
            for (std::uint8_t v : output->outOfGamut)
                oog += v;
            d.status = tr("%1 on %2: ΔE00 mean %3, std %4, max %5; %6 % of the inked area is outside this skin's gamut")
                           .arg(strategyDisplayName(strategy), QString::fromStdString(skin))
                           .arg(QLocale().toString(stats.meanDeltaE00(), 'f', 2))
                           .arg(QLocale().toString(stats.stdDeltaE00(), 'f', 2))
                           .arg(QLocale().toString(stats.maxDeltaE00, 'f', 2))
                           .arg(QLocale().toString(stats.pixels ? 100.0 * double(oog) / double(stats.pixels) : 0.0, 'f', 1));
            return d;
        }).future());
    if (!final) {
        ++m_proxyShown; // a first look: 17³ LUT and/or view-sized proxy
        if (m_stage == Stage::QuickApply) {
            m_stage = Stage::FullBake;
            m_bake = startLutBake(m_ctx);
            m_bakeWatcher.setFuture(m_bake.future());
        } else if (m_ctxBaked && m_ctx->focus != m_design) {
            startRefocus();
        } else {
            startApply(m_ctx, false, Stage::FullApply);
        }
        return;
    }
    m_stage = Stage::Idle; // shown when its images are ready (onDisplayReady)
}

void PreviewController::onDisplayReady() {
    const Display d = m_displayWatcher.result();
    if (d.generation != m_generation) return; // the document changed meanwhile: new work is under way
    emit imagesReady(d.predicted, d.overlay, d.heat, d.final);
    if (!d.final) return;
    m_shownGeneration = d.generation;
    m_predictedImage = d.predicted.full;
    m_heatImage = d.heat.full;
    m_overlayImage = d.overlay.full;
    m_lastOutput = d.output;
    m_lastStats = d.stats;
    emit busyChanged(false);
    emit statusText(d.status);
    emit finished();
}

void PreviewController::cancel() {
    m_jobGeneration = m_generation; // a pending change is cancelled too
    m_bake.cancel();
    m_job.task.cancel();
}

} // namespace skinscreen::ui
