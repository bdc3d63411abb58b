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

    /// Narrows the swatches to names or ids containing `text` (searchKey: case, separators and
    /// leading zeros aside).
    void setFilter(const QString& text);
    /// The list of swatches (keyboard focus, tests).
    QListView* list() const { return m_list; }
    /// How many swatches the filter leaves.
    int visibleCount() const;
    QString currentName() const;

protected:
    /// Ctrl+Z and Ctrl+Shift+Z in the search field undo and redo the document's edits (the
    /// field's own text undo took them: issue 31), not the typing.
    bool eventFilter(QObject* watched, QEvent* event) override;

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
    bool m_quiet = false; // the panel moves the list's current row itself
};

/// `text` as the skin search compares it: case-folded, runs of spaces, hyphens and underscores
/// as one space, numbers without leading zeros ("Monk-08" → "monk 8").
QString searchKey(const QString& text);

} // namespace skinscreen::ui
