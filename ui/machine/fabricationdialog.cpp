#include "fabricationdialog.h"
#include "displaycolour.h"
#include "errortext.h"

#include "designloader.h"
#include "previewcontroller.h"
#include "toolpathview.h"

#include <skinscreen/io/files.h>

#include <QLocale>
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSaveFile>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>

namespace skinscreen::ui {


FabricationDialog::FabricationDialog(std::shared_ptr<const TiledImage> design, const JobRequest& base, QWidget* parent)
    : QDialog(parent), m_design(std::move(design)), m_base(base) {
    setWindowTitle(tr("Prepare Tattoo"));
    setObjectName(QStringLiteral("fabricationDialog"));
    auto* top = new QHBoxLayout(this);
    auto* left = new QVBoxLayout;
    auto* form = new QFormLayout;
    buildSettingsForm(form);
    left->addLayout(form);
    m_prepare = new QPushButton(tr("&Prepare Job"), this);
    m_prepare->setDefault(true);
    m_progress = new ProgressRow(this);
    m_progress->row()->insertWidget(0, m_prepare);
    m_task.attach(m_progress);
    left->addWidget(m_progress);
    m_summary = new QLabel(this);
    m_summary->setWordWrap(true);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    left->addWidget(m_summary, 1);
    m_save = new QPushButton(tr("&Save Job…"), this);
    m_export = new QPushButton(tr("&Export G-code…"), this);
    m_save->setEnabled(false);
    m_export->setEnabled(false);
    auto* row2 = new QHBoxLayout;
    row2->addWidget(m_save);
    row2->addWidget(m_export);
    left->addLayout(row2);
    auto* close = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(close, &QDialogButtonBox::rejected, this, &QDialog::reject);
    left->addWidget(close);
    top->addLayout(left, 0);
    auto* right = new QVBoxLayout;
    buildJobPane(right);
    top->addLayout(right, 1);

    wireActions();
    resize(1100, 620);
}

// The job's settings: size and place on the bed, the machine profile and height map, the ink
// order and cartridge offsets, functional ink and a trace beside the colours.
void FabricationDialog::buildSettingsForm(QFormLayout* form) {
    const MachineProfile& prof = m_base.profile;
    const double aspect = m_design && m_design->width() > 0 ? double(m_design->height()) / m_design->width() : 1.0;
    m_width = new QDoubleSpinBox(this);
    m_width->setRange(1, prof.bedWidthMm);
    m_width->setDecimals(1);
    m_width->setSuffix(tr(" mm"));
    m_width->setValue(std::min({60.0, prof.bedWidthMm - 20, (prof.bedHeightMm - 20) / std::max(aspect, 1e-3)}));
    m_x = new QDoubleSpinBox(this);
    m_x->setRange(0, prof.bedWidthMm);
    m_x->setSuffix(tr(" mm"));
    m_x->setValue(m_base.placement.xMm);
    m_y = new QDoubleSpinBox(this);
    m_y->setRange(0, prof.bedHeightMm);
    m_y->setSuffix(tr(" mm"));
    m_y->setValue(m_base.placement.yMm);
    m_order = new QLineEdit(this);
    m_order->setPlaceholderText(tr("light to dark"));
    m_order->setToolTip(tr("Ink ids in tattooing order, comma separated, e.g. Y,M,C,K"));
    m_surface = new QLabel(tr("Flat surface assumed (no height map)"), this);
    m_surface->setWordWrap(true);
    auto* loadMap = new QPushButton(tr("Load Height Map…"), this);
    connect(loadMap, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Load Height Map"), QString(),
                                                          tr("Height maps (*.csv *.txt *.log);;All files (*)"));
        QString e;
        if (!path.isEmpty() && !loadHeightMap(path, &e))
            QMessageBox::warning(this, tr("Cannot load the height map"), e);
    });
    auto spin = [this](double lo, double hi, int dec, double v, const QString& suffix) {
        auto* b = new QDoubleSpinBox(this);
        b->setRange(lo, hi);
        b->setDecimals(dec);
        b->setValue(v);
        b->setSuffix(suffix);
        return b;
    };
    m_pitch = spin(0.02, 5, 3, prof.pixelPitchMm, tr(" mm"));
    m_spacing = spin(0.02, 5, 3, prof.lineSpacingMm, tr(" mm"));
    m_feed = spin(0.1, prof.maxFeedMmPerMin / 60.0, 1, prof.tattooFeedMmPerMin / 60.0, tr(" mm/s"));
    m_offsets = new QLineEdit(this);
    m_offsets->setPlaceholderText(tr("e.g. C=0.1, K=0.05"));
    m_offsets->setToolTip(tr("How much longer each cartridge's needle is than the calibrated one (mm)"));
    m_functional = new QCheckBox(tr("Functional ink: tattoo the dark parts of the design with one ink at one liftoff"), this);
    m_functionalInk = new QLineEdit(QStringLiteral("K"), this);
    m_functionalLiftoff = spin(prof.liftoff.minMm, prof.liftoff.maxMm, 2, 1.0, tr(" mm"));
    auto* loadProfile = new QPushButton(tr("Load Machine Profile…"), this);
    connect(loadProfile, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Load Machine Profile"), QString(), tr("Machine profiles (*.json)"));
        QString e;
        if (!path.isEmpty() && !loadMachineProfile(path, &e))
            QMessageBox::warning(this, tr("Cannot load the machine profile"), e);
    });
    // The height follows the width (the design keeps its aspect): shown beside it, so the artist
    // sees the tattoo's size on the skin before preparing (issue 31, item 11).
    m_height = new QLabel(this);
    m_height->setObjectName(QStringLiteral("designHeightLabel"));
    auto* sizeRow = new QHBoxLayout;
    sizeRow->addWidget(m_width, 1);
    sizeRow->addWidget(m_height);
    auto updateHeight = [this, aspect] {
        m_height->setText(tr("× %1 mm high").arg(QLocale().toString(m_width->value() * aspect, 'f', 1)));
    };
    connect(m_width, &QDoubleSpinBox::valueChanged, this, updateHeight);
    updateHeight();
    form->addRow(tr("Width:"), sizeRow);
    form->addRow(tr("Left edge on the bed:"), m_x);
    form->addRow(tr("Top edge on the bed:"), m_y);
    form->addRow(tr("Ink order:"), m_order);
    form->addRow(tr("Surface:"), m_surface);
    form->addRow(QString(), loadMap);
    form->addRow(tr("Pixel pitch:"), m_pitch);
    form->addRow(tr("Line spacing:"), m_spacing);
    form->addRow(tr("Speed:"), m_feed);
    form->addRow(tr("Cartridge offsets:"), m_offsets);
    form->addRow(QString(), loadProfile);
    form->addRow(m_functional);
    form->addRow(tr("Functional ink / liftoff:"), m_functionalInk);
    form->addRow(QString(), m_functionalLiftoff);
    // A conductive trace beside the colours (method §9: a touch button, a bend sensor).
    m_traceLabel = new QLabel(tr("No trace"), this);
    auto* loadTraceButton = new QPushButton(tr("Load Trace…"), this);
    loadTraceButton->setToolTip(tr("An SVG path or a mask image drawn on the design's canvas: a conductive ink at one liftoff, in its own pass"));
    auto* clearTraceButton = new QPushButton(tr("No Trace"), this);
    m_traceInk = new QLineEdit(QStringLiteral("E"), this);
    m_traceLiftoff = spin(prof.liftoff.minMm, prof.liftoff.maxMm, 2, 1.0, tr(" mm"));
    m_traceWidth = spin(0.05, 20, 2, 0.5, tr(" mm"));
    m_sheet = spin(0, 1e6, 2, 0, tr(" Ω/□"));
    m_sheet->setSpecialValueText(tr("unknown"));
    m_sheet->setToolTip(tr("The cured conductive ink's sheet resistance: the trace's resistance is estimated from it"));
    m_clearance = spin(0, 10, 2, 0, tr(" mm"));
    m_clearance->setToolTip(tr("No colour ink within this distance of the trace"));
    auto* traceRow = new QHBoxLayout;
    traceRow->addWidget(m_traceLabel, 1);
    traceRow->addWidget(loadTraceButton);
    traceRow->addWidget(clearTraceButton);
    form->addRow(tr("Trace:"), traceRow);
    form->addRow(tr("Trace ink / liftoff:"), m_traceInk);
    form->addRow(QString(), m_traceLiftoff);
    form->addRow(tr("Trace width:"), m_traceWidth);
    form->addRow(tr("Sheet resistance:"), m_sheet);
    form->addRow(tr("Colour clearance:"), m_clearance);
    connect(loadTraceButton, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Load Trace"), QString(), designFileFilter());
        QString e;
        if (!path.isEmpty() && !loadTrace(path, &e)) QMessageBox::warning(this, tr("Cannot load the trace"), e);
    });
    connect(clearTraceButton, &QPushButton::clicked, this, &FabricationDialog::clearTrace);
}

