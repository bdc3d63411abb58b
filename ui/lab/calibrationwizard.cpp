#include "calibrationwizard.h"
#include "displaycolour.h"
#include "errortext.h"

#include "calibrationplots.h"

#include <skinscreen/calibration/virtuallab.h>
#include <skinscreen/io/files.h>
#include <skinscreen/io/materialio.h>
#include <skinscreen/library/library.h>

#include <QLocale>
#include <QCheckBox>
#include <QDateTime>
#include <QFileInfo>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QSaveFile>
#include <QScrollArea>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QWizardPage>

namespace skinscreen::ui {

struct CalibrationWizard::FitResult {
    std::optional<DeviceCalibration> device;
    std::optional<SkinFit> skin;
    std::optional<Error> error;
};

// Pages whose completeness the wizard decides.
class ImportPage : public QWizardPage {
public:
    explicit ImportPage(CalibrationWizard* w) : m_w(w) {}
    bool isComplete() const override {
        return m_w->mode() == CalibrationWizard::Mode::Device ? m_w->hasInput(CalibrationWizard::Input::Primaries)
                                                              : m_w->hasInput(CalibrationWizard::Input::Skin);
    }
    void changed() { emit completeChanged(); }

private:
    CalibrationWizard* m_w;
};

class FitPage : public QWizardPage {
public:
    explicit FitPage(CalibrationWizard* w) : m_w(w) {}
    void initializePage() override { m_w->startFit(); }
    bool isComplete() const override {
        return !m_w->isFitting() && (m_w->calibratedDevice() || m_w->calibratedSkin());
    }
    void changed() { emit completeChanged(); }

private:
    CalibrationWizard* m_w;
};

namespace {

QLabel* wrapLabel(const QString& text, QWidget* parent) {
    auto* l = new QLabel(text, parent);
    l->setWordWrap(true);
    return l;
}

QString labText(const Lab& l) {
    return QStringLiteral("%1 / %2 / %3") /* not commas: the decimal comma of many languages */.arg(QLocale().toString(l.L, 'f', 1)).arg(QLocale().toString(l.a, 'f', 1)).arg(QLocale().toString(l.b, 'f', 1));
}

} // namespace

CalibrationWizard::CalibrationWizard(const Device& current, QWidget* parent) : QWizard(parent), m_current(current) {
    setWindowTitle(tr("Calibrate"));
    setObjectName(QStringLiteral("calibrationWizard"));
    // Targets are placed with the current device as prior; should it be unusable, with the
    // reference device.
    const Device& prior = current.validate() ? current : referenceDevice();
    m_primaries = *primariesTarget(prior);
    m_ramps = *rampsTarget(prior);
    m_skin = *skinTarget(prior);
    buildPages();
    m_task.onStep([this](const QString& t) {
        if (!t.isEmpty()) m_fitStatus->setText(t);
    });
    resize(820, 640);
}

CalibrationWizard::~CalibrationWizard() {
    m_task.cancelAndWait();
}

const CalibrationTarget& CalibrationWizard::targetFor(Input input) const {
    switch (input) {
    case Input::Primaries: return m_primaries;
    case Input::Ramps: return m_ramps;
    case Input::Skin: return m_skin;
    }
    return m_primaries;
}

void CalibrationWizard::buildPages() {
    // 1. Target.
    auto* target = new QWizardPage(this);
    target->setTitle(tr("Calibration target"));
    target->setSubTitle(tr("Choose what to calibrate, save the target, tattoo it and measure every patch."));
    auto* tl = new QVBoxLayout(target);
    m_deviceMode = new QRadioButton(tr("The machine and its inks (primaries target, plus the liftoff ramps)"), target);
    m_skinMode = new QRadioButton(tr("A new skin sheet, with the current inks (skin set: five patches)"), target);
    m_deviceMode->setChecked(true);
    connect(m_deviceMode, &QRadioButton::toggled, this, [this](bool on) { setMode(on ? Mode::Device : Mode::Skin); });
    tl->addWidget(m_deviceMode);
    tl->addWidget(m_skinMode);
    m_targetNote = wrapLabel(QString(), target);
    tl->addWidget(m_targetNote);
    auto* scroll = new QScrollArea(target);
    m_targetPicture = new QLabel(scroll);
    scroll->setWidget(m_targetPicture);
    scroll->setWidgetResizable(true);
    tl->addWidget(scroll, 1);
    auto* save = new QPushButton(tr("Save Target Files…"), target);
    connect(save, &QPushButton::clicked, this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Folder for the Target Files"));
        QString e;
        if (!dir.isEmpty() && !saveTargetFiles(dir, &e))
            QMessageBox::warning(this, tr("Cannot save the target"), e);
    });
    tl->addWidget(save, 0, Qt::AlignLeft);
    setPage(TargetPageId, target);

