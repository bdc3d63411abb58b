#include "tryonpanel.h"

#include "clientproof.h"
#include "designloader.h"
#include "errortext.h"
#include "previewcontroller.h"
#include "progressrow.h"
#include "studiodocument.h"
#include "tryonview.h"

#include <skinscreen/common/encoding.h>
#include <skinscreen/fabrication/jobbuilder.h>
#include <skinscreen/preview/previewengine.h>

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QVBoxLayout>

#include <cmath>

namespace skinscreen::ui {
namespace {
constexpr qint64 kMaxPhotoBytes = qint64(32) << 20; // embedded in the project beside a design of up to 32 MB: within its 160 MB
constexpr int kProofLongSide = 2400; // the proof's layer: 8 in at 300 dpi
constexpr int kViewLongSide = 1024;  // the canvas's (TryOnView shrinks to this anyway)

// The design's prediction on the skin (or its own colours) as a try-on layer, at most `longSide`
// pixels: the preview's table applied to a copy of that size from the design's pyramid (not
// applied for "As drawn").
Result<TryOnLayer> layerFor(const PreviewContext& ctx, const TiledImage& design, bool asDrawn, int longSide,
                            std::shared_ptr<const Image>* predictedOut = nullptr, std::shared_ptr<const Image>* smallOut = nullptr) {
    const Image small = design.fitted(longSide);
    if (smallOut) *smallOut = std::make_shared<const Image>(small);
    const Lab skin = ctx.pipeline->substrateLab();
    if (asDrawn) return TryOnLayer::asDrawn(small, skin);
    PreviewImages out;
    applyPreviewLut(ctx, small, out, Executor::shared());
    if (predictedOut) *predictedOut = std::make_shared<const Image>(out.predicted);
    return TryOnLayer::fromPrediction(small, out.predicted, skin);
}
} // namespace

TryOnPanel::TryOnPanel(StudioDocument* document, PreviewController* preview, TryOnView* view, QWidget* parent)
    : QWidget(parent), m_doc(document), m_preview(preview), m_view(view) {
    auto* open = new QPushButton(tr("Open &Photo…"));
    auto* ruler = new QPushButton(tr("Draw &Ruler"));
    ruler->setToolTip(tr("Click both ends of something of known length on the photo (a ruler held to the skin)."));
    m_asDrawn = new QCheckBox(tr("&As drawn"));
    m_asDrawn->setToolTip(tr("The design's own colours instead of the prediction, to compare."));
    m_width = new QDoubleSpinBox;
    m_width->setRange(0, 1000);
    m_width->setDecimals(1);
    m_width->setSuffix(tr(" mm"));
    m_width->setSpecialValueText(tr("from the ruler"));
    m_width->setToolTip(tr("The design's width on the skin (the ruler gives it when one is drawn)."));
    m_bend = new QDoubleSpinBox;
    m_bend->setRange(0, 500);
    m_bend->setDecimals(0);
    m_bend->setSuffix(tr(" mm"));
    m_bend->setSpecialValueText(tr("flat"));
    m_bend->setToolTip(tr("The limb's radius: the design wraps round it."));
    m_axis = new QComboBox;
    m_axis->addItem(tr("limb along the design's height"), int(TryOnBend::Axis::AlongHeight));
    m_axis->addItem(tr("limb along the design's width"), int(TryOnBend::Axis::AlongWidth));
    auto* pickSkin = new QPushButton(tr("Pick &Skin from This Photo…"));
    pickSkin->setToolTip(tr("The client's skin from the photo, under the design (with a white card in the photo for the white balance)."));
    auto* proof = new QPushButton(tr("Export Client &Proof…"));
    proof->setToolTip(tr("A PDF for the client: the try-on, the design, its predicted colours, the size and the machine time"));
    m_size = new QLabel;
    m_size->setWordWrap(true);
    m_status = new QLabel;
    m_status->setWordWrap(true);
    m_progress = new ProgressRow(this);
    auto* form = new QFormLayout;
    form->addRow(tr("Width:"), m_width);
    form->addRow(tr("Bend:"), m_bend);
    form->addRow(QString(), m_axis);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(open);
    buttons->addWidget(ruler);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(buttons);
    layout->addWidget(pickSkin);
    layout->addWidget(m_asDrawn);
    layout->addLayout(form);
    layout->addWidget(m_size);
    layout->addWidget(proof);
    layout->addWidget(m_progress);
    layout->addWidget(m_status);
    layout->addStretch(1);

    m_photoTask = std::make_unique<TaskWatcher<Result<std::shared_ptr<const Image>>>>(this, [this] {
        auto r = m_photoTask->result();
        if (!r) {
            m_status->setText(errorText(r.error()));
            return;
        }
        m_photo = *r;
        m_view->setPhoto(m_photo);
        syncFromDocument();
    });
    m_layerTask = std::make_unique<TaskWatcher<Layer>>(this, [this] {
        if (auto l = m_layerTask->result().layer) m_view->setLayer(l);
        if (std::exchange(m_layerAgain, false)) refreshLayer();
        else emit layerReady();
    });
    m_proofTask = std::make_unique<TaskWatcher<Status>>(this, [this] {
        m_progress->setVisible(false);
        const Status s = m_proofTask->result();
        const QString error = s ? QString() : errorText(s.error());
        m_status->setText(s ? tr("Client proof written: %1").arg(QDir::toNativeSeparators(m_proofPath)) : error);
        emit proofWritten(m_proofPath, error);
    });
    m_proofTask->attach(m_progress);
    m_progress->setVisible(false); // only while a proof is being written

    connect(open, &QPushButton::clicked, this, [this] { openPhoto(); });
    connect(ruler, &QPushButton::clicked, m_view, &TryOnView::startRuler);
    connect(proof, &QPushButton::clicked, this, [this] { exportProof(); });
    connect(pickSkin, &QPushButton::clicked, this, [this] {
        if (m_photo) emit pickSkinRequested();
        else m_status->setText(tr("Open the client's photo first."));
    });
    connect(m_view, &TryOnView::photoDropped, this, [this](const QString& path) { openPhoto(path); });
    connect(m_view, &TryOnView::placementEdited, this, [this](const TryOnPlacement& p, bool) { editPlacement(p, true); });
    connect(m_view, &TryOnView::placementProblem, m_status, &QLabel::setText);
    connect(m_view, &TryOnView::rulerDrawn, this, [this](const PhotoPoint& a, const PhotoPoint& b) {
        bool ok = false;
        const double mm = QInputDialog::getDouble(this, tr("Ruler"), tr("The length of the line you drew, in mm:"), 50, 0.1, 5000, 1, &ok);
        if (!ok || !m_doc->tryOn()) return;
        TryOnPlacement p = m_doc->tryOn()->placement;
        p.ruler = PhotoRuler{a, b, mm};
        editPlacement(p, false);
    });
    connect(m_asDrawn, &QCheckBox::toggled, this, [this](bool on) {
        if (!m_doc->tryOn() || m_doc->tryOn()->asDrawn == on) return;
        ProjectTryOn t = *m_doc->tryOn();
        t.asDrawn = on;
        m_doc->editTryOn(t, on ? tr("Show Design as Drawn") : tr("Show Predicted Tattoo"));
    });
    auto sizes = [this] {
        if (!m_doc->tryOn()) return;
        TryOnPlacement p = m_doc->tryOn()->placement;
        p.widthMm = m_width->value();
        p.bend.radiusMm = m_bend->value();
        p.bend.axis = TryOnBend::Axis(m_axis->currentData().toInt());
        editPlacement(p, false);
    };
    connect(m_width, &QDoubleSpinBox::editingFinished, this, sizes);
    connect(m_bend, &QDoubleSpinBox::editingFinished, this, sizes);
    connect(m_axis, &QComboBox::activated, this, sizes);
    connect(m_doc, &StudioDocument::tryOnChanged, this, &TryOnPanel::syncFromDocument);
    connect(m_doc, &StudioDocument::effectiveDesignChanged, this, &TryOnPanel::refreshLayer);
    syncFromDocument();
    refreshLayer();
}

TryOnPanel::~TryOnPanel() = default;

bool TryOnPanel::hasPhoto() const { return m_doc->tryOn().has_value(); }

PixelBox TryOnPanel::skinUnderDesign() const {
    if (!m_doc->tryOn()) return {};
    const TryOnPlacement& p = m_doc->tryOn()->placement;
    const PhotoPoint c = p.centre();
    const double across = std::hypot(p.corners[1].x - p.corners[0].x, p.corners[1].y - p.corners[0].y);
    const int side = std::max(3, int(std::lround(across / 10)));
    return {int(std::lround(c.x)) - side / 2, int(std::lround(c.y)) - side / 2, side, side};
}

bool TryOnPanel::isWorking() const { return m_photoTask->isRunning() || m_layerTask->isRunning() || m_proofTask->isRunning(); }

bool TryOnPanel::openPhoto(const QString& given) {
    QString path = given;
    if (path.isEmpty())
        path = QFileDialog::getOpenFileName(this, tr("Open Photo of the Client's Skin"), QString(),
                                            tr("Photos (*.jpg *.jpeg *.png *.tif *.tiff *.heic *.heif *.webp);;All files (*)"));
    if (path.isEmpty()) return false;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly) || f.size() > kMaxPhotoBytes) {
        QMessageBox::warning(this, tr("Try On"), f.isOpen() ? tr("%1 is larger than 32 MB; save the photo smaller.").arg(QFileInfo(path).fileName())
                                                            : tr("%1 cannot be read: %2").arg(QFileInfo(path).fileName(), f.errorString()));
        return false;
    }
    const QByteArray bytes = f.readAll();
    // Decoded here once to say at once whether it is a photo at all; the view decodes it again on the pool.
    auto img = loadDesignData(bytes, QFileInfo(path).fileName());
    if (!img) {
        QMessageBox::warning(this, tr("Try On"), tr("%1 is not a photo the studio can read: %2").arg(QFileInfo(path).fileName(), errorText(img.error())));
        return false;
    }
    ProjectTryOn t;
    t.fileName = QFileInfo(path).fileName().toStdString();
    t.bytes = bytes.toStdString();
    t.sha1 = sha1Hex(t.bytes);
    const auto design = m_doc->effectiveDesign();
    const double w = design ? design->width() : 1, h = design ? design->height() : 1;
    // Upright in the middle, half the photo's width (or 60 % of its height) across.
    const double scale = std::min(0.5 * img->width / w, 0.6 * img->height / h);
    t.placement = TryOnPlacement::upright(w, h, {img->width / 2.0, img->height / 2.0}, scale);
    t.placement.widthMm = m_doc->placement().widthMm;
    if (m_doc->tryOn()) { // a new photo of the same client keeps the sizes
        t.placement.widthMm = m_doc->tryOn()->placement.widthMm;
        t.placement.bend = m_doc->tryOn()->placement.bend;
        t.asDrawn = m_doc->tryOn()->asDrawn;
    }
    m_doc->editTryOn(t, tr("Open Try-On Photo"));
    return true;
}