// The prepared job as the machine runs it: the ink shown, the toolpath and the liftoff maps.
void FabricationDialog::buildJobPane(QVBoxLayout* right) {
    m_inkView = new QComboBox(this);
    m_inkView->setEnabled(false);
    right->addWidget(m_inkView);
    // The toolpath as the machine runs it (zig-zag, hover, travel, a time scrubber) and the
    // liftoff maps (how deep each ink goes), both fitted to the pane (issue 31, item 11).
    m_views = new QTabWidget(this);
    m_views->setObjectName(QStringLiteral("jobViews"));
    m_toolpath = new ToolpathView(m_views);
    m_toolpath->setObjectName(QStringLiteral("jobToolpath"));
    m_views->addTab(m_toolpath, tr("Toolpath"));
    m_mapsArea = new QScrollArea(m_views);
    m_preview = new QLabel(m_mapsArea);
    m_preview->setAlignment(Qt::AlignCenter);
    m_mapsArea->setWidget(m_preview);
    m_mapsArea->setWidgetResizable(true);
    m_views->addTab(m_mapsArea, tr("Liftoff Maps"));
    right->addWidget(m_views, 1);
    // Re-rendered to the pane's size once a resize settles.
    m_refit = new QTimer(this);
    m_refit->setSingleShot(true);
    m_refit->setInterval(80);
    connect(m_refit, &QTimer::timeout, this, &FabricationDialog::showPreview);
    m_mapsArea->viewport()->installEventFilter(this);
}

