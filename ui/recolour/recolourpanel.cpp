#include "recolourpanel.h"
#include "displaycolour.h"
#include "errortext.h"

#include "recolourcontroller.h"

#include <QLocale>
#include <QColorDialog>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPainter>
#include <QPushButton>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace skinscreen::ui {
namespace {

QColor toColor(const Rgb& c) { return QColor::fromRgbF(float(std::clamp(c.r, 0.0, 1.0)), float(std::clamp(c.g, 0.0, 1.0)), float(std::clamp(c.b, 0.0, 1.0))); }
/// For the swatches: as the monitor must be sent them (toColor is the colour itself, for the picker).
QColor shown(const Rgb& c) { return displayColor(c); }
QColor shown(const Lab& l) { return displayColor(clampUnit(labToSrgb(l))); }

// Two halves: the colour to paint (left or top) and what it shows as on the skin.
QIcon swatch(const QColor& design, const QColor& shown, const QSize& size, bool vertical) {
    QPixmap pm(size);
    pm.fill(Qt::transparent);
    QPainter p(&pm);
    if (vertical) {
        p.fillRect(QRect(0, 0, size.width(), size.height() / 2), design);
        p.fillRect(QRect(0, size.height() / 2, size.width(), size.height() - size.height() / 2), shown);
    } else {
        p.fillRect(QRect(0, 0, size.width() / 2, size.height()), design);
        p.fillRect(QRect(size.width() / 2, 0, size.width() - size.width() / 2, size.height()), shown);
    }
    p.setPen(QColor(90, 90, 90));
    p.drawRect(QRect(QPoint(0, 0), size - QSize(1, 1)));
    return QIcon(pm);
}

QString reasonText(const std::string& r) {
    if (r == "invisible") return RecolourPanel::tr("will not show");
    if (r == "shifted") return RecolourPanel::tr("shifted");
    if (r == "merges") return RecolourPanel::tr("merges with another key");
    return QString::fromStdString(r);
}

} // namespace

RecolourPanel::RecolourPanel(RecolourController* controller, QWidget* parent) : QWidget(parent), m_controller(controller) {
    setObjectName(QStringLiteral("recolourPanel"));
    auto* v = new QVBoxLayout(this);
    m_status = new QLabel(tr("Fitting the design's key colours…"), this);
    m_status->setWordWrap(true);
    v->addWidget(m_status);
    m_keys = new QTreeWidget(this);
    m_keys->setColumnCount(3);
    m_keys->setHeaderLabels({tr("Key"), tr("Share"), tr("On this skin")});
    m_keys->setRootIsDecorated(false);
    m_keys->setIconSize(QSize(36, 18));
    m_keys->header()->setSectionResizeMode(2, QHeaderView::Stretch);
    m_keys->setToolTip(tr("Each key colour of the design: left half as drawn, right half as it will look healed on this skin. "
                          "Click one, or click the design, to get replacements."));
    // Room for five keys (a typical design's) however the docks share the height.
    m_keys->setMinimumHeight(m_keys->header()->sizeHint().height() + 5 * 22 + 2 * m_keys->frameWidth());
    v->addWidget(m_keys, 1);
    m_proposalTitle = new QLabel(this);
    m_proposalTitle->setWordWrap(true);
    v->addWidget(m_proposalTitle);
    m_proposalBox = new QWidget(this);
    m_proposalRow = new QHBoxLayout(m_proposalBox);
    m_proposalRow->setContentsMargins(0, 0, 0, 0);
    m_proposalRow->addStretch(1);
    m_proposalBox->setMinimumHeight(40 + 2 * fontMetrics().height() + 12); // a swatch, its score and tie-break
    v->addWidget(m_proposalBox);
    auto* form = new QFormLayout;
    m_tOld = new QDoubleSpinBox(this);
    m_tOld->setRange(0, 100);
    m_tOld->setValue(m_controller->proposalOptions().tOld);
    m_tOld->setSuffix(tr(" ΔE00"));
    m_tOld->setToolTip(tr("How different from the old colour a replacement must be"));
    m_tSkin = new QDoubleSpinBox(this);
    m_tSkin->setRange(0, 100);
    m_tSkin->setValue(m_controller->proposalOptions().tSkin);
    m_tSkin->setSuffix(tr(" ΔE00"));
    m_tSkin->setToolTip(tr("How far from the bare skin a replacement must be to show"));
    form->addRow(tr("Differ from the old colour by:"), m_tOld);
    form->addRow(tr("Stand out from the skin by:"), m_tSkin);
    v->addLayout(form);
    auto* buttons = new QHBoxLayout;
    m_manual = new QPushButton(tr("Pick Colour…"), this);
    m_manual->setToolTip(tr("Choose a colour by hand; it is taken to the nearest colour the inks make on this skin"));
    m_reset = new QPushButton(tr("Reset Colours"), this);
    m_reset->setToolTip(tr("Back to the design's own colours"));
    buttons->addWidget(m_manual);
    buttons->addWidget(m_reset);
    v->addLayout(buttons);

    auto options = [this] {
        ProposalOptions o = m_controller->proposalOptions();
        o.tOld = m_tOld->value();
        o.tSkin = m_tSkin->value();
        m_controller->setProposalOptions(o);
    };
    connect(m_tOld, &QDoubleSpinBox::editingFinished, this, options);
    connect(m_tSkin, &QDoubleSpinBox::editingFinished, this, options);
    connect(m_keys, &QTreeWidget::itemClicked, this, [this](QTreeWidgetItem* item) { m_controller->pick(item->data(0, Qt::UserRole).toInt()); });
    connect(m_manual, &QPushButton::clicked, this, &RecolourPanel::pickByHand);
    connect(m_reset, &QPushButton::clicked, m_controller, &RecolourController::resetColours);
    connect(m_controller, &RecolourController::paletteChanged, this, &RecolourPanel::refreshKeys);
    connect(m_controller, &RecolourController::reportsChanged, this, &RecolourPanel::refreshKeys);
    connect(m_controller, &RecolourController::proposalsChanged, this, &RecolourPanel::refreshProposals);
    connect(m_controller, &RecolourController::statusText, m_status, &QLabel::setText);
    refreshKeys();
    refreshProposals();
}

