#pragma once
// The substrate library (and substrates the user loads from files) as a list model, each row
// with its bare colour as a swatch.

#include <skinscreen/km/material.h>

#include <QAbstractListModel>

#include <vector>

namespace skinscreen::ui {

class SubstrateListModel : public QAbstractListModel {
    Q_OBJECT
public:
    enum Roles { IdRole = Qt::UserRole + 1, LabRole };

    explicit SubstrateListModel(QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;

    const Substrate& substrate(int row) const { return m_items[static_cast<std::size_t>(row)]; }
    /// Row of the substrate with this id, or -1.
    int rowOf(const QString& id) const;
    /// Adds (or replaces, by id) a substrate loaded from a file; returns its row.
    int addSubstrate(const Substrate& substrate);
    /// The library followed by these skins (one with a library id replaces that entry).
    void setUserSubstrates(const std::vector<Substrate>& user);

    /// The bare substrate's colour as sRGB for swatches.
    static QColor swatch(const Substrate& substrate);

private:
    std::vector<Substrate> m_items;
};

} // namespace skinscreen::ui