// Prepare, Cancel, Save, Export, and a new plan wanted whenever a setting changes.
void FabricationDialog::wireActions() {
    connect(m_prepare, &QPushButton::clicked, this, &FabricationDialog::prepare);
    connect(m_save, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save Tattoo Job"),
                                                          m_suggestedName.isEmpty() ? QString() : m_suggestedName + QStringLiteral(".job.json"),
                                                          tr("Tattoo jobs (*.job.json *.json)"));
        QString e;
        if (!path.isEmpty() && !saveJob(path, &e)) QMessageBox::warning(this, tr("Cannot save the job"), e);
    });
    connect(m_export, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Export G-code"),
                                                          m_suggestedName.isEmpty() ? QString() : m_suggestedName + QStringLiteral(".nc"),
                                                          tr("G-code (*.nc *.gcode)"));
        QString e;
        if (!path.isEmpty() && !exportGcode(path, &e)) QMessageBox::warning(this, tr("Cannot export the G-code"), e);
    });
    connect(m_inkView, &QComboBox::currentIndexChanged, this, &FabricationDialog::showPreview);
    for (QDoubleSpinBox* s : {m_width, m_x, m_y, m_pitch, m_spacing, m_feed, m_functionalLiftoff, m_traceLiftoff, m_traceWidth, m_sheet, m_clearance})
        connect(s, &QDoubleSpinBox::valueChanged, this, &FabricationDialog::settingsChanged);
    for (QLineEdit* e : {m_order, m_offsets, m_functionalInk, m_traceInk})
        connect(e, &QLineEdit::textChanged, this, &FabricationDialog::settingsChanged);
    connect(m_functional, &QCheckBox::toggled, this, &FabricationDialog::settingsChanged);
    m_task.onStep([this](const QString& t) {
        if (!t.isEmpty()) m_summary->setText(t);
    });
}