    // 2. Import.
    m_importPage = new ImportPage(this);
    m_importPage->setTitle(tr("Import measurements"));
    m_importPage->setSubTitle(tr("CGATS (i1Profiler, ArgyllCMS .ti3) or CSV, any wavelength grid; patches are matched by SAMPLE_ID."));
    auto* il = new QVBoxLayout(m_importPage);
    auto* form = new QFormLayout;
    const QString names[3] = {tr("Primaries:"), tr("Ramps (optional):"), tr("Skin set:")};
    for (int i = 0; i < 3; ++i) {
        auto* row = new QHBoxLayout;
        m_inputLabels[i] = new QLabel(tr("not loaded"), m_importPage);
        m_inputButtons[i] = new QPushButton(tr("Browse…"), m_importPage);
        row->addWidget(m_inputLabels[i], 1);
        row->addWidget(m_inputButtons[i]);
        form->addRow(names[i], row);
        connect(m_inputButtons[i], &QPushButton::clicked, this, [this, i] {
            const QString path = QFileDialog::getOpenFileName(this, tr("Open Measurements"), QString(),
                                                              tr("Measurements (*.txt *.cgats *.ti3 *.csv *.tsv);;All files (*)"));
            QString e;
            if (!path.isEmpty() && !loadMeasurements(Input(i), path, &e))
                QMessageBox::warning(this, tr("Cannot import the measurements"), e);
        });
    }
    il->addLayout(form);
    auto* lab = new QPushButton(tr("Use Virtual Lab Measurements"), m_importPage);
    lab->setToolTip(tr("Simulate tattooing and measuring the target with the virtual lab's machine (realistic noise)"));
    connect(lab, &QPushButton::clicked, this, &CalibrationWizard::useVirtualLab);
    il->addWidget(lab, 0, Qt::AlignLeft);
    m_importStatus = wrapLabel(QString(), m_importPage);
    il->addWidget(m_importStatus);
    il->addStretch(1);
    setPage(ImportPageId, m_importPage);

    // 3. Fit.
    m_fitPage = new FitPage(this);
    m_fitPage->setTitle(tr("Fit"));
    m_fitPage->setSubTitle(tr("Kubelka–Munk fit with Ceres (method Eq. 4–6); the current device stays untouched until you save."));
    auto* fl = new QVBoxLayout(m_fitPage);
    m_progress = new ProgressRow(m_fitPage, tr("Cancel Fit"));
    m_task.attach(m_progress);
    m_fitStatus = wrapLabel(QString(), m_fitPage);
    fl->addWidget(m_progress);
    fl->addWidget(m_fitStatus);
    fl->addStretch(1);
    setPage(FitPageId, m_fitPage);

    // 4. Review.
    auto* review = new QWizardPage(this);
    review->setTitle(tr("Review"));
    auto* rl = new QVBoxLayout(review);
    m_reviewSummary = wrapLabel(QString(), review);
    rl->addWidget(m_reviewSummary);
    m_reviewTabs = new QTabWidget(review);
    m_spectra = new QLabel(m_reviewTabs);
    m_swatches = new QLabel(m_reviewTabs);
    m_histogram = new QLabel(m_reviewTabs);
    m_table = new QTableWidget(m_reviewTabs);
    m_table->setColumnCount(5);
    m_table->setHorizontalHeaderLabels({tr("Patch"), tr("Contents"), tr("ΔE00"), tr("Measured L*a*b*"), tr("Predicted L*a*b*")});
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSortingEnabled(true);
    m_reviewTabs->addTab(m_swatches, tr("Measured | Predicted"));
    m_reviewTabs->addTab(m_histogram, tr("ΔE00 Histogram"));
    m_reviewTabs->addTab(m_table, tr("ΔE00 Table"));
    m_reviewTabs->addTab(m_spectra, tr("K and S Spectra"));
    rl->addWidget(m_reviewTabs, 1);
    setPage(ReviewPageId, review);

