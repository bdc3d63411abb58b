#include "fabricationtask.h"
#include "errortext.h"

#include <skinscreen/fabrication/gcodeinterpreter.h>


#include <QCoreApplication>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace skinscreen::ui {

namespace {
struct FabricationText {
    Q_DECLARE_TR_FUNCTIONS(FabricationText)
};
} // namespace

Result<TattooJob> buildJobBlocking(const Image& design, const JobRequest& r, const RunControl& run) {
    return buildJobFromDesign(design, r, run); // its stages are said in the studio's language (errortext.h)
}

QString formatDuration(double s) { return translated(durationText(s)); }

namespace {

// Each XY move of an ink, replayed through the one G-code interpreter, as the safety check and
// the clock read it.
template <class Fn>
void forEachMove(const JobInk& ji, Fn&& fn) {
    GcodeInterpreter gi;
    for (const std::string& line : ji.gcode) {
        auto st = gi.execute(line);
        if (!st || !st->motion() || !st->movesXY()) continue;
        const double* a = st->from;
        const double* b = st->to;
        if (std::isnan(a[0]) || std::isnan(a[1]) || std::isnan(b[0]) || std::isnan(b[1])) continue;
        fn(*st, a, b);
    }
}

} // namespace

QImage renderJobPreview(const TattooJob& job, int ink, QSize size) {
    QImage img(size, QImage::Format_RGB32);
    img.fill(QColor(250, 250, 248));
    if (job.inks.empty()) return img;
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing, false);
    std::vector<int> inks;
    if (ink >= 0 && ink < int(job.inks.size())) inks = {ink};
    else for (int k = 0; k < int(job.inks.size()); ++k) inks.push_back(k);
    const int n = int(inks.size());
    const double panelW = double(size.width()) / n;
    const double margin = 0.04;
    // The design's area on the bed and every move of the shown inks (a row's spin-up and the
    // travel start outside the design: the whole path is in view, issue 31 item 11), 4 % margin.
    const double dx0 = job.placement.xMm, dy0 = job.placement.yMm;
    double x0 = dx0, y0 = dy0, x1 = dx0 + job.placement.widthMm, y1 = dy0 + job.heightMm;
    for (int k : inks)
        forEachMove(job.inks[std::size_t(k)], [&](const GcodeStep&, const double* a, const double* b) {
            x0 = std::min({x0, a[0], b[0]}), x1 = std::max({x1, a[0], b[0]});
            y0 = std::min({y0, a[1], b[1]}), y1 = std::max({y1, a[1], b[1]});
        });
    const double w = std::max(x1 - x0, 1e-3), h = std::max(y1 - y0, 1e-3);
    for (int pi = 0; pi < n; ++pi) {
        const JobInk& ji = job.inks[std::size_t(inks[std::size_t(pi)])];
        const double scale = std::min(panelW * (1 - 2 * margin) / w, (size.height() - 24) * (1 - 2 * margin) / h);
        const double ox = pi * panelW + (panelW - w * scale) / 2, oy = 20 + (size.height() - 20 - h * scale) / 2;
        auto map = [&](double x, double y) { return QPointF(ox + (x - x0) * scale, oy + (y - y0) * scale); };
        p.setPen(QColor(190, 190, 190));
        p.drawRect(QRectF(map(dx0, dy0), map(dx0 + job.placement.widthMm, dy0 + job.heightMm)));
        p.setPen(Qt::black);
        p.drawText(QRectF(pi * panelW, 2, panelW, 18), Qt::AlignCenter,
                   FabricationText::tr("%1: %2 px, %3").arg(QString::fromStdString(ji.name)).arg(ji.pixels).arg(formatDuration(ji.estimatedSeconds)));
        const HeightMap* hm = job.heightMap ? &*job.heightMap : nullptr;
        const double off = job.profile.cartridgeOffset(ji.id);
        const QPen travel(QColor(120, 160, 220, 90), 0);
        const QPen hover(QColor(230, 140, 40, 110), 0); // the gun running above the skin
        forEachMove(ji, [&](const GcodeStep& st, const double* a, const double* b) {
            const double lift = std::min(a[2], b[2]) - off - (hm ? hm->at(b[0], b[1]) : 0.0);
            if (st.gun && st.kind == GcodeStep::Kind::Linear && lift <= job.profile.liftoff.maxMm + 1e-3) {
                // Depth: 0.5 mm liftoff (deepest, most ink) dark, 2.4 mm light.
                const double t = std::clamp((lift - job.profile.liftoff.minMm) / (job.profile.liftoff.maxMm - job.profile.liftoff.minMm), 0.0, 1.0);
                const int v = int(30 + 190 * t);
                p.setPen(QPen(QColor(v, v, v), std::max(1.0, job.profile.lineSpacingMm * scale)));
            } else {
                p.setPen(st.gun ? hover : travel);
            }
            p.drawLine(map(a[0], a[1]), map(b[0], b[1]));
        });
    }
    return img;
}

} // namespace skinscreen::ui
