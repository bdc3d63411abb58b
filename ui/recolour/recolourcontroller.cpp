#include "recolourcontroller.h"
#include "displaycolour.h"
#include "errortext.h"

#include "previewcontroller.h"
#include "studiodocument.h"

#include <skinscreen/io/image.h>

#include <QLocale>
#include <QCoreApplication>
#include <QUndoStack>

#include <algorithm>

namespace skinscreen::ui {
namespace {

constexpr int kProxyLongSide = 1024;
constexpr int kMarksLongSide = 1024;


} // namespace

namespace {
// The proxy recoloured with `colours` and its prediction on the skin, ready for display.
std::pair<QImage, QImage> livePreview(const DesignPalette& palette, const Image& proxy, const PreviewContext& ctx,
                                      const Lab& skin, const std::vector<Rgb>& colours) {
    Image design;
    palette.renderProxy(colours, proxy, design);
    PreviewImages out = PreviewImages::allocate(design.width, design.height);
    PreviewStats stats;
    applyLutRows(ctx.lut, skin, design, 0, design.height, out, stats);
    return {toDisplayImage(design), toDisplayImage(out.predicted)};
}
} // namespace

RecolourController::RecolourController(StudioDocument* document, PreviewController* preview, QObject* parent)
    : QObject(parent), m_doc(document), m_preview(preview) {
    connect(m_doc, &StudioDocument::designChanged, this, &RecolourController::onDesignChanged);
    connect(m_doc, &StudioDocument::colourEditsChanged, this, &RecolourController::onEditsChanged);
    connect(m_preview, &PreviewController::finished, this, &RecolourController::onPreviewFinished);
    connect(&m_fitWatcher, &QFutureWatcherBase::finished, this, [this] {
        Fitted f = m_fitWatcher.future().result();
        if (!f.palette || f.palette->tiles() != m_doc->design().get()) return; // cancelled, or for a design that is gone
        m_palette = std::move(f.palette);
        m_proxy = std::move(f.proxy);
        m_picked = -1;
        m_proposals.clear();
        emit paletteChanged();
        emit statusText(tr("%n key colour(s) in %1 triad(s); %2 % of the pixels farther than 10 ΔE00 from their sail", "",
                           int(m_palette->keys().size()))
                            .arg(m_palette->triads().size())
                            .arg(QLocale().toString(m_palette->shareOver10() * 100, 'f', 1)));
        render();
        review();
    });
    connect(&m_liveWatcher, &QFutureWatcherBase::finished, this, [this] {
        if (m_liveWanted) {
            const auto images = m_live.result();
            if (!images.first.isNull()) emit livePreviewReady(images.first, images.second);
        }
        if (m_liveWaiting) startLivePreview(*std::exchange(m_liveWaiting, std::nullopt));
    });
    connect(&m_renderWatcher, &QFutureWatcherBase::finished, this, [this] {
        auto img = m_renderWatcher.future().result();
        if (!img || m_renderEdits != m_doc->colourEdits()) return; // superseded
        m_doc->setRecolouredDesign(std::move(img), m_doc->design());
    });
    onDesignChanged();
}

RecolourController::~RecolourController() {
    m_fit.cancel();
    m_render.cancel();
    m_fit.waitForFinished();
    m_render.waitForFinished();
    m_live.waitForFinished();
}

void RecolourController::onDesignChanged() {
    const auto design = m_doc->design();
    if (design == m_fitFor) return;
    m_fitFor = design;
    m_fit.cancel();
    m_palette.reset();
    m_reports.clear();
    m_proposals.clear();
    m_picked = -1;
    m_marks = QImage();
    emit paletteChanged();
    emit marksChanged(m_marks);
    // Tens of seconds for a large, noisy design: below the preview's priority, so that a skin's
    // first look never waits on it.
    m_fit = BackgroundTask<Fitted>::startIdle([design](const RunControl& run) -> Fitted {
        auto p = DesignPalette::fit(design, {}, run.cancelFlag());
        if (!p) return {}; // a fully transparent design has nothing to recolour
        return {std::make_shared<const DesignPalette>(std::move(*p)), std::make_shared<const Image>(design->fitted(kProxyLongSide))};
    });
    m_fitWatcher.setFuture(m_fit.future());
}

std::vector<Rgb> RecolourController::currentColours() const {
    return m_palette ? coloursWithEdits(*m_palette, m_doc->colourEdits()) : std::vector<Rgb>{};
}

int RecolourController::keyAt(const QPoint& px) const { return m_palette ? m_palette->keyAt(px.x(), px.y()) : -1; }

void RecolourController::onEditsChanged() {
    render();
    review();
    if (m_picked >= 0) pick(m_picked);
}

void RecolourController::render() {
    if (!m_palette) return;
    m_render.cancel();
    m_renderEdits = m_doc->colourEdits();
    if (m_renderEdits.empty()) {
        m_doc->setRecolouredDesign(nullptr, m_doc->design());
        return;
    }
    const auto palette = m_palette;
    const std::vector<Rgb> colours = currentColours();
    // A design of a couple of megapixels renders in a few milliseconds: at once, not queued
    // behind a preview bake on the pool.
    if (palette->tiles()->pixelCount() <= 2'000'000) {
        m_doc->setRecolouredDesign(std::make_shared<const TiledImage>(palette->renderTiled(colours, std::nullopt, studioExecutor())),
                                   m_doc->design());
        return;
    }
    // In tiles at the design's own depth, a band at a time: a 48 MP design's recolouring was a
    // second float image of 768 MB beside it.
    m_render = BackgroundTask<std::shared_ptr<const TiledImage>>::start([palette, colours](const RunControl& run) -> std::shared_ptr<const TiledImage> {
        auto tiles = std::make_shared<const TiledImage>(palette->renderTiled(colours, std::nullopt, studioExecutor(), run));
        if (tiles->empty()) return nullptr; // cancelled
        return tiles;
    });
    m_renderWatcher.setFuture(m_render.future());
}

void RecolourController::onPreviewFinished() { review(); }

void RecolourController::review() {
    const auto ctx = m_preview->context();
    if (!m_palette || !ctx || !m_preview->isBaked()) return;
    m_skin = ctx->pipeline ? ctx->pipeline->substrateLab() : Lab{};
    const std::vector<Rgb> colours = currentColours();
    m_reports = reviewKeys(colours, ctx->lut, m_skin);
    // A key the artist recoloured was chosen for how it shows: it is judged by that (showing,
    // merging), not by how far its new design colour is from its prediction.
    const std::vector<Rgb> drawn = m_palette->originalColours();
    for (std::size_t k = 0; k < m_reports.size(); ++k)
        if (hexColour(colours[k]) != hexColour(drawn[k])) std::erase(m_reports[k].reasons, std::string("shifted"));
    if (m_gamutOf != ctx) {
        m_gamut = sampleGamut(ctx->lut);
        m_gamutOf = ctx;
    }
    makeMarks();
    emit reportsChanged();
}

void RecolourController::makeMarks() {
    if (!m_palette || m_reports.empty()) return;
    const int W = m_palette->width(), H = m_palette->height();
    const double s = std::min(1.0, double(kMarksLongSide) / std::max(W, H));
    const int w = std::max(1, int(W * s)), h = std::max(1, int(H * s));
    QImage marks(w, h, QImage::Format_ARGB32_Premultiplied);
    marks.fill(Qt::transparent);
    bool any = false;
    for (int y = 0; y < h; ++y) {
        auto* line = reinterpret_cast<QRgb*>(marks.scanLine(y));
        for (int x = 0; x < w; ++x) {
            const int k = m_palette->keyAt(std::min(W - 1, int((x + 0.5) / s)), std::min(H - 1, int((y + 0.5) / s)));
            if (k < 0 || !m_reports[std::size_t(k)].problem()) continue;
            line[x] = qRgba(230, 40, 40, 255); // a mask: the view hatches it at screen resolution
            any = true;
        }
    }
    m_marks = any ? marks : QImage();
    emit marksChanged(m_marks);
}

void RecolourController::setProposalOptions(const ProposalOptions& options) {
    m_options = options;
    if (m_picked >= 0) pick(m_picked);
}

void RecolourController::pick(int key) {
    m_proposals.clear();
    m_error.clear();
    m_picked = -1;
    if (!m_palette || key < 0 || key >= int(m_palette->keys().size())) {
        m_error = tr("Pick an inked pixel of the design.");
        emit proposalsChanged();
        return;
    }
    m_picked = key;
    if (m_reports.size() != m_palette->keys().size() || m_gamut.design.empty()) {
        m_error = tr("Wait until the preview has been computed.");
        emit proposalsChanged();
        return;
    }
    // Measured against the colours as drawn now: after an applied proposal, its replacements
    // differ from it (not from the design's original colour, which would list the applied
    // colour as its own replacement).
    const std::vector<Rgb> colours = currentColours();
    std::vector<Lab> drawn;
    for (const Rgb& c : colours) drawn.push_back(srgbToLab(c));
    auto r = proposeReplacements(colours, drawn, m_reports, key, m_gamut, m_skin, m_options);
    if (!r) m_error = errorText(r.error());
    else m_proposals = std::move(*r);
    emit proposalsChanged();
}

void RecolourController::setKeyColour(int key, const Rgb& colour) {
    if (!m_palette || key < 0 || key >= int(m_palette->keys().size())) return;
    const std::string from = hexColour(m_palette->keys()[std::size_t(key)].srgb), to = hexColour(colour);
    std::vector<ColourEdit> edits = m_doc->colourEdits();
    std::erase_if(edits, [&](const ColourEdit& e) { return e.from == from; });
    if (to != from) edits.push_back({from, to}); // painting a key its own colour undoes its edit
    m_doc->applyColourEdits(
        edits, QCoreApplication::translate("Commands", "Recolour %1 → %2").arg(QString::fromStdString(from), QString::fromStdString(to)));
}

bool RecolourController::accept(int index) {
    if (m_picked < 0 || index < 0 || index >= int(m_proposals.size())) return false;
    setKeyColour(m_picked, m_proposals[std::size_t(index)].design);
    return true;
}

std::optional<Proposal> RecolourController::nearestInGamut(const Rgb& wanted) const {
    if (m_gamut.design.empty()) return std::nullopt;
    const Lab target = srgbToLab(wanted);
    std::size_t best = 0;
    double d = 1e9;
    for (std::size_t i = 0; i < m_gamut.predicted.size(); ++i)
        if (const double e = deltaE2000(m_gamut.predicted[i], target); e < d) d = e, best = i;
    Proposal p;
    p.design = m_gamut.design[best];
    p.predicted = m_gamut.predicted[best];
    p.deltaESkin = deltaE2000(p.predicted, m_skin);
    p.deltaEOld = d; // here: how far from the wanted colour
    return p;
}

void RecolourController::resetColours() {
    if (m_doc->colourEdits().empty()) return;
    m_doc->applyColourEdits({}, QCoreApplication::translate("Commands", "Reset Colours"));
}


std::pair<QImage, QImage> RecolourController::previewColours(const std::vector<Rgb>& colours) const {
    const auto ctx = m_preview->context();
    if (!m_palette || !m_proxy || !ctx || !m_preview->isBaked()) return {};
    return livePreview(*m_palette, *m_proxy, *ctx, m_skin, colours);
}

void RecolourController::requestLivePreview(const std::vector<Rgb>& colours) {
    m_liveWanted = true;
    if (m_liveWatcher.isRunning()) m_liveWaiting = colours;
    else startLivePreview(colours);
}

void RecolourController::requestProposalPreview(int index) {
    if (auto colours = proposalColours(index)) requestLivePreview(*colours);
}

std::optional<std::vector<Rgb>> RecolourController::proposalColours(int index) const {
    if (m_picked < 0 || index < 0 || index >= int(m_proposals.size())) return std::nullopt;
    std::vector<Rgb> colours = currentColours();
    colours[std::size_t(m_picked)] = m_proposals[std::size_t(index)].design;
    return colours;
}

void RecolourController::endLivePreview() {
    m_liveWanted = false;
    m_liveWaiting.reset();
}

void RecolourController::startLivePreview(std::vector<Rgb> colours) {
    const auto ctx = m_preview->context();
    if (!m_palette || !m_proxy || !ctx || !m_preview->isBaked()) return;
    m_live = BackgroundTask<std::pair<QImage, QImage>>::start(
        [palette = m_palette, proxy = m_proxy, ctx, skin = m_skin, colours = std::move(colours)](const RunControl&) {
            return livePreview(*palette, *proxy, *ctx, skin, colours);
        });
    m_liveWatcher.setFuture(m_live.future());
}

std::pair<QImage, QImage> RecolourController::previewProposal(int index) const {
    const auto colours = proposalColours(index);
    return colours ? previewColours(*colours) : std::pair<QImage, QImage>{};
}

} // namespace skinscreen::ui
