#include "imageview.h"

#include <QPainter>

namespace skinscreen::ui {

ImageView::ImageView(const QString& caption, QWidget* parent)
    : QWidget(parent), m_caption(caption), m_background(QColor(60, 60, 60)) {
    setMinimumSize(200, 150);
    setAttribute(Qt::WA_OpaquePaintEvent);
}

void ImageView::setImage(const QImage& image) {
    m_image = image;
    update();
}

void ImageView::setCaption(const QString& caption) {
    m_caption = caption;
    update();
}

void ImageView::setBackground(const QColor& colour) {
    m_background = colour;
    update();
}

void ImageView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), QColor(45, 45, 48));
    const int captionHeight = fontMetrics().height() + 8;
    const QRect area = rect().adjusted(8, captionHeight, -8, -8);
    if (!m_image.isNull() && area.width() > 0 && area.height() > 0) {
        QSize s = m_image.size().scaled(area.size(), Qt::KeepAspectRatio);
        QRect target(QPoint(0, 0), s);
        target.moveCenter(area.center());
        p.fillRect(target, m_background);
        p.setRenderHint(QPainter::SmoothPixmapTransform);
        p.drawImage(target, m_image);
    }
    p.setPen(QColor(230, 230, 230));
    p.drawText(QRect(8, 4, width() - 16, captionHeight - 4), Qt::AlignLeft | Qt::AlignVCenter, m_caption);
}

} // namespace skinscreen::ui
