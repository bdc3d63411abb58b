#include "substratelistmodel.h"
#include "displaycolour.h"

#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/library/library.h>

#include <QIcon>
#include <QPixmap>

namespace skinscreen::ui {

SubstrateListModel::SubstrateListModel(QObject* parent)
    : QAbstractListModel(parent), m_items(substrateLibrary()) {}

int SubstrateListModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(m_items.size());
}

QColor SubstrateListModel::swatch(const Substrate& s) {
    static const Colorimeter cm;
    Spectrum R;
    for (int b = 0; b < Spectrum::kBands; ++b)
        R[b] = kubelkaMunkReflectance(s.material.K[b] / s.material.S[b]);
    return displayColor(clampUnit(labToSrgb(cm.lab(R))));
}

QVariant SubstrateListModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const Substrate& s = m_items[static_cast<std::size_t>(index.row())];
    switch (role) {
    case Qt::DisplayRole:
        return QString::fromStdString(s.name);
    case Qt::ToolTipRole:
        return QString::fromStdString(s.id + "\n" + s.provenance);
    case Qt::DecorationRole: {
        // The same pixmap when selected: the style's selected tint turned a brown skin grey.
        QPixmap px(32, 32);
        px.fill(swatch(s));
        QIcon icon;
        for (QIcon::Mode mode : {QIcon::Normal, QIcon::Selected, QIcon::Active}) icon.addPixmap(px, mode);
        return icon;
    }
    case IdRole:
        return QString::fromStdString(s.id);
    default:
        return {};
    }
}

int SubstrateListModel::rowOf(const QString& id) const {
    for (std::size_t i = 0; i < m_items.size(); ++i)
        if (QString::fromStdString(m_items[i].id) == id)
            return static_cast<int>(i);
    return -1;
}

int SubstrateListModel::addSubstrate(const Substrate& s) {
    const int existing = rowOf(QString::fromStdString(s.id));
    if (existing >= 0) {
        m_items[static_cast<std::size_t>(existing)] = s;
        emit dataChanged(index(existing), index(existing));
        return existing;
    }
    const int row = rowCount();
    beginInsertRows({}, row, row);
    m_items.push_back(s);
    endInsertRows();
    return row;
}

void SubstrateListModel::setUserSubstrates(const std::vector<Substrate>& user) {
    beginResetModel();
    m_items = substrateLibrary();
    for (const Substrate& s : user) {
        auto it = std::find_if(m_items.begin(), m_items.end(), [&](const Substrate& e) { return e.id == s.id; });
        if (it != m_items.end())
            *it = s;
        else
            m_items.push_back(s);
    }
    endResetModel();
}

} // namespace skinscreen::ui
