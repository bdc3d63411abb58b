#include "tryonview.h"

#include "displaycolour.h"
#include "errortext.h"

#include <QLocale>
#include <QMimeData>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <cmath>

namespace skinscreen::ui {
namespace {
constexpr int kProxyLongSide = 1600; // the view's copy of the photo: a screen's worth
constexpr int kLayerLongSide = 1024;
constexpr double kHandleRadius = 7;
} // namespace

TryOnView::TryOnView(QWidget* parent) : QWidget(parent) {
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(320, 240);
    setAcceptDrops(true);
    setToolTip(tr("Drag a corner to fit the design to the body, drag inside it to move it; "
                  "the wheel scales it, Shift+wheel turns it."));
}

void TryOnView::setPhoto(std::shared_ptr<const Image> photo) {
    m_photo = std::move(photo);
    rebuildProxy();
}

void TryOnView::setLayer(std::shared_ptr<const TryOnLayer> layer) {
    m_layer = std::move(layer);
    if (m_layer) m_shownLayer = m_layer->shrunk(kLayerLongSide);
    recomposite();
}

void TryOnView::setPlacement(const TryOnPlacement& placement) {
    if (placement == m_placement && !m_composite.isNull()) return;
    m_placement = placement;
    recomposite();
}

void TryOnView::startRuler() {
    m_ruler = true;
    m_rulerStart.reset();
    setCursor(Qt::CrossCursor);
}

void TryOnView::rebuildProxy() {
    m_proxy = m_photo ? downscaleToFit(*m_photo, kProxyLongSide) : Image{};
    recomposite();
}

double TryOnView::proxyScale() const {
    return m_photo && m_photo->width > 0 ? double(m_proxy.width) / m_photo->width : 1.0;
}

QRectF TryOnView::imageRect() const {
    if (m_proxy.empty()) return {};
    const double s = std::min(double(width()) / m_proxy.width, double(height()) / m_proxy.height);
    const QSizeF size(m_proxy.width * s, m_proxy.height * s);
    return {QPointF((width() - size.width()) / 2, (height() - size.height()) / 2), size};
}

QPointF TryOnView::toPhoto(const QPointF& w) const {
    const QRectF r = imageRect();
    if (r.isEmpty() || !m_photo) return {};
    return {(w.x() - r.left()) / r.width() * m_photo->width, (w.y() - r.top()) / r.height() * m_photo->height};
}

QPointF TryOnView::toWidget(const PhotoPoint& p) const {
    const QRectF r = imageRect();
    if (r.isEmpty() || !m_photo) return {};
    return {r.left() + p.x / m_photo->width * r.width(), r.top() + p.y / m_photo->height * r.height()};
}

void TryOnView::recomposite() {
    m_tattooed = 0;
    if (m_proxy.empty()) {
        m_composite = QImage();
        update();
        return;
    }
    if (!m_layer) {
        m_composite = toDisplayImage(m_proxy);
        update();
        return;
    }
    // The placement at the proxy's scale: the same corners, in its pixels.
    TryOnPlacement atProxy = m_placement;
    const double s = proxyScale();
    for (PhotoPoint& c : atProxy.corners) c = {c.x * s, c.y * s};
    if (atProxy.ruler) atProxy.ruler = PhotoRuler{{atProxy.ruler->a.x * s, atProxy.ruler->a.y * s}, {atProxy.ruler->b.x * s, atProxy.ruler->b.y * s}, atProxy.ruler->lengthMm};
    auto tried = renderTryOn(m_proxy, m_shownLayer, atProxy);
    if (!tried) {
        m_composite = toDisplayImage(m_proxy);
        emit placementProblem(errorText(tried.error()));
    } else {
        m_composite = toDisplayImage(tried->image);
        m_tattooed = tried->tattooedPixels;
        emit placementProblem(QString());
    }
    update();
}

void TryOnView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), palette().window());
    if (m_composite.isNull()) {
        p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, tr("Open a photo of the client's skin, or drop it here."));
        return;
    }
    p.setRenderHint(QPainter::SmoothPixmapTransform);
    p.drawImage(imageRect(), m_composite);
    p.setRenderHint(QPainter::Antialiasing);
    QPolygonF quad;
    for (const PhotoPoint& c : m_placement.corners) quad << toWidget(c);
    p.setPen(QPen(QColor(255, 255, 255, 200), 1, Qt::DashLine));
    p.setBrush(Qt::NoBrush);
    p.drawPolygon(quad);
    p.setPen(QPen(Qt::black, 1));
    p.setBrush(QColor(255, 255, 255, 220));
    for (const QPointF& c : quad) p.drawEllipse(c, kHandleRadius, kHandleRadius);
    if (m_placement.ruler) {
        p.setPen(QPen(QColor(255, 210, 0), 2));
        const QPointF a = toWidget(m_placement.ruler->a), b = toWidget(m_placement.ruler->b);
        p.drawLine(a, b);
        p.drawText(QRectF((a + b) / 2 + QPointF(6, -18), QSizeF(160, 18)), Qt::AlignLeft,
                   tr("%1 mm").arg(QLocale().toString(m_placement.ruler->lengthMm, 'f', 1)));
    }
}

