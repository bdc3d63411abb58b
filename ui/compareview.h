#pragma once
// Shows a design and its prediction in one of the studio's view modes: side by side, a split
// slider, a toggle, the out-of-gamut overlay, or the ΔE00 heat map.

#include <QImage>
#include <QWidget>

namespace skinscreen::ui {

class CompareView : public QWidget {
    Q_OBJECT
public:
    enum class Mode { SideBySide, Split, Toggle, OutOfGamut, HeatMap };
    Q_ENUM(Mode)

    explicit CompareView(QWidget* parent = nullptr);

    void setOriginal(const QImage& image, const QColor& skin);
    /// The prediction, the out-of-gamut overlay and the heat map, all the design's size.
    void setPrediction(const QImage& predicted, const QImage& overlay, const QImage& heatMap);
    void setMode(Mode mode);
    Mode mode() const { return m_mode; }
    /// Toggle mode: show the original instead of the prediction.
    void setShowingOriginal(bool original);
    bool showingOriginal() const { return m_showOriginal; }
    /// Split mode: where the divider sits, 0 (all prediction) … 1 (all original).
    void setSplit(double fraction);
    double split() const { return m_split; }

    QSize sizeHint() const override { return {960, 600}; }

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;

private:
    QRect fitted(const QRect& area, const QSize& image) const;
    void drawPane(class QPainter& p, const QRect& area, const QImage& img, const QString& caption);

    QImage m_original, m_predicted, m_overlay, m_heat;
    QColor m_skin;
    Mode m_mode = Mode::SideBySide;
    bool m_showOriginal = false;
    double m_split = 0.5;
};

} // namespace skinscreen::ui
