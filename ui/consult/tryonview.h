#pragma once
// The try-on's canvas: the client's photo with the design on it, placed by dragging its four
// corners (a perspective quad), moved by dragging inside it, scaled with the wheel and turned
// with Shift+wheel; a ruler is drawn with two clicks; a photo dropped on it is opened. It paints a view-sized copy of the photo
// composited by core's renderTryOn at that size (a corner's move re-renders only that copy).

#include <skinscreen/tryon/tryon.h>

#include <QImage>
#include <QWidget>

#include <memory>
#include <optional>

namespace skinscreen::ui {

class TryOnView : public QWidget {
    Q_OBJECT
public:
    explicit TryOnView(QWidget* parent = nullptr);

    /// The photo (full size) and its view-sized copy is made here.
    void setPhoto(std::shared_ptr<const Image> photo);
    /// The layer to place, at any size (shrunk here to the view's).
    void setLayer(std::shared_ptr<const TryOnLayer> layer);
    void setPlacement(const TryOnPlacement& placement);
    const TryOnPlacement& placement() const { return m_placement; }
    /// The next two clicks draw a ruler (photo pixels); rulerDrawn says where.
    void startRuler();
    /// The composite shown (view-sized), for tests and the benchmark.
    const QImage& composite() const { return m_composite; }
    std::size_t tattooedPixels() const { return m_tattooed; }
    /// The photo-pixel position of a widget point, and back.
    QPointF toPhoto(const QPointF& widget) const;
    QPointF toWidget(const PhotoPoint& photo) const;
    QSize sizeHint() const override { return {900, 640}; }

signals:
    /// The artist moved the design; `finished` once the drag or the wheel step ends.
    void placementEdited(const skinscreen::TryOnPlacement& placement, bool finished);
    void rulerDrawn(const skinscreen::PhotoPoint& a, const skinscreen::PhotoPoint& b);
    /// A placement the renderer refuses (its reason), or an empty string once it is fine again.
    void placementProblem(const QString& why);
    /// A file dropped on the view (a photo to open).
    void photoDropped(const QString& path);

protected:
    void paintEvent(QPaintEvent*) override;
    void mousePressEvent(QMouseEvent*) override;
    void mouseMoveEvent(QMouseEvent*) override;
    void mouseReleaseEvent(QMouseEvent*) override;
    void wheelEvent(QWheelEvent*) override;
    void resizeEvent(QResizeEvent*) override;
    void dragEnterEvent(QDragEnterEvent*) override;
    void dropEvent(QDropEvent*) override;

private:
    void rebuildProxy();
    void recomposite();
    double proxyScale() const; // proxy pixels per photo pixel
    QRectF imageRect() const;  // where the proxy is drawn in the widget

    std::shared_ptr<const Image> m_photo;
    Image m_proxy;
    std::shared_ptr<const TryOnLayer> m_layer;
    TryOnLayer m_shownLayer;
    TryOnPlacement m_placement;
    QImage m_composite;
    std::size_t m_tattooed = 0;
    int m_dragCorner = -1;
    bool m_dragMove = false;
    QPointF m_lastPhoto;
    bool m_ruler = false;
    std::optional<PhotoPoint> m_rulerStart;
};

} // namespace skinscreen::ui