void TryOnView::mousePressEvent(QMouseEvent* e) {
    if (m_composite.isNull() || e->button() != Qt::LeftButton) return;
    const QPointF at = toPhoto(e->position());
    if (m_ruler) {
        if (!m_rulerStart) {
            m_rulerStart = PhotoPoint{at.x(), at.y()};
        } else {
            const PhotoPoint a = *m_rulerStart, b{at.x(), at.y()};
            m_ruler = false;
            m_rulerStart.reset();
            unsetCursor();
            emit rulerDrawn(a, b);
        }
        return;
    }
    m_dragCorner = -1;
    for (int i = 0; i < 4; ++i)
        if (QLineF(toWidget(m_placement.corners[std::size_t(i)]), e->position()).length() <= kHandleRadius + 3) m_dragCorner = i;
    QPolygonF quad;
    for (const PhotoPoint& c : m_placement.corners) quad << QPointF(c.x, c.y);
    m_dragMove = m_dragCorner < 0 && quad.containsPoint(at, Qt::OddEvenFill);
    m_lastPhoto = at;
}

void TryOnView::mouseMoveEvent(QMouseEvent* e) {
    if (!(e->buttons() & Qt::LeftButton) || (m_dragCorner < 0 && !m_dragMove)) return;
    const QPointF at = toPhoto(e->position());
    TryOnPlacement next = m_placement;
    if (m_dragCorner >= 0) next.corners[std::size_t(m_dragCorner)] = {at.x(), at.y()};
    else next = m_placement.moved(at.x() - m_lastPhoto.x(), at.y() - m_lastPhoto.y());
    m_lastPhoto = at;
    setPlacement(next);
    emit placementEdited(m_placement, false);
}

void TryOnView::mouseReleaseEvent(QMouseEvent* e) {
    if (e->button() != Qt::LeftButton) return;
    const bool dragged = m_dragCorner >= 0 || m_dragMove;
    m_dragCorner = -1;
    m_dragMove = false;
    if (dragged) emit placementEdited(m_placement, true);
}

void TryOnView::wheelEvent(QWheelEvent* e) {
    if (m_composite.isNull()) return;
    const double steps = e->angleDelta().y() / 120.0;
    if (steps == 0) return;
    const TryOnPlacement next = (e->modifiers() & Qt::ShiftModifier) ? m_placement.rotated(5 * steps)
                                                                      : m_placement.scaled(std::pow(1.05, steps));
    setPlacement(next);
    emit placementEdited(m_placement, true);
    e->accept();
}

void TryOnView::resizeEvent(QResizeEvent*) { update(); }

void TryOnView::dragEnterEvent(QDragEnterEvent* e) {
    if (e->mimeData()->hasUrls() && e->mimeData()->urls().front().isLocalFile()) e->acceptProposedAction();
}

void TryOnView::dropEvent(QDropEvent* e) {
    const QList<QUrl> urls = e->mimeData()->urls();
    if (urls.isEmpty() || !urls.front().isLocalFile()) return;
    e->acceptProposedAction();
    emit photoDropped(urls.front().toLocalFile());
}

} // namespace skinscreen::ui
