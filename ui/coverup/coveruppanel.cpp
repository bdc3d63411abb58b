#include "coveruppanel.h"
#include "displaycolour.h"

#include "coverupcontroller.h"
#include "designloader.h"
#include "studiodocument.h"

#include <skinscreen/library/library.h>
#include <skinscreen/recolour/recolour.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QSlider>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace skinscreen::ui {

CoverupPane::CoverupPane(const QString& title, QWidget* parent) : QWidget(parent), m_title(title) {
    setMinimumSize(120, 100);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void CoverupPane::setImage(const QImage& image) {
    m_image = image;
    update();
}

void CoverupPane::setOverlay(const QImage& over, double opacity) {
    m_over = over;
    m_opacity = opacity;
    update();
}

void CoverupPane::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), palette().window());
    const int titleH = fontMetrics().height() + 4;
    p.drawText(QRect(0, 0, width(), titleH), Qt::AlignCenter, m_title);
    const QRect area = rect().adjusted(2, titleH, -2, -2);
    if (m_image.isNull()) {
        p.setPen(palette().color(QPalette::PlaceholderText));
        p.drawText(area, Qt::AlignCenter | Qt::TextWordWrap, tr("—"));
        return;
    }
    const QSize s = m_image.size().scaled(area.size(), Qt::KeepAspectRatio);
    const QRect target(area.x() + (area.width() - s.width()) / 2, area.y() + (area.height() - s.height()) / 2, s.width(), s.height());
    p.setRenderHint(QPainter::SmoothPixmapTransform);
    p.drawImage(target, m_image);
    if (!m_over.isNull() && m_opacity > 0) {
        p.setOpacity(m_opacity);
        p.drawImage(target, m_over);
    }
}

