#include "gamutplot.h"

#include <QCoreApplication>
#include <QPainter>
#include <QPainterPath>

#include <cmath>
#include <functional>
#include <numbers>

namespace skinscreen::ui {
namespace {

constexpr double kRange = 110.0; // a*, b* from −110 to 110

QPointF toPoint(const QRectF& r, double a, double b) {
    return {r.center().x() + a / kRange * r.width() / 2, r.center().y() - b / kRange * r.height() / 2};
}

// Largest sRGB chroma per hue (any lightness), sampled on the cube's surface.
const std::vector<double>& srgbChromaByHue() {
    static const std::vector<double> c = [] {
        std::vector<double> best(360, 0.0);
        const int n = 48;
        for (int i = 0; i <= n; ++i)
            for (int j = 0; j <= n; ++j)
                for (int face = 0; face < 6; ++face) {
                    double v[3];
                    const int axis = face % 3;
                    v[axis] = face < 3 ? 0.0 : 1.0;
                    v[(axis + 1) % 3] = double(i) / n;
                    v[(axis + 2) % 3] = double(j) / n;
                    const LCh p = labToLch(srgbToLab({v[0], v[1], v[2]}));
                    const int h = static_cast<int>(p.h) % 360;
                    best[static_cast<std::size_t>(h)] = std::max(best[static_cast<std::size_t>(h)], p.C);
                }
        return best;
    }();
    return c;
}

void drawAxes(QPainter& p, const QRectF& r, const QString& title) {
    p.fillRect(r, QColor(250, 250, 250));
    p.setPen(QPen(QColor(200, 200, 200), 1));
    for (int v = -100; v <= 100; v += 50) {
        p.drawLine(toPoint(r, v, -kRange), toPoint(r, v, kRange));
        p.drawLine(toPoint(r, -kRange, v), toPoint(r, kRange, v));
    }
    p.setPen(QColor(60, 60, 60));
    p.setBrush(Qt::NoBrush);
    p.drawRect(r);
    p.drawText(r.adjusted(6, 4, -6, -4), Qt::AlignTop | Qt::AlignLeft, title);
    p.drawText(r.adjusted(6, 4, -6, -4), Qt::AlignBottom | Qt::AlignRight, QStringLiteral("a*"));
    p.drawText(r.adjusted(6, 20, -6, -4), Qt::AlignTop | Qt::AlignRight, QStringLiteral("b*"));
}

QPolygonF outline(const QRectF& r, const std::function<double(double)>& chromaAt) {
    QPolygonF poly;
    for (int h = 0; h < 360; h += 2) {
        const double C = chromaAt(h + 1.0);
        const double rad = (h + 1.0) * std::numbers::pi / 180;
        poly << toPoint(r, C * std::cos(rad), C * std::sin(rad));
    }
    return poly;
}

} // namespace

QColor seriesColour(int i) {
    static const QColor c[] = {QColor(20, 20, 20), QColor(200, 60, 30), QColor(30, 110, 200),
                               QColor(30, 150, 60), QColor(150, 60, 170), QColor(200, 140, 0)};
    return c[i % 6];
}

void paintChromaticityPanel(QPainter& p, const QRectF& r, const std::vector<GamutPlotSeries>& series,
                            const std::vector<Lab>& designColours, const QString& title) {
    drawAxes(p, r, title);
    p.setRenderHint(QPainter::Antialiasing);
    const auto& srgb = srgbChromaByHue();
    p.setPen(QPen(QColor(120, 120, 120), 1.5, Qt::DashLine));
    p.setBrush(Qt::NoBrush);
    p.drawPolygon(outline(r, [&](double h) { return srgb[static_cast<std::size_t>(h) % 360]; }));
    for (const Lab& c : designColours) {
        const Rgb rgb = clampUnit(labToSrgb(c));
        p.setPen(QPen(QColor(0, 0, 0, 120), 0.5));
        p.setBrush(QColor::fromRgbF(float(rgb.r), float(rgb.g), float(rgb.b)));
        p.drawEllipse(toPoint(r, c.a, c.b), 3, 3);
    }
    int row = 0;
    for (const GamutPlotSeries& s : series) {
        p.setPen(QPen(s.colour, 2));
        p.setBrush(Qt::NoBrush);
        p.drawPolygon(outline(r, [&](double h) { return s.gamut->cusp(h).second; }));
        const Lab w = s.gamut->white();
        p.setBrush(s.colour);
        p.drawEllipse(toPoint(r, w.a, w.b), 4, 4);
        p.setPen(s.colour);
        p.drawText(QRectF(r.left() + 6, r.top() + 22 + 16 * row, r.width() - 12, 16), Qt::AlignLeft,
                   QCoreApplication::translate("GamutPlot", "%1 (● = bare skin)").arg(s.name));
        ++row;
    }
    p.setPen(QColor(120, 120, 120));
    p.drawText(QRectF(r.left() + 6, r.bottom() - 20, r.width() - 12, 16), Qt::AlignLeft,
               QCoreApplication::translate("GamutPlot", "dashed: sRGB"));
}

QImage renderGamutPlot(const std::vector<GamutPlotSeries>& series, QSize size, bool withSlices,
                       const std::vector<Lab>& designColours) {
    QImage img(size, QImage::Format_RGB32);
    img.fill(Qt::white);
    QPainter p(&img);
    const double pad = 8;
    const double side = withSlices ? std::min(size.height() - 2 * pad, size.width() * 0.5 - 2 * pad)
                                   : std::min(size.width(), size.height()) - 2 * pad;
    paintChromaticityPanel(p, QRectF(pad, pad, side, side), series, designColours,
                           QCoreApplication::translate("GamutPlot", "Gamut, a*b* projection"));
    if (withSlices) {
        const double x0 = side + 3 * pad, small = (side - pad) / 2;
        const double Ls[4] = {30, 50, 70, 90};
        for (int k = 0; k < 4; ++k) {
            const QRectF r(x0 + (k % 2) * (small + pad), pad + (k / 2) * (small + pad), small, small);
            drawAxes(p, r, QCoreApplication::translate("GamutPlot", "L* = %1").arg(Ls[k]));
            p.setRenderHint(QPainter::Antialiasing);
            for (const GamutPlotSeries& s : series) {
                QPainterPath path;
                QPolygonF outer, inner;
                bool any = false;
                for (int h = 0; h < 360; h += 2) {
                    const auto cr = s.gamut->chromaRange(Ls[k], h + 1.0);
                    const double rad = (h + 1.0) * std::numbers::pi / 180;
                    const double cmax = cr ? cr->second : 0, cmin = cr ? cr->first : 0;
                    any = any || cr.has_value();
                    outer << toPoint(r, cmax * std::cos(rad), cmax * std::sin(rad));
                    inner << toPoint(r, cmin * std::cos(rad), cmin * std::sin(rad));
                }
                if (!any)
                    continue;
                path.addPolygon(outer);
                path.closeSubpath();
                path.addPolygon(inner);
                path.closeSubpath();
                QColor fill = s.colour;
                fill.setAlpha(50);
                p.setPen(QPen(s.colour, 1.5));
                p.setBrush(fill);
                p.drawPath(path);
            }
        }
    }
    return img;
}

} // namespace skinscreen::ui
