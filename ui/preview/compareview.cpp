#include "compareview.h"

#include <QFontMetrics>
#include <QKeyEvent>
#include <QLocale>
#include <QMouseEvent>
#include <QNativeGestureEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace skinscreen::ui {

namespace {
constexpr int kRulerWidth = 18; // the rulers' strips along the top and left of a pane
// The vertical ruler's major tick: as long as the strip leaves beside a label (3 to 8 px).
int rulerTickLength(const QFontMetrics& fm) { return std::clamp(kRulerWidth - fm.ascent() - fm.descent() - 2, 3, 8); }
} // namespace


CompareView::CompareView(QWidget* parent) : QWidget(parent), m_skin(60, 60, 60) {
    setMinimumSize(320, 240);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setMouseTracking(false);
    setFocusPolicy(Qt::StrongFocus); // keyboard zoom and pan
}

namespace {
constexpr double kMinZoom = 1.0 / 64, kMaxZoom = 64.0, kStep = 1.25;
} // namespace

ViewImage ViewImage::of(QImage full) {
    ViewImage v{std::move(full), {}, {}};
    if (std::max(v.full.width(), v.full.height()) > kSmallLongSide)
        v.small = v.full.scaled(kSmallLongSide, kSmallLongSide, Qt::KeepAspectRatio, Qt::SmoothTransformation);
    return v;
}

const QImage& ViewImage::forSize(const QSize& onScreen) const {
    return !small.isNull() && onScreen.width() <= small.width() && onScreen.height() <= small.height() ? small : full;
}

void CompareView::drawImage(QPainter& p, const QRect& target, const QRect& visible, const ViewImage& img) const {
    if (!img.tiles) {
        p.drawImage(target, img.forSize(target.size()));
        return;
    }
    // From tiles: the level the zoom needs, over the visible part only; where a tile is not made
    // yet, the part of the coarsest-but-one ready tile above it (one of the coarsest levels is
    // always made first). Tile edges are rounded once, so neighbours meet without a seam.
    const ViewTiles& tiles = *img.tiles;
    const QSize size0 = tiles.levelSize(0);
    const QRect shown = visible.intersected(target);
    if (size0.isEmpty() || shown.isEmpty()) return;
    const double sx = double(target.width()) / size0.width(), sy = double(target.height()) / size0.height();
    const QRectF wanted((shown.left() - target.left()) / sx, (shown.top() - target.top()) / sy, shown.width() / sx,
                        shown.height() / sy);
    tiles.want(sx, wanted);
    const int level = tiles.levelForScale(sx);
    const QSize sizeL = tiles.levelSize(level);
    const double fx = double(size0.width()) / sizeL.width(), fy = double(size0.height()) / sizeL.height(); // design px per level px
    const int ts = ViewTiles::kTileSize;
    const auto screenX = [&](double levelX) { return target.left() + int(std::lround(levelX * fx * sx)); };
    const auto screenY = [&](double levelY) { return target.top() + int(std::lround(levelY * fy * sy)); };
    const int tx0 = std::max(0, int(wanted.left() / fx) / ts), ty0 = std::max(0, int(wanted.top() / fy) / ts);
    const int tx1 = std::min((sizeL.width() - 1) / ts, int(wanted.right() / fx) / ts);
    const int ty1 = std::min((sizeL.height() - 1) / ts, int(wanted.bottom() / fy) / ts);
    for (int ty = ty0; ty <= ty1; ++ty)
        for (int tx = tx0; tx <= tx1; ++tx) {
            const int x0 = tx * ts, y0 = ty * ts;
            const int x1 = std::min(sizeL.width(), x0 + ts), y1 = std::min(sizeL.height(), y0 + ts);
            const QRect on(QPoint(screenX(x0), screenY(y0)), QPoint(screenX(x1) - 1, screenY(y1) - 1));
            if (const QImage t = tiles.tile(level, tx, ty); !t.isNull()) {
                p.drawImage(on, t);
                continue;
            }
            for (int up = level + 1; up < tiles.levels(); ++up) { // a coarser tile's part meanwhile
                const QSize sizeU = tiles.levelSize(up);
                const double ux = double(sizeU.width()) / sizeL.width(), uy = double(sizeU.height()) / sizeL.height();
                const QRectF src(x0 * ux, y0 * uy, (x1 - x0) * ux, (y1 - y0) * uy);
                const int utx = int(src.left()) / ts, uty = int(src.top()) / ts;
                const QImage t = tiles.tile(up, utx, uty);
                if (t.isNull()) continue;
                p.drawImage(QRectF(on), t, src.translated(-utx * ts, -uty * ts));
                break;
            }
        }
}