FabricationDialog::~FabricationDialog() {
    m_task.cancelAndWait();
}

void FabricationDialog::setWidthMm(double mm) { m_width->setValue(mm); }

QString FabricationDialog::heightText() const { return m_height->text(); }
void FabricationDialog::setInkOrder(const QString& ids) { m_order->setText(ids); }

bool FabricationDialog::loadHeightMap(const QString& path, QString* error) {
    auto text = readTextFile(path.toStdString(), 64u << 20);
    Result<HeightMap> hm = text ? (text->find("[PRB:") != std::string::npos ? HeightMap::fromProbeReports(*text, path.toStdString())
                                                                           : HeightMap::fromCsv(*text, path.toStdString()))
                                : Result<HeightMap>(text.error());
    if (!hm) {
        if (error) *error = errorText(hm.error());
        return false;
    }
    m_heightMap = *hm;
    m_surface->setText(tr("Height map %1: %2 x %3 points, %4 to %5 mm")
                           .arg(QFileInfo(path).fileName()).arg(hm->nx).arg(hm->ny)
                           .arg(QLocale().toString(hm->minZ(), 'f', 2)).arg(QLocale().toString(hm->maxZ(), 'f', 2)));
    settingsChanged();
    return true;
}

bool FabricationDialog::loadMachineProfile(const QString& path, QString* error) {
    auto prof = loadMachineProfileFile(path.toStdString());
    if (!prof) {
        if (error) *error = errorText(prof.error());
        return false;
    }
    m_base.profile = *prof;
    m_pitch->setValue(prof->pixelPitchMm);
    m_spacing->setValue(prof->lineSpacingMm);
    m_feed->setValue(prof->tattooFeedMmPerMin / 60.0);
    QStringList offs;
    for (const auto& [id, mm] : prof->cartridgeZOffsetMm) offs << QStringLiteral("%1=%2").arg(QString::fromStdString(id)).arg(mm);
    m_offsets->setText(offs.join(QStringLiteral(", ")));
    settingsChanged();
    return true;
}

void FabricationDialog::setFunctionalInk(bool on, const QString& inkId, double liftoffMm) {
    m_functionalInk->setText(inkId);
    m_functionalLiftoff->setValue(liftoffMm);
    m_functional->setChecked(on);
}

void FabricationDialog::setCartridgeOffsets(const QString& text) { m_offsets->setText(text); }