void TryOnPanel::editPlacement(const TryOnPlacement& p, bool merge) {
    if (!m_doc->tryOn()) return;
    ProjectTryOn t = *m_doc->tryOn();
    if (t.placement == p) return;
    t.placement = p;
    m_doc->editTryOn(t, tr("Place Design on Photo"), merge);
}

void TryOnPanel::syncFromDocument() {
    const auto& t = m_doc->tryOn();
    if (!t) {
        m_photo.reset();
        m_photoSha1.clear();
        m_view->setPhoto(nullptr);
        m_size->setText(tr("Open a photo of the body part where the tattoo goes."));
        return;
    }
    if (m_layerStale) refreshLayer();
    if (t->sha1 != m_photoSha1) {
        m_photoSha1 = t->sha1;
        m_photoTask->start([bytes = QByteArray::fromStdString(t->bytes), name = QString::fromStdString(t->fileName)](const RunControl&)
                               -> Result<std::shared_ptr<const Image>> {
            auto img = loadDesignData(bytes, name);
            if (!img) return img.error();
            return std::make_shared<const Image>(std::move(img).value());
        });
    }
    const QSignalBlocker b1(m_asDrawn), b2(m_width), b3(m_bend), b4(m_axis);
    if (m_asDrawn->isChecked() != t->asDrawn) {
        m_asDrawn->setChecked(t->asDrawn);
        refreshLayer();
    }
    m_width->setValue(t->placement.ruler ? 0 : t->placement.widthMm);
    m_width->setEnabled(!t->placement.ruler);
    m_bend->setValue(t->placement.bend.radiusMm);
    m_axis->setCurrentIndex(m_axis->findData(int(t->placement.bend.axis)));
    m_view->setPlacement(t->placement);
    const double widthMm = t->placement.designWidthMm();
    const auto design = m_doc->effectiveDesign();
    m_size->setText(widthMm > 0 && design && design->width() > 0
                          ? tr("%1 on %2: %3 × %4 mm").arg(QString::fromStdString(t->fileName), QString::fromStdString(m_doc->substrate().name),
                                                           QLocale().toString(widthMm, 'f', 0),
                                                           QLocale().toString(widthMm * design->height() / design->width(), 'f', 0))
                          : tr("%1 on %2: give the design's width or draw a ruler for its size")
                                .arg(QString::fromStdString(t->fileName), QString::fromStdString(m_doc->substrate().name)));
}