int RecolourPanel::keyRows() const { return m_keys->topLevelItemCount(); }

QString RecolourPanel::keyRowText(int row) const {
    const QTreeWidgetItem* i = m_keys->topLevelItem(row);
    return i ? QStringLiteral("%1 · %2 · %3").arg(i->text(0), i->text(1), i->text(2)) : QString();
}

int RecolourPanel::proposalButtons() const { return m_proposalBox->findChildren<QToolButton*>().size(); }

QToolButton* RecolourPanel::proposalButton(int index) const {
    for (QToolButton* b : m_proposalBox->findChildren<QToolButton*>())
        if (b->property("proposal").toInt() == index) return b;
    return nullptr;
}

void RecolourPanel::refreshKeys() {
    m_keys->clear();
    const auto palette = m_controller->palette();
    m_manual->setEnabled(palette != nullptr);
    if (!palette) return;
    const auto& reports = m_controller->reports();
    const std::vector<Rgb> colours = m_controller->currentColours();
    int problems = 0;
    for (std::size_t k = 0; k < palette->keys().size(); ++k) {
        const bool reviewed = k < reports.size();
        auto* item = new QTreeWidgetItem(m_keys);
        item->setData(0, Qt::UserRole, int(k));
        item->setText(0, QString::fromStdString(hexColour(colours[k])));
        item->setText(1, QStringLiteral("%1 %").arg(QLocale().toString(palette->keys()[k].share * 100, 'f', 1)));
        item->setIcon(0, swatch(shown(colours[k]), reviewed ? shown(reports[k].predicted) : shown(colours[k]), QSize(36, 18), false));
        if (!reviewed) {
            item->setText(2, tr("(waiting for the preview)"));
            continue;
        }
        const KeyReport& r = reports[k];
        QStringList why;
        for (const std::string& s : r.reasons) why << reasonText(s);
        item->setText(2, r.problem() ? QStringLiteral("⚠ ") + why.join(QStringLiteral(", "))
                                     : tr("shows (%1 ΔE00 from the skin)").arg(QLocale().toString(r.toSkin, 'f', 1)));
        QStringList figures;
        for (const Message& m : r.reasonMessages({})) figures << translated(m);
        item->setToolTip(2, r.problem() ? figures.join(QStringLiteral("; ")) : item->text(2));
        if (r.problem()) {
            ++problems;
            QFont f = item->font(2);
            f.setBold(true);
            item->setFont(2, f);
            item->setForeground(2, QColor(200, 40, 40));
        }
        if (int(k) == m_controller->picked()) item->setSelected(true);
    }
    if (reports.empty()) return;
    if (problems) {
        m_status->setText(tr("%n key colour(s) will not look right on this skin (hatched on the canvas). "
                             "Click one to get replacements.", "", problems));
        return;
    }
    // Beside the status line's share of the inked area outside the gamut: the keys are judged
    // as the preview shows them, mapped into the gamut, and none moved too far to be itself.
    double largestShift = 0;
    for (const KeyReport& r : reports) largestShift = std::max(largestShift, r.shift);
    m_status->setText(tr("Every key colour shows on this skin: as the preview maps it into what the inks make here, "
                         "none is lost on the skin or merges with another, and none moves more than %1 ΔE00 "
                         "(the largest move is %2 ΔE00).")
                          .arg(QLocale().toString(ProblemThresholds{}.shifted, 'f', 0))
                          .arg(QLocale().toString(largestShift, 'f', 1)));
}

