// The fabrication commands: gcode (a design to a machine job) and probe-grid.

#include "clisupport.h"

#include <designloader.h>
#include <fabricationtask.h>

#include <skinscreen/fabrication/jobbuilder.h>
#include <skinscreen/io/files.h>
#include <skinscreen/library/library.h>

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <cmath>

namespace skinscreen::app {

namespace {

// --trace and its options: the trace's mask on the design's canvas and its figures.
Result<TraceRequest> traceRequestFor(const QCommandLineParser& p, const Image& design) {
    auto mask = ui::loadTraceMask(p.value(QStringLiteral("trace")), design.width, design.height);
    if (!mask) return mask.error();
    TraceRequest t;
    t.mask = std::move(*mask);
    t.inkId = p.value(QStringLiteral("trace-ink")).toStdString();
    bool a = false, b = false, c = false, d = true;
    t.liftoffMm = p.value(QStringLiteral("trace-liftoff-mm")).toDouble(&a);
    t.lineWidthMm = p.value(QStringLiteral("trace-width-mm")).toDouble(&b);
    t.clearanceMm = p.value(QStringLiteral("trace-clearance-mm")).toDouble(&c);
    if (p.isSet(QStringLiteral("sheet-resistance"))) t.sheetResistanceOhmPerSquare = p.value(QStringLiteral("sheet-resistance")).toDouble(&d);
    if (!a || !b || !c || !d)
        return makeError(ErrorCode::InvalidArgument, "--trace-liftoff-mm, --trace-width-mm, --trace-clearance-mm and --sheet-resistance take numbers");
    return t;
}

// `gcode --json`: the job, its machine time by what the machine does beside the needle's own,
// and what the merge left out.
QJsonObject gcodeSummaryJson(const TattooJob& j, const JobRequest& r, const DesignSeparation& sep, const QString& outPath) {
    const TattooJob* job = &j;
    const double bytesPerPixel = double(job->gcodeBytes()) / double(std::max<std::size_t>(1, job->inkedPixels()));
    // The machine time by what the machine does (GRBL's planner), and the needle's own time.
    auto timeJson = [&](const MachineTime& t, std::size_t pixels) {
        return QJsonObject{{QStringLiteral("tattooing_s"), t.tattooing}, {QStringLiteral("hovering_s"), t.hovering},
                           {QStringLiteral("travel_s"), t.travel}, {QStringLiteral("z_s"), t.z},
                           {QStringLiteral("spin_up_s"), t.spinUp}, {QStringLiteral("dwell_s"), t.dwell},
                           {QStringLiteral("operator_pauses"), t.pauses},
                           {QStringLiteral("needle_s"), double(pixels) * job->profile.pixelPitchMm / (job->profile.tattooFeedMmPerMin / 60.0)}};
    };
    QJsonArray inks;
    for (const JobInk& i : job->inks)
        inks.append(QJsonObject{{QStringLiteral("id"), QString::fromStdString(i.id)},
                                {QStringLiteral("estimated_seconds"), i.estimatedSeconds},
                                {QStringLiteral("time"), timeJson(i.time, i.pixels)},
                                {QStringLiteral("tattoo_length_mm"), i.tattooLengthMm},
                                {QStringLiteral("travel_length_mm"), i.travelLengthMm},
                                {QStringLiteral("pixels"), double(i.pixels)}, {QStringLiteral("rows"), i.rows},
                                {QStringLiteral("lines"), double(i.gcode.size())}});
    return QJsonObject{
        {QStringLiteral("job"), outPath}, {QStringLiteral("columns"), job->columns}, {QStringLiteral("rows"), job->rows},
        {QStringLiteral("width_mm"), job->placement.widthMm}, {QStringLiteral("height_mm"), job->heightMm},
        {QStringLiteral("surface"), QString::fromStdString(job->surface)},
        {QStringLiteral("lut_size"), r.lutSize},
        {QStringLiteral("surface_note"), QString::fromStdString(job->surfaceNote)},
        {QStringLiteral("estimated_seconds"), job->estimatedSeconds()},
        {QStringLiteral("time"), timeJson(job->machineTime(), job->inkedPixels())},
        {QStringLiteral("gcode_bytes"), double(job->gcodeBytes())},
        {QStringLiteral("bytes_per_inked_pixel"), bytesPerPixel}, {QStringLiteral("inks"), inks},
        {QStringLiteral("merge"), QJsonObject{{QStringLiteral("tolerance_delta_e00"), r.merge.toleranceDeltaE00},
                                              {QStringLiteral("dropped_pixels"), double(sep.merge.droppedPixels)},
                                              {QStringLiteral("bridged_pixels"), double(sep.merge.bridgedPixels)},
                                              {QStringLiteral("levelled_pixels"), double(sep.merge.levelledPixels)},
                                              {QStringLiteral("runs_before"), double(sep.merge.runsBefore)},
                                              {QStringLiteral("runs_after"), double(sep.merge.runsAfter)},
                                              {QStringLiteral("height_changes_before"), double(sep.merge.changesBefore)},
                                              {QStringLiteral("height_changes_after"), double(sep.merge.changesAfter)},
                                              {QStringLiteral("mean_delta_e00"), std::round(sep.merge.meanDeltaE00 * 1000) / 1000},
                                              {QStringLiteral("max_delta_e00"), std::round(sep.merge.maxDeltaE00 * 1000) / 1000}}},
        {QStringLiteral("trace"), job->trace ? QJsonValue(QJsonObject{
                                                     {QStringLiteral("ink"), QString::fromStdString(job->trace->inkId)},
                                                     {QStringLiteral("length_mm"), std::round(job->trace->lengthMm * 100) / 100},
                                                     {QStringLiteral("width_mm"), job->trace->widthMm},
                                                     {QStringLiteral("squares"), std::round(job->trace->squares * 100) / 100},
                                                     {QStringLiteral("resistance_ohm"), std::round(job->trace->resistanceOhm * 10) / 10}})
                                             : QJsonValue()}};
}

// `gcode`'s summary for people.
void printGcodeSummary(const TattooJob& j, const QString& outPath) {
    const TattooJob* job = &j;
    const double bytesPerPixel = double(job->gcodeBytes()) / double(std::max<std::size_t>(1, job->inkedPixels()));
    out(QStringLiteral("%1 x %2 machine pixels (%3 x %4 mm at %5, %6 mm); %7\n")
            .arg(job->columns).arg(job->rows).arg(num(job->placement.widthMm, 1), num(job->heightMm, 1),
                 num(job->placement.xMm, 1), num(job->placement.yMm, 1), QString::fromStdString(job->surfaceNote)));
    for (const JobInk& i : job->inks)
        out(QStringLiteral("  ink %1: %2 pixels in %3 rows, %4 mm tattooed, about %5 (tattooing %6, Z %7, hovering %8, travel %9)\n")
                .arg(QString::fromStdString(i.id)).arg(i.pixels).arg(i.rows)
                .arg(num(i.tattooLengthMm, 0), duration(i.estimatedSeconds), duration(i.time.tattooing),
                     duration(i.time.z), duration(i.time.hovering), duration(i.time.travel + i.time.spinUp)));
    if (job->trace)
        out(QStringLiteral("  trace (ink %1): about %2 mm long, %3 mm wide, %4 squares%5\n")
                .arg(QString::fromStdString(job->trace->inkId), num(job->trace->lengthMm, 1), num(job->trace->widthMm, 2), num(job->trace->squares, 1),
                     job->trace->resistanceOhm > 0 ? QStringLiteral(": about %1 ohm at %2 ohm per square").arg(num(job->trace->resistanceOhm, 0), num(job->trace->sheetResistanceOhmPerSquare, 1))
                                                   : QString()));
    out(QStringLiteral("total about %1; %2 bytes of G-code (%3 per inked pixel); wrote %4\n")
            .arg(duration(job->estimatedSeconds())).arg(job->gcodeBytes()).arg(num(bytesPerPixel, 2), outPath));
}

} // namespace

int cmdGcode(const QStringList& args) {
    QCommandLineParser p;
    p.addPositionalArgument(QStringLiteral("IN"), QStringLiteral("The design (PNG, JPEG, TIFF, PSD, SVG…) or a project (.skinscreen: its design, skin, device, strategy, placement and machine profile unless an option overrides them), or with --functional-ink a mask."));
    p.addOption({QStringLiteral("width-mm"), QStringLiteral("Physical width of the design; its height follows the aspect (a project's by default)."), QStringLiteral("MM")});
    p.addOption({{QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("The job file to write (JSON)."), QStringLiteral("JOB")});
    p.addOption({QStringLiteral("substrate"), QStringLiteral("Skin: library id or substrate file (default monk-03)."), QStringLiteral("ID|FILE"), QStringLiteral("monk-03")});
    p.addOption({QStringLiteral("device"), QStringLiteral("Device JSON (default: the reference device)."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("strategy"), QStringLiteral("Gamut mapping: direct (default), adapted, morph, sgck, hpminde, none."), QStringLiteral("NAME"), QStringLiteral("direct")});
    p.addOption({QStringLiteral("x-mm"), QStringLiteral("Left edge on the bed (default 10)."), QStringLiteral("MM"), QStringLiteral("10")});
    p.addOption({QStringLiteral("y-mm"), QStringLiteral("Top edge on the bed (default 10)."), QStringLiteral("MM"), QStringLiteral("10")});
    p.addOption({QStringLiteral("ink-order"), QStringLiteral("Ink ids in tattooing order, e.g. Y,M,C,K (default: light to dark)."), QStringLiteral("IDS")});
    p.addOption({QStringLiteral("height-map"), QStringLiteral("Surface scan: CSV x_mm,y_mm,z_mm on a regular grid."), QStringLiteral("CSV")});
    p.addOption({QStringLiteral("probe-log"), QStringLiteral("Surface from GRBL probe reports ([PRB:…]) of a probe-grid run."), QStringLiteral("LOG")});
    p.addOption({QStringLiteral("functional-ink"), QStringLiteral("Functional-ink mode: tattoo the mask with this ink id at --functional-liftoff-mm."), QStringLiteral("ID")});
    p.addOption({QStringLiteral("functional-liftoff-mm"), QStringLiteral("The constant liftoff of the functional ink (default 1.0)."), QStringLiteral("MM"), QStringLiteral("1.0")});
    p.addOption({QStringLiteral("trace"), QStringLiteral("A functional trace beside the colours: an SVG path or a mask image drawn on the design's canvas, tattooed last in its own pass at --trace-liftoff-mm."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("trace-ink"), QStringLiteral("The trace's ink id (default E)."), QStringLiteral("ID"), QStringLiteral("E")});
    p.addOption({QStringLiteral("trace-liftoff-mm"), QStringLiteral("The trace's constant liftoff (default 1.0)."), QStringLiteral("MM"), QStringLiteral("1.0")});
    p.addOption({QStringLiteral("trace-width-mm"), QStringLiteral("The trace's line width, for its length and resistance (default 0.5)."), QStringLiteral("MM"), QStringLiteral("0.5")});
    p.addOption({QStringLiteral("sheet-resistance"), QStringLiteral("The cured conductive ink's sheet resistance in ohm per square: the trace's resistance is estimated from it."), QStringLiteral("OHM")});
    p.addOption({QStringLiteral("trace-clearance-mm"), QStringLiteral("No colour ink within this distance of the trace (default 0)."), QStringLiteral("MM"), QStringLiteral("0")});
    p.addOption({QStringLiteral("profile"), QStringLiteral("Machine profile JSON (see 'skinscreen machine-profile'); the options below override it."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("pitch-mm"), QStringLiteral("Pixel pitch along a row (default 0.209)."), QStringLiteral("MM")});
    p.addOption({QStringLiteral("line-spacing-mm"), QStringLiteral("Zig-zag line spacing (default 0.189)."), QStringLiteral("MM")});
    p.addOption({QStringLiteral("feed-mm-s"), QStringLiteral("Tattooing speed (default 5)."), QStringLiteral("MM_PER_S")});
    p.addOption({QStringLiteral("cartridge-offset"), QStringLiteral("INK=MM: that cartridge's needle is MM longer (repeatable)."), QStringLiteral("INK=MM")});
    p.addOption({QStringLiteral("nc"), QStringLiteral("Also write plain G-code for other senders (UGS, cncjs, Candle)."), QStringLiteral("FILE.nc")});
    p.addOption({QStringLiteral("preview"), QStringLiteral("Also draw what the needle will do, per ink (PNG)."), QStringLiteral("FILE.png")});
    p.addOption({QStringLiteral("lut-size"), QStringLiteral("Grid of the 3D LUT the liftoffs come from: 33 (default) or 65 (closer to the exact separation, slower)."), QStringLiteral("N"), QStringLiteral("33")});
    p.addOption({QStringLiteral("maps"), QStringLiteral("Also write per-ink concentration and liftoff maps (16-bit TIFF on the machine grid, with a legend) into DIR."), QStringLiteral("DIR")});
    p.addOption({QStringLiteral("merge-delta-e"), QStringLiteral("Leave out the moves the skin would not show: drop or trim an ink's faint runs, bridge short gaps at the largest liftoff and level flickering liftoffs, each where a pixel's predicted colour moves at most this many ΔE00 (default 1; 0 keeps every move of the separation)."), QStringLiteral("DE00"), QStringLiteral("1")});
    p.addOption({QStringLiteral("json"), QStringLiteral("Print the job summary as JSON.")});
    addColourSpaceOptions(p);
    int code = 0;
    if (!parse(p, args, QStringLiteral("Turns a design into a tattoo job: resampled to the machine grid, separated into "
                                       "per-ink liftoffs on the skin, zig-zag toolpaths per ink (light to dark), GRBL "
                                       "G-code with a pause between inks, time and length estimates, checked against "
                                       "the safety invariants (method 1, 8)."), code))
        return code;
    if (p.positionalArguments().size() != 1 || !p.isSet(QStringLiteral("output")))
        return fail(QStringLiteral("gcode needs IN, --width-mm W and -o JOB"));
    const QString in = p.positionalArguments().front();
    const auto colour = colourSpaceOptions(p);
    if (!colour) return fail(colour.error());
    auto input = loadDesignInput(in, *colour);
    if (!input) return fail(input.error());
    if (!input->project && !p.isSet(QStringLiteral("width-mm")))
        return fail(QStringLiteral("gcode needs IN, --width-mm W and -o JOB"));
    bool ok[7] = {true, true, true, true, true, true, true};
    JobRequest r;
    if (input->project) {
        r.profile = input->project->profile;
        r.placement = input->project->placement;
    }
    if (p.isSet(QStringLiteral("profile"))) {
        auto prof = loadMachineProfileFile(p.value(QStringLiteral("profile")).toStdString());
        if (!prof) return fail(prof.error());
        r.profile = *prof;
    }
    if (!input->project || p.isSet(QStringLiteral("width-mm"))) r.placement.widthMm = p.value(QStringLiteral("width-mm")).toDouble(&ok[0]);
    if (!input->project || p.isSet(QStringLiteral("x-mm"))) r.placement.xMm = p.value(QStringLiteral("x-mm")).toDouble(&ok[1]);
    if (!input->project || p.isSet(QStringLiteral("y-mm"))) r.placement.yMm = p.value(QStringLiteral("y-mm")).toDouble(&ok[2]);
    if (p.isSet(QStringLiteral("pitch-mm"))) r.profile.pixelPitchMm = p.value(QStringLiteral("pitch-mm")).toDouble(&ok[3]);
    if (p.isSet(QStringLiteral("line-spacing-mm"))) r.profile.lineSpacingMm = p.value(QStringLiteral("line-spacing-mm")).toDouble(&ok[4]);
    if (p.isSet(QStringLiteral("feed-mm-s"))) r.profile.tattooFeedMmPerMin = 60.0 * p.value(QStringLiteral("feed-mm-s")).toDouble(&ok[5]);
    const double fl = p.value(QStringLiteral("functional-liftoff-mm")).toDouble(&ok[6]);
    for (bool b : ok)
        if (!b) return fail(QStringLiteral("--width-mm, --x-mm, --y-mm, --pitch-mm, --line-spacing-mm, --feed-mm-s and --functional-liftoff-mm take numbers"));
    for (const QString& c : p.values(QStringLiteral("cartridge-offset"))) {
        const QStringList kv = c.split(QLatin1Char('='));
        bool okv = false;
        const double v = kv.value(1).toDouble(&okv);
        if (kv.size() != 2 || !okv) return fail(QStringLiteral("--cartridge-offset takes INK=MM, e.g. C=0.1"));
        r.profile.cartridgeZOffsetMm.emplace_back(kv[0].toStdString(), v);
    }
    const auto strategy = strategyFor(p, *input);
    if (!strategy) return fail(QStringLiteral("unknown --strategy '%1'").arg(p.value(QStringLiteral("strategy"))));
    r.strategy = *strategy;
    const auto lutSize = lutSizeFor(p, *input);
    if (!lutSize)
        return 1;
    r.lutSize = *lutSize;
    {
        bool ok = false;
        const double m = p.value(QStringLiteral("merge-delta-e")).toDouble(&ok); // C-locale parse: "1.5", never "1,5"
        if (!ok || !(m >= 0) || m > 10) return fail(QStringLiteral("--merge-delta-e takes a ΔE00 from 0 to 10"));
        r.merge.toleranceDeltaE00 = m;
    }
    auto device = deviceFor(p, *input);
    if (!device) return fail(device.error());
    r.device = *device;
    auto substrate = substrateFor(p, *input);
    if (!substrate) return fail(substrate.error());
    r.substrate = *substrate;
    if (p.isSet(QStringLiteral("ink-order")))
        for (const QString& id : p.value(QStringLiteral("ink-order")).split(QLatin1Char(','), Qt::SkipEmptyParts))
            r.inkOrder.push_back(id.trimmed().toStdString());
    if (p.isSet(QStringLiteral("height-map")) && p.isSet(QStringLiteral("probe-log")))
        return fail(QStringLiteral("use --height-map or --probe-log, not both"));
    for (const QString opt : {QStringLiteral("height-map"), QStringLiteral("probe-log")}) {
        if (!p.isSet(opt)) continue;
        const std::string path = p.value(opt).toStdString();
        auto text = readUtf8TextFile(path, 64u << 20);
        if (!text) return fail(text.error());
        auto hm = opt == QLatin1String("height-map") ? HeightMap::fromCsv(*text, path) : HeightMap::fromProbeReports(*text, path);
        if (!hm) return fail(hm.error());
        r.heightMap = *hm;
    }
    if (p.isSet(QStringLiteral("functional-ink")))
        r.functionalInk = std::make_pair(p.value(QStringLiteral("functional-ink")).toStdString(), fl);
    if (p.isSet(QStringLiteral("trace"))) {
        if (r.functionalInk) return fail(QStringLiteral("--trace goes beside a colour design, not with --functional-ink"));
        auto t = traceRequestFor(p, input->design);
        if (!t) return fail(t.error());
        r.trace = std::move(t).value();
    }
    r.designSource = input->source.toStdString();
    DesignSeparation separation;
    auto job = buildJobFromDesign(input->design, r, {}, &separation);
    if (!job) return fail(job.error());
    if (p.isSet(QStringLiteral("maps"))) {
        if (r.functionalInk) return fail(QStringLiteral("--maps needs a colour design (not --functional-ink)"));
        const QString base = QFileInfo(in).completeBaseName();
        auto files = writeInkMaps(separation, p.value(QStringLiteral("maps")).toStdString(), base.toStdString(),
                                  QFileInfo(in).fileName().toStdString() + " on " + r.substrate.id + ", " + toString(r.strategy));
        if (!files) return fail(files.error());
    }
    const QString outPath = p.value(QStringLiteral("output"));
    if (Status s = saveJobFile(outPath.toStdString(), *job); !s) return fail(s.error());
    if (p.isSet(QStringLiteral("nc")))
        if (Status s = writeFileAtomically(p.value(QStringLiteral("nc")).toStdString(), plainGcode(*job)); !s) return fail(s.error());
    if (p.isSet(QStringLiteral("preview"))) {
        QSaveFile f(p.value(QStringLiteral("preview")));
        const QImage img = ui::renderJobPreview(*job, -1, QSize(360 * int(job->inks.size()), 420));
        if (!f.open(QIODevice::WriteOnly) || !img.save(&f, "PNG") || !f.commit())
            return fail(QStringLiteral("cannot write '%1': %2").arg(f.fileName(), f.errorString()));
    }
    if (p.isSet(QStringLiteral("json")))
        out(QString::fromUtf8(QJsonDocument(gcodeSummaryJson(*job, r, separation, outPath)).toJson()));
    else
        printGcodeSummary(*job, outPath);
    return 0;
}

int cmdMachineProfile(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({{QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("Write to FILE instead of stdout."), QStringLiteral("FILE")});
    int code = 0;
    if (!parse(p, args, QStringLiteral("Prints the default machine profile (method 1) as JSON, to edit and pass to "
                                       "'gcode --profile'."), code))
        return code;
    const std::string text = machineProfileToJson(MachineProfile{});
    if (!p.isSet(QStringLiteral("output"))) {
        out(QString::fromStdString(text));
        return 0;
    }
    if (Status s = writeFileAtomically(p.value(QStringLiteral("output")).toStdString(), text); !s) return fail(s.error());
    return 0;
}

int cmdProbeGrid(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({QStringLiteral("x-mm"), QStringLiteral("Left edge (default 10)."), QStringLiteral("MM"), QStringLiteral("10")});
    p.addOption({QStringLiteral("y-mm"), QStringLiteral("Top edge (default 10)."), QStringLiteral("MM"), QStringLiteral("10")});
    p.addOption({QStringLiteral("width-mm"), QStringLiteral("Grid width."), QStringLiteral("MM")});
    p.addOption({QStringLiteral("height-mm"), QStringLiteral("Grid height."), QStringLiteral("MM")});
    p.addOption({QStringLiteral("points"), QStringLiteral("Grid points across and down, e.g. 6x4 (default 5x5)."), QStringLiteral("NXxNY"), QStringLiteral("5x5")});
    p.addOption({{QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("The probe program (.nc)."), QStringLiteral("FILE")});
    int code = 0;
    if (!parse(p, args, QStringLiteral("Writes an opt-in probe program (G38.2) over a grid; run it with a probe fitted and "
                                       "pass its log to 'gcode --probe-log' as the height map."), code))
        return code;
    bool ok[4] = {};
    const double x = p.value(QStringLiteral("x-mm")).toDouble(&ok[0]), y = p.value(QStringLiteral("y-mm")).toDouble(&ok[1]);
    const double w = p.value(QStringLiteral("width-mm")).toDouble(&ok[2]), h = p.value(QStringLiteral("height-mm")).toDouble(&ok[3]);
    const QStringList pts = p.value(QStringLiteral("points")).split(QLatin1Char('x'));
    const int nx = pts.value(0).toInt(), ny = pts.value(1).toInt();
    if (!ok[0] || !ok[1] || !ok[2] || !ok[3] || nx < 2 || ny < 2 || nx > 100 || ny > 100 || !p.isSet(QStringLiteral("output")))
        return fail(QStringLiteral("probe-grid needs --width-mm, --height-mm, --points NXxNY (2-100 each) and -o FILE"));
    const MachineProfile profile;
    if (x < 0 || y < 0 || w <= 0 || h <= 0 || x + w > profile.bedWidthMm || y + h > profile.bedHeightMm)
        return fail(QStringLiteral("the probe grid must lie on the %1 x %2 mm bed").arg(profile.bedWidthMm).arg(profile.bedHeightMm));
    std::string text;
    for (const std::string& l : probeGridGcode(x, y, w, h, nx, ny, profile)) text += l + "\n";
    if (Status s = writeFileAtomically(p.value(QStringLiteral("output")).toStdString(), text); !s) return fail(s.error());
    out(QStringLiteral("wrote %1 probe points to %2\n").arg(nx * ny).arg(p.value(QStringLiteral("output"))));
    return 0;
}

} // namespace skinscreen::app
