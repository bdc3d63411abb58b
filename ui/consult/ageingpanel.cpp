#include "ageingpanel.h"

#include "ageingview.h"
#include "designloader.h"
#include "displaycolour.h"
#include "errortext.h"
#include "previewcontroller.h"
#include "studiodocument.h"

#include <skinscreen/library/library.h>
#include <skinscreen/preview/previewengine.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QInputDialog>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>

namespace skinscreen::ui {
namespace {
constexpr int kViewLongSide = 1024; // the view's copy of the design: a screen's worth
} // namespace

AgeingPanel::AgeingPanel(StudioDocument* document, PreviewController* preview, AgeingView* view, QWidget* parent)
    : QWidget(parent), m_doc(document), m_preview(preview), m_view(view) {
    m_slider = new QSlider(Qt::Horizontal);
    m_slider->setRange(0, 30);
    m_slider->setPageStep(5);
    m_slider->setTickPosition(QSlider::TicksBelow);
    m_slider->setTickInterval(5);
    m_slider->setToolTip(tr("How many years after healing"));
    m_yearsLabel = new QLabel;
    m_sun = new QComboBox;
    m_sun->addItem(tr("no sun"), int(SunExposure::None));
    m_sun->addItem(tr("some sun"), int(SunExposure::Low));
    m_sun->addItem(tr("much sun"), int(SunExposure::High));
    m_sun->setToolTip(tr("The sun fades inks faster: 1, 1.5 or 3 times as fast (assumptions; see the user guide)"));
    m_skinThen = new QComboBox;
    m_skinThen->addItem(tr("unchanged"), QString());
    for (const Substrate& sub : substrateLibrary()) m_skinThen->addItem(QString::fromStdString(sub.name), QString::fromStdString(sub.id));
    m_skinThen->setToolTip(tr("The skin at that age, if it will change (a tan, a lighter skin); the ink is coloured on it"));
    auto* settings = new QPushButton(tr("Model &Settings…"));
    auto* fit = new QPushButton(tr("&Fit to an Old Tattoo…"));
    fit->setToolTip(tr("The spread and the fading fitted to a photo of one of the client's healed tattoos of known age, and its design"));
    settings->setToolTip(tr("The spread after 10 years, spreading and fading, and each ink's half-life"));
    m_summary = new QLabel;
    m_summary->setWordWrap(true);
    m_details = new QListWidget;
    m_details->setToolTip(tr("Lines thinner and gaps narrower than the spread keeps at this age"));
    auto* row = new QHBoxLayout;
    row->addWidget(m_slider, 1);
    row->addWidget(m_yearsLabel);
    auto* form = new QFormLayout;
    form->addRow(tr("Age:"), row);
    form->addRow(tr("Sun:"), m_sun);
    form->addRow(tr("Skin then:"), m_skinThen);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(settings);
    layout->addWidget(fit);
    layout->addWidget(m_summary);
    layout->addWidget(new QLabel(tr("Details at risk:")));
    layout->addWidget(m_details, 1);

    m_prepare = std::make_unique<TaskWatcher<Prepared>>(this, [this] {
        m_prepared = m_prepare->result();
        if (!m_prepared.error.isEmpty()) m_view->setMessage(m_prepared.error);
        if (std::exchange(m_prepareAgain, false)) refresh();
        else age();
    });
    m_ageing = std::make_unique<TaskWatcher<Aged>>(this, [this] {
        const Aged a = m_ageing->result();
        if (a.agedSkin) m_agedSkin = a.agedSkin, m_agedSkinId = a.agedSkinId;
        if (std::exchange(m_ageAgain, false)) {
            age();
            return;
        }
        if (!a.error.isEmpty()) {
            m_view->setMessage(a.error);
            return;
        }
        m_view->setImages(m_prepared.today, a.image, a.atRisk, a.years);
        m_details->clear();
        const double mmPerPx = m_prepared.input ? m_prepared.input->pixelMm : 0;
        for (const DetailAtRisk& d : a.atRisk)
            m_details->addItem(d.kind == DetailAtRisk::Kind::Line
                                   ? tr("line of %1, %2 mm wide (at %3, %4 mm)").arg(QString::fromStdString(d.ink), QLocale().toString(d.widthMm, 'f', 2),
                                                                                    QLocale().toString(d.x * mmPerPx, 'f', 0), QLocale().toString(d.y * mmPerPx, 'f', 0))
                                   : tr("gap of %1 mm (at %2, %3 mm)").arg(QLocale().toString(d.widthMm, 'f', 2), QLocale().toString(d.x * mmPerPx, 'f', 0),
                                                                           QLocale().toString(d.y * mmPerPx, 'f', 0)));
        m_summary->setText(tr("In %1 years the ink has spread by σ %2 mm; %3 details at risk.")
                               .arg(QLocale().toString(a.years, 'f', 0), QLocale().toString(a.sigmaMm, 'f', 2))
                               .arg(a.atRisk.size()));
        emit aged();
    });

    connect(m_slider, &QSlider::valueChanged, this, [this](int v) { setYears(v, m_slider->isSliderDown()); });
    connect(m_slider, &QSlider::sliderReleased, this, [this] { setYears(m_slider->value(), true); });
    connect(m_sun, &QComboBox::activated, this, [this] {
        ProjectAgeing a = current();
        a.settings.sun = SunExposure(m_sun->currentData().toInt());
        edit(a, tr("Change Sun Exposure"), false);
    });
    connect(m_skinThen, &QComboBox::activated, this, [this] {
        ProjectAgeing a = current();
        a.settings.agedSkinId = m_skinThen->currentData().toString().toStdString();
        edit(a, tr("Change the Skin in Later Years"), false);
    });
    connect(settings, &QPushButton::clicked, this, &AgeingPanel::openSettings);
    connect(fit, &QPushButton::clicked, this, [this] { fitToOldTattoo(); });
    m_fit = std::make_unique<TaskWatcher<Result<AgeingFit>>>(this, [this] {
        const Result<AgeingFit> f = m_fit->result();
        if (!f) {
            m_summary->setText(errorText(f.error()));
            emit fitted(m_summary->text());
            return;
        }
        ProjectAgeing a = current();
        a.settings.sigma10Mm = f->sigma10Mm;
        a.settings.fadeScale = f->fadeScale;
        a.settings.spread = a.settings.fade = true;
        edit(a, tr("Fit Ageing to an Old Tattoo"), false);
        m_summary->setText(tr("Fitted to the old tattoo: spread %1 mm after 10 years, fading ×%2 (mean %3 ΔE00 from the photo; %4 with the defaults).")
                               .arg(QLocale().toString(f->sigma10Mm, 'f', 2), QLocale().toString(f->fadeScale, 'f', 2),
                                    QLocale().toString(f->meanDeltaE00, 'f', 1), QLocale().toString(f->meanDeltaE00Defaults, 'f', 1)));
        emit fitted(QString());
    });
    connect(m_doc, &StudioDocument::ageingChanged, this, [this] {
        syncFromDocument();
        age();
    });
    connect(m_doc, &StudioDocument::effectiveDesignChanged, this, &AgeingPanel::refresh);
    connect(m_doc, &StudioDocument::placementChanged, this, &AgeingPanel::refresh);
    syncFromDocument();
}

AgeingPanel::~AgeingPanel() = default;

bool AgeingPanel::isWorking() const { return m_prepare->isRunning() || m_ageing->isRunning() || m_fit->isRunning(); }

void AgeingPanel::fitToOldTattoo(const QString& designPath, const QString& photoPath, double years) {
    if (m_fit->isRunning()) return;
    QString designFile = designPath, photoFile = photoPath;
    if (designFile.isEmpty())
        designFile = QFileDialog::getOpenFileName(this, tr("The Old Tattoo's Design"), QString(), designFileFilter());
    if (designFile.isEmpty()) return;
    if (photoFile.isEmpty())
        photoFile = QFileDialog::getOpenFileName(this, tr("A Photo of the Old Tattoo Healed, Framed as Its Design"), QString(),
                                                 tr("Photos (*.jpg *.jpeg *.png *.tif *.tiff *.heic *.heif *.webp);;All files (*)"));
    if (photoFile.isEmpty()) return;
    if (!(years > 0)) {
        bool ok = false;
        years = QInputDialog::getDouble(this, tr("Fit to an Old Tattoo"), tr("How many years old is that tattoo?"), 10, 0.5, 100, 1, &ok);
        if (!ok) return;
    }
    const auto ctx = m_preview->context();
    if (!ctx || !m_preview->isBaked()) {
        m_summary->setText(tr("The preview is not ready yet; fit when it shows."));
        emit fitted(m_summary->text());
        return;
    }
    const double widthMm = m_doc->placement().widthMm;
    const AgeingSettings base = current().settings;
    m_summary->setText(tr("Fitting the ageing to the old tattoo…"));
    m_fit->start([ctx, designFile, photoFile, years, widthMm, base](const RunControl& run) -> Result<AgeingFit> {
        auto design = loadDesign(designFile);
        if (!design) return design.error();
        auto photo = loadDesign(photoFile);
        if (!photo) return photo.error();
        const Image small = downscaleToFit(*design, 512); // 170 trials: seconds on a 512-pixel copy
        auto in = ageingInput(small, ctx->lut, ctx->device, ctx->pipeline->substrateLab(), widthMm);
        if (!in) return in.error();
        const ConcentrationColours colours(Mixer(ctx->device, ctx->substrate, Colorimeter()));
        return fitAgeing(*in, ctx->device, colours, resampleArea(*photo, small.width, small.height), years, base, Executor::shared(), run);
    });
}

ProjectAgeing AgeingPanel::current() const { return m_doc->ageing().value_or(ProjectAgeing{}); }

void AgeingPanel::edit(const ProjectAgeing& a, const QString& text, bool merge) { m_doc->editAgeing(a, text, merge); }

void AgeingPanel::setYears(double years, bool merge) {
    ProjectAgeing a = current();
    if (a.years == years && m_doc->ageing()) return;
    a.years = years;
    edit(a, tr("Change Age"), merge);
}

void AgeingPanel::syncFromDocument() {
    const ProjectAgeing a = current();
    const QSignalBlocker b1(m_slider), b2(m_sun), b3(m_skinThen);
    m_skinThen->setCurrentIndex(std::max(0, m_skinThen->findData(QString::fromStdString(a.settings.agedSkinId))));
    m_slider->setValue(int(std::lround(a.years)));
    m_yearsLabel->setText(tr("%1 years").arg(QLocale().toString(a.years, 'f', 0)));
    m_sun->setCurrentIndex(m_sun->findData(int(a.settings.sun)));
}

void AgeingPanel::setActive(bool active) {
    m_active = active;
    if (active && m_stale) refresh();
}

void AgeingPanel::refresh() {
    m_stale = true;
    if (!m_active) return;
    if (m_prepare->isRunning()) {
        m_prepareAgain = true;
        return;
    }
    const auto ctx = m_preview->context();
    const auto design = m_doc->effectiveDesign();
    if (!ctx || !m_preview->isBaked() || !design) return; // again when the preview is ready
    m_stale = false;
    const double widthMm = m_doc->placement().widthMm;
    m_prepare->start([ctx, design, widthMm](const RunControl&) -> Prepared {
        Prepared p;
        const Image view = design->fitted(kViewLongSide); // from its pyramid
        auto in = ageingInput(view, ctx->lut, ctx->device, ctx->pipeline->substrateLab(), widthMm);
        if (!in) {
            p.error = errorText(in.error());
            return p;
        }
        p.device = ctx->device;
        p.colours = std::make_shared<const ConcentrationColours>(Mixer(ctx->device, ctx->substrate, Colorimeter()));
        PreviewImages today;
        applyPreviewLut(*ctx, view, today, Executor::shared());
        p.today = toDisplayImage(today.predicted);
        p.input = std::make_shared<const AgeingInput>(std::move(in).value());
        return p;
    });
}

void AgeingPanel::age() {
    if (!m_active || !m_prepared.input) return;
    if (m_ageing->isRunning()) { // the latest step wins: one runs, the newest waits
        m_ageAgain = true;
        return;
    }
    const ProjectAgeing a = current();
    m_yearsLabel->setText(tr("%1 years").arg(QLocale().toString(a.years, 'f', 0)));
    std::shared_ptr<const ConcentrationColours> cached = a.settings.agedSkinId == m_agedSkinId ? m_agedSkin : nullptr;
    m_ageing->start([input = m_prepared.input, colours = m_prepared.colours, device = m_prepared.device, a, cached](const RunControl& run) -> Aged {
        Aged out;
        out.agedSkin = cached;
        out.agedSkinId = a.settings.agedSkinId;
        if (!a.settings.agedSkinId.empty() && !out.agedSkin) {
            const Substrate* later = findSubstrate(a.settings.agedSkinId);
            if (!later) {
                out.error = tr("The skin '%1' is not in the library.").arg(QString::fromStdString(a.settings.agedSkinId));
                return out;
            }
            out.agedSkin = std::make_shared<const ConcentrationColours>(Mixer(device, *later, Colorimeter()));
        }
        auto r = ageDesign(*input, device, *colours, a.years, a.settings, AgeingOutputs{.deltaE00 = false, .details = true},
                           Executor::shared(), run, a.settings.agedSkinId.empty() ? nullptr : out.agedSkin.get());
        if (!r) {
            out.error = errorText(r.error());
            return out;
        }
        out.image = toDisplayImage(r->image);
        out.atRisk = std::move(r->atRisk);
        out.years = a.years;
        out.sigmaMm = r->sigmaMm;
        return out;
    });
}

void AgeingPanel::openSettings() {
    const ProjectAgeing a = current();
    QDialog d(this);
    d.setWindowTitle(tr("Ageing Model"));
    auto* sigma = new QDoubleSpinBox;
    sigma->setRange(0, 10);
    sigma->setDecimals(2);
    sigma->setSingleStep(0.05);
    sigma->setSuffix(tr(" mm"));
    sigma->setValue(a.settings.sigma10Mm);
    sigma->setToolTip(tr("How far the ink has spread after 10 years (σ of a Gaussian; 0.4 mm by default, after I. Eames 2011)"));
    auto* spread = new QCheckBox(tr("Spreading"));
    spread->setChecked(a.settings.spread);
    auto* fade = new QCheckBox(tr("Fading"));
    fade->setChecked(a.settings.fade);
    auto* form = new QFormLayout(&d);
    form->addRow(tr("Spread after 10 years:"), sigma);
    form->addRow(spread);
    form->addRow(fade);
    const Device device = m_doc->device();
    std::vector<QDoubleSpinBox*> lives;
    for (int i = 0; i < device.inkCount(); ++i) {
        auto* life = new QDoubleSpinBox;
        life->setRange(0.5, 1000);
        life->setDecimals(1);
        life->setSuffix(tr(" years"));
        life->setValue(a.settings.halfLife(device, i));
        life->setToolTip(tr("Out of the sun; the device file's value or an assumption from the ink's colour until you set one"));
        form->addRow(tr("Half-life of %1:").arg(QString::fromStdString(device.inks[std::size_t(i)].name)), life);
        lives.push_back(life);
    }
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, &d, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &d, &QDialog::reject);
    if (d.exec() != QDialog::Accepted) return;
    ProjectAgeing next = a;
    next.settings.sigma10Mm = sigma->value();
    next.settings.spread = spread->isChecked();
    next.settings.fade = fade->isChecked();
    next.settings.halfLifeYears.clear();
    AgeingSettings defaults = a.settings;
    defaults.halfLifeYears.clear();
    for (int i = 0; i < device.inkCount(); ++i)
        if (std::abs(lives[std::size_t(i)]->value() - defaults.halfLife(device, i)) > 0.05) // only what was changed is kept
            next.settings.halfLifeYears.emplace_back(device.inks[std::size_t(i)].id, lives[std::size_t(i)]->value());
    edit(next, tr("Change Ageing Model"), false);
}

} // namespace skinscreen::ui
