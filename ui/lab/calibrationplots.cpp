#include "calibrationplots.h"

#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/km/mixing.h>

#include <QLocale>
#include <QCoreApplication>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace skinscreen::ui {
namespace {

QColor displayColour(const Lab& lab) {
    const Rgb c = clampUnit(labToSrgb(lab));
    return QColor::fromRgbF(float(c.r), float(c.g), float(c.b));
}

struct CalibrationPlots {
    Q_DECLARE_TR_FUNCTIONS(CalibrationPlots)
};

const QColor kInkColours[] = {QColor(0, 160, 220), QColor(220, 0, 130), QColor(230, 190, 0), QColor(30, 30, 30),
                              QColor(120, 60, 200), QColor(0, 150, 80), QColor(230, 110, 0), QColor(120, 120, 120)};

} // namespace

QImage renderTargetPicture(const CalibrationTarget& t, const Device& prior, double pxPerMm) {
    const double margin = 4;
    const double wMm = t.widthMm() + margin, hMm = t.heightMm() + margin + 4;
    QImage img(int(std::ceil(wMm * pxPerMm)), int(std::ceil(hMm * pxPerMm)), QImage::Format_RGB32);
    img.fill(Qt::white);
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    const Mixer mixer(prior, prior.base, Colorimeter());
    QFont f = p.font();
    f.setPixelSize(std::max(6, int(pxPerMm * 1.3)));
    p.setFont(f);
    p.setPen(Qt::black);
    p.drawText(QPointF(2 * pxPerMm, 3 * pxPerMm),
               CalibrationPlots::tr("Skin-Screen %1 target, %2 patches, %3 x %4 mm (bed origin top left)")
                   .arg(QString::fromStdString(toString(t.kind)))
                   .arg(t.patches.size())
                   .arg(QLocale().toString(t.widthMm(), 'f', 0))
                   .arg(QLocale().toString(t.heightMm(), 'f', 0)));
    f.setPixelSize(std::max(5, int(pxPerMm * 0.75)));
    p.setFont(f);
    for (const TargetPatch& patch : t.patches) {
        Concentrations c = Concentrations::Zero(prior.inkCount());
        for (int k = 0; k < prior.inkCount() && k < int(patch.liftoffsMm.size()); ++k)
            if (patch.liftoffsMm[std::size_t(k)])
                c(k) = prior.inks[std::size_t(k)].liftoff.concentration(*patch.liftoffsMm[std::size_t(k)]);
        if (c.sum() > 1)
            c /= c.sum();
        const QRectF r((patch.xMm - t.layout.originXMm + 2) * pxPerMm, (patch.yMm - t.layout.originYMm + 5) * pxPerMm,
                       t.layout.patchMm * pxPerMm, t.layout.patchMm * pxPerMm);
        p.fillRect(r, displayColour(mixer.lab(c)));
        p.setPen(QColor(180, 180, 180));
        p.drawRect(r);
        p.setPen(Qt::black);
        const QRectF label(r.left() - 0.5 * t.layout.gapMm * pxPerMm, r.bottom(),
                           r.width() + t.layout.gapMm * pxPerMm, t.layout.gapMm * pxPerMm);
        p.drawText(label, Qt::AlignHCenter | Qt::AlignTop, QString::fromStdString(patch.id));
    }
    return img;
}

QImage renderSpectraPlot(const Device& d, QSize size) {
    QImage img(size, QImage::Format_RGB32);
    img.fill(Qt::white);
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    const int panelW = size.width() / 2;
    for (int panel = 0; panel < 2; ++panel) {
        const QRectF area(panel * panelW + 45, 25, panelW - 60, size.height() - 60);
        double vmax = 1e-6;
        auto value = [&](int m, int b) {
            const Material& mat = m < 0 ? d.base.material : d.inks[std::size_t(m)].material;
            return panel == 0 ? mat.K[b] : mat.S[b];
        };
        for (int m = -1; m < d.inkCount(); ++m)
            for (int b = 0; b < Spectrum::kBands; ++b) vmax = std::max(vmax, value(m, b));
        p.setPen(Qt::black);
        p.drawRect(area);
        p.drawText(QRectF(area.left(), 2, area.width(), 20), Qt::AlignCenter,
                   panel == 0 ? CalibrationPlots::tr("Absorption K(λ)") : CalibrationPlots::tr("Scattering S(λ)"));
        p.drawText(QRectF(area.left(), area.bottom() + 4, area.width(), 20), Qt::AlignCenter, CalibrationPlots::tr("380–730 nm"));
        p.drawText(QRectF(area.left() - 44, area.top() - 6, 42, 14), Qt::AlignRight, QLocale().toString(vmax, 'g', 3));
        p.drawText(QRectF(area.left() - 44, area.bottom() - 8, 42, 14), Qt::AlignRight, QStringLiteral("0"));
        for (int m = -1; m < d.inkCount(); ++m) {
            QPainterPath path;
            for (int b = 0; b < Spectrum::kBands; ++b) {
                const QPointF pt(area.left() + area.width() * b / (Spectrum::kBands - 1),
                                 area.bottom() - area.height() * value(m, b) / vmax);
                b ? path.lineTo(pt) : path.moveTo(pt);
            }
            QPen pen(m < 0 ? QColor(150, 110, 60) : kInkColours[std::size_t(m) % 8], 2);
            if (m < 0) pen.setStyle(Qt::DashLine);
            p.setPen(pen);
            p.drawPath(path);
            p.drawText(QPointF(area.right() - 60, area.top() + 16 + 14 * (m + 1)),
                       m < 0 ? CalibrationPlots::tr("sheet") : QString::fromStdString(d.inks[std::size_t(m)].id));
        }
    }
    return img;
}

