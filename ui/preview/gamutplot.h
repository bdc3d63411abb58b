#pragma once
// Draws what the paper's gamut figures show: each substrate's gamut outline in the a*b* plane
// against sRGB with the substrate's white marked, and a*b* slices at fixed lightness. Used by
// the studio's gamut panel and by `skinscreen gamut --plot`.

#include <skinscreen/gamut/gamutdescriptor.h>

#include <QColor>
#include <QImage>
#include <QString>

#include <vector>

class QPainter;

namespace skinscreen::ui {

struct GamutPlotSeries {
    QString name;
    const GamutDescriptor* gamut = nullptr;
    QColor colour;
};

/// Renders the chromaticity panel and, if `withSlices`, slices at L* 30, 50, 70, 90.
/// `designColours` (optional) are drawn as dots on the chromaticity panel.
QImage renderGamutPlot(const std::vector<GamutPlotSeries>& series, QSize size, bool withSlices = true,
                       const std::vector<Lab>& designColours = {});
/// Paints the chromaticity panel into `rect` (for widgets).
void paintChromaticityPanel(QPainter& p, const QRectF& rect, const std::vector<GamutPlotSeries>& series,
                            const std::vector<Lab>& designColours, const QString& title);

/// A distinct colour for series i.
QColor seriesColour(int i);

} // namespace skinscreen::ui