    // 5. Save.
    auto* savePage = new QWizardPage(this);
    savePage->setTitle(tr("Save"));
    auto* sl = new QFormLayout(savePage);
    m_name = new QLineEdit(savePage);
    m_skinId = new QLineEdit(savePage);
    m_skinId->setPlaceholderText(tr("e.g. client-0412"));
    m_useNow = new QCheckBox(tr("Use it in the studio now"), savePage);
    m_useNow->setChecked(true);
    auto* toFile = new QPushButton(tr("Save to File…"), savePage);
    connect(toFile, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save Calibration"), QString(), tr("JSON (*.json)"));
        if (path.isEmpty())
            return;
        Status s;
        if (auto d = calibratedDevice())
            s = saveDeviceFile(path.toStdString(), *d);
        else if (auto k = calibratedSkin())
            s = saveSubstrateFile(path.toStdString(), *k);
        if (!s)
            QMessageBox::warning(this, tr("Cannot save"), errorText(s.error()));
    });
    sl->addRow(tr("Name:"), m_name);
    sl->addRow(tr("Skin id:"), m_skinId);
    sl->addRow(QString(), m_useNow);
    sl->addRow(QString(), toFile);
    setPage(SavePageId, savePage);

    connect(this, &QWizard::currentIdChanged, this, [this](int id) {
        if (id == ReviewPageId)
            fillReview();
        if (id == SavePageId) {
            m_skinId->setEnabled(m_mode == Mode::Skin);
            if (m_name->text().isEmpty())
                m_name->setText(m_mode == Mode::Device ? tr("My machine") : tr("New skin"));
            if (m_mode == Mode::Skin && m_skinId->text().isEmpty())
                m_skinId->setText(QStringLiteral("skin-%1").arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmm"))));
        }
    });
    refreshTargetPage();
    refreshImportPage();
}

void CalibrationWizard::setMode(Mode mode) {
    if (mode == m_mode && m_targetPicture && !m_targetPicture->pixmap().isNull())
        return;
    m_mode = mode;
    m_deviceMode->setChecked(mode == Mode::Device);
    m_skinMode->setChecked(mode == Mode::Skin);
    m_result.reset();
    refreshTargetPage();
    refreshImportPage();
}

void CalibrationWizard::refreshTargetPage() {
    const CalibrationTarget& t = m_mode == Mode::Device ? m_primaries : m_skin;
    const Device& prior = m_current.validate() ? m_current : referenceDevice();
    m_targetPicture->setPixmap(displayPixmap(renderTargetPicture(t, prior, 7.0)));
    m_targetNote->setText(m_mode == Mode::Device
                              ? tr("Primaries: %1 patches of 6 mm (each ink at 25/50/75/100 % coverage, combined up to 100 %). "
                                   "Ramps: %2 patches, each ink alone from 0.5 to 2.4 mm. Save the target files, tattoo "
                                   "both targets on the white sheet, measure every patch keeping its SAMPLE_ID.")
                                    .arg(m_primaries.patches.size())
                                    .arg(m_ramps.patches.size())
                              : tr("Skin set: the bare sheet and each ink at its strongest level (%1 patches). Tattoo it "
                                   "on the new skin sheet and measure every patch.")
                                    .arg(m_skin.patches.size()));
}

void CalibrationWizard::refreshImportPage() {
    const bool dev = m_mode == Mode::Device;
    for (int i = 0; i < 3; ++i) {
        const bool shown = dev ? i < 2 : i == 2;
        m_inputLabels[i]->setEnabled(shown);
        m_inputButtons[i]->setEnabled(shown);
        m_inputLabels[i]->setText(m_inputs[i] ? tr("%1 (%2 patches)").arg(m_inputPaths[i]).arg(m_inputs[i]->samples.size())
                                              : tr("not loaded"));
    }
    m_importPage->changed();
}

bool CalibrationWizard::hasInput(Input input) const { return m_inputs[int(input)].has_value(); }

bool CalibrationWizard::loadMeasurements(Input input, const QString& path, QString* error) {
    auto m = loadSpectralMeasurements(path.toStdString());
    Status matched;
    if (m) {
        auto mm = matchMeasurements(targetFor(input), *m, path.toStdString());
        if (!mm)
            matched = mm.error();
    }
    if (!m || !matched) {
        const QString e = m ? errorText(matched.error()) : errorText(m.error());
        m_importStatus->setText(tr("Not imported: %1").arg(e));
        if (error)
            *error = e;
        return false;
    }
    m_inputs[int(input)] = std::move(*m);
    m_inputPaths[int(input)] = QFileInfo(path).fileName();
    m_importStatus->setText(tr("Imported %1.").arg(QFileInfo(path).fileName()));
    m_result.reset();
    refreshImportPage();
    return true;
}

