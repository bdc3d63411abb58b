// skinscreen coverup: a new design over an old tattoo (method §9, Eq. 10), against the rule of thumb.
#include "clisupport.h"

#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/coverup/coverup.h>
#include <skinscreen/fabrication/job.h>
#include <skinscreen/io/files.h>
#include <skinscreen/library/library.h>
#include <skinscreen/recolour/recolour.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace skinscreen::app {
namespace {

QJsonArray concJson(const Concentrations& c) {
    QJsonArray a;
    for (int p = 0; p < c.size(); ++p) a.append(std::round(c(p) * 10000) / 10000);
    return a;
}
double r2(double v) { return std::round(v * 100) / 100; }

// `--job`: the added ink as a job, from the one request Prepare Tattoo builds too.
Result<TattooJob> coverupJobFor(const QCommandLineParser& p, const CoverupPlan& plan, const DesignInput& newIn, const Device& device,
                                const Substrate& substrate, const std::optional<TattooJob>& oldJob) {
    MachineProfile profile = oldJob ? oldJob->profile : MachineProfile{};
    if (p.isSet(QStringLiteral("profile"))) {
        auto prof = loadMachineProfileFile(p.value(QStringLiteral("profile")).toStdString());
        if (!prof) return prof.error();
        profile = *prof;
    }
    Placement placement = oldJob ? oldJob->placement : Placement{};
    bool okW = true, okX = true, okY = true;
    if (p.isSet(QStringLiteral("width-mm"))) placement.widthMm = p.value(QStringLiteral("width-mm")).toDouble(&okW);
    else if (!oldJob) return makeError(ErrorCode::InvalidArgument, "--job needs --width-mm W (the new design's width on the skin)");
    if (p.isSet(QStringLiteral("x-mm"))) placement.xMm = p.value(QStringLiteral("x-mm")).toDouble(&okX);
    if (p.isSet(QStringLiteral("y-mm"))) placement.yMm = p.value(QStringLiteral("y-mm")).toDouble(&okY);
    if (!okW || !okX || !okY) return makeError(ErrorCode::InvalidArgument, "--width-mm, --x-mm and --y-mm take numbers");
    // The one request a job takes, as Prepare Tattoo builds it (core: buildCoverupJob).
    JobRequest request;
    request.device = device;
    request.substrate = substrate;
    request.profile = profile;
    request.placement = placement;
    request.designSource = newIn.source.toStdString();
    if (p.isSet(QStringLiteral("ink-order")))
        for (const QString& id : p.value(QStringLiteral("ink-order")).split(QLatin1Char(','), Qt::SkipEmptyParts))
            request.inkOrder.push_back(id.trimmed().toStdString());
    if (p.isSet(QStringLiteral("height-map"))) {
        const std::string path = p.value(QStringLiteral("height-map")).toStdString();
        auto text = readUtf8TextFile(path, 64u << 20);
        if (!text) return text.error();
        auto hm = HeightMap::fromCsv(*text, path);
        if (!hm) return hm.error();
        request.heightMap = std::move(*hm);
    }
    return buildCoverupJob(plan, newIn.design, request);
}

// `--json`: the plan per (old, new) colour pair beside the rule of thumb, and the job.
QJsonObject coverupSummaryJson(const CoverupPlan& plan, const std::string& substrateId, const QString& kind, const QJsonValue& job) {
    QJsonArray pairs;
    for (const CoverupPair& pr : plan.pairs)
        pairs.append(QJsonObject{
            {QStringLiteral("old_srgb"), pr.oldColour ? QJsonValue(QString::fromStdString(hexColour(*pr.oldColour))) : QJsonValue()},
            {QStringLiteral("new_srgb"), QString::fromStdString(hexColour(pr.newColour))},
            {QStringLiteral("pixels"), double(pr.pixels)},
            {QStringLiteral("old_concentrations"), concJson(pr.oldConcentrations)},
            {QStringLiteral("concentrations"), concJson(pr.plan)},
            {QStringLiteral("predicted_lab"), labJson(pr.predicted)},
            {QStringLiteral("target_lab"), labJson(pr.target)},
            {QStringLiteral("delta_e"), r2(pr.deltaE)},
            {QStringLiteral("reachable"), pr.reachable},
            {QStringLiteral("bare_skin_delta_e"), r2(pr.bareDeltaE)},
            {QStringLiteral("worse_than_bare_skin"), pr.worseThanBare},
            {QStringLiteral("naive_concentrations"), concJson(pr.naive)},
            {QStringLiteral("naive_predicted_lab"), labJson(pr.naivePredicted)},
            {QStringLiteral("naive_delta_e"), r2(pr.naiveDeltaE)}});
    return QJsonObject{{QStringLiteral("substrate"), QString::fromStdString(substrateId)},
                                                    {QStringLiteral("mean_delta_e"), r2(plan.meanDeltaE)},
                                                    {QStringLiteral("max_delta_e"), r2(plan.maxDeltaE)},
                                                    {QStringLiteral("naive_mean_delta_e"), r2(plan.naiveMeanDeltaE)},
                                                    {QStringLiteral("naive_max_delta_e"), r2(plan.naiveMaxDeltaE)},
                                                    {QStringLiteral("unreachable_pixels"), double(plan.unreachablePixels)},
                                                    {QStringLiteral("worse_than_bare_skin_pixels"), double(plan.worseThanBarePixels)},
                                                    {QStringLiteral("unreachable_on_bare_skin_pixels"), double(plan.unreachableOnBareSkinPixels)},
                                                    {QStringLiteral("added_ink"), r2(plan.addedInk)},
                                                    {QStringLiteral("naive_added_ink"), r2(plan.naiveAddedInk)},
                                                    {QStringLiteral("warning"), QString::fromStdString(plan.warning)},
                                                    {QStringLiteral("old_kind"), kind},
                                                    {QStringLiteral("job"), job},
                                                    {QStringLiteral("pairs"), pairs}};
}

} // namespace