JobRequest FabricationDialog::request() const {
    JobRequest r = m_base;
    r.profile.pixelPitchMm = m_pitch->value();
    r.profile.lineSpacingMm = m_spacing->value();
    r.profile.tattooFeedMmPerMin = m_feed->value() * 60.0;
    r.profile.cartridgeZOffsetMm.clear();
    for (const QString& kv : m_offsets->text().split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        const QStringList parts = kv.split(QLatin1Char('='));
        bool ok = false;
        const double v = parts.value(1).trimmed().toDouble(&ok);
        // Unparseable entries are kept as NaN so that the profile check refuses them by name.
        r.profile.cartridgeZOffsetMm.emplace_back(parts.value(0).trimmed().toStdString(), ok && parts.size() == 2 ? v : NAN);
    }
    if (m_functional->isChecked())
        r.functionalInk = std::make_pair(m_functionalInk->text().trimmed().toStdString(), m_functionalLiftoff->value());
    else
        r.functionalInk.reset();
    r.placement = {m_width->value(), m_x->value(), m_y->value()};
    r.inkOrder.clear();
    for (const QString& id : m_order->text().split(QLatin1Char(','), Qt::SkipEmptyParts))
        r.inkOrder.push_back(id.trimmed().toStdString());
    r.heightMap = m_heightMap;
    r.trace.reset();
    if (m_traceMask) {
        TraceRequest t;
        t.mask = *m_traceMask;
        t.inkId = m_traceInk->text().trimmed().toStdString();
        t.liftoffMm = m_traceLiftoff->value();
        t.lineWidthMm = m_traceWidth->value();
        t.sheetResistanceOhmPerSquare = m_sheet->value();
        t.clearanceMm = m_clearance->value();
        r.trace = std::move(t);
    }
    return r;
}

void FabricationDialog::settingsChanged() {
    if (isPreparing()) cancel();
    m_job.reset();
    m_save->setEnabled(false);
    m_export->setEnabled(false);
    if (m_toolpath) m_toolpath->setJob(nullptr); // the views show no job that the settings no longer make
    if (m_preview && !m_traceMask) m_preview->clear();
    const double h = m_design && m_design->width() > 0 ? m_width->value() * m_design->height() / m_design->width() : 0;
    m_summary->setText(tr("%1 x %2 mm. Press Prepare Job to plan the toolpaths and see the time.")
                           .arg(QLocale().toString(m_width->value(), 'f', 1)).arg(QLocale().toString(h, 'f', 1)));
}

void FabricationDialog::setCoverupPlan(std::shared_ptr<const CoverupPlan> plan) {
    m_coverup = std::move(plan);
    setWindowTitle(m_coverup ? tr("Prepare Tattoo: Cover-up") : tr("Prepare Tattoo"));
    settingsChanged();
}

void FabricationDialog::prepare() {
    if (isPreparing() || !m_design) return;
    m_error.clear();
    m_job.reset();
    const JobRequest r = request();
    auto design = m_design;
    m_prepare->setEnabled(false);
    m_summary->setText(tr("Preparing…"));
    auto onController = std::make_shared<std::optional<grbl::ControllerEstimate>>();
    m_onController = onController;
    // With the job, on the pool: its time on the connected controller's rates (issue 32).
    auto timed = [onController, settings = m_controller](Result<TattooJob> job) {
        if (job && !settings.empty()) *onController = grbl::estimateOnController(*job, settings);
        return job;
    };
    if (m_coverup && !r.functionalInk) {
        // The added ink of the cover-up plan only (core/coverup), on the machine grid.
        m_task.start(
            [r, design, plan = m_coverup, timed](const RunControl& run) -> Result<TattooJob> {
                run.report(0.1, tr("Placing the added ink on the machine grid").toStdString());
                auto job = buildCoverupJob(*plan, design->toImage(), r, run); // as `skinscreen coverup --job` builds it
                run.report(1.0, tr("Done").toStdString());
                return timed(std::move(job));
            });
    } else {
        m_task.start(
            [r, design, timed](const RunControl& run) { return timed(buildJobBlocking(design->toImage(), r, run)); });
    }
}

void FabricationDialog::cancel() {
    m_task.cancel();
}

bool FabricationDialog::isPreparing() const { return m_task.isRunning(); }