QSize CompareView::designSize() const {
    if (!m_designSize.isEmpty()) return m_designSize;
    return m_original.isNull() ? m_predicted.size() : m_original.size();
}

void CompareView::setDesignSize(const QSize& size) {
    if (size != m_designSize) m_fit = true; // another design: start fitted
    m_designSize = size;
    update();
}

void CompareView::setOriginal(const ViewImage& image, const QColor& skin) {
    // Without a design size, the image's own size says whether it is another design.
    if (m_designSize.isEmpty() && image.size() != m_original.size()) m_fit = true;
    m_original = image;
    m_skin = skin;
    update();
}

void CompareView::setSkin(const QColor& skin) {
    m_skin = skin;
    update();
}

void CompareView::setPrediction(const ViewImage& predicted, const ViewImage& overlay, const ViewImage& heat) {
    m_predicted = predicted;
    m_overlay = overlay;
    m_heat = heat;
    update();
}

void CompareView::setMode(Mode mode) {
    m_mode = mode;
    update();
}

void CompareView::setShowingOriginal(bool original) {
    m_showOriginal = original;
    update();
}

void CompareView::setSplit(double f) {
    m_split = std::clamp(f, 0.0, 1.0);
    update();
}

QRect CompareView::paneBody(const QRect& area) const {
    const int ch = fontMetrics().height() + 8;
    const int ruler = m_widthMm > 0 ? kRulerWidth : 0;
    return area.adjusted(8 + ruler, ch + ruler, -8, -8);
}

QRect CompareView::firstPaneBody() const {
    return paneBody(twoPanes() ? QRect(0, 0, width() / 2, height()) : rect());
}

double CompareView::fitScale() const {
    const QSize img = designSize();
    const QRect body = firstPaneBody();
    if (img.isEmpty() || body.isEmpty()) return 1.0;
    return std::min(double(body.width()) / img.width(), double(body.height()) / img.height());
}

double CompareView::zoom() const { return m_fit ? fitScale() : m_zoom; }

QPointF CompareView::centre() const {
    const QSize img = designSize();
    return m_fit ? QPointF(img.width() / 2.0, img.height() / 2.0) : m_centre;
}

void CompareView::setZoom(double factor) {
    const QPointF c = centre();
    m_zoom = std::clamp(factor, kMinZoom, kMaxZoom);
    m_centre = c;
    m_fit = false;
    update();
}

void CompareView::zoomIn() { setZoom(zoom() * kStep); }
void CompareView::zoomOut() { setZoom(zoom() / kStep); }

void CompareView::fitToWindow() {
    m_fit = true;
    update();
}

void CompareView::zoomAbout(double factor, const QPointF& screen) {
    // Keep the design pixel under `screen` where it is.
    const QRect body = firstPaneBody();
    const QPointF offset = screen - QPointF(body.center());
    const double before = zoom();
    const QPointF under = centre() + offset / before;
    const double after = std::clamp(before * factor, kMinZoom, kMaxZoom);
    m_centre = under - offset / after;
    m_zoom = after;
    m_fit = false;
    update();
}

void CompareView::panBy(const QPointF& delta) {
    const QPointF c = centre();
    const double z = zoom();
    m_zoom = z;
    m_centre = c - delta / z;
    m_fit = false;
    update();
}

void CompareView::setPhysicalWidthMm(double mm) {
    m_widthMm = std::isfinite(mm) && mm > 0 ? mm : 0;
    update();
}