CoverupPanel::CoverupPanel(CoverupController* controller, StudioDocument* document, QWidget* parent)
    : QWidget(parent), m_controller(controller), m_doc(document) {
    auto* layout = new QVBoxLayout(this);
    auto* top = new QHBoxLayout;
    m_load = new QPushButton(tr("Load Old Tattoo…"), this);
    m_load->setToolTip(tr("The tattoo to cover: an image of its design, a job file of this studio, or a photo of it healed on the skin"));
    m_remove = new QPushButton(tr("Remove"), this);
    m_remove->setToolTip(tr("No cover-up: the design is tattooed on bare skin"));
    m_showOnCanvas = new QPushButton(tr("Show on Canvas"), this);
    m_showOnCanvas->setObjectName(QStringLiteral("coverupShowOnCanvas"));
    m_showOnCanvas->setToolTip(tr("The old tattoo under the new design on the main canvas: drag it there to align it; "
                                  "View ▸ View Mode has the plan and the rule of thumb too"));
    connect(m_showOnCanvas, &QPushButton::clicked, this, &CoverupPanel::showOnCanvasRequested);
    top->addWidget(m_load);
    top->addWidget(m_remove);
    top->addWidget(m_showOnCanvas);
    top->addStretch();
    layout->addLayout(top);
    m_file = new QLabel(tr("No old tattoo: load one to plan a cover-up."), this);
    m_file->setWordWrap(true);
    layout->addWidget(m_file);

    auto* form = new QFormLayout;
    m_kind = new QComboBox(this);
    m_kind->addItem(tr("The old design (as it was tattooed)"), int(ProjectCoverup::OldKind::Image));
    m_kind->addItem(tr("A photo of the healed tattoo"), int(ProjectCoverup::OldKind::Photo));
    m_kind->addItem(tr("A job file of this studio"), int(ProjectCoverup::OldKind::Job));
    form->addRow(tr("The old image is:"), m_kind);
    m_oldSkin = new QComboBox(this);
    m_oldSkin->setToolTip(tr("The skin the old tattoo's separation was planned on (for an old design or job)"));
    form->addRow(tr("Old tattoo planned on:"), m_oldSkin);
    auto spin = [this](double lo, double hi, double step, int decimals, const QString& suffix) {
        auto* b = new QDoubleSpinBox(this);
        b->setRange(lo, hi);
        b->setSingleStep(step);
        b->setDecimals(decimals);
        b->setSuffix(suffix);
        b->setKeyboardTracking(false);
        return b;
    };
    m_dx = spin(-20000, 20000, 1, 1, tr(" px"));
    m_dy = spin(-20000, 20000, 1, 1, tr(" px"));
    m_scale = spin(0.01, 100, 0.01, 3, tr(" ×"));
    auto* offsets = new QHBoxLayout;
    offsets->addWidget(m_dx);
    offsets->addWidget(m_dy);
    form->addRow(tr("Offset (x, y):"), offsets);
    form->addRow(tr("Scale:"), m_scale);
    m_opacity = new QSlider(Qt::Horizontal, this);
    m_opacity->setRange(0, 100);
    m_opacity->setToolTip(tr("How strongly the new design is drawn over the old tattoo, to align them"));
    form->addRow(tr("New design over old:"), m_opacity);
    layout->addLayout(form);

    auto* progressRow = new QHBoxLayout;
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 1000);
    m_progress->setTextVisible(true);
    m_cancel = new QPushButton(tr("Cancel"), this);
    m_cancel->setEnabled(false);
    progressRow->addWidget(m_progress);
    progressRow->addWidget(m_cancel);
    layout->addLayout(progressRow);

    auto* grid = new QGridLayout;
    const QString titles[4] = {tr("Old on skin (new design over it)"), tr("New, as planned"), tr("New, by the rule of thumb"),
                               tr("ΔE00 of the plan (red ≥ 10)")};
    for (int i = 0; i < 4; ++i) {
        m_panes[i] = new CoverupPane(titles[i], this);
        grid->addWidget(m_panes[i], i / 2, i % 2);
    }
    layout->addLayout(grid, 1);
    m_figures = new QLabel(this);
    m_figures->setWordWrap(true);
    m_figures->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_figures);
    m_pairs = new QTreeWidget(this);
    m_pairs->setRootIsDecorated(false);
    m_pairs->setHeaderLabels({tr("Old"), tr("New"), tr("Pixels"), tr("Plan ΔE00"), tr("Rule ΔE00"), tr("Note")});
    m_pairs->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    layout->addWidget(m_pairs, 1);

    connect(m_load, &QPushButton::clicked, this, &CoverupPanel::chooseOldTattoo);
    connect(m_remove, &QPushButton::clicked, m_controller, &CoverupController::remove);
    connect(m_cancel, &QPushButton::clicked, m_controller, &CoverupController::cancel);
    connect(m_kind, &QComboBox::activated, this, [this](int i) {
        if (m_syncing) return;
        m_controller->setOldKind(ProjectCoverup::OldKind(m_kind->itemData(i).toInt()));
    });
    connect(m_oldSkin, &QComboBox::activated, this, [this](int i) {
        if (!m_syncing) m_controller->setOldSubstrate(m_oldSkin->itemData(i).toString());
    });
    for (QDoubleSpinBox* b : {m_dx, m_dy, m_scale})
        connect(b, &QDoubleSpinBox::valueChanged, this, &CoverupPanel::alignmentEdited);
    connect(m_opacity, &QSlider::valueChanged, this, [this](int v) {
        if (!m_syncing) m_controller->setOpacity(v / 100.0);
    });
    connect(m_doc, &StudioDocument::coverupChanged, this, &CoverupPanel::syncFromDocument);
    connect(m_doc, &StudioDocument::userSubstratesChanged, this, &CoverupPanel::fillSkins);
    connect(m_controller, &CoverupController::planningStarted, this, [this] {
        m_progress->setValue(0);
        m_progress->setFormat(tr("Planning…"));
        m_cancel->setEnabled(true);
    });
    connect(m_controller, &CoverupController::progress, this, [this](int v, const QString& what) {
        m_progress->setValue(v);
        m_progress->setFormat(what.isEmpty() ? tr("Planning… %p%") : what + QStringLiteral(" %p%"));
    });
    connect(m_controller, &CoverupController::outcomeChanged, this, &CoverupPanel::showOutcome);
    fillSkins();
    syncFromDocument();
    showOutcome();
}

