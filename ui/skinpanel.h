#pragma once
// The Skin panel: the current skin as a swatch with its name, always in view; a searchable
// swatch picker over the library (Monk scale, CIE skins) and the user's own skins; and the ways
// to add one: pick from a photo, import a measured spectrum (CGATS), load a skin file.

#include <QWidget>

class QLabel;
class QLineEdit;
class QListView;
class QSortFilterProxyModel;

namespace skinscreen::ui {

class StudioDocument;

class SkinPanel : public QWidget {
    Q_OBJECT
public:
    explicit SkinPanel(StudioDocument* document, QWidget* parent = nullptr);

    /// Narrows the swatches to names or ids containing `text` (case-insensitive).
    void setFilter(const QString& text);
    /// How many swatches the filter leaves.
    int visibleCount() const;
    QString currentName() const;

signals:
    /// The artist chose a skin in the picker.
    void skinChosen(const QString& id);
    void pickFromPhotoRequested();
    void importSpectrumRequested();
    void loadSkinFileRequested();

private:
    void showCurrent();

    StudioDocument* m_doc;
    QLabel* m_swatch = nullptr;
    QLabel* m_name = nullptr;
    QLineEdit* m_search = nullptr;
    QListView* m_list = nullptr;
    QSortFilterProxyModel* m_filter = nullptr;
};

} // namespace skinscreen::ui
