#pragma once
// The Cover-up panel: load the old tattoo (an image of its design, a job file, or a photo of it
// healed), align it over the new design (offset, scale, opacity; undoable), and see side by side
// the old tattoo on the skin with the new design over it, the new design as planned (Eq. 10), the
// new design by the artists' rule of thumb, and the ΔE00 heat map of what cannot be reached, with
// the figures per colour pair. Planning runs on the pool with progress and cancel.

#include <QImage>
#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSlider;
class QTreeWidget;

namespace skinscreen::ui {

class CoverupController;
class StudioDocument;

/// One picture of the panel, scaled to fit with its aspect, titled; an overlay (the new design
/// over the old tattoo) can be drawn on top at an opacity.
class CoverupPane : public QWidget {
    Q_OBJECT
public:
    explicit CoverupPane(const QString& title, QWidget* parent = nullptr);
    void setImage(const QImage& image);
    /// `over` drawn on top of the image at `opacity` (0: not at all).
    void setOverlay(const QImage& over, double opacity);
    const QImage& image() const { return m_image; }
    QSize sizeHint() const override { return {220, 170}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    QString m_title;
    QImage m_image, m_over;
    double m_opacity = 0;
};

class CoverupPanel : public QWidget {
    Q_OBJECT
public:
    CoverupPanel(CoverupController* controller, StudioDocument* document, QWidget* parent = nullptr);

    /// Opens a file dialog and loads the chosen old tattoo.
    void chooseOldTattoo();
    /// The figures line, e.g. "Plan: mean 2.1 ΔE00 (max 6.0) · rule of thumb: …".
    QString figuresText() const;
    int pairRows() const;
    CoverupPane* pane(int index) const { return m_panes[index]; }
    QDoubleSpinBox* offsetX() const { return m_dx; }
    QSlider* opacitySlider() const { return m_opacity; }
    QPushButton* cancelButton() const { return m_cancel; }

signals:
    /// Show on Canvas: the main canvas's cover-up view (the old tattoo under the new design).
    void showOnCanvasRequested();

private:
    void syncFromDocument();
    void showOutcome();
    void alignmentEdited();
    void fillSkins();

    CoverupController* m_controller;
    StudioDocument* m_doc;
    QLabel* m_file = nullptr;
    QComboBox* m_kind = nullptr;
    QComboBox* m_oldSkin = nullptr;
    QPushButton* m_load = nullptr;
    QPushButton* m_remove = nullptr;
    QPushButton* m_showOnCanvas = nullptr;
    QDoubleSpinBox* m_dx = nullptr;
    QDoubleSpinBox* m_dy = nullptr;
    QDoubleSpinBox* m_scale = nullptr;
    QSlider* m_opacity = nullptr;
    QProgressBar* m_progress = nullptr;
    QPushButton* m_cancel = nullptr;
    QLabel* m_figures = nullptr;
    QTreeWidget* m_pairs = nullptr;
    CoverupPane* m_panes[4] = {nullptr, nullptr, nullptr, nullptr};
    bool m_syncing = false;
};

} // namespace skinscreen::ui
