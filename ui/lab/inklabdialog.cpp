#include "inklabdialog.h"
#include "displaycolour.h"
#include "errortext.h"

#include "gamutplot.h"

#include <skinscreen/gamut/gamutdescriptor.h>
#include <skinscreen/io/files.h>
#include <skinscreen/io/materialio.h>

#include <QLocale>
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

namespace skinscreen::ui {

InkLabDialog::InkLabDialog(const Device& device, const Substrate& skin, std::shared_ptr<const TiledImage> design, QWidget* parent)
    : QDialog(parent), m_device(device), m_skin(skin), m_design(std::move(design)) {
    setObjectName(QStringLiteral("inkLabDialog"));
    setWindowTitle(tr("Ink Lab — a new ink for %1").arg(QString::fromStdString(skin.name.empty() ? skin.id : skin.name)));
    auto* v = new QVBoxLayout(this);
    auto* intro = new QLabel(tr("Designs the K and S spectra of one more ink that, beside the %1 inks, brings the target colours "
                                "closest on this skin (Eq. 11), and shows how far the gamut grows.")
                                 .arg(device.inkCount()),
                             this);
    intro->setWordWrap(true);
    v->addWidget(intro);
    auto* form = new QFormLayout;
    m_targets = new QComboBox(this);
    m_targets->addItem(tr("The design's colours this skin misses"), int(Targets::Design));
    m_targets->addItem(tr("The 24 ColorChecker colours"), int(Targets::ColorChecker));
    m_targets->addItem(tr("CIELAB values from a file…"), int(Targets::File));
    if (!m_design) m_targets->setCurrentIndex(1);
    form->addRow(tr("Targets:"), m_targets);
    m_bound = new QCheckBox(tr("Bound the new ink's scattering (S ≤ 0.1, as inkjet inks)"), this);
    m_bound->setChecked(true);
    form->addRow(QString(), m_bound);
    v->addLayout(form);
    m_run = new QPushButton(tr("Design the Ink"), this);
    m_run->setDefault(true);
    m_progress = new ProgressRow(this);
    m_progress->row()->insertWidget(0, m_run);
    m_task.attach(m_progress);
    v->addWidget(m_progress);
    m_text = new QLabel(this);
    m_text->setWordWrap(true);
    m_text->setTextInteractionFlags(Qt::TextSelectableByMouse);
    v->addWidget(m_text);
    m_plot = new QLabel(this);
    m_plot->setMinimumSize(600, 300);
    m_plot->setAlignment(Qt::AlignCenter);
    v->addWidget(m_plot, 1);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    m_use = buttons->addButton(tr("Use This Device"), QDialogButtonBox::AcceptRole);
    m_saveDevice = buttons->addButton(tr("Save Device…"), QDialogButtonBox::ActionRole);
    m_saveSpectra = buttons->addButton(tr("Save K and S…"), QDialogButtonBox::ActionRole);
    for (QPushButton* b : {m_use, m_saveDevice, m_saveSpectra}) b->setEnabled(false);
    v->addWidget(buttons);

    connect(m_targets, &QComboBox::activated, this, [this](int i) {
        if (Targets(m_targets->itemData(i).toInt()) != Targets::File) return;
        const QString path = QFileDialog::getOpenFileName(this, tr("CIELAB Targets"), QString(), tr("Text files (*.txt *.csv);;All files (*)"));
        QString e;
        if (path.isEmpty() || !loadTargets(path, &e)) {
            if (!e.isEmpty()) QMessageBox::warning(this, tr("Cannot read the targets"), e);
            m_targets->setCurrentIndex(m_design ? 0 : 1);
        }
    });
    connect(m_run, &QPushButton::clicked, this, &InkLabDialog::run);
    connect(m_progress->cancelButton(), &QPushButton::clicked, this, &InkLabDialog::cancel);
    connect(m_use, &QPushButton::clicked, this, [this] {
        useResult();
        accept();
    });
    connect(m_saveDevice, &QPushButton::clicked, this, &InkLabDialog::saveDevice);
    connect(m_saveSpectra, &QPushButton::clicked, this, &InkLabDialog::saveSpectra);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

InkLabDialog::~InkLabDialog() {
    // The work holds copies of everything it reads; it is asked to stop and waited for, so that
    // no result arrives at a dialog that is gone.
    m_task.cancelAndWait();
}

void InkLabDialog::setTargets(Targets t) { m_targets->setCurrentIndex(m_targets->findData(int(t))); }

bool InkLabDialog::loadTargets(const QString& path, QString* error) {
    auto text = readTextFile(path.toStdString(), 1u << 20);
    auto parsed = text ? parseLabTargets(*text, QFileInfo(path).fileName().toStdString()) : Result<std::vector<Lab>>(text.error());
    if (!parsed) {
        if (error) *error = errorText(parsed.error());
        return false;
    }
    m_fileTargets = *parsed;
    m_fileName = QFileInfo(path).fileName();
    m_targets->setItemText(m_targets->findData(int(Targets::File)), tr("CIELAB values from %1 (%2)").arg(m_fileName).arg(m_fileTargets.size()));
    setTargets(Targets::File);
    return true;
}

void InkLabDialog::setScatterBound(bool on) { m_bound->setChecked(on); }

std::vector<Lab> InkLabDialog::currentTargets(QString* why) const {
    switch (Targets(m_targets->currentData().toInt())) {
    case Targets::ColorChecker: return colorCheckerTargets();
    case Targets::File:
        if (m_fileTargets.empty()) *why = tr("Choose a file of CIELAB values first.");
        return m_fileTargets;
    case Targets::Design:
        if (!m_design) *why = tr("There is no design; choose the ColorChecker colours or a file.");
        return {};
    }
    return {};
}

void InkLabDialog::run() {
    if (m_running) return;
    QString why;
    const Targets which = Targets(m_targets->currentData().toInt());
    std::vector<Lab> targets = currentTargets(&why);
    if (!why.isEmpty()) {
        m_text->setText(why);
        return;
    }
    InkLabOptions o;
    o.boundScatter = m_bound->isChecked();
    m_result.reset();
    m_plot->clear();
    m_plotImage = QImage();
    for (QPushButton* b : {m_use, m_saveDevice, m_saveSpectra}) b->setEnabled(false);
    m_text->setText(tr("Designing…"));
    m_running = true;
    m_run->setEnabled(false);
    m_task.start(
        [device = m_device, skin = m_skin, design = m_design, targets = std::move(targets), which, o](
            const RunControl& run) mutable -> Result<InkLabResult> {
            if (which == Targets::Design) {
                run.report(0.01, tr("finding the design's colours this skin misses").toStdString());
                targets = missedDesignColours(design->toImage(), device, skin);
                if (targets.empty())
                    return makeError(ErrorCode::InvalidArgument,
                                     tr("Every colour of the design shows on this skin (within 5 ΔE00): a new ink has nothing to gain.").toStdString());
            }
            o.run = run;
            return designInk(device, skin, targets, o);
        });
}

void InkLabDialog::cancel() {
    if (!m_running) return;
    m_task.cancel();
    m_text->setText(tr("Cancelling…"));
}

bool InkLabDialog::isRunning() const { return m_running; }

void InkLabDialog::onFinished() {
    m_running = false;
    m_run->setEnabled(true);
    const Result<InkLabResult> r = m_task.result();
    if (!r) {
        m_text->setText(r.error().code == ErrorCode::Cancelled ? tr("Cancelled; nothing was changed.")
                                                               : errorText(r.error()).toHtmlEscaped());
        emit runFinished();
        return;
    }
    m_result = *r;
    const InkLabResult& x = *m_result;
    auto pct = [](double v) { return QLocale().toString(100 * v, 'f', 2); };
    QString t = tr("<b>%1 targets</b>: ΔE00 mean %2 → %3, max %4 → %5<br>"
                   "Gamut on this skin: volume %6 → %7 ΔE³, sRGB inside %8 % → %9 %, L* %10–%11 → %12–%13")
                    .arg(x.targets.size())
                    .arg(QLocale().toString(x.meanBefore, 'f', 2)).arg(QLocale().toString(x.meanAfter, 'f', 2)).arg(QLocale().toString(x.maxBefore, 'f', 2)).arg(QLocale().toString(x.maxAfter, 'f', 2))
                    .arg(QLocale().toString(x.before.volume, 'f', 0)).arg(QLocale().toString(x.after.volume, 'f', 0)).arg(pct(x.before.srgbShare), pct(x.after.srgbShare))
                    .arg(QLocale().toString(x.before.lightnessMin, 'f', 1)).arg(QLocale().toString(x.before.lightnessMax, 'f', 1))
                    .arg(QLocale().toString(x.after.lightnessMin, 'f', 1)).arg(QLocale().toString(x.after.lightnessMax, 'f', 1));
    if (x.nothingToGain) t = tr("<b>Nothing to gain</b>: %1").arg(translated(x.note).toHtmlEscaped());
    else if (!x.note.english().empty()) t += QStringLiteral("<br>") + translated(x.note).toHtmlEscaped();
    if (!x.nothingToGain)
        t += tr("<br>The new ink's liftoff model is assumed: once it exists, measure a ramp (Tools ▸ Calibrate).");
    m_text->setText(t);
    if (x.beforeGamut && x.afterGamut) {
        const std::vector<GamutPlotSeries> series = {
            {tr("%1 inks").arg(m_device.inkCount()), x.beforeGamut.get(), seriesColour(0)},
            {tr("with the new ink"), x.afterGamut.get(), seriesColour(1)}};
        std::vector<Lab> dots;
        for (const InkLabTarget& tg : x.targets) dots.push_back(tg.target);
        m_plotImage = renderGamutPlot(series, QSize(1000, 500), true, dots);
        m_plot->setPixmap(displayPixmap(m_plotImage).scaled(m_plot->size(), Qt::KeepAspectRatio, Qt::SmoothTransformation));
    }
    for (QPushButton* b : {m_use, m_saveDevice, m_saveSpectra}) b->setEnabled(!x.nothingToGain);
    emit runFinished();
}

QString InkLabDialog::resultText() const { return m_text->text(); }

void InkLabDialog::useResult() {
    if (m_result && !m_result->nothingToGain) emit useDevice(m_result->device);
}

void InkLabDialog::saveDevice() {
    if (!m_result) return;
    const QString path = QFileDialog::getSaveFileName(this, tr("Save Device"), QStringLiteral("device-with-lab-ink.json"), tr("Devices (*.json)"));
    if (path.isEmpty()) return;
    if (Status s = saveDeviceFile(path.toStdString(), m_result->device); !s)
        QMessageBox::warning(this, tr("Cannot save the device"), errorText(s.error()));
}

void InkLabDialog::saveSpectra() {
    if (!m_result) return;
    const QString path = QFileDialog::getSaveFileName(this, tr("Save K and S"), QStringLiteral("lab-ink.txt"), tr("CGATS (*.txt *.cgats)"));
    if (path.isEmpty()) return;
    if (Status s = writeFileAtomically(path.toStdString(), inkSpectraToCgats(m_result->ink)); !s)
        QMessageBox::warning(this, tr("Cannot save the spectra"), errorText(s.error()));
}

} // namespace skinscreen::ui