void CompareView::setRulerInches(bool inches) {
    m_inches = inches;
    update();
}

double CompareView::rulerStepMm(double pixelsPerMm) {
    if (!(pixelsPerMm > 0)) return 1.0;
    double step = std::pow(10.0, std::floor(std::log10(8.0 / pixelsPerMm)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (step * m * pixelsPerMm >= 8.0) return step * m;
    return step * 10.0;
}

QRect CompareView::fitted(const QRect& area, const QSize& image) const {
    if (image.isEmpty())
        return area;
    if (m_fit) {
        QRect r(QPoint(0, 0), image.scaled(area.size(), Qt::KeepAspectRatio));
        r.moveCenter(area.center());
        return r;
    }
    const QSizeF s = QSizeF(image) * m_zoom;
    const QPointF topLeft = QPointF(area.center()) - m_centre * m_zoom;
    return QRectF(topLeft, s).toAlignedRect();
}

void CompareView::drawRuler(QPainter& p, const QRect& body, const QRect& image) {
    const QSize img = designSize();
    if (m_widthMm <= 0 || img.isEmpty() || image.isEmpty()) return;
    // In the ruler's unit (mm or inches): "Mm" below is that unit.
    const double unitMm = m_inches ? 25.4 : 1.0;
    const double pxPerMm = double(image.width()) / m_widthMm * unitMm;
    const double step = rulerStepMm(pxPerMm);
    const double heightMm = m_widthMm * img.height() / img.width() / unitMm;
    const double widthUnits = m_widthMm / unitMm;
    p.save();
    p.setPen(QColor(200, 200, 200));
    QFont f = p.font();
    f.setPointSizeF(std::max(6.0, f.pointSizeF() * 0.8));
    p.setFont(f);
    const QRect top(body.left(), body.top() - kRulerWidth, body.width(), kRulerWidth),
        left(body.left() - kRulerWidth, body.top(), kRulerWidth, body.height());
    // The vertical ruler's labels stand beside its ticks, not over them (they overlapped).
    const QFontMetrics fm(f);
    const int vTick = rulerTickLength(fm), vBaseline = kRulerWidth - vTick - 1 - fm.ascent();
    p.fillRect(top, QColor(60, 60, 64));
    p.fillRect(left, QColor(60, 60, 64));
    const int labelEvery = step * pxPerMm >= 40 ? 1 : (step * pxPerMm >= 16 ? 5 : 10);
    for (int i = 0; i * step <= widthUnits + 1e-9; ++i) {
        const int x = image.left() + int(std::lround(i * step * pxPerMm));
        if (x < top.left() || x > top.right()) continue;
        const bool major = i % labelEvery == 0;
        p.drawLine(x, top.bottom(), x, top.bottom() - (major ? 8 : 4));
        if (major) p.drawText(x + 2, top.top() + 10, QLocale().toString(i * step, 'g', 4));
    }
    for (int i = 0; i * step <= heightMm + 1e-9; ++i) {
        const int y = image.top() + int(std::lround(i * step * pxPerMm));
        if (y < left.top() || y > left.bottom()) continue;
        const bool major = i % labelEvery == 0;
        p.drawLine(left.right(), y, left.right() - (major ? vTick : vTick / 2), y);
        if (major) {
            p.save();
            p.translate(left.left() + vBaseline, y + 2);
            p.rotate(90);
            p.drawText(0, 0, QLocale().toString(i * step, 'g', 4));
            p.restore();
        }
    }
    p.drawText(top.adjusted(0, 0, -4, 0), Qt::AlignRight | Qt::AlignVCenter, m_inches ? tr("in") : tr("mm"));
    p.restore();
}

void CompareView::drawPane(QPainter& p, const QRect& area, const ViewImage& img, const QString& caption) {
    const int ch = fontMetrics().height() + 8;
    const QRect body = paneBody(area);
    if (!img.isNull()) {
        const QRect t = fitted(body, designSize()); // a proxy fills the design's place
        p.save();
        p.setClipRect(body);
        p.fillRect(t, m_skin);
        drawImage(p, t, body, img);
        if (!m_marks.isNull() && m_marksVisible) drawMarks(p, t.intersected(body), t);
        p.restore();
        drawRuler(p, body, t);
    }
    p.setPen(QColor(230, 230, 230));
    p.drawText(QRect(area.left() + 8, area.top() + 4, area.width() - 16, ch - 4), Qt::AlignLeft | Qt::AlignVCenter, caption);
}

void CompareView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::SmoothPixmapTransform);
    p.fillRect(rect(), QColor(45, 45, 48));
    switch (m_mode) {
    case Mode::SideBySide: {
        const QRect left(0, 0, width() / 2, height()), right(width() / 2, 0, width() - width() / 2, height());
        drawPane(p, left, m_original, tr("Design"));
        drawPane(p, right, m_predicted, tr("Predicted on skin (healed)"));
        break;
    }
    case Mode::Toggle:
        drawPane(p, rect(), m_showOriginal ? m_original : m_predicted,
                 m_showOriginal ? tr("Design (click or press T to see the prediction)")
                                : tr("Predicted (click or press T to see the design)"));
        break;
    case Mode::OutOfGamut:
        drawPane(p, rect(), m_overlay, tr("Out of gamut: hatched colours cannot show on this skin"));
        break;
    case Mode::HeatMap:
        drawPane(p, rect(), m_heat, tr("ΔE00 intended vs predicted: blue 0, green 2, yellow 5, red ≥ 10"));
        break;
    case Mode::CoverupAlign:
        drawCoverupAlign(p);
        break;
    case Mode::CoverupPlan:
    case Mode::CoverupRule: {
        const QRect left(0, 0, width() / 2, height()), right(width() / 2, 0, width() - width() / 2, height());
        if (!hasCoverup()) {
            p.setPen(QColor(230, 230, 230));
            p.drawText(rect(), Qt::AlignCenter, tr("No cover-up: load the old tattoo in the Cover-up panel"));
            break;
        }
        if (m_mode == Mode::CoverupPlan) {
            drawPane(p, left, m_coOld, tr("Old tattoo on the skin"));
            drawPane(p, right, m_coPlanned, tr("New design over it, as planned (Eq. 10)"));
        } else {
            drawPane(p, left, m_coPlanned, tr("As planned (Eq. 10)"));
            drawPane(p, right, m_coRule, tr("By the rule of thumb"));
        }
        break;
    }
    case Mode::Split: {
        drawPane(p, rect(), m_predicted, tr("Design | prediction (drag the divider)"));
        const QRect body = paneBody(rect());
        const QRect t = fitted(body, designSize());
        if (!m_original.isNull() && !m_predicted.isNull()) {
            const int splitX = t.left() + int(m_split * t.width());
            p.save();
            p.setClipRect(QRect(t.left(), t.top(), splitX - t.left(), t.height()).intersected(body));
            p.fillRect(t, m_skin);
            drawImage(p, t, body, m_original);
            p.restore();
            p.setPen(QPen(Qt::white, 2));
            p.drawLine(splitX, t.top(), splitX, t.bottom());
        }
        break;
    }
    }
}