QImage renderSwatches(const std::vector<PatchError>& errors, QSize size) {
    QImage img(size, QImage::Format_RGB32);
    img.fill(Qt::white);
    if (errors.empty())
        return img;
    QPainter p(&img);
    const int cols = std::max(1, int(std::ceil(std::sqrt(errors.size() * double(size.width()) / size.height()))));
    const int rows = int((errors.size() + cols - 1) / cols);
    const double cw = double(size.width()) / cols, ch = double(size.height()) / rows;
    QFont f = p.font();
    f.setPixelSize(std::max(7, int(ch * 0.18)));
    p.setFont(f);
    for (std::size_t i = 0; i < errors.size(); ++i) {
        const QRectF cell((i % cols) * cw + 2, (i / cols) * ch + 2, cw - 4, ch - 4);
        const QRectF sw(cell.left(), cell.top(), cell.width(), cell.height() * 0.7);
        p.fillRect(QRectF(sw.left(), sw.top(), sw.width() / 2, sw.height()), displayColour(errors[i].measured));
        p.fillRect(QRectF(sw.center().x(), sw.top(), sw.width() / 2, sw.height()), displayColour(errors[i].predicted));
        p.setPen(errors[i].deltaE00 > 3 ? Qt::red : Qt::black);
        p.drawText(QRectF(cell.left(), sw.bottom(), cell.width(), cell.height() * 0.3), Qt::AlignCenter,
                   QStringLiteral("%1 %2").arg(QString::fromStdString(errors[i].id)).arg(QLocale().toString(errors[i].deltaE00, 'f', 2)));
    }
    return img;
}

QImage renderErrorHistogram(const std::vector<PatchError>& errors, QSize size) {
    QImage img(size, QImage::Format_RGB32);
    img.fill(Qt::white);
    QPainter p(&img);
    const ErrorStats s = ErrorStats::of(errors);
    const double top = std::max(1.0, std::ceil(s.max));
    const int bins = std::clamp(int(top * 4), 4, 40);
    std::vector<int> counts(std::size_t(bins), 0);
    for (const PatchError& e : errors)
        ++counts[std::size_t(std::min(bins - 1, int(e.deltaE00 / top * bins)))];
    const int cmax = std::max(1, *std::max_element(counts.begin(), counts.end()));
    const QRectF area(40, 30, size.width() - 60, size.height() - 60);
    p.setPen(Qt::black);
    p.drawText(QRectF(0, 4, size.width(), 20), Qt::AlignCenter,
               CalibrationPlots::tr("ΔE00 per patch: mean %1, std %2, max %3 (%4 patches)")
                   .arg(QLocale().toString(s.mean, 'f', 2)).arg(QLocale().toString(s.std, 'f', 2)).arg(QLocale().toString(s.max, 'f', 2)).arg(s.count));
    for (int b = 0; b < bins; ++b) {
        const double h = area.height() * counts[std::size_t(b)] / cmax;
        p.fillRect(QRectF(area.left() + area.width() * b / bins + 1, area.bottom() - h, area.width() / bins - 2, h),
                   QColor(70, 110, 170));
    }
    p.drawLine(area.bottomLeft(), area.bottomRight());
    p.drawText(QRectF(area.left() - 10, area.bottom() + 4, 40, 16), Qt::AlignLeft, QStringLiteral("0"));
    p.drawText(QRectF(area.right() - 40, area.bottom() + 4, 50, 16), Qt::AlignRight, QLocale().toString(top, 'f', 1));
    p.drawText(QRectF(area.left() - 38, area.top() - 6, 34, 14), Qt::AlignRight, QString::number(cmax));
    return img;
}

} // namespace skinscreen::ui
