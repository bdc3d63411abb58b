// The lab on the command line: `skinscreen ink-lab` (Eq. 11, a new ink for a skin).
#include "clisupport.h"

#include <designloader.h>
#include <gamutplot.h>

#include <skinscreen/calibration/inklab.h>
#include <skinscreen/gamut/gamutdescriptor.h>
#include <skinscreen/io/files.h>
#include <skinscreen/io/materialio.h>
#include <skinscreen/fabrication/job.h>
#include <skinscreen/fabrication/jobbuilder.h>
#include <skinscreen/library/library.h>
#include <skinscreen/lut/separationlut.h>
#include <skinscreen/skin/photoskin.h>
#include <skinscreen/skin/replicate.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <cmath>

namespace skinscreen::app {
namespace {

QJsonArray spectrumJson(const Spectrum& s) {
    QJsonArray a;
    for (int b = 0; b < Spectrum::kBands; ++b) a.append(s[b]);
    return a;
}
double r2(double v) { return std::round(v * 100) / 100; }

} // namespace

int cmdInkLab(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({QStringLiteral("substrate"), QStringLiteral("The skin: library id or substrate file (default: monk-08)."), QStringLiteral("NAME|FILE"), QStringLiteral("monk-08")});
    p.addOption({QStringLiteral("device"), QStringLiteral("Device JSON file (default: the reference device)."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("targets"), QStringLiteral("The target colours: 'colorchecker' (the 24 ColorChecker colours, default), 'design:IN' (the colours of a design that the skin misses) or a file of CIELAB values, one 'L,a,b' per line."), QStringLiteral("SET"), QStringLiteral("colorchecker")});
    p.addOption({QStringLiteral("no-scatter-bound"), QStringLiteral("Let the new ink scatter more than S = 0.1 (the paper shows both).")});
    p.addOption({QStringLiteral("max-concentration"), QStringLiteral("The most of the new ink a needle deposits (default 0.52)."), QStringLiteral("C"), QStringLiteral("0.52")});
    p.addOption({QStringLiteral("id"), QStringLiteral("The new ink's id (default N)."), QStringLiteral("ID"), QStringLiteral("N")});
    p.addOption({QStringLiteral("name"), QStringLiteral("The new ink's name (default 'Lab ink')."), QStringLiteral("NAME"), QStringLiteral("Lab ink")});
    p.addOption({{QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("The device with the new ink added (JSON)."), QStringLiteral("DEVICE.json")});
    p.addOption({QStringLiteral("cgats"), QStringLiteral("Also write the new ink's K and S as CGATS."), QStringLiteral("FILE.txt")});
    p.addOption({QStringLiteral("plot"), QStringLiteral("Draw the gamut's a*b* outline on the skin before and after (PNG)."), QStringLiteral("FILE.png")});
    p.addOption({QStringLiteral("json"), QStringLiteral("Print the figures and the new ink's K and S as JSON.")});
    int code = 0;
    if (!parse(p, args, QStringLiteral("The ink lab (method 9, Eq. 11): designs the K and S spectra of a new ink that, added to "
                                       "the device, brings the target colours closest on the skin, and reports how the "
                                       "gamut grows (volume, L* range, share of sRGB, the targets' dE00 before and after)."), code))
        return code;
    auto device = resolveDevice(p.value(QStringLiteral("device")).toStdString());
    if (!device) return fail(device.error());
    auto skin = resolveSubstrate(p.value(QStringLiteral("substrate")).toStdString());
    if (!skin) return fail(skin.error());
    const QString set = p.value(QStringLiteral("targets"));
    std::vector<Lab> targets;
    if (set == QLatin1String("colorchecker")) {
        targets = colorCheckerTargets();
    } else if (set.startsWith(QLatin1String("design:"))) {
        auto in = loadDesignInput(set.mid(7));
        if (!in) return fail(in.error());
        targets = missedDesignColours(in->design, *device, *skin);
        if (targets.empty()) {
            err(QStringLiteral("every colour of the design shows on %1 within 5 dE00: nothing to gain\n").arg(QString::fromStdString(skin->id)));
            return 0;
        }
    } else {
        auto text = readUtf8TextFile(set.toStdString(), 1u << 20);
        if (!text) return fail(text.error());
        auto parsed = parseLabTargets(*text, set.toStdString());
        if (!parsed) return fail(parsed.error());
        targets = *parsed;
    }
    InkLabOptions o;
    o.boundScatter = !p.isSet(QStringLiteral("no-scatter-bound"));
    bool ok = false;
    o.maxConcentration = p.value(QStringLiteral("max-concentration")).toDouble(&ok);
    if (!ok || !(o.maxConcentration > 0 && o.maxConcentration <= 1)) return fail(QStringLiteral("--max-concentration takes a number in (0, 1]"));
    o.inkId = p.value(QStringLiteral("id")).toStdString();
    o.inkName = p.value(QStringLiteral("name")).toStdString();
    if (o.inkId.empty() || o.inkId.size() > 8) return fail(QStringLiteral("--id takes 1 to 8 characters"));
    const bool json = p.isSet(QStringLiteral("json"));
    if (!json) o.run = RunControl([](double f, const Message& what) { err(QStringLiteral("\r%1 %  %2        ").arg(100 * f, 5, 'f', 1).arg(QString::fromStdString(what.english()))); });
    auto r = designInk(*device, *skin, targets, o);
    if (!json) err(QStringLiteral("\n"));
    if (!r) return fail(r.error());
    // Files first, each written whole (nothing half-written on a failure).
    if (p.isSet(QStringLiteral("output")) && !r->nothingToGain)
        if (Status s = saveDeviceFile(p.value(QStringLiteral("output")).toStdString(), r->device); !s) return fail(s.error());
    if (p.isSet(QStringLiteral("cgats")) && !r->nothingToGain)
        if (Status s = writeFileAtomically(p.value(QStringLiteral("cgats")).toStdString(), inkSpectraToCgats(r->ink)); !s) return fail(s.error());
    if (p.isSet(QStringLiteral("plot"))) {
        std::vector<ui::GamutPlotSeries> series = {
            {QStringLiteral("%1, %2 inks").arg(QString::fromStdString(skin->id)).arg(device->inkCount()), r->beforeGamut.get(), ui::seriesColour(0)},
            {QStringLiteral("with %1").arg(QString::fromStdString(o.inkName)), r->afterGamut.get(), ui::seriesColour(1)}};
        const QImage img = ui::renderGamutPlot(series, QSize(1200, 600));
        QSaveFile file(p.value(QStringLiteral("plot")));
        if (!file.open(QIODevice::WriteOnly) || !img.save(&file, "PNG") || !file.commit())
            return fail(QStringLiteral("cannot write '%1': %2").arg(p.value(QStringLiteral("plot")), file.errorString()));
    }
    if (json) {
        QJsonArray ts;
        for (const InkLabTarget& t : r->targets)
            ts.append(QJsonObject{{QStringLiteral("target"), labJson(t.target)}, {QStringLiteral("before"), labJson(t.before)},
                                  {QStringLiteral("after"), labJson(t.after)}, {QStringLiteral("delta_e_before"), r2(t.deltaEBefore)},
                                  {QStringLiteral("delta_e_after"), r2(t.deltaEAfter)}, {QStringLiteral("new_ink"), std::round(t.newInk * 1e4) / 1e4}});
        QJsonObject j{{QStringLiteral("substrate"), QString::fromStdString(skin->id)},
                      {QStringLiteral("targets"), ts},
                      {QStringLiteral("nothing_to_gain"), r->nothingToGain},
                      {QStringLiteral("note"), QString::fromStdString(r->note.english())},
                      {QStringLiteral("volume_before"), std::round(r->before.volume)},
                      {QStringLiteral("volume_after"), std::round(r->after.volume)},
                      {QStringLiteral("srgb_share_before"), std::round(r->before.srgbShare * 1e5) / 1e5},
                      {QStringLiteral("srgb_share_after"), std::round(r->after.srgbShare * 1e5) / 1e5},
                      {QStringLiteral("L_range_before"), QJsonArray{r2(r->before.lightnessMin), r2(r->before.lightnessMax)}},
                      {QStringLiteral("L_range_after"), QJsonArray{r2(r->after.lightnessMin), r2(r->after.lightnessMax)}},
                      {QStringLiteral("targets_mean_delta_e_before"), r2(r->meanBefore)},
                      {QStringLiteral("targets_mean_delta_e_after"), r2(r->meanAfter)},
                      {QStringLiteral("targets_max_delta_e_before"), r2(r->maxBefore)},
                      {QStringLiteral("targets_max_delta_e_after"), r2(r->maxAfter)},
                      {QStringLiteral("scatter_bound"), o.boundScatter},
                      {QStringLiteral("K"), spectrumJson(r->ink.material.K)},
                      {QStringLiteral("S"), spectrumJson(r->ink.material.S)}};
        out(QString::fromUtf8(QJsonDocument(j).toJson()));
    } else {
        out(QStringLiteral("%1 targets on %2%3\n").arg(targets.size()).arg(QString::fromStdString(skin->id), r->nothingToGain ? QStringLiteral(": nothing to gain") : QString()));
        out(QStringLiteral("  targets dE00 mean %1 -> %2, max %3 -> %4\n").arg(num(r->meanBefore, 2), num(r->meanAfter, 2), num(r->maxBefore, 2), num(r->maxAfter, 2)));
        out(QStringLiteral("  gamut volume %1 -> %2, sRGB inside %3 % -> %4 %, L* %5-%6 -> %7-%8\n")
                .arg(num(r->before.volume, 0), num(r->after.volume, 0), num(100 * r->before.srgbShare, 2), num(100 * r->after.srgbShare, 2),
                     num(r->before.lightnessMin, 1), num(r->before.lightnessMax, 1), num(r->after.lightnessMin, 1), num(r->after.lightnessMax, 1)));
        if (!r->note.english().empty()) out(QStringLiteral("  %1\n").arg(QString::fromStdString(r->note.english())));
    }
    return 0;
}

int cmdReplicate(const QStringList& args) {
    QCommandLineParser p;
    p.addPositionalArgument(QStringLiteral("PHOTO"), QStringLiteral("A photo of the skin region to reproduce."));
    p.addOption({QStringLiteral("substrate"), QStringLiteral("Where it is tattooed: a skin-toned sheet or the client's skin (library id or file)."), QStringLiteral("NAME|FILE"), QStringLiteral("monk-03")});
    p.addOption({QStringLiteral("device"), QStringLiteral("Device JSON file (default: the reference device)."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("white"), QStringLiteral("A white or grey card in the photo at pixel X,Y (a 5 x 5 box is averaged): the photo is white-balanced on it."), QStringLiteral("X,Y")});
    p.addOption({{QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("The predicted result (.png, .tif)."), QStringLiteral("OUT")});
    p.addOption({QStringLiteral("heatmap"), QStringLiteral("dE00 of the prediction against the photo per pixel (blue 0, green 2, yellow 5, red >= 10)."), QStringLiteral("MAP.png")});
    p.addOption({QStringLiteral("job"), QStringLiteral("Also write the job that tattoos it."), QStringLiteral("JOB.json")});
    p.addOption({QStringLiteral("width-mm"), QStringLiteral("The region's physical width for --job."), QStringLiteral("MM")});
    p.addOption({QStringLiteral("x-mm"), QStringLiteral("Left edge on the bed for --job (default 10)."), QStringLiteral("MM"), QStringLiteral("10")});
    p.addOption({QStringLiteral("y-mm"), QStringLiteral("Top edge on the bed for --job (default 10)."), QStringLiteral("MM"), QStringLiteral("10")});
    p.addOption({QStringLiteral("json"), QStringLiteral("Print the statistics as JSON.")});
    int code = 0;
    if (!parse(p, args, QStringLiteral("Replicates a photographed skin region (method 9, the medical application): the photo, "
                                       "white-balanced, separated colorimetrically on the substrate, its dE00 map and statistics, "
                                       "overall and outside the shadows darker than the gamut's L*min."), code))
        return code;
    if (p.positionalArguments().size() != 1) return fail(QStringLiteral("replicate needs PHOTO"));
    if (p.isSet(QStringLiteral("job")) && !p.isSet(QStringLiteral("width-mm"))) return fail(QStringLiteral("--job needs --width-mm"));
    auto device = resolveDevice(p.value(QStringLiteral("device")).toStdString());
    if (!device) return fail(device.error());
    auto skin = resolveSubstrate(p.value(QStringLiteral("substrate")).toStdString());
    if (!skin) return fail(skin.error());
    auto photo = ui::loadDesign(p.positionalArguments().front()); // every format a design opens in
    if (!photo) return fail(photo.error());
    ReplicationOptions o;
    if (p.isSet(QStringLiteral("white"))) {
        const QStringList xy = p.value(QStringLiteral("white")).split(QLatin1Char(','));
        bool a = false, b = false;
        const int x = xy.size() == 2 ? xy[0].toInt(&a) : 0, y = xy.size() == 2 ? xy[1].toInt(&b) : 0;
        if (!a || !b) return fail(QStringLiteral("--white takes the pixel X,Y of the card"));
        const PixelBox box{std::max(0, x - 2), std::max(0, y - 2), 5, 5};
        auto c = meanColour(*photo, box);
        if (!c) return fail(c.error());
        o.whiteReference = *c;
    }
    const bool json = p.isSet(QStringLiteral("json"));
    if (!json) o.run = RunControl([](double f, const Message&) { err(QStringLiteral("\rreplicating %1 %   ").arg(100 * f, 5, 'f', 1)); });
    auto r = replicateSkin(*photo, *device, *skin, o);
    if (!json) err(QStringLiteral("\n"));
    if (!r) return fail(r.error());
    // The job first: a refused job writes nothing at all.
    std::optional<TattooJob> job;
    if (p.isSet(QStringLiteral("job"))) {
        JobRequest req;
        req.device = *device;
        req.substrate = *skin;
        req.strategy = MappingStrategy::Hpminde;
        bool a = false, b = false, c = false;
        req.placement.widthMm = p.value(QStringLiteral("width-mm")).toDouble(&a);
        req.placement.xMm = p.value(QStringLiteral("x-mm")).toDouble(&b);
        req.placement.yMm = p.value(QStringLiteral("y-mm")).toDouble(&c);
        if (!a || !b || !c) return fail(QStringLiteral("--width-mm, --x-mm and --y-mm take numbers"));
        req.designSource = p.positionalArguments().front().toStdString();
        auto built = buildJobFromDesign(r->target, req);
        if (!built) return fail(built.error());
        job = std::move(*built);
    }
    if (p.isSet(QStringLiteral("output")))
        if (Status s = saveImage(p.value(QStringLiteral("output")).toStdString(), r->predicted); !s) return fail(s.error());
    if (p.isSet(QStringLiteral("heatmap"))) {
        Image map = r->predicted;
        for (std::size_t i = 0; i < map.pixelCount(); ++i) {
            const Rgb h = heatColour(r->deltaE00[i]);
            float* q = map.rgba.data() + 4 * i;
            q[0] = float(h.r), q[1] = float(h.g), q[2] = float(h.b), q[3] = 1;
        }
        if (Status s = saveImage(p.value(QStringLiteral("heatmap")).toStdString(), map); !s) return fail(s.error());
    }
    if (job)
        if (Status s = saveJobFile(p.value(QStringLiteral("job")).toStdString(), *job); !s) return fail(s.error());
    const ReplicationStats& st = r->stats;
    if (json) {
        out(QString::fromUtf8(QJsonDocument(QJsonObject{
            {QStringLiteral("substrate"), QString::fromStdString(skin->id)},
            {QStringLiteral("pixels"), double(st.pixels)},
            {QStringLiteral("mean_delta_e"), r2(st.mean)}, {QStringLiteral("std_delta_e"), r2(st.std)}, {QStringLiteral("max_delta_e"), r2(st.max)},
            {QStringLiteral("mean_delta_e_reachable"), r2(st.meanReachable)}, {QStringLiteral("std_delta_e_reachable"), r2(st.stdReachable)},
            {QStringLiteral("max_delta_e_reachable"), r2(st.maxReachable)},
            {QStringLiteral("unreachable_share"), std::round(st.unreachableShare * 1e5) / 1e5},
            {QStringLiteral("lightness_min"), r2(st.lightnessMin)},
            {QStringLiteral("white_balanced"), o.whiteReference.has_value()}}).toJson()));
    } else {
        out(QStringLiteral("%1 pixels on %2: dE00 mean %3, std %4, max %5; outside the shadows below L* %6 (%7 % of the pixels): mean %8, std %9, max %10\n")
                .arg(st.pixels).arg(QString::fromStdString(skin->id), num(st.mean, 2), num(st.std, 2), num(st.max, 2), num(st.lightnessMin, 1),
                     num(100 * st.unreachableShare, 1), num(st.meanReachable, 2), num(st.stdReachable, 2)).arg(num(st.maxReachable, 2)));
    }
    return 0;
}

} // namespace skinscreen::app