void CompareView::setCoverup(const ViewImage& oldOnSkin, const ViewImage& planned, const ViewImage& rule, const QImage& design, double opacity) {
    m_coOld = oldOnSkin;
    m_coPlanned = planned;
    m_coRule = rule;
    m_coDesign = design;
    m_coOpacity = std::clamp(opacity, 0.0, 1.0);
    if (!m_aligning) m_alignDrag = {}; // the new plan has the dragged alignment in it
    update();
}

void CompareView::drawCoverupAlign(QPainter& p) {
    if (!hasCoverup()) {
        p.setPen(QColor(230, 230, 230));
        p.drawText(rect(), Qt::AlignCenter, tr("No cover-up: load the old tattoo in the Cover-up panel"));
        return;
    }
    // The old tattoo where it is being dragged to, the new design over it at the panel's opacity.
    const QRect body = paneBody(rect());
    const QRect t = fitted(body, designSize());
    const double s = designSize().width() > 0 ? double(t.width()) / designSize().width() : 1.0;
    const QRect moved = t.translated((m_alignDrag * s).toPoint());
    p.save();
    p.setClipRect(body);
    p.fillRect(t, m_skin);
    p.drawImage(moved, m_coOld.forSize(moved.size()));
    p.setOpacity(m_coOpacity);
    p.drawImage(t, m_coDesign);
    p.setOpacity(1);
    p.setPen(QPen(QColor(255, 255, 255, 160), 1, Qt::DashLine));
    p.drawRect(moved.adjusted(0, 0, -1, -1));
    p.restore();
    drawRuler(p, body, t);
    const int ch = fontMetrics().height() + 8;
    p.setPen(QColor(230, 230, 230));
    p.drawText(QRect(8, 4, width() - 16, ch - 4), Qt::AlignLeft | Qt::AlignVCenter,
               tr("Old tattoo under the new design: drag to align it (opacity and scale in the Cover-up panel)"));
}

