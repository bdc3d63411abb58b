#include "gamutpanel.h"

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
    QPainter p(this);
    p.fillRect(rect(), palette().window());
    std::vector<GamutPlotSeries> series;
    if (m_white)
        series.push_back({tr("White sheet"), m_white.get(), QColor(130, 130, 130)});
    if (m_skin)
        series.push_back({m_skinName, m_skin.get(), QColor(200, 60, 30)});
    const double side = std::min(width(), height()) - 8;
    paintChromaticityPanel(p, QRectF((width() - side) / 2, 4, side, side), series, m_colours, tr("Gamut"));
}

} // namespace skinscreen::ui
