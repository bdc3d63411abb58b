#include "compareview.h"

#include <QMouseEvent>
#include <QPainter>

namespace skinscreen::ui {

CompareView::CompareView(QWidget* parent) : QWidget(parent), m_skin(60, 60, 60) {
    setMinimumSize(320, 240);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setMouseTracking(false);
}

void CompareView::setOriginal(const QImage& image, const QColor& skin) {
    m_original = image;
    m_skin = skin;
    update();
}

void CompareView::setPrediction(const QImage& predicted, const QImage& overlay, const QImage& heat) {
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

QRect CompareView::fitted(const QRect& area, const QSize& image) const {
    if (image.isEmpty())
        return area;
    QRect r(QPoint(0, 0), image.scaled(area.size(), Qt::KeepAspectRatio));
    r.moveCenter(area.center());
    return r;
}

void CompareView::drawPane(QPainter& p, const QRect& area, const QImage& img, const QString& caption) {
    const int ch = fontMetrics().height() + 8;
    const QRect body = area.adjusted(8, ch, -8, -8);
    if (!img.isNull()) {
        const QRect t = fitted(body, img.size());
        p.fillRect(t, m_skin);
        p.drawImage(t, img);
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
    case Mode::Split: {
        drawPane(p, rect(), m_predicted, tr("Design | prediction (drag the divider)"));
        const int ch = fontMetrics().height() + 8;
        const QRect t = fitted(rect().adjusted(8, ch, -8, -8), m_predicted.size());
        if (!m_original.isNull() && !m_predicted.isNull()) {
            const int splitX = t.left() + int(m_split * t.width());
            p.save();
            p.setClipRect(QRect(t.left(), t.top(), splitX - t.left(), t.height()));
            p.fillRect(t, m_skin);
            p.drawImage(t, m_original);
            p.restore();
            p.setPen(QPen(Qt::white, 2));
            p.drawLine(splitX, t.top(), splitX, t.bottom());
        }
        break;
    }
    }
}

void CompareView::mousePressEvent(QMouseEvent* e) {
    if (m_mode == Mode::Toggle) {
        setShowingOriginal(!m_showOriginal);
        return;
    }
    mouseMoveEvent(e);
}

void CompareView::mouseMoveEvent(QMouseEvent* e) {
    if (m_mode != Mode::Split)
        return;
    const int ch = fontMetrics().height() + 8;
    const QRect t = fitted(rect().adjusted(8, ch, -8, -8), m_predicted.size());
    if (t.width() > 0)
        setSplit(double(e->position().x() - t.left()) / t.width());
}

} // namespace skinscreen::ui
