#include "ageingview.h"

#include <QLocale>
#include <QPainter>

namespace skinscreen::ui {

AgeingView::AgeingView(QWidget* parent) : QWidget(parent) {
    setMinimumSize(320, 240);
    setToolTip(tr("Left: the tattoo healed. Right: the same in the years the Ageing panel says, with the details at risk marked."));
}

void AgeingView::setImages(const QImage& today, const QImage& aged, std::vector<DetailAtRisk> atRisk, double years) {
    m_today = today;
    m_aged = aged;
    m_risks = std::move(atRisk);
    m_years = years;
    m_message.clear();
    update();
}

void AgeingView::setMessage(const QString& text) {
    m_message = text;
    update();
}

void AgeingView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), palette().window());
    if (m_aged.isNull() || m_today.isNull()) {
        p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, m_message.isEmpty() ? tr("The aged tattoo is being computed…") : m_message);
        return;
    }
    const int gap = 12, caption = 22;
    const QSizeF pane((width() - 3 * gap) / 2.0, height() - 2 * gap - caption);
    const double s = std::min(pane.width() / m_today.width(), pane.height() / m_today.height());
    const QSizeF size(m_today.width() * s, m_today.height() * s);
    const QRectF left(QPointF(gap + (pane.width() - size.width()) / 2, gap + caption), size);
    const QRectF right(QPointF(2 * gap + pane.width() + (pane.width() - size.width()) / 2, gap + caption), size);
    p.setRenderHint(QPainter::SmoothPixmapTransform);
    p.drawImage(left, m_today);
    p.drawImage(right, m_aged);
    p.setPen(palette().windowText().color());
    p.drawText(QRectF(left.left(), gap, left.width(), caption), Qt::AlignCenter, tr("Healed"));
    p.drawText(QRectF(right.left(), gap, right.width(), caption), Qt::AlignCenter,
               tr("In %1 years: details at risk: %2").arg(QLocale().toString(m_years, 'f', 0)).arg(m_risks.size()));
    p.setRenderHint(QPainter::Antialiasing);
    const double k = right.width() / m_aged.width();
    for (const DetailAtRisk& d : m_risks) {
        const QRectF box(right.left() + d.x * k - 2, right.top() + d.y * k - 2, d.width * k + 4, d.height * k + 4);
        p.setPen(QPen(QColor(230, 30, 60), 1.5));
        p.setBrush(Qt::NoBrush);
        p.drawRect(box);
        p.drawText(box.bottomLeft() + QPointF(0, 13), tr("%1 mm").arg(QLocale().toString(d.widthMm, 'f', 1)));
    }
}

} // namespace skinscreen::ui