void CompareView::setMarks(const QImage& marks) {
    m_marks = marks;
    update();
}

void CompareView::setMarksVisible(bool visible) {
    if (visible == m_marksVisible) return;
    m_marksVisible = visible;
    update();
}

void CompareView::drawMarks(QPainter& p, const QRect& visible, const QRect& image) {
    if (visible.isEmpty()) return;
    // Diagonal stripes two screen pixels wide every eight, anchored to the design so that they
    // move with it when panning, kept where the mask (stretched over the design) is opaque.
    QImage overlay(visible.size(), QImage::Format_ARGB32_Premultiplied);
    overlay.fill(Qt::transparent);
    static const QImage stripes = [] { // one 8 × 8 tile: a diagonal two pixels wide
        QImage t(8, 8, QImage::Format_ARGB32_Premultiplied);
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x) t.setPixel(x, y, (x + y) % 8 < 2 ? qPremultiply(qRgba(230, 40, 40, 215)) : 0);
        return t;
    }();
    QPainter o(&overlay);
    o.drawImage(QRect(image.topLeft() - visible.topLeft(), image.size()), m_marks); // nearest: crisp edges
    o.setCompositionMode(QPainter::CompositionMode_SourceIn); // the stripes where the mask is
    QBrush brush(stripes);
    brush.setTransform(QTransform::fromTranslate(image.left() - visible.left(), image.top() - visible.top()));
    o.fillRect(overlay.rect(), brush);
    o.end();
    p.drawImage(visible.topLeft(), overlay);
}

std::pair<std::pair<int, int>, std::pair<int, int>> CompareView::verticalRulerColumns() const {
    QFont f = font();
    f.setPointSizeF(std::max(6.0, f.pointSizeF() * 0.8));
    const QFontMetrics fm(f);
    const int tick = rulerTickLength(fm);
    const int baseline = kRulerWidth - tick - 1 - fm.ascent(); // glyphs reach ascent to its right (rotated 90°)
    return {{baseline - fm.descent(), baseline + fm.ascent()}, {kRulerWidth - tick, kRulerWidth}};
}

QPoint CompareView::designPixelAt(const QPointF& pos) const {
    const QSize img = designSize();
    if (img.isEmpty()) return {-1, -1};
    QRect area = rect();
    if (twoPanes())
        area = pos.x() < width() / 2 ? QRect(0, 0, width() / 2, height()) : QRect(width() / 2, 0, width() - width() / 2, height());
    const QRect t = fitted(paneBody(area), img);
    if (t.isEmpty() || !t.contains(pos.toPoint())) return {-1, -1};
    const int x = std::clamp(int((pos.x() - t.left()) * img.width() / t.width()), 0, img.width() - 1);
    const int y = std::clamp(int((pos.y() - t.top()) * img.height() / t.height()), 0, img.height() - 1);
    return {x, y};
}

