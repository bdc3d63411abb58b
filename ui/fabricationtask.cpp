#include "fabricationtask.h"

#include <skinscreen/lut/previewpipeline.h>

#include <QCoreApplication>
#include <QPainter>

#include <cmath>

namespace skinscreen::ui {

namespace {
struct FabricationText {
    Q_DECLARE_TR_FUNCTIONS(FabricationText)
};
} // namespace

Result<std::vector<int>> parseInkOrder(const std::vector<std::string>& order, const Device& device) {
    std::vector<int> idx;
    for (const std::string& id : order) {
        int found = -1;
        for (int k = 0; k < device.inkCount(); ++k)
            if (device.inks[std::size_t(k)].id == id) found = k;
        if (found < 0)
            return makeError(ErrorCode::InvalidArgument, "ink order: the device has no ink '" + id + "'");
        idx.push_back(found);
    }
    if (idx.empty())
        idx = lightToDarkOrder(device);
    return idx;
}

Result<TattooJob> buildJobBlocking(const Image& design, const JobRequest& r, const std::atomic<bool>* cancel,
                                   const std::function<void(double, const QString&)>& progress) {
    auto step = [&](double x, const QString& what) {
        if (progress) progress(x, what);
    };
    if (design.empty()) return makeError(ErrorCode::InvalidArgument, "the design is empty");
    auto grid = machineGrid(design.width, design.height, r.placement, r.profile);
    if (!grid) return grid.error();
    step(0.05, FabricationText::tr("Resampling to the machine grid"));
    const Image g = resampleToGrid(design, grid->columns, grid->rows);
    if (cancel && cancel->load()) return makeError(ErrorCode::Cancelled, "job preparation cancelled");
    LiftoffMaps maps;
    JobOptions o;
    o.designSource = r.designSource.toStdString();
    o.designSha1 = designHash(design);
    o.deviceName = r.device.name;
    o.substrateId = r.substrate.id;
    o.heightMap = r.heightMap ? &*r.heightMap : nullptr;
    if (r.functionalInk) {
        auto f = functionalInkMap(g, r.functionalInk->first, r.functionalInk->second, r.profile);
        if (!f) return f.error();
        maps = std::move(*f);
        o.strategy = "functional";
    } else {
        step(0.1, FabricationText::tr("Baking the separation for this skin"));
        // On the calling thread: this runs inside a pool task itself, and waiting there for
        // further pool tasks (startLutBake) could starve the pool.
        const PreviewPipeline pipeline(r.device, r.substrate, r.strategy);
        // Refined where this design's colours are, as the studio's preview is.
        const LutFocus focus = LutFocus::ofImage(g, r.lutSize);
        auto lut = bakeLut(pipeline, r.lutSize, cancel, &focus);
        if (!lut) return lut.error();
        step(0.5, FabricationText::tr("Turning colours into liftoffs"));
        maps = liftoffMapsFromDesign(g, *lut, r.device, cancel);
        auto order = parseInkOrder(r.inkOrder, r.device);
        if (!order) return order.error();
        o.inkOrder = *order;
        o.strategy = toString(r.strategy);
    }
    if (cancel && cancel->load()) return makeError(ErrorCode::Cancelled, "job preparation cancelled");
    step(0.6, FabricationText::tr("Planning toolpaths and writing G-code"));
    Placement pl = r.placement;
    auto job = buildJob(maps, r.profile, pl, o, cancel);
    step(1.0, FabricationText::tr("Done"));
    return job;
}

QString formatDuration(double s) {
    const long total = std::lround(s);
    if (total < 60) return FabricationText::tr("%1 s").arg(total);
    const long h = total / 3600, m = (total % 3600) / 60;
    if (h == 0) return FabricationText::tr("%1 min").arg(m);
    return FabricationText::tr("%1 h %2 min").arg(h).arg(m);
}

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
    // The design's area on the bed, with 4 % margin.
    const double x0 = job.placement.xMm, y0 = job.placement.yMm, w = job.placement.widthMm, h = job.heightMm;
    for (int pi = 0; pi < n; ++pi) {
        const JobInk& ji = job.inks[std::size_t(inks[std::size_t(pi)])];
        const double scale = std::min(panelW * (1 - 2 * margin) / w, (size.height() - 24) * (1 - 2 * margin) / h);
        const double ox = pi * panelW + (panelW - w * scale) / 2, oy = 20 + (size.height() - 20 - h * scale) / 2;
        auto map = [&](double x, double y) { return QPointF(ox + (x - x0) * scale, oy + (y - y0) * scale); };
        p.setPen(QColor(190, 190, 190));
        p.drawRect(QRectF(map(x0, y0), map(x0 + w, y0 + h)));
        p.setPen(Qt::black);
        p.drawText(QRectF(pi * panelW, 2, panelW, 18), Qt::AlignCenter,
                   FabricationText::tr("%1: %2 px, %3").arg(QString::fromStdString(ji.name)).arg(ji.pixels).arg(formatDuration(ji.estimatedSeconds)));
        const HeightMap* hm = job.heightMap ? &*job.heightMap : nullptr;
        const double off = job.profile.cartridgeOffset(ji.id);
        double x = NAN, y = NAN, z = NAN;
        bool rapid = true, gun = false;
        const QPen travel(QColor(120, 160, 220, 90), 0);
        for (const std::string& line : ji.gcode) {
            auto g = parseGrblLine(line);
            if (!g || g->empty) continue;
            double nx = x, ny = y, nz = z;
            bool moved = false;
            for (auto [wd, v] : g->words) {
                if (wd == 'G' && (v == 0 || v == 1)) rapid = v == 0;
                else if (wd == 'M') gun = v == 3;
                else if (wd == 'X') { nx = v; moved = true; }
                else if (wd == 'Y') { ny = v; moved = true; }
                else if (wd == 'Z') { nz = v; moved = true; }
            }
            if (moved && !std::isnan(x) && !std::isnan(y) && !std::isnan(nx) && !std::isnan(ny) && (nx != x || ny != y)) {
                if (gun && !rapid) {
                    // Depth: 0.5 mm liftoff (deepest, most ink) dark, 2.4 mm light.
                    const double lift = nz - off - (hm ? hm->at(nx, ny) : 0.0);
                    const double t = std::clamp((lift - job.profile.liftoff.minMm) /
                                                    (job.profile.liftoff.maxMm - job.profile.liftoff.minMm), 0.0, 1.0);
                    const int v = int(30 + 190 * t);
                    p.setPen(QPen(QColor(v, v, v), std::max(1.0, job.profile.lineSpacingMm * scale)));
                } else {
                    p.setPen(travel);
                }
                p.drawLine(map(x, y), map(nx, ny));
            }
            x = nx; y = ny; z = nz;
        }
    }
    return img;
}

} // namespace skinscreen::ui
