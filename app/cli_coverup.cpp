// skinscreen coverup: a new design over an old tattoo (method §9, Eq. 10), against the rule of thumb.
#include "clisupport.h"

#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/coverup/coverup.h>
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

} // namespace

int cmdCoverup(const QStringList& args) {
    QCommandLineParser p;
    p.addPositionalArgument(QStringLiteral("OLD"), QStringLiteral("The old tattoo's design (an image)."));
    p.addPositionalArgument(QStringLiteral("NEW"), QStringLiteral("The new design to tattoo over it."));
    p.addOption({QStringLiteral("substrate"), QStringLiteral("The client's skin: library id or substrate file. Default: %1.").arg(QLatin1String(kDefaultSubstrateId)),
                 QStringLiteral("NAME|FILE"), QLatin1String(kDefaultSubstrateId)});
    p.addOption({QStringLiteral("old-substrate"), QStringLiteral("The skin the old tattoo's separation was planned on (default: --substrate)."), QStringLiteral("NAME|FILE")});
    p.addOption({QStringLiteral("device"), QStringLiteral("Device JSON file (default: the reference device)."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("strategy"), QStringLiteral("The gamut mapping the old tattoo was separated with (default direct)."), QStringLiteral("NAME"), QStringLiteral("direct")});
    p.addOption({QStringLiteral("old-kind"), QStringLiteral("What OLD is: image (the old design, default) or photo (the healed tattoo on this skin)."), QStringLiteral("KIND"), QStringLiteral("image")});
    p.addOption({QStringLiteral("offset"), QStringLiteral("Where the old design's top-left lies on the new one, in new pixels."), QStringLiteral("DX,DY")});
    p.addOption({QStringLiteral("scale"), QStringLiteral("New pixels per old pixel (default 1)."), QStringLiteral("S"), QStringLiteral("1")});
    p.addOption({{QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("The predicted result of the plan (.png, .tif)."), QStringLiteral("OUT")});
    p.addOption({QStringLiteral("naive-output"), QStringLiteral("The predicted result of the rule of thumb."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("json"), QStringLiteral("Print the plan per colour pair and over the design as JSON.")});
    int code = 0;
    if (!parse(p, args, QStringLiteral("Plans a cover-up: for each new colour over the old ink, the concentrations "
                                       "c >= old closest to it (Eq. 10), beside the artists' rule of thumb (add the "
                                       "difference of the two separations)."), code))
        return code;
    if (p.positionalArguments().size() != 2) return fail(QStringLiteral("coverup needs OLD and NEW"));
    CoverupOptions co;
    if (p.value(QStringLiteral("old-kind")) == QLatin1String("photo")) co.oldKind = CoverupOptions::OldKind::Photo;
    else if (p.value(QStringLiteral("old-kind")) != QLatin1String("image"))
        return fail(QStringLiteral("--old-kind %1 is not supported (use image or photo; a job file as the old tattoo is not supported yet)")
                        .arg(p.value(QStringLiteral("old-kind"))));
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
    auto oldIn = loadDesignInput(p.positionalArguments()[0]);
    if (!oldIn) return fail(oldIn.error());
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
    }
    const auto strategy = parseMappingStrategy(p.value(QStringLiteral("strategy")).toStdString());
    if (!strategy) return fail(QStringLiteral("unknown --strategy '%1'").arg(p.value(QStringLiteral("strategy"))));
    const PreviewPipeline oldPipeline(*device, oldSkin, *strategy);
    const Mixer skin(*device, *substrate, Colorimeter());
    auto plan = planCoverup(oldIn->design, oldPipeline, newIn->design, skin, *device, reg, co);
    if (!plan) return fail(plan.error());
    if (!plan->warning.empty()) err(QStringLiteral("skinscreen: warning: %1\n").arg(QString::fromStdString(plan->warning)));
    if (p.isSet(QStringLiteral("output")))
        if (Status s = saveImage(p.value(QStringLiteral("output")).toStdString(), coverupResultImage(*plan, skin, oldIn->design, oldPipeline, reg), 8); !s)
            return fail(s.error());
    if (p.isSet(QStringLiteral("naive-output")))
        if (Status s = saveImage(p.value(QStringLiteral("naive-output")).toStdString(),
                                 coverupResultImage(*plan, skin, oldIn->design, oldPipeline, reg, true), 8); !s)
            return fail(s.error());
    if (p.isSet(QStringLiteral("json"))) {
        QJsonArray pairs;
        for (const CoverupPair& pr : plan->pairs)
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
                {QStringLiteral("naive_concentrations"), concJson(pr.naive)},
                {QStringLiteral("naive_predicted_lab"), labJson(pr.naivePredicted)},
                {QStringLiteral("naive_delta_e"), r2(pr.naiveDeltaE)}});
        out(QString::fromUtf8(QJsonDocument(QJsonObject{{QStringLiteral("substrate"), QString::fromStdString(substrate->id)},
                                                        {QStringLiteral("mean_delta_e"), r2(plan->meanDeltaE)},
                                                        {QStringLiteral("max_delta_e"), r2(plan->maxDeltaE)},
                                                        {QStringLiteral("naive_mean_delta_e"), r2(plan->naiveMeanDeltaE)},
                                                        {QStringLiteral("naive_max_delta_e"), r2(plan->naiveMaxDeltaE)},
                                                        {QStringLiteral("unreachable_pixels"), double(plan->unreachablePixels)},
                                                        {QStringLiteral("added_ink"), r2(plan->addedInk)},
                                                        {QStringLiteral("naive_added_ink"), r2(plan->naiveAddedInk)},
                                                        {QStringLiteral("warning"), QString::fromStdString(plan->warning)},
                                                        {QStringLiteral("pairs"), pairs}})
                                  .toJson()));
        return 0;
    }
    out(QStringLiteral("cover-up on %1: plan mean %2 ΔE00 (max %3), rule of thumb mean %4 (max %5); %6 of %7 pixels cannot be reached\n")
            .arg(QString::fromStdString(substrate->id), num(plan->meanDeltaE, 2), num(plan->maxDeltaE, 2), num(plan->naiveMeanDeltaE, 2),
                 num(plan->naiveMaxDeltaE, 2))
            .arg(plan->unreachablePixels).arg(plan->inkedPixels));
    for (const CoverupPair& pr : plan->pairs)
        out(QStringLiteral("  %1 over %2 (%3 px): plan %4 ΔE00, rule %5%6\n")
                .arg(QString::fromStdString(hexColour(pr.newColour)),
                     pr.oldColour ? QString::fromStdString(hexColour(*pr.oldColour)) : QStringLiteral("bare skin"))
                .arg(pr.pixels).arg(num(pr.deltaE, 2), num(pr.naiveDeltaE, 2))
                .arg(pr.reachable ? QString() : QStringLiteral(" — cannot be reached over the old ink")));
    return 0;
}

} // namespace skinscreen::app