void CoverupPanel::fillSkins() {
    m_syncing = true;
    const QString current = m_oldSkin->currentData().toString();
    m_oldSkin->clear();
    m_oldSkin->addItem(tr("The client's skin"), QString());
    for (const Substrate& s : substrateLibrary()) m_oldSkin->addItem(QString::fromStdString(s.name), QString::fromStdString(s.id));
    for (const Substrate& s : m_doc->userSubstrates()) m_oldSkin->addItem(QString::fromStdString(s.name), QString::fromStdString(s.id));
    m_oldSkin->setCurrentIndex(std::max(0, m_oldSkin->findData(current)));
    m_syncing = false;
    syncFromDocument();
}

void CoverupPanel::chooseOldTattoo() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Load Old Tattoo"), QString(),
                                                      tr("Old tattoos: designs, photos and jobs (*.png *.jpg *.jpeg *.tif *.tiff *.psd *.svg *.webp *.json);;") +
                                                          designFileFilter() + tr(";;Tattoo jobs (*.json)"));
    if (path.isEmpty()) return;
    QString error;
    std::optional<ProjectCoverup::OldKind> kind;
    if (!path.endsWith(QLatin1String(".json"), Qt::CaseInsensitive) && m_kind->currentData().toInt() == int(ProjectCoverup::OldKind::Photo))
        kind = ProjectCoverup::OldKind::Photo;
    if (!m_controller->loadOld(path, kind, &error))
        QMessageBox::warning(this, tr("Cannot load the old tattoo"),
                             tr("%1\n\nChoose an image of the old design, a photo of it healed, or a job file of this studio.").arg(error));
}

void CoverupPanel::syncFromDocument() {
    m_syncing = true;
    const auto& c = m_doc->coverup();
    const bool on = c.has_value();
    for (QWidget* w : std::initializer_list<QWidget*>{m_remove, m_showOnCanvas, m_kind, m_oldSkin, m_dx, m_dy, m_scale, m_opacity}) w->setEnabled(on);
    if (on) {
        const QString kind = c->oldKind == ProjectCoverup::OldKind::Job     ? tr("job")
                             : c->oldKind == ProjectCoverup::OldKind::Photo ? tr("photo")
                                                                            : tr("design");
        m_file->setText(tr("Old tattoo: %1 (%2)").arg(QString::fromStdString(c->fileName), kind));
        m_kind->setCurrentIndex(m_kind->findData(int(c->oldKind)));
        m_kind->setEnabled(c->oldKind != ProjectCoverup::OldKind::Job);
        m_oldSkin->setCurrentIndex(std::max(0, m_oldSkin->findData(QString::fromStdString(c->oldSubstrateId))));
        m_oldSkin->setEnabled(c->oldKind != ProjectCoverup::OldKind::Photo);
        m_dx->setValue(c->dx);
        m_dy->setValue(c->dy);
        m_scale->setValue(c->scale);
        m_opacity->setValue(int(std::lround(c->opacity * 100)));
    } else {
        m_file->setText(tr("No old tattoo: load one to plan a cover-up."));
    }
    m_syncing = false;
    showOutcome();
}

void CoverupPanel::alignmentEdited() {
    if (m_syncing) return;
    m_controller->setAlignment(m_dx->value(), m_dy->value(), m_scale->value());
}

QString CoverupPanel::figuresText() const { return m_figures->text(); }

int CoverupPanel::pairRows() const { return m_pairs->topLevelItemCount(); }

