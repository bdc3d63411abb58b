#pragma once
// The Recolour panel: the design's key colours with what each shows as on the skin, the problem
// keys marked (invisible, shifted, merging, with the figures), and for the picked key (click it
// here or on the canvas) the proposed replacements as swatches with their Eq. 9 scores. Hovering
// a swatch previews it on the canvas (a view-sized proxy); clicking accepts it (undoable). A
// picker limited to the skin's gamut and Reset Colours are offered too.

#include <QWidget>

class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QToolButton;
class QTreeWidget;
class QHBoxLayout;

namespace skinscreen::ui {

class RecolourController;

class RecolourPanel : public QWidget {
    Q_OBJECT
public:
    explicit RecolourPanel(RecolourController* controller, QWidget* parent = nullptr);

    /// The rows of the key list (for tests): one per key.
    int keyRows() const;
    /// The row's text, e.g. "#ffd500 · 15 % · invisible: …".
    QString keyRowText(int row) const;
    int proposalButtons() const;
    QToolButton* proposalButton(int index) const;
    /// What the panel says of the keys as a whole (under the list).
    QString statusText() const;

signals:
    /// A proposal is hovered (its index), or the pointer left them (−1).
    void proposalHovered(int index);
    /// The manual picker shows `colour` (encoded sRGB 0–1) for the picked key, or ended (invalid).
    void pickerColour(const QColor& colour);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void refreshKeys();
    void refreshProposals();
    void pickByHand();

    RecolourController* m_controller;
    QLabel* m_status = nullptr;
    QTreeWidget* m_keys = nullptr;
    QLabel* m_proposalTitle = nullptr;
    QWidget* m_proposalBox = nullptr;
    QHBoxLayout* m_proposalRow = nullptr;
    QPushButton* m_manual = nullptr;
    QPushButton* m_reset = nullptr;
    QDoubleSpinBox* m_tOld = nullptr;
    QDoubleSpinBox* m_tSkin = nullptr;
};

} // namespace skinscreen::ui