QString RecolourPanel::statusText() const { return m_status->text(); }

void RecolourPanel::refreshProposals() {
    for (QToolButton* b : m_proposalBox->findChildren<QToolButton*>()) b->deleteLater();
    const int key = m_controller->picked();
    const auto& props = m_controller->proposals();
    if (key < 0) {
        m_proposalTitle->setText(m_controller->lastError().isEmpty() ? tr("Click a key colour, here or on the design, for replacements.")
                                                                     : m_controller->lastError());
        return;
    }
    if (props.empty()) {
        m_proposalTitle->setText(tr("No replacement: %1").arg(m_controller->lastError()));
        return;
    }
    m_proposalTitle->setText(tr("Replacements for %1 (hover to preview, click to use):")
                                 .arg(QString::fromStdString(hexColour(m_controller->currentColours()[std::size_t(key)]))));
    for (std::size_t i = 0; i < props.size(); ++i) {
        const Proposal& p = props[i];
        auto* b = new QToolButton(m_proposalBox);
        b->setProperty("proposal", int(i));
        b->setIcon(swatch(shown(p.design), shown(p.predicted), QSize(40, 40), true));
        b->setIconSize(QSize(40, 40));
        // Proposals often tie on Eq. 9's score (it counts harmonious pairs): the tie-break, the
        // sum of the harmonies, is shown then.
        bool tied = false;
        for (std::size_t j = 0; j < props.size(); ++j)
            tied = tied || (j != i && std::abs(props[j].score - p.score) < 1e-9);
        b->setText(tied ? tr("%1 (Σ %2)").arg(QLocale().toString(p.score, 'f', 2), QLocale().toString(p.harmonySum, 'f', 2))
                        : QLocale().toString(p.score, 'f', 2));
        b->setToolButtonStyle(Qt::ToolButtonTextUnderIcon);
        b->setToolTip(tr("Paint %1; it shows as L* %2 a* %3 b* %4.\nScore %5 (Eq. 9): %6 harmonious pairs with the skin and the other keys; "
                         "equal scores are ranked by the sum of the harmonies (%9).\n"
                         "%7 ΔE00 from the old colour, %8 ΔE00 from the skin.")
                          .arg(QString::fromStdString(hexColour(p.design)))
                          .arg(QLocale().toString(p.predicted.L, 'f', 1)).arg(QLocale().toString(p.predicted.a, 'f', 1)).arg(QLocale().toString(p.predicted.b, 'f', 1))
                          .arg(QLocale().toString(p.score, 'f', 3)).arg(p.harmoniousPairs)
                          .arg(QLocale().toString(p.deltaEOld, 'f', 1)).arg(QLocale().toString(p.deltaESkin, 'f', 1))
                          .arg(QLocale().toString(p.harmonySum, 'f', 2)));
        b->installEventFilter(this);
        connect(b, &QToolButton::clicked, this, [this, i] { m_controller->accept(int(i)); });
        m_proposalRow->insertWidget(int(i), b);
    }
}

bool RecolourPanel::eventFilter(QObject* watched, QEvent* event) {
    if (auto* b = qobject_cast<QToolButton*>(watched)) {
        if (event->type() == QEvent::Enter) emit proposalHovered(b->property("proposal").toInt());
        else if (event->type() == QEvent::Leave) emit proposalHovered(-1);
    }
    return QWidget::eventFilter(watched, event);
}

void RecolourPanel::pickByHand() {
    const int key = m_controller->picked();
    if (key < 0) {
        m_proposalTitle->setText(tr("Click a key colour first."));
        return;
    }
    const Rgb start = m_controller->currentColours()[std::size_t(key)];
    QColorDialog dialog(toColor(start), this);
    dialog.setWindowTitle(tr("Colour for %1 (the nearest the inks make on this skin is used)").arg(QString::fromStdString(hexColour(start))));
    connect(&dialog, &QColorDialog::currentColorChanged, this, &RecolourPanel::pickerColour);
    if (dialog.exec() == QDialog::Accepted) {
        const QColor c = dialog.selectedColor();
        if (const auto near = m_controller->nearestInGamut({c.redF(), c.greenF(), c.blueF()})) {
            m_controller->setKeyColour(key, near->design);
            m_status->setText(tr("Painted %1: the nearest to the chosen colour this skin shows (%2 ΔE00 from it).")
                                  .arg(QString::fromStdString(hexColour(near->design))).arg(QLocale().toString(near->deltaEOld, 'f', 1)));
        }
    }
    emit pickerColour(QColor());
}

} // namespace skinscreen::ui
