#include "gamutpanel.h"
#include "displaycolour.h"

#include <QPainter>

namespace skinscreen::ui {

GamutPanel::GamutPanel(QWidget* parent) : QWidget(parent) { setMinimumSize(240, 240); }

void GamutPanel::setGamuts(std::shared_ptr<const GamutDescriptor> skin, const QString& skinName,
                           std::shared_ptr<const GamutDescriptor> whiteSheet) {
    m_skin = std::move(skin);
    m_white = std::move(whiteSheet);
    m_skinName = skinName;
    update();
}

void GamutPanel::setDesignColours(std::vector<Lab> colours) {
    m_colours = std::move(colours);
    update();
}

void GamutPanel::paintEvent(QPaintEvent*) {
    // Drawn into an image first, so that the plot's colours go through the monitor transform.
    const qreal dpr = devicePixelRatioF();
    QImage plot((QSizeF(size()) * dpr).toSize(), QImage::Format_ARGB32_Premultiplied);
    plot.setDevicePixelRatio(dpr);
    plot.fill(Qt::transparent);
    QPainter p(&plot);
    std::vector<GamutPlotSeries> series;
    if (m_white)
        series.push_back({tr("White sheet"), m_white.get(), QColor(130, 130, 130)});
    if (m_skin)
        series.push_back({m_skinName, m_skin.get(), QColor(200, 60, 30)});
    const double side = std::min(width(), height()) - 8;
    paintChromaticityPanel(p, QRectF((width() - side) / 2, 4, side, side), series, m_colours, tr("Gamut"));
    p.end();
    QPainter w(this);
    w.fillRect(rect(), palette().window());
    QImage shown = toDisplay(plot);
    shown.setDevicePixelRatio(dpr);
    w.drawImage(QPointF(0, 0), shown);
}

} // namespace skinscreen::ui