void FabricationDialog::onFinished() {
    m_prepare->setEnabled(true);
    Result<TattooJob> result = m_task.result();
    const bool ok = result.ok();
    if (ok) {
        m_job = std::make_shared<TattooJob>(std::move(result).value());
        m_inkView->blockSignals(true);
        m_inkView->clear();
        m_inkView->addItem(tr("All inks"));
        for (const JobInk& i : m_job->inks) m_inkView->addItem(QString::fromStdString(i.name));
        m_inkView->setEnabled(true);
        m_inkView->blockSignals(false);
        m_summary->setText(summaryText());
        m_toolpath->setJob(m_job);
        showPreview();
    } else {
        m_error = errorText(result.error());
        m_summary->setText(tr("Not prepared: %1").arg(m_error));
    }
    m_save->setEnabled(ok);
    m_export->setEnabled(ok);
    emit prepared(ok);
}

QString FabricationDialog::summaryText() const {
    if (!m_job) return QString();
    QString s = m_coverup && m_job->strategy == "coverup"
                    ? tr("<b>Cover-up:</b> only the ink added over the old tattoo (pixels that need none are skipped).<br>")
                    : QString();
    s += tr("<b>Estimated time: %1</b> (machine time; add the pauses to apply and clean each ink).<br>"
                   "%2 x %3 machine pixels, %4 x %5 mm at (%6, %7) mm.<br>%8.<br>")
                    .arg(formatDuration(m_job->estimatedSeconds()))
                    .arg(m_job->columns).arg(m_job->rows)
                    .arg(QLocale().toString(m_job->placement.widthMm, 'f', 1)).arg(QLocale().toString(m_job->heightMm, 'f', 1))
                    .arg(QLocale().toString(m_job->placement.xMm, 'f', 1)).arg(QLocale().toString(m_job->placement.yMm, 'f', 1))
                    .arg(QString::fromStdString(m_job->surfaceNote));
    if (m_onController && *m_onController && (*m_onController)->differs())
        s += tr("<b>About %1 on the connected controller</b> (its rates and accelerations, $110-$122); the profile says %2.<br>")
                 .arg(formatDuration((*m_onController)->controllerSeconds), formatDuration((*m_onController)->profileSeconds));
    const MachineTime all = m_job->machineTime();
    const double needle = double(m_job->inkedPixels()) * m_job->profile.pixelPitchMm / (m_job->profile.tattooFeedMmPerMin / 60.0);
    s += tr("Tattooing %1 · onto and off the skin (Z) %2 · hovering %3 · travel and spin-up %4; the needle's own time %5 (×%6).<br>")
             .arg(formatDuration(all.tattooing), formatDuration(all.z), formatDuration(all.hovering),
                  formatDuration(all.travel + all.spinUp + all.dwell), formatDuration(needle))
             .arg(QLocale().toString(needle > 0 ? all.total() / needle : 0.0, 'f', 2));
    for (const JobInk& i : m_job->inks)
        s += tr("%1. %2: %3 pixels, %4 (tattooing %5, Z %6, hovering %7)<br>").arg(&i - m_job->inks.data() + 1).arg(QString::fromStdString(i.name))
                 .arg(i.pixels).arg(formatDuration(i.estimatedSeconds), formatDuration(i.time.tattooing), formatDuration(i.time.z),
                      formatDuration(i.time.hovering));
    if (m_job->trace) {
        const JobTrace& t = *m_job->trace;
        s += tr("<b>Trace</b> (ink %1 at %2 mm): about %3 mm long, %4 mm wide, %5 squares").arg(QString::fromStdString(t.inkId))
                 .arg(QLocale().toString(t.liftoffMm, 'f', 2)).arg(QLocale().toString(t.lengthMm, 'f', 1)).arg(QLocale().toString(t.widthMm, 'f', 2)).arg(QLocale().toString(t.squares, 'f', 1));
        s += t.resistanceOhm > 0 ? tr(": about %1 Ω at %2 Ω/□.<br>").arg(QLocale().toString(t.resistanceOhm, 'f', 0)).arg(QLocale().toString(t.sheetResistanceOhmPerSquare, 'f', 1))
                                 : tr(" (enter the ink's sheet resistance for an estimate of its resistance).<br>");
    }
    s += tr("G-code: %1 kB (%2 bytes per inked pixel).")
             .arg(QLocale().toString(double(m_job->gcodeBytes()) / 1024, 'f', 0))
             .arg(QLocale().toString(double(m_job->gcodeBytes()) / double(std::max<std::size_t>(1, m_job->inkedPixels())), 'f', 1));
    return s;
}