int cmdCoverup(const QStringList& args) {
    QCommandLineParser p;
    p.addPositionalArgument(QStringLiteral("OLD"), QStringLiteral("The old tattoo: its design (an image), a job file of this studio, or a photo of it healed."));
    p.addPositionalArgument(QStringLiteral("NEW"), QStringLiteral("The new design to tattoo over it."));
    p.addOption({QStringLiteral("substrate"), QStringLiteral("The client's skin: library id or substrate file. Default: %1.").arg(QLatin1String(kDefaultSubstrateId)),
                 QStringLiteral("NAME|FILE"), QLatin1String(kDefaultSubstrateId)});
    p.addOption({QStringLiteral("old-substrate"), QStringLiteral("The skin the old tattoo's separation was planned on (default: --substrate)."), QStringLiteral("NAME|FILE")});
    p.addOption({QStringLiteral("device"), QStringLiteral("Device JSON file (default: the reference device)."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("strategy"), QStringLiteral("The gamut mapping the old tattoo was separated with (default direct)."), QStringLiteral("NAME"), QStringLiteral("direct")});
    p.addOption({QStringLiteral("old-kind"), QStringLiteral("What OLD is: image (the old design), job (a job file: its G-code gives the old ink) or photo (the healed tattoo on this skin). Default: job for a .json file, else image."), QStringLiteral("KIND")});
    p.addOption({QStringLiteral("offset"), QStringLiteral("Where the old design's top-left lies on the new one, in new pixels."), QStringLiteral("DX,DY")});
    p.addOption({QStringLiteral("scale"), QStringLiteral("New pixels per old pixel (default 1)."), QStringLiteral("S"), QStringLiteral("1")});
    p.addOption({{QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("The predicted result of the plan (.png, .tif)."), QStringLiteral("OUT")});
    p.addOption({QStringLiteral("naive-output"), QStringLiteral("The predicted result of the rule of thumb."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("heatmap"), QStringLiteral("The plan's dE00 to the new design per pixel (blue 0, green 2, yellow 5, red >= 10)."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("job"), QStringLiteral("Also write the job for the added ink only (pixels that need no ink are skipped)."), QStringLiteral("JOB.json")});
    p.addOption({QStringLiteral("width-mm"), QStringLiteral("The new design's physical width for --job (default: an old job's width)."), QStringLiteral("MM")});
    p.addOption({QStringLiteral("x-mm"), QStringLiteral("Left edge on the bed for --job (default: an old job's, else 10)."), QStringLiteral("MM")});
    p.addOption({QStringLiteral("y-mm"), QStringLiteral("Top edge on the bed for --job (default: an old job's, else 10)."), QStringLiteral("MM")});
    p.addOption({QStringLiteral("profile"), QStringLiteral("Machine profile JSON for --job (default: an old job's, else the built-in one)."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("ink-order"), QStringLiteral("Ink ids in tattooing order for --job, e.g. Y,M,C,K (default: light to dark)."), QStringLiteral("IDS")});
    p.addOption({QStringLiteral("height-map"), QStringLiteral("Surface scan for --job: CSV x_mm,y_mm,z_mm on a regular grid."), QStringLiteral("CSV")});
    p.addOption({QStringLiteral("json"), QStringLiteral("Print the plan per colour pair and over the design as JSON.")});
    int code = 0;
    if (!parse(p, args, QStringLiteral("Plans a cover-up: for each new colour over the old ink, the concentrations "
                                       "c >= old closest to it (Eq. 10), beside the artists' rule of thumb (add the "
                                       "difference of the two separations)."), code))
        return code;
    if (p.positionalArguments().size() != 2) return fail(QStringLiteral("coverup needs OLD and NEW"));
    CoverupOptions co;
    QString kind = p.value(QStringLiteral("old-kind"));
    if (kind.isEmpty()) kind = p.positionalArguments()[0].endsWith(QLatin1String(".json"), Qt::CaseInsensitive) ? QStringLiteral("job") : QStringLiteral("image");
    if (kind == QLatin1String("photo")) co.oldKind = CoverupOptions::OldKind::Photo;
    else if (kind != QLatin1String("image") && kind != QLatin1String("job"))
        return fail(QStringLiteral("--old-kind %1 is not supported (use image, job or photo)").arg(kind));
    const bool oldIsJob = kind == QLatin1String("job");
    CoverupRegistration reg;
    bool ok = true;
    if (p.isSet(QStringLiteral("offset"))) {
        const QStringList xy = p.value(QStringLiteral("offset")).split(QLatin1Char(','));
        bool a = false, b = false;
        if (xy.size() == 2) reg.dx = xy[0].toDouble(&a), reg.dy = xy[1].toDouble(&b);
        if (!a || !b) return fail(QStringLiteral("--offset needs DX,DY in pixels"));
    }
    reg.scale = p.value(QStringLiteral("scale")).toDouble(&ok);
    if (!ok || !(reg.scale > 0)) return fail(QStringLiteral("--scale must be a positive number"));
    std::optional<DesignInput> oldImage;
    std::optional<TattooJob> oldJob;
    if (oldIsJob) {
        auto j = loadJobFile(p.positionalArguments()[0].toStdString());
        if (!j) return fail(j.error());
        oldJob = std::move(j).value();
    } else {
        auto in = loadDesignInput(p.positionalArguments()[0]);
        if (!in) return fail(in.error());
        oldImage = std::move(in).value();
    }
    auto newIn = loadDesignInput(p.positionalArguments()[1]);
    if (!newIn) return fail(newIn.error());
    auto device = deviceFor(p, *newIn);
    if (!device) return fail(device.error());
    auto substrate = substrateFor(p, *newIn);
    if (!substrate) return fail(substrate.error());
    Substrate oldSkin = *substrate;
    if (p.isSet(QStringLiteral("old-substrate"))) {
        auto s = resolveSubstrate(p.value(QStringLiteral("old-substrate")).toStdString());
        if (!s) return fail(s.error());
        oldSkin = *s;
    } else if (oldJob && !oldJob->substrateId.empty()) {
        if (auto s = resolveSubstrate(oldJob->substrateId)) oldSkin = *s; // the skin the job was planned on
    }
    const auto strategy = parseMappingStrategy(p.value(QStringLiteral("strategy")).toStdString());
    if (!strategy) return fail(QStringLiteral("unknown --strategy '%1'").arg(p.value(QStringLiteral("strategy"))));
    const Mixer skin(*device, *substrate, Colorimeter());
    const int w = newIn->design.width, h = newIn->design.height;
    Result<OldInk> old = makeError(ErrorCode::InvalidArgument, "no old tattoo");
    if (oldJob) {
        old = oldInkFromJob(*oldJob, *device, Mixer(*device, oldSkin, Colorimeter()), w, h, reg);
    } else if (co.oldKind == CoverupOptions::OldKind::Photo) {
        old = oldInkFromPhoto(oldImage->design, skin, *device, w, h, reg, co);
    } else {
        const PreviewPipeline oldPipeline(*device, oldSkin, *strategy);
        old = oldInkFromDesign(oldImage->design, oldPipeline, w, h, reg);
    }
    if (!old) return fail(old.error());
    auto plan = planCoverup(*old, newIn->design, skin, *device, co);
    if (!plan) return fail(plan.error());
    if (!plan->warning.empty()) err(QStringLiteral("skinscreen: warning: %1\n").arg(QString::fromStdString(plan->warning)));
    // The job first: an error there writes nothing at all.
    std::optional<TattooJob> job;
    if (p.isSet(QStringLiteral("job"))) {
        auto built = coverupJobFor(p, *plan, *newIn, *device, *substrate, oldJob);
        if (!built) return fail(built.error());
        job = std::move(built).value();
    }
    auto save = [&](const QString& option, const Image& image) -> bool {
        if (!p.isSet(option)) return true;
        if (Status s = saveImage(p.value(option).toStdString(), image, 8); !s) {
            fail(s.error());
            return false;
        }
        return true;
    };
    if (!save(QStringLiteral("output"), coverupResultImage(*plan, skin, *old)) ||
        !save(QStringLiteral("naive-output"), coverupResultImage(*plan, skin, *old, true)) ||
        !save(QStringLiteral("heatmap"), coverupHeatMap(*plan, skin)))
        return 1;
    QJsonObject jobJson;
    if (job) {
        if (Status s = saveJobFile(p.value(QStringLiteral("job")).toStdString(), *job); !s) return fail(s.error());
        QJsonArray inks;
        for (const JobInk& i : job->inks)
            inks.append(QJsonObject{{QStringLiteral("id"), QString::fromStdString(i.id)}, {QStringLiteral("pixels"), double(i.pixels)},
                                    {QStringLiteral("estimated_seconds"), r2(i.estimatedSeconds)}});
        jobJson = {{QStringLiteral("path"), p.value(QStringLiteral("job"))}, {QStringLiteral("columns"), job->columns},
                   {QStringLiteral("rows"), job->rows}, {QStringLiteral("inked_pixels"), double(job->inkedPixels())},
                   {QStringLiteral("estimated_seconds"), r2(job->estimatedSeconds())}, {QStringLiteral("inks"), inks}};
    }
    if (p.isSet(QStringLiteral("json"))) {
        out(QString::fromUtf8(QJsonDocument(coverupSummaryJson(*plan, substrate->id, kind, job ? QJsonValue(jobJson) : QJsonValue())).toJson()));
        return 0;
    }
    out(QStringLiteral("cover-up on %1: plan mean %2 ΔE00 (max %3), rule of thumb mean %4 (max %5); %6 of %7 pixels cannot be reached\n")
            .arg(QString::fromStdString(substrate->id), num(plan->meanDeltaE, 2), num(plan->maxDeltaE, 2), num(plan->naiveMeanDeltaE, 2),
                 num(plan->naiveMaxDeltaE, 2))
            .arg(plan->unreachablePixels).arg(plan->inkedPixels));
    out(QStringLiteral("  the old ink: %1 pixels more than 5 ΔE00 worse than on bare skin; %2 unreachable on bare skin too (the skin's gamut)\n")
            .arg(plan->worseThanBarePixels).arg(plan->unreachableOnBareSkinPixels));
    for (const CoverupPair& pr : plan->pairs)
        out(QStringLiteral("  %1 over %2 (%3 px): plan %4 ΔE00, rule %5%6\n")
                .arg(QString::fromStdString(hexColour(pr.newColour)),
                     pr.oldColour ? QString::fromStdString(hexColour(*pr.oldColour)) : QStringLiteral("bare skin"))
                .arg(pr.pixels).arg(num(pr.deltaE, 2), num(pr.naiveDeltaE, 2))
                .arg(pr.reachable ? QString() : QStringLiteral(" — cannot be reached over the old ink")));
    if (job)
        out(QStringLiteral("added-ink job: %1 (%2 inks, %3 inked machine pixels, about %4 min)\n")
                .arg(p.value(QStringLiteral("job"))).arg(job->inks.size()).arg(job->inkedPixels()).arg(num(job->estimatedSeconds() / 60.0, 1)));
    return 0;
}

} // namespace skinscreen::app