void CoverupPanel::showOutcome() {
    const auto o = m_controller->outcome();
    const bool planning = m_controller->isPlanning();
    m_cancel->setEnabled(planning);
    if (!planning) {
        m_progress->setValue(o ? 1000 : 0);
        m_progress->setFormat(o ? tr("Planned") : QString());
    }
    const QLocale loc;
    if (!m_doc->coverup()) {
        for (CoverupPane* p : m_panes) p->setImage({}), p->setOverlay({}, 0);
        m_figures->setText(QString());
        m_pairs->clear();
        return;
    }
    if (!o) {
        m_figures->setText(m_controller->lastError().isEmpty() ? tr("Planning…") : m_controller->lastError());
        return;
    }
    m_panes[0]->setImage(o->oldOnSkin);
    m_panes[0]->setOverlay(o->designImage, m_doc->coverup()->opacity);
    m_panes[1]->setImage(o->planned);
    m_panes[2]->setImage(o->rule);
    m_panes[3]->setImage(o->heat);
    const CoverupPlan& pl = *o->plan;
    QString text = tr("Plan (Eq. 10): mean %1 ΔE00 (max %2) · rule of thumb: mean %3 (max %4) · %5 of %6 pixels cannot be reached (> 5 ΔE00)")
                       .arg(loc.toString(pl.meanDeltaE, 'f', 2), loc.toString(pl.maxDeltaE, 'f', 2), loc.toString(pl.naiveMeanDeltaE, 'f', 2),
                            loc.toString(pl.naiveMaxDeltaE, 'f', 2), loc.toString(qulonglong(pl.unreachablePixels)),
                            loc.toString(qulonglong(pl.inkedPixels)));
    // The second figure (issue 31, item 10): what the old ink does, told from what this skin
    // cannot show whatever is under it.
    text += QStringLiteral("\n") +
            tr("The old ink: %1 pixels come out more than 5 ΔE00 worse than the same colours on bare skin; %2 of the unreachable "
               "pixels cannot be reached on bare skin either (this skin's own gamut)")
                .arg(loc.toString(qulonglong(pl.worseThanBarePixels)), loc.toString(qulonglong(pl.unreachableOnBareSkinPixels)));
    if (!m_controller->lastError().isEmpty()) text += QStringLiteral("\n") + m_controller->lastError();
    if (!pl.warning.empty()) text += QStringLiteral("\n") + tr("Warning: %1").arg(QString::fromStdString(pl.warning));
    m_figures->setText(text);
    m_pairs->clear();
    std::vector<const CoverupPair*> pairs;
    for (const CoverupPair& pr : pl.pairs) pairs.push_back(&pr);
    std::sort(pairs.begin(), pairs.end(), [](auto* a, auto* b) { return a->pixels > b->pixels; });
    if (pairs.size() > 60) pairs.resize(60); // the largest; an antialiased edge has many tiny ones
    auto swatch = [](const Rgb& c) {
        QPixmap px(16, 16);
        px.fill(displayColor(c));
        return QIcon(px);
    };
    for (const CoverupPair* pr : pairs) {
        auto* item = new QTreeWidgetItem(m_pairs);
        if (pr->oldColour) {
            item->setIcon(0, swatch(*pr->oldColour));
            item->setText(0, QString::fromStdString(hexColour(*pr->oldColour)));
        } else {
            item->setText(0, tr("bare skin"));
        }
        item->setIcon(1, swatch(pr->newColour));
        item->setText(1, QString::fromStdString(hexColour(pr->newColour)));
        item->setText(2, loc.toString(qulonglong(pr->pixels)));
        item->setText(3, loc.toString(pr->deltaE, 'f', 2));
        item->setText(4, loc.toString(pr->naiveDeltaE, 'f', 2));
        item->setText(5, !pr->reachable ? tr("cannot be reached over the old ink") : pr->noInkNeeded ? tr("no ink needed") : QString());
    }
}

} // namespace skinscreen::ui