bool FabricationDialog::loadTrace(const QString& path, QString* error) {
    if (!m_design) return false;
    auto mask = loadTraceMask(path, m_design->width(), m_design->height());
    if (!mask) {
        if (error) *error = errorText(mask.error());
        return false;
    }
    setTrace(*mask, QFileInfo(path).fileName());
    return true;
}

void FabricationDialog::setTrace(const Image& mask, const QString& name) {
    m_traceMask = mask;
    m_traceOverlay = overlayOfTrace(); // once: every resize of the dialog shows it again
    m_traceName = name;
    m_traceLabel->setText(name);
    settingsChanged();
    showPreview();
}

void FabricationDialog::clearTrace() {
    m_traceMask.reset();
    m_traceOverlay = QImage();
    m_traceName.clear();
    m_traceLabel->setText(tr("No trace"));
    settingsChanged();
    showPreview();
}

void FabricationDialog::setTraceParameters(double width, double sheet, double clearance, double liftoff) {
    m_traceWidth->setValue(width);
    m_sheet->setValue(sheet);
    m_clearance->setValue(clearance);
    m_traceLiftoff->setValue(liftoff);
}

QImage FabricationDialog::overlayOfTrace() const {
    if (!m_design) return QImage();
    QImage img = toDisplayImage(m_design->toImage()).convertToFormat(QImage::Format_ARGB32);
    if (!m_traceMask || m_traceMask->width != img.width() || m_traceMask->height != img.height()) return img;
    // The trace in a colour no design uses for it: a translucent copper over the design.
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
            const float* p = m_traceMask->pixel(x, y);
            if (p[3] >= 0.5f && 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2] < 0.5)
                img.setPixelColor(x, y, QColor(214, 120, 40));
        }
    return img;
}

bool FabricationDialog::eventFilter(QObject* watched, QEvent* event) {
    if (watched == m_mapsArea->viewport() && event->type() == QEvent::Resize) m_refit->start();
    return QDialog::eventFilter(watched, event);
}

QSize FabricationDialog::mapsSize() const {
    // The pane's own size (no scroll bars: the whole path in view), never below a legible minimum.
    const QSize v = m_mapsArea->viewport()->size();
    return QSize(std::max(v.width(), 240), std::max(v.height(), 180));
}

void FabricationDialog::showPreview() {
    const QSize size = mapsSize();
    if (!m_job) {
        if (m_traceMask) m_preview->setPixmap(displayPixmap(m_traceOverlay.scaled(size, Qt::KeepAspectRatio, Qt::SmoothTransformation)));
        else m_preview->clear();
        return;
    }
    const int ink = m_inkView->currentIndex() - 1;
    m_toolpath->setInk(ink);
    m_preview->setPixmap(displayPixmap(renderJobPreview(*m_job, ink, size)));
}

void FabricationDialog::setPreviewInk(int ink) { m_inkView->setCurrentIndex(ink + 1); }

QImage FabricationDialog::liftoffMapsImage() const { return m_preview->pixmap().toImage(); }

bool FabricationDialog::saveJob(const QString& path, QString* error) {
    if (!m_job) return false;
    if (Status s = saveJobFile(path.toStdString(), *m_job); !s) {
        if (error) *error = errorText(s.error());
        return false;
    }
    return true;
}

bool FabricationDialog::exportGcode(const QString& path, QString* error) {
    if (!m_job) return false;
    if (Status s = writeFileAtomically(path.toStdString(), plainGcode(*m_job)); !s) {
        if (error) *error = errorText(s.error());
        return false;
    }
    return true;
}

} // namespace skinscreen::ui