void CalibrationWizard::useVirtualLab() {
    const Device truth = virtualLabDevice();
    if (m_mode == Mode::Device) {
        m_inputs[0] = simulateMeasurements(m_primaries, truth, truth.base, {});
        m_inputs[1] = simulateMeasurements(m_ramps, truth, truth.base, {});
        m_inputPaths[0] = m_inputPaths[1] = tr("virtual lab");
    } else {
        m_inputs[2] = simulateMeasurements(m_skin, truth, *findSubstrate("monk-05"), {});
        m_inputPaths[2] = tr("virtual lab, Monk 5 sheet");
    }
    m_importStatus->setText(tr("Virtual-lab measurements with realistic noise."));
    m_result.reset();
    refreshImportPage();
}

void CalibrationWizard::startFit() {
    if (isFitting())
        return;
    m_error.clear();
    m_result.reset();
    m_fitStatus->setText(tr("Fitting…"));
    const Mode mode = m_mode;
    const Device current = m_current;
    auto primaries = m_inputs[0], ramps = m_inputs[1], skin = m_inputs[2];
    const QString primariesName = m_inputPaths[0].isEmpty() ? tr("primaries") : m_inputPaths[0];
    const QString rampsName = m_inputPaths[1].isEmpty() ? tr("ramps") : m_inputPaths[1];
    const CalibrationTarget* st = &m_skin;
    m_task.start([=](const RunControl& run) {
        auto result = std::make_shared<FitResult>();
        CalibrationOptions o;
        o.run = run;
        if (mode == Mode::Device) {
            // The CLI's flow: a ramps set that does not match is an error, never dropped.
            const NamedMeasurements p{&*primaries, primariesName.toStdString()};
            const NamedMeasurements r{ramps ? &*ramps : nullptr, rampsName.toStdString()};
            auto cal = calibrateDeviceFromMeasurements(p, ramps ? &r : nullptr, current.validate() ? current : referenceDevice(), 5, o);
            if (cal)
                result->device = std::move(*cal);
            else
                result->error = cal.error();
        } else {
            auto ms = matchMeasurements(*st, *skin, "skin");
            if (!ms) {
                result->error = ms.error();
                return result;
            }
            auto fit = fitSkin(*ms, current, "new-skin", "New skin", o);
            if (fit)
                result->skin = std::move(*fit);
            else
                result->error = fit.error();
        }
        return result;
    });
    m_fitPage->changed();
}

void CalibrationWizard::cancelFit() { m_task.cancel(); }

bool CalibrationWizard::isFitting() const { return m_task.isRunning(); }

void CalibrationWizard::onFitDone() {
    m_result = m_task.result();
    const bool ok = m_result && !m_result->error;
    m_progress->end(ok);
    if (ok) {
        const ErrorStats s = reviewStats();
        m_fitStatus->setText(tr("Done: mean %1, max %2 ΔE00. Continue to review the fit.").arg(QLocale().toString(s.mean, 'f', 2)).arg(QLocale().toString(s.max, 'f', 2)));
    } else {
        m_error = m_result && m_result->error ? errorText(*m_result->error) : tr("no result");
        m_fitStatus->setText(tr("The fit did not succeed: %1").arg(m_error));
    }
    m_fitPage->changed();
    emit fitFinished(ok);
}

ErrorStats CalibrationWizard::reviewStats() const {
    if (!m_result)
        return {};
    if (m_result->device)
        return m_result->device->crossValidation ? m_result->device->crossValidation->stats
                                                 : ErrorStats::of(m_result->device->primaries.training);
    if (m_result->skin)
        return m_result->skin->stats;
    return {};
}