void CompareView::mousePressEvent(QMouseEvent* e) {
    m_pressPos = e->position();
    if (m_mode == Mode::CoverupAlign && hasCoverup() && e->button() == Qt::LeftButton && !m_spaceHeld) {
        m_aligning = true;
        m_alignDrag = {};
        m_lastPos = e->position();
        setCursor(Qt::SizeAllCursor);
        return;
    }
    m_clickCandidate = e->button() == Qt::LeftButton && !m_spaceHeld && m_mode != Mode::Split && m_mode != Mode::Toggle;
    // Space-drag and middle-drag pan in every mode; a plain drag pans where it has no other use.
    m_panning = e->button() == Qt::MiddleButton || m_spaceHeld ||
                (e->button() == Qt::LeftButton && m_mode != Mode::Split && m_mode != Mode::Toggle);
    m_lastPos = e->position();
    if (m_panning) {
        setCursor(Qt::ClosedHandCursor);
        return;
    }
    if (m_mode == Mode::Toggle) {
        setShowingOriginal(!m_showOriginal);
        return;
    }
    mouseMoveEvent(e);
}

void CompareView::mouseMoveEvent(QMouseEvent* e) {
    if (m_aligning) {
        const double z = zoom();
        if (z > 0) m_alignDrag += (e->position() - m_lastPos) / z;
        m_lastPos = e->position();
        update();
        return;
    }
    if (m_panning) {
        panBy(e->position() - m_lastPos);
        m_lastPos = e->position();
        return;
    }
    if (m_mode != Mode::Split)
        return;
    const QRect t = fitted(paneBody(rect()), designSize());
    if (t.width() > 0)
        setSplit(double(e->position().x() - t.left()) / t.width());
}

void CompareView::mouseReleaseEvent(QMouseEvent* e) {
    if (m_aligning) {
        m_aligning = false;
        unsetCursor();
        // Whole design pixels, as the panel's offsets; the drawing keeps the drag until the new
        // plan (with the alignment in it) arrives.
        const QPointF delta(std::round(m_alignDrag.x()), std::round(m_alignDrag.y()));
        if (delta.isNull()) m_alignDrag = {};
        else emit oldTattooDragged(delta);
        update();
        return;
    }
    if (m_panning) unsetCursor();
    m_panning = false;
    if (m_clickCandidate && (e->position() - m_pressPos).manhattanLength() < 4) {
        const QPoint px = designPixelAt(e->position());
        if (px.x() >= 0) emit pixelClicked(px);
    }
    m_clickCandidate = false;
}

void CompareView::wheelEvent(QWheelEvent* e) {
    const double steps = e->angleDelta().y() / 120.0;
    if (steps == 0) return;
    zoomAbout(std::pow(kStep, steps), e->position());
    e->accept();
}

bool CompareView::event(QEvent* e) {
    if (e->type() == QEvent::NativeGesture) { // pinch on a touchpad
        auto* g = static_cast<QNativeGestureEvent*>(e);
        if (g->gestureType() == Qt::ZoomNativeGesture) {
            zoomAbout(1.0 + g->value(), g->position());
            return true;
        }
    }
    return QWidget::event(e);
}

void CompareView::keyPressEvent(QKeyEvent* e) {
    const double step = 40.0;
    switch (e->key()) {
    case Qt::Key_Space:
        if (!e->isAutoRepeat()) m_spaceHeld = true;
        return;
    case Qt::Key_Left: panBy({step, 0}); return;
    case Qt::Key_Right: panBy({-step, 0}); return;
    case Qt::Key_Up: panBy({0, step}); return;
    case Qt::Key_Down: panBy({0, -step}); return;
    default: break;
    }
    if (e->matches(QKeySequence::ZoomIn) || (e->key() == Qt::Key_Plus && e->modifiers() & Qt::ControlModifier)) {
        zoomIn();
        return;
    }
    if (e->matches(QKeySequence::ZoomOut)) {
        zoomOut();
        return;
    }
    QWidget::keyPressEvent(e);
}

void CompareView::keyReleaseEvent(QKeyEvent* e) {
    if (e->key() == Qt::Key_Space && !e->isAutoRepeat()) {
        m_spaceHeld = false;
        return;
    }
    QWidget::keyReleaseEvent(e);
}

} // namespace skinscreen::ui