void TryOnPanel::refreshLayer() {
    m_layerStale = true;
    if (!m_doc->tryOn()) return; // made when a photo comes: the preview's every table need not be
    if (m_layerTask->isRunning()) {
        m_layerAgain = true;
        return;
    }
    const auto ctx = m_preview->context();
    const auto design = m_doc->effectiveDesign();
    if (!ctx || !m_preview->isBaked() || !design) return;
    m_layerStale = false;
    const bool asDrawn = m_doc->tryOn()->asDrawn;
    m_layerTask->start([ctx, design, asDrawn](const RunControl&) -> Layer {
        auto l = layerFor(*ctx, *design, asDrawn, kViewLongSide);
        return {l ? std::make_shared<const TryOnLayer>(std::move(l).value()) : nullptr};
    });
}

void TryOnPanel::exportProof(const QString& given) {
    if (m_proofTask->isRunning()) return;
    const auto ctx = m_preview->context();
    const auto design = m_doc->effectiveDesign();
    if (!ctx || !m_preview->isBaked() || !design) {
        m_status->setText(tr("The preview is not ready yet; export the proof when it shows."));
        emit proofWritten(given, m_status->text());
        return;
    }
    QString path = given;
    if (path.isEmpty())
        path = QFileDialog::getSaveFileName(this, tr("Export Client Proof"), QStringLiteral("%1-proof.pdf").arg(QFileInfo(m_doc->designName()).completeBaseName()),
                                            tr("PDF (*.pdf);;PNG image (*.png)"));
    if (path.isEmpty()) return;
    m_proofPath = path;
    m_progress->setVisible(true);
    ClientProofInput in;
    in.designName = m_doc->designName();
    in.skinName = QString::fromStdString(m_doc->substrate().name);
    in.skinLab = ctx->pipeline->substrateLab();
    in.strategy = QString::fromStdString(toString(ctx->strategy));
    const auto tryOn = m_doc->tryOn();
    const Placement jobPlacement = m_doc->placement();
    const double widthMm = tryOn && tryOn->placement.designWidthMm() > 0 ? tryOn->placement.designWidthMm() : jobPlacement.widthMm;
    in.widthMm = widthMm;
    in.heightMm = design->width() > 0 ? widthMm * design->height() / design->width() : 0;
    JobRequest request;
    request.device = ctx->device;
    request.substrate = ctx->substrate;
    request.strategy = ctx->strategy;
    request.profile = m_doc->project().profile;
    request.placement = jobPlacement;
    request.placement.widthMm = widthMm;
    std::shared_ptr<const Image> photo = tryOn ? m_photo : nullptr;
    m_proofTask->start([in, ctx, design, photo, tryOn, request, path](const RunControl& run) mutable -> Status {
        run.report(0.05, SKS_MSG_IN("skinscreen", "predicting the design on the skin"));
        std::shared_ptr<const Image> predicted, drawn;
        auto layer = layerFor(*ctx, *design, false, kProofLongSide, &predicted, &drawn);
        if (!layer) return layer.error();
        in.design = drawn; // as drawn, at the prediction's size
        in.predicted = predicted;
        in.lut = &ctx->lut;
        if (photo && tryOn) {
            run.report(0.2, SKS_MSG_IN("skinscreen", "putting the tattoo on the photo"));
            // The proof shows the prediction, whatever the view's "As drawn" shows.
            auto tried = renderTryOn(*photo, *layer, tryOn->placement, Executor::shared(), run);
            if (!tried) return tried.error();
            in.tryOn = std::make_shared<const Image>(std::move(tried->image));
        }
        run.report(0.35, SKS_MSG_IN("skinscreen", "estimating the machine time"));
        auto job = buildJobFromDesign(design->toImage(), request, run.part(0.35, 0.85));
        in.machineSeconds = job ? job->estimatedSeconds() : -1; // a design too large for the bed: the time is not known
        if (run.cancelled()) return makeError(ErrorCode::Cancelled, SKS_MSG_IN("skinscreen", "the proof was cancelled"));
        run.report(0.9, SKS_MSG_IN("skinscreen", "writing the proof"));
        return writeClientProof(path, in);
    });
}

} // namespace skinscreen::ui
