#include "skinpanel.h"

#include "studiodocument.h"
#include "substratelistmodel.h"

#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QPushButton>
#include <QScopedValueRollback>
#include <QSortFilterProxyModel>
#include <QVBoxLayout>

namespace skinscreen::ui {

namespace {
// Matches the name or the id the way people write them: case, spaces, hyphens and underscores
// alike, and a number's leading zeros left out ("monk 08", "Monk-8" and "monk-08" all find
// "Monk 8 (#604134)", id monk-08).
class SkinFilter : public QSortFilterProxyModel {
public:
    using QSortFilterProxyModel::QSortFilterProxyModel;
    void setNeedle(const QString& needle) {
        m_needle = searchKey(needle);
        invalidateFilter();
    }

protected:
    bool filterAcceptsRow(int row, const QModelIndex& parent) const override {
        const QModelIndex i = sourceModel()->index(row, 0, parent);
        return m_needle.isEmpty() || searchKey(i.data(Qt::DisplayRole).toString()).contains(m_needle) ||
               searchKey(i.data(SubstrateListModel::IdRole).toString()).contains(m_needle);
    }

private:
    QString m_needle;
};
} // namespace

QString searchKey(const QString& text) {
    QString out;
    bool separator = false;
    for (int i = 0; i < text.size(); ++i) {
        const QChar c = text[i];
        if (c.isSpace() || c == QLatin1Char('-') || c == QLatin1Char('_')) {
            separator = !out.isEmpty();
            continue;
        }
        if (separator) out += QLatin1Char(' ');
        separator = false;
        // A leading zero of a number ("08"), not a lone zero nor one after a digit or a point.
        const bool startsNumber = out.isEmpty() || !(out.back().isDigit() || out.back() == QLatin1Char('.'));
        if (c == QLatin1Char('0') && startsNumber && i + 1 < text.size() && text[i + 1].isDigit()) continue;
        out += c.toCaseFolded();
    }
    return out;
}

SkinPanel::SkinPanel(StudioDocument* document, QWidget* parent) : QWidget(parent), m_doc(document) {
    auto* layout = new QVBoxLayout(this);
    auto* current = new QHBoxLayout;
    m_swatch = new QLabel(this);
    m_swatch->setFixedSize(40, 40);
    m_swatch->setToolTip(tr("The client's skin as the studio predicts on it"));
    m_name = new QLabel(this);
    m_name->setWordWrap(true);
    current->addWidget(m_swatch);
    current->addWidget(m_name, 1);
    layout->addLayout(current);

    m_search = new QLineEdit(this);
    m_search->setPlaceholderText(tr("Search skins (Monk, TCS, your own)…"));
    m_search->setClearButtonEnabled(true);
    layout->addWidget(m_search);
    m_filter = new SkinFilter(this);
    m_filter->setSourceModel(document->substrateModel());
    m_list = new QListView(this);
    m_list->setModel(m_filter);
    m_list->setIconSize(QSize(32, 32));
    m_list->setUniformItemSizes(true);
    m_list->setToolTip(tr("Click a swatch to predict on that skin"));
    layout->addWidget(m_list, 1);
    connect(m_search, &QLineEdit::textChanged, this, &SkinPanel::setFilter);
    m_search->installEventFilter(this);
    connect(m_list, &QListView::activated, this, [this](const QModelIndex& i) {
        emit skinChosen(i.data(SubstrateListModel::IdRole).toString());
    });
    connect(m_list, &QListView::clicked, this, [this](const QModelIndex& i) {
        emit skinChosen(i.data(SubstrateListModel::IdRole).toString());
    });
    // The arrow keys choose as they move, as in any picker (Enter was needed); a move the
    // panel makes itself (showing the current skin, the search narrowing the list) chooses
    // nothing.
    connect(m_list->selectionModel(), &QItemSelectionModel::currentChanged, this, [this](const QModelIndex& i) {
        if (m_quiet || !i.isValid()) return;
        const QString id = i.data(SubstrateListModel::IdRole).toString();
        if (id != m_doc->substrateId()) emit skinChosen(id);
    });

    auto* photo = new QPushButton(tr("Pick from &Photo…"), this);
    photo->setToolTip(tr("Click bare skin in a photo of the client (optionally a white card for white balance)"));
    auto* spectrum = new QPushButton(tr("Import &Spectrum…"), this);
    spectrum->setToolTip(tr("A spectrometer's measurement of the bare skin (CGATS, i1Profiler, ArgyllCMS .ti3)"));
    auto* file = new QPushButton(tr("Load Skin &File…"), this);
    connect(photo, &QPushButton::clicked, this, &SkinPanel::pickFromPhotoRequested);
    connect(spectrum, &QPushButton::clicked, this, &SkinPanel::importSpectrumRequested);
    connect(file, &QPushButton::clicked, this, &SkinPanel::loadSkinFileRequested);
    layout->addWidget(photo);
    layout->addWidget(spectrum);
    layout->addWidget(file);

    connect(document, &StudioDocument::substrateChanged, this, &SkinPanel::showCurrent);
    connect(document, &StudioDocument::userSubstratesChanged, this, &SkinPanel::showCurrent);
    showCurrent();
}

bool SkinPanel::eventFilter(QObject* watched, QEvent* event) {
    if (watched == m_search && event->type() == QEvent::ShortcutOverride) {
        auto* key = static_cast<QKeyEvent*>(event);
        if (key->matches(QKeySequence::Undo) || key->matches(QKeySequence::Redo)) {
            event->ignore(); // not the line edit's: the window's Undo and Redo take the shortcut
            return true;
        }
    }
    return QWidget::eventFilter(watched, event);
}

void SkinPanel::setFilter(const QString& text) {
    const QScopedValueRollback quiet(m_quiet, true);
    if (m_search->text() != text) m_search->setText(text);
    static_cast<SkinFilter*>(m_filter)->setNeedle(text);
}

int SkinPanel::visibleCount() const { return m_filter->rowCount(); }

QString SkinPanel::currentName() const { return m_name->text(); }

void SkinPanel::showCurrent() {
    const Substrate& s = m_doc->substrate();
    QPixmap px(40, 40);
    px.fill(SubstrateListModel::swatch(s));
    m_swatch->setPixmap(px);
    m_name->setText(QString::fromStdString(s.name));
    m_name->setToolTip(QString::fromStdString(s.id + "\n" + s.provenance));
    const int row = m_doc->substrateModel()->rowOf(m_doc->substrateId());
    const QScopedValueRollback quiet(m_quiet, true);
    if (row >= 0) m_list->setCurrentIndex(m_filter->mapFromSource(m_doc->substrateModel()->index(row)));
}

} // namespace skinscreen::ui
