// skinscreen age: how the tattoo will look in years (core/ageing, method §11).
#include "clisupport.h"

#include <skinscreen/ageing/ageing.h>
#include <skinscreen/library/library.h>
#include <skinscreen/preview/previewengine.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace skinscreen::app {
namespace {
double r4(double v) { return std::round(v * 10000) / 10000; }
} // namespace

int cmdAge(const QStringList& args) {
    QCommandLineParser p;
    p.addPositionalArgument(QStringLiteral("DESIGN"), QStringLiteral("Design image or project (.skinscreen: its design, skin, strategy and width unless an option overrides them)."));
    p.addOption({QStringLiteral("substrate"), QStringLiteral("The client's skin: library id or substrate file. Default: %1.").arg(QLatin1String(kDefaultSubstrateId)),
                 QStringLiteral("NAME|FILE"), QLatin1String(kDefaultSubstrateId)});
    p.addOption({QStringLiteral("device"), QStringLiteral("Device JSON file (default: the reference device); its inks' half_life_years are used."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("strategy"), QStringLiteral("Gamut mapping: direct (default), adapted, morph, sgck, hpminde or none."), QStringLiteral("NAME"), QStringLiteral("direct")});
    p.addOption({QStringLiteral("width-mm"), QStringLiteral("The design's width on the skin (default: a project's tattoo width)."), QStringLiteral("W")});
    p.addOption({QStringLiteral("years"), QStringLiteral("How many years after healing (0 to 100)."), QStringLiteral("Y")});
    p.addOption({QStringLiteral("sun"), QStringLiteral("Sun exposure: none, low (default) or high (the inks fade 1, 1.5 or 3 times as fast)."), QStringLiteral("none|low|high"), QStringLiteral("low")});
    p.addOption({QStringLiteral("no-fade"), QStringLiteral("Leave the fading out (spreading only).")});
    p.addOption({QStringLiteral("no-spread"), QStringLiteral("Leave the spreading out (fading only).")});
    p.addOption({QStringLiteral("sigma10-mm"), QStringLiteral("The spread's sigma after 10 years (default 0.4 mm: I. Eames, 2011; an assumption)."), QStringLiteral("S"), QStringLiteral("0.4")});
    p.addOption({QStringLiteral("half-life"), QStringLiteral("An ink's half-life in years out of the sun, e.g. Y=10 (repeatable; default: the device file's, else by the ink's colour)."), QStringLiteral("INK=YEARS")});
    p.addOption({QStringLiteral("fit-photo"), QStringLiteral("Fit sigma10 and the fade scale to a photo of this design healed --fit-years ago (the client's own old tattoo, framed as the design: it is resampled to the design's size), then age with them."), QStringLiteral("PHOTO")});
    p.addOption({QStringLiteral("fit-years"), QStringLiteral("How old the tattoo in --fit-photo is."), QStringLiteral("Y")});
    p.addOption({QStringLiteral("aged-substrate"), QStringLiteral("The skin at that age when it changes (a tan, a lighter skin): library id or substrate file (default: unchanged)."), QStringLiteral("NAME|FILE")});
    p.addOption({QStringLiteral("fade-scale"), QStringLiteral("Every ink's fading rate times this (default 1)."), QStringLiteral("K"), QStringLiteral("1")});
    p.addOption({{QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("The aged prediction (.png, .tif)."), QStringLiteral("OUT.png")});
    p.addOption({QStringLiteral("heatmap"), QStringLiteral("Also write the dE00 of aged against fresh per pixel (blue 0, green 2, yellow 5, red >= 10)."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("json"), QStringLiteral("Print the inks' totals, the colour change and the details at risk as JSON.")});
    int code = 0;
    if (!parse(p, args, QStringLiteral("Predicts how the tattoo will look after some years: each ink's concentration spreads (a Gaussian of "
                                       "sigma10 * sqrt(years / 10) at the tattoo's size) and fades (a half-life per ink, faster in the sun), "
                                       "then goes through the same Kubelka-Munk model on the skin; lines and gaps that lose half their "
                                       "contrast are listed as details at risk."), code))
        return code;
    if (p.positionalArguments().size() != 1) return fail(QStringLiteral("age needs exactly one DESIGN"));
    if (!p.isSet(QStringLiteral("output"))) return fail(QStringLiteral("age needs -o OUT.png"));
    if (!p.isSet(QStringLiteral("years"))) return fail(QStringLiteral("age needs --years Y"));
    bool ok = false;
    const double years = p.value(QStringLiteral("years")).toDouble(&ok);
    if (!ok || !(years >= 0 && years <= 100)) return fail(QStringLiteral("--years must be a number from 0 to 100"));
    AgeingSettings settings;
    settings.sigma10Mm = p.value(QStringLiteral("sigma10-mm")).toDouble(&ok);
    if (!ok || !(settings.sigma10Mm >= 0 && settings.sigma10Mm <= 10)) return fail(QStringLiteral("--sigma10-mm must be a number from 0 to 10"));
    settings.fadeScale = p.value(QStringLiteral("fade-scale")).toDouble(&ok);
    if (!ok || !(settings.fadeScale >= 0 && settings.fadeScale <= 100)) return fail(QStringLiteral("--fade-scale must be a number from 0 to 100"));
    if (p.isSet(QStringLiteral("fit-photo")) != p.isSet(QStringLiteral("fit-years")))
        return fail(QStringLiteral("--fit-photo and --fit-years go together (the photo of the old tattoo and its age)"));
    const auto sun = parseSunExposure(p.value(QStringLiteral("sun")).toStdString());
    if (!sun) return fail(QStringLiteral("--sun must be none, low or high"));
    settings.sun = *sun;
    settings.fade = !p.isSet(QStringLiteral("no-fade"));
    settings.spread = !p.isSet(QStringLiteral("no-spread"));
    for (const QString& h : p.values(QStringLiteral("half-life"))) {
        const QStringList kv = h.split(QLatin1Char('='));
        const double t = kv.size() == 2 ? kv[1].toDouble(&ok) : 0;
        if (kv.size() != 2 || !ok || !(t > 0)) return fail(QStringLiteral("--half-life takes INK=YEARS with a positive number, not '%1'").arg(h));
        settings.halfLifeYears.emplace_back(kv[0].trimmed().toStdString(), t);
    }

    auto input = loadDesignInput(p.positionalArguments().front());
    if (!input) return fail(input.error());
    auto device = deviceFor(p, *input);
    if (!device) return fail(device.error());
    for (const auto& [id, t] : settings.halfLifeYears) {
        bool known = false;
        for (const Ink& ink : device->inks) known = known || ink.id == id;
        if (!known) return fail(QStringLiteral("--half-life: the device has no ink '%1'").arg(QString::fromStdString(id)));
    }
    auto substrate = substrateFor(p, *input);
    if (!substrate) return fail(substrate.error());
    const auto strategy = strategyFor(p, *input);
    if (!strategy) return fail(QStringLiteral("unknown --strategy '%1'").arg(p.value(QStringLiteral("strategy"))));
    double widthMm = input->project ? input->project->placement.widthMm : 0;
    if (p.isSet(QStringLiteral("width-mm"))) {
        widthMm = p.value(QStringLiteral("width-mm")).toDouble(&ok);
        if (!ok || !(widthMm > 0)) return fail(QStringLiteral("--width-mm must be a positive number"));
    }
    if (!(widthMm > 0)) return fail(QStringLiteral("age needs --width-mm W (the design's width on the skin)"));

    auto design = std::make_shared<const Image>(std::move(input->design));
    auto ctx = PreviewContext::create(*device, *substrate, *strategy);
    ctx->focus = design;
    if (!bakePreviewLut(*ctx, Executor::shared())) return fail(QStringLiteral("the prediction could not be computed"));
    const Mixer mixer(*device, *substrate, Colorimeter());
    auto in = ageingInput(*design, ctx->lut, *device, ctx->pipeline->substrateLab(), widthMm);
    if (!in) return fail(in.error());
    const ConcentrationColours colours(mixer);
    std::optional<AgeingFit> fitted;
    if (p.isSet(QStringLiteral("fit-photo"))) {
        const double fitYears = p.value(QStringLiteral("fit-years")).toDouble(&ok);
        if (!ok || !(fitYears > 0 && fitYears <= 100)) return fail(QStringLiteral("--fit-years must be a number of years above 0 and at most 100"));
        auto photo = loadImage(p.value(QStringLiteral("fit-photo")).toStdString());
        if (!photo) return fail(photo.error());
        // The fit on a copy of at most 512 pixels: its 170 trials take seconds, not minutes.
        const Image small = downscaleToFit(*design, 512);
        auto smallIn = ageingInput(small, ctx->lut, *device, ctx->pipeline->substrateLab(), widthMm);
        if (!smallIn) return fail(smallIn.error());
        auto f = fitAgeing(*smallIn, *device, colours, resampleArea(*photo, small.width, small.height), fitYears, settings);
        if (!f) return fail(f.error());
        fitted = *f;
        settings.sigma10Mm = f->sigma10Mm;
        settings.fadeScale = f->fadeScale;
        settings.spread = settings.fade = true;
    }
    std::unique_ptr<ConcentrationColours> agedSkin;
    std::optional<Substrate> laterSkin;
    if (p.isSet(QStringLiteral("aged-substrate"))) {
        auto s = resolveSubstrate(p.value(QStringLiteral("aged-substrate")).toStdString());
        if (!s) return fail(s.error());
        laterSkin = *s;
        settings.agedSkinId = s->id;
        agedSkin = std::make_unique<ConcentrationColours>(Mixer(*device, *s, Colorimeter()));
    }
    auto aged = ageDesign(*in, *device, colours, years, settings, {}, Executor::shared(), {}, agedSkin.get());
    if (!aged) return fail(aged.error());
    // Opaque like the preview's: the aged tattoo is on skin everywhere (ink spreads past the design's edge).
    if (Status s = saveImage(p.value(QStringLiteral("output")).toStdString(), aged->image, 8); !s) return fail(s.error());
    if (p.isSet(QStringLiteral("heatmap"))) {
        Image heat = Image::filled(in->width, in->height, 0, 0, 0, 1);
        for (std::size_t i = 0; i < aged->deltaE00.size(); ++i) {
            const Rgb c = heatColour(aged->deltaE00[i]);
            heat.rgba[i * 4] = float(c.r), heat.rgba[i * 4 + 1] = float(c.g), heat.rgba[i * 4 + 2] = float(c.b);
        }
        if (Status s = saveImage(p.value(QStringLiteral("heatmap")).toStdString(), heat, 8); !s) return fail(s.error());
    }
    if (p.isSet(QStringLiteral("json"))) {
        QJsonArray inks, risks;
        for (std::size_t i = 0; i < in->inkIds.size(); ++i)
            inks.append(QJsonObject{{QStringLiteral("id"), QString::fromStdString(in->inkIds[i])},
                                    {QStringLiteral("half_life_years"), r4(settings.halfLife(*device, int(i)))},
                                    {QStringLiteral("total_before"), r4(aged->totalBefore[i])},
                                    {QStringLiteral("total_after"), r4(aged->totalAfter[i])}});
        for (const DetailAtRisk& d : aged->atRisk)
            risks.append(QJsonObject{{QStringLiteral("kind"), d.kind == DetailAtRisk::Kind::Line ? QStringLiteral("line") : QStringLiteral("gap")},
                                     {QStringLiteral("box"), QJsonArray{d.x, d.y, d.width, d.height}},
                                     {QStringLiteral("width_mm"), r4(d.widthMm)},
                                     {QStringLiteral("ink"), QString::fromStdString(d.ink)},
                                     {QStringLiteral("contrast_today"), r4(d.contrastToday)},
                                     {QStringLiteral("contrast_aged"), r4(d.contrastAged)}});
        QJsonValue fitJson;
        if (fitted)
            fitJson = QJsonObject{{QStringLiteral("photo"), p.value(QStringLiteral("fit-photo"))},
                                  {QStringLiteral("years"), p.value(QStringLiteral("fit-years")).toDouble()},
                                  {QStringLiteral("sigma10_mm"), r4(fitted->sigma10Mm)},
                                  {QStringLiteral("fade_scale"), r4(fitted->fadeScale)},
                                  {QStringLiteral("mean_delta_e"), r4(fitted->meanDeltaE00)},
                                  {QStringLiteral("mean_delta_e_with_defaults"), r4(fitted->meanDeltaE00Defaults)}};
        out(QString::fromUtf8(QJsonDocument(QJsonObject{
            {QStringLiteral("fit"), fitJson},
            {QStringLiteral("fade_scale"), r4(settings.fadeScale)},
            {QStringLiteral("design"), p.positionalArguments().front()},
            {QStringLiteral("output"), p.value(QStringLiteral("output"))},
            {QStringLiteral("substrate"), QString::fromStdString(substrate->id)},
            {QStringLiteral("aged_substrate"), laterSkin ? QJsonValue(QString::fromStdString(laterSkin->id)) : QJsonValue()},
            {QStringLiteral("width_mm"), widthMm},
            {QStringLiteral("years"), years},
            {QStringLiteral("sun"), QString::fromStdString(toString(settings.sun))},
            {QStringLiteral("fade"), settings.fade},
            {QStringLiteral("spread"), settings.spread},
            {QStringLiteral("sigma10_mm"), settings.sigma10Mm},
            {QStringLiteral("spread_sigma_mm"), r4(aged->sigmaMm)},
            {QStringLiteral("inks"), inks},
            {QStringLiteral("mean_delta_e_vs_fresh"), r4(aged->meanDeltaE00)},
            {QStringLiteral("details_at_risk"), risks},
            {QStringLiteral("details_at_risk_count"), int(aged->atRisk.size())}}).toJson()));
    } else {
        if (fitted)
            err(QStringLiteral("fitted to the old tattoo: sigma10 %1 mm, fade scale %2 (mean %3 ΔE00; the defaults %4)\n")
                    .arg(num(fitted->sigma10Mm, 3), num(fitted->fadeScale, 2), num(fitted->meanDeltaE00, 2), num(fitted->meanDeltaE00Defaults, 2)));
        err(QStringLiteral("%1 after %2 years on %3: mean %4 ΔE00 from fresh, spread σ %5 mm, %6 details at risk\n")
                .arg(p.positionalArguments().front(), num(years, 1), QString::fromStdString(substrate->id), num(aged->meanDeltaE00, 2),
                     num(aged->sigmaMm, 3))
                .arg(aged->atRisk.size()));
    }
    return 0;
}

} // namespace skinscreen::app