void CalibrationWizard::fillReview() {
    if (!m_result || (!m_result->device && !m_result->skin))
        return;
    std::vector<PatchError> shown;
    const Device* dev = nullptr;
    QString summary;
    if (m_result->device) {
        const DeviceCalibration& c = *m_result->device;
        shown = c.crossValidation ? c.crossValidation->heldOut : c.primaries.training;
        dev = &c.device;
        const ErrorStats t = ErrorStats::of(c.primaries.training);
        summary = tr("Fit: mean %1, std %2, max %3 ΔE00 over %4 patches.").arg(QLocale().toString(t.mean, 'f', 2)).arg(QLocale().toString(t.std, 'f', 2)).arg(QLocale().toString(t.max, 'f', 2)).arg(t.count);
        if (c.crossValidation) {
            const ErrorStats& s = c.crossValidation->stats;
            summary += QLatin1Char(' ') + tr("%1-fold cross-validation: mean %2, std %3, max %4 ΔE00 (the paper reports 2.6 / 1.1 / 5.2).")
                                              .arg(c.crossValidation->folds).arg(QLocale().toString(s.mean, 'f', 2)).arg(QLocale().toString(s.std, 'f', 2)).arg(QLocale().toString(s.max, 'f', 2));
        }
    } else {
        shown = m_result->skin->errors;
        const ErrorStats& s = m_result->skin->stats;
        summary = tr("Skin fit: mean %1, std %2, max %3 ΔE00 over the five patches (the paper reports 0.84 / 0.64 / 2.22).")
                      .arg(QLocale().toString(s.mean, 'f', 2)).arg(QLocale().toString(s.std, 'f', 2)).arg(QLocale().toString(s.max, 'f', 2));
    }
    m_reviewSummary->setText(summary);
    m_swatches->setPixmap(displayPixmap(renderSwatches(shown, {760, 420})));
    m_histogram->setPixmap(displayPixmap(renderErrorHistogram(shown, {700, 320})));
    m_spectra->setPixmap(dev ? displayPixmap(renderSpectraPlot(*dev, {760, 320})) : QPixmap());
    m_reviewTabs->setTabEnabled(3, dev != nullptr);
    m_table->setSortingEnabled(false);
    m_table->setRowCount(int(shown.size()));
    for (int r = 0; r < int(shown.size()); ++r) {
        const PatchError& e = shown[std::size_t(r)];
        m_table->setItem(r, 0, new QTableWidgetItem(QString::fromStdString(e.id)));
        m_table->setItem(r, 1, new QTableWidgetItem(QString::fromStdString(e.label)));
        auto* de = new QTableWidgetItem;
        de->setData(Qt::DisplayRole, std::round(e.deltaE00 * 100) / 100);
        m_table->setItem(r, 2, de);
        m_table->setItem(r, 3, new QTableWidgetItem(labText(e.measured)));
        m_table->setItem(r, 4, new QTableWidgetItem(labText(e.predicted)));
    }
    m_table->setSortingEnabled(true);
}

std::optional<Device> CalibrationWizard::calibratedDevice() const {
    if (!m_result || !m_result->device || isFitting())
        return std::nullopt;
    Device d = m_result->device->device;
    if (m_name && !m_name->text().trimmed().isEmpty())
        d.name = m_name->text().trimmed().toStdString();
    return d;
}

std::optional<Substrate> CalibrationWizard::calibratedSkin() const {
    if (!m_result || !m_result->skin || isFitting())
        return std::nullopt;
    Substrate s = m_result->skin->substrate;
    if (m_skinId && !m_skinId->text().trimmed().isEmpty())
        s.id = m_skinId->text().trimmed().toStdString();
    if (m_name && !m_name->text().trimmed().isEmpty())
        s.name = m_name->text().trimmed().toStdString();
    return s;
}

bool CalibrationWizard::useInStudio() const { return m_useNow && m_useNow->isChecked(); }

bool CalibrationWizard::saveTargetFiles(const QString& dirPath, QString* error) {
    const QDir dir(dirPath);
    const Device& prior = m_current.validate() ? m_current : referenceDevice();
    std::vector<const CalibrationTarget*> targets;
    if (m_mode == Mode::Device)
        targets = {&m_primaries, &m_ramps};
    else
        targets = {&m_skin};
    for (const CalibrationTarget* t : targets) {
        const QString name = QString::fromStdString(toString(t->kind));
        if (Status s = writeFileAtomically(dir.filePath(name + QStringLiteral("-template.txt")).toStdString(), measurementTemplate(*t)); !s) {
            if (error) *error = errorText(s.error());
            return false;
        }
        QSaveFile f(dir.filePath(name + QStringLiteral("-layout.png")));
        if (!f.open(QIODevice::WriteOnly) || !renderTargetPicture(*t, prior).save(&f, "PNG") || !f.commit()) {
            if (error) *error = tr("cannot write '%1': %2").arg(f.fileName(), f.errorString());
            return false;
        }
    }
    return true;
}

void CalibrationWizard::done(int result) {
    if (isFitting()) m_task.cancelAndWait();
    QWizard::done(result);
}

} // namespace skinscreen::ui
