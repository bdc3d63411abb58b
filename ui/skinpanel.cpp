#include "skinpanel.h"

#include "studiodocument.h"
#include "substratelistmodel.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QVBoxLayout>

namespace skinscreen::ui {

namespace {
// Matches the name or the id.
class SkinFilter : public QSortFilterProxyModel {
public:
    using QSortFilterProxyModel::QSortFilterProxyModel;
    void setNeedle(const QString& needle) {
        m_needle = needle.trimmed();
        invalidateFilter();
    }

protected:
    bool filterAcceptsRow(int row, const QModelIndex& parent) const override {
        const QModelIndex i = sourceModel()->index(row, 0, parent);
        return m_needle.isEmpty() || i.data(Qt::DisplayRole).toString().contains(m_needle, Qt::CaseInsensitive) ||
               i.data(SubstrateListModel::IdRole).toString().contains(m_needle, Qt::CaseInsensitive);
    }

private:
    QString m_needle;
};
} // namespace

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
    connect(m_list, &QListView::activated, this, [this](const QModelIndex& i) {
        emit skinChosen(i.data(SubstrateListModel::IdRole).toString());
    });
    connect(m_list, &QListView::clicked, this, [this](const QModelIndex& i) {
        emit skinChosen(i.data(SubstrateListModel::IdRole).toString());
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

void SkinPanel::setFilter(const QString& text) {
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
    if (row >= 0) m_list->setCurrentIndex(m_filter->mapFromSource(m_doc->substrateModel()->index(row)));
}

} // namespace skinscreen::ui
