#include "previewcontroller.h"

#include "studiodocument.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace skinscreen::ui {

QImage toQImage(const Image& image) {
    QImage out(image.width, image.height, QImage::Format_RGBA8888);
    for (int y = 0; y < image.height; ++y) {
        uchar* line = out.scanLine(y);
        const float* src = image.pixel(0, y);
        for (int x = 0; x < image.width * 4; ++x)
            line[x] = static_cast<uchar>(std::lround(std::clamp(src[x], 0.f, 1.f) * 255.f));
    }
    return out;
}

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
    connect(document, &StudioDocument::designChanged, this, &PreviewController::onDesignChanged);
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
    m_job.future.cancel();
    m_bake.waitForFinished();
    m_job.future.waitForFinished();
}

void PreviewController::onDesignChanged() {
    m_design = m_doc->design();
    // Large designs get a view-sized proxy shown first, then the full resolution.
    m_proxy = m_design && m_design->pixelCount() > 1'500'000 ? std::make_shared<const Image>(proxyOf(*m_design, 1024))
                                                              : nullptr;
    schedule();
}

bool PreviewController::busy() const { return m_bake.isRunning() || m_job.future.isRunning(); }

PreviewController::Key PreviewController::currentKey() const {
    return {m_doc->substrateId(), m_substrateRevision, m_doc->strategy(), m_doc->deviceVersion(), m_doc->lutSize()};
}

void PreviewController::schedule() {
    if (!m_design) return;
    ++m_generation;
    if (busy()) { // the running work stops at its next slice; finished() starts the new one
        m_bake.cancel();
        m_job.future.cancel();
    } else {
        startJob();
    }
}

void PreviewController::startJob() {
    m_jobGeneration = m_generation;
    const Key key = currentKey();
    emit busyChanged(true);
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
    m_bakeWatcher.setFuture(m_bake);
}

void PreviewController::startRefocus() {
    m_ctx = refocusedContext(*m_ctx, m_design);
    m_stage = Stage::FullBake;
    m_bake = startLutBake(m_ctx);
    m_bakeWatcher.setFuture(m_bake);
}

void PreviewController::startApply(std::shared_ptr<PreviewContext> ctx, bool onProxy, Stage stage) {
    m_stage = stage;
    m_job = startLutApply(std::move(ctx), onProxy ? m_proxy : m_design);
    m_applyWatcher.setFuture(m_job.future);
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
    if (m_bake.isCanceled()) {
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
    if (m_job.future.isCanceled()) {
        stopped();
        return;
    }
    const PreviewImages& out = *m_job.output;
    const QImage predicted = toQImage(out.predicted);
    const QImage heat = toQImage(skinscreen::heatMapImage(out, *m_job.design));
    const QImage overlay = overlayImage(predicted, out);
    if (m_stage == Stage::QuickApply || m_stage == Stage::ProxyApply) {
        emit imagesReady(predicted, overlay, heat, false);
        ++m_proxyShown; // a first look: 17³ LUT and/or view-sized proxy
        if (m_stage == Stage::QuickApply) {
            m_stage = Stage::FullBake;
            m_bake = startLutBake(m_ctx);
            m_bakeWatcher.setFuture(m_bake);
        } else if (m_ctxBaked && m_ctx->focus != m_design) {
            startRefocus();
        } else {
            startApply(m_ctx, false, Stage::FullApply);
        }
        return;
    }
    m_stage = Stage::Idle;
    m_shownGeneration = m_jobGeneration;
    m_predictedImage = predicted;
    m_heatImage = heat;
    m_overlayImage = overlay;
    m_lastOutput = m_job.output;
    m_lastStats = m_job.future.result();
    std::size_t oog = 0;
    for (std::uint8_t v : out.outOfGamut)
        oog += v;
    emit imagesReady(predicted, overlay, heat, true);
    emit busyChanged(false);
    emit statusText(tr("%1 on %2: ΔE00 mean %3, std %4, max %5; %6 % of the inked area cannot show")
                        .arg(strategyDisplayName(m_ctx->strategy), QString::fromStdString(m_ctx->substrate.name))
                        .arg(m_lastStats.meanDeltaE00(), 0, 'f', 2)
                        .arg(m_lastStats.stdDeltaE00(), 0, 'f', 2)
                        .arg(m_lastStats.maxDeltaE00, 0, 'f', 2)
                        .arg(m_lastStats.pixels ? 100.0 * double(oog) / double(m_lastStats.pixels) : 0.0, 0, 'f', 1));
    emit finished();
}

void PreviewController::cancel() {
    m_jobGeneration = m_generation; // a pending change is cancelled too
    m_bake.cancel();
    m_job.future.cancel();
}

} // namespace skinscreen::ui
