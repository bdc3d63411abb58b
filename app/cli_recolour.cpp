// skinscreen recolour: the design's key colours, which will not show on a skin, and harmonious
// replacements that will (method §9, Eq. 9); --apply writes the recoloured design.
#include "clisupport.h"

#include <skinscreen/preview/previewengine.h>

#include <skinscreen/library/library.h>
#include <skinscreen/recolour/harmony.h>
#include <skinscreen/recolour/recolour.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace skinscreen::app {
namespace {


double round3(double v) { return std::round(v * 1000) / 1000; }

bool parseDouble(const QCommandLineParser& p, const char* name, double& v) {
    if (!p.isSet(QLatin1String(name))) return true;
    bool ok = false;
    v = p.value(QLatin1String(name)).toDouble(&ok); // QString::toDouble is locale-independent
    return ok && std::isfinite(v) && v >= 0;
}

// `--json`: the design's key colours, each as it shows on the skin and why it is a problem.
QJsonArray keysJson(const DesignPalette& palette, const std::vector<KeyReport>& reports) {
    const int K = int(palette.keys().size());
    QJsonArray keys;
    for (int k = 0; k < K; ++k) {
        const KeyColour& key = palette.keys()[std::size_t(k)];
        const KeyReport& r = reports[std::size_t(k)];
        QJsonArray reasons;
        for (const std::string& s : r.reasons) reasons.append(QString::fromStdString(s));
        keys.append(QJsonObject{{QStringLiteral("index"), k},
                                {QStringLiteral("design_srgb"), QString::fromStdString(hexColour(key.srgb))},
                                {QStringLiteral("design_lab"), labJson(key.lab)},
                                {QStringLiteral("predicted_lab"), labJson(r.predicted)},
                                {QStringLiteral("share"), round3(key.share)},
                                {QStringLiteral("problem"), r.problem()},
                                {QStringLiteral("reasons"), reasons},
                                {QStringLiteral("delta_e_skin"), std::round(r.toSkin * 100) / 100},
                                {QStringLiteral("delta_e_shift"), std::round(r.shift * 100) / 100},
                                {QStringLiteral("explanation"), QString::fromStdString(r.explanation({}))},
                                {QStringLiteral("triad"), key.triad}});
    }
    return keys;
}

// `--json`: the replacements proposed for the picked key, with their Eq. 9 scores.
QJsonArray proposalsJson(const std::vector<Proposal>& proposals, int picked, int K) {
    QJsonArray props;
    for (const Proposal& pr : proposals) {
        QJsonObject h{{QStringLiteral("skin"), round3(pr.harmonySkin)}};
        for (int k = 0; k < K; ++k)
            if (k != picked) h.insert(QString::number(k), round3(pr.harmony[std::size_t(k)]));
        props.append(QJsonObject{{QStringLiteral("design_srgb"), QString::fromStdString(hexColour(pr.design))},
                                 {QStringLiteral("predicted_lab"), labJson(pr.predicted)},
                                 {QStringLiteral("score"), round3(pr.score)},
                                 {QStringLiteral("harmonious_pairs"), pr.harmoniousPairs},
                                 {QStringLiteral("harmony"), h},
                                 {QStringLiteral("delta_e_old"), std::round(pr.deltaEOld * 10) / 10},
                                 {QStringLiteral("delta_e_skin"), std::round(pr.deltaESkin * 10) / 10}});
    }
    return props;
}

} // namespace

int cmdRecolour(const QStringList& args) {
    QCommandLineParser p;
    p.addPositionalArgument(QStringLiteral("IN"), QStringLiteral("Design image (PNG, JPEG, TIFF, PSD, SVG) or project (.skinscreen)."));
    p.addOption({QStringLiteral("substrate"), QStringLiteral("Library id or substrate JSON file. Default: %1.").arg(QLatin1String(kDefaultSubstrateId)),
                 QStringLiteral("NAME|FILE"), QLatin1String(kDefaultSubstrateId)});
    p.addOption({QStringLiteral("device"), QStringLiteral("Device JSON file (default: the reference device)."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("strategy"), QStringLiteral("Gamut mapping: direct (default), adapted, morph, sgck, hpminde or none."),
                 QStringLiteral("NAME"), QStringLiteral("direct")});
    p.addOption({QStringLiteral("lut-size"), QStringLiteral("Grid of the preview's 3D LUT: 33 (default) or 65."), QStringLiteral("N"), QStringLiteral("33")});
    p.addOption({QStringLiteral("keys"), QStringLiteral("Number of key colours (default: chosen automatically)."), QStringLiteral("N")});
    p.addOption({QStringLiteral("pick"), QStringLiteral("Pick the key of the design pixel at X,Y."), QStringLiteral("X,Y")});
    p.addOption({QStringLiteral("key"), QStringLiteral("Pick key K (0-based, as listed). Default: the first problem key."), QStringLiteral("K")});
    p.addOption({QStringLiteral("proposals"), QStringLiteral("How many replacements to propose (default 5)."), QStringLiteral("N"), QStringLiteral("5")});
    p.addOption({QStringLiteral("t-old"), QStringLiteral("Least ΔE00 from the old colour (default 15)."), QStringLiteral("D"), QStringLiteral("15")});
    p.addOption({QStringLiteral("t-skin"), QStringLiteral("Least ΔE00 from the bare skin (default 20)."), QStringLiteral("D"), QStringLiteral("20")});
    p.addOption({QStringLiteral("apply"), QStringLiteral("Recolour the picked key with proposal P (0-based, as listed); needs -o."), QStringLiteral("P")});
    p.addOption({{QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("The recoloured design (.png, .tif; same size and alpha)."), QStringLiteral("OUT")});
    p.addOption({QStringLiteral("bits"), QStringLiteral("Bits per channel of OUT: 8 (default) or 16."), QStringLiteral("N"), QStringLiteral("8")});
    p.addOption({QStringLiteral("json"), QStringLiteral("Print the keys, problems and proposals as JSON.")});
    addColourSpaceOptions(p);
    int code = 0;
    if (!parse(p, args, QStringLiteral("Reduces a design to its key colours, says which will not show on the skin "
                                       "(invisible, shifted, merging), and proposes harmonious replacements that do "
                                       "(Eq. 9, Ou-Luo harmony), searched among the colours the inks make on that skin."), code))
        return code;
    if (p.positionalArguments().size() != 1) return fail(QStringLiteral("recolour needs exactly one design"));
    if (p.isSet(QStringLiteral("apply")) != p.isSet(QStringLiteral("output")))
        return fail(QStringLiteral("--apply P and -o OUT go together"));
    if (p.isSet(QStringLiteral("pick")) && p.isSet(QStringLiteral("key"))) return fail(QStringLiteral("give --pick or --key, not both"));
    bool ok = false;
    const int bits = p.value(QStringLiteral("bits")).toInt(&ok);
    if (!ok || (bits != 8 && bits != 16)) return fail(QStringLiteral("--bits must be 8 or 16"));
    PaletteOptions po;
    if (p.isSet(QStringLiteral("keys"))) {
        po.keys = p.value(QStringLiteral("keys")).toInt(&ok);
        if (!ok || po.keys < 1 || po.keys > 12) return fail(QStringLiteral("--keys must be 1-12"));
    }
    ProposalOptions prop;
    prop.count = p.value(QStringLiteral("proposals")).toInt(&ok);
    if (!ok || prop.count < 1 || prop.count > 50) return fail(QStringLiteral("--proposals must be 1-50"));
    if (!parseDouble(p, "t-old", prop.tOld) || !parseDouble(p, "t-skin", prop.tSkin))
        return fail(QStringLiteral("--t-old and --t-skin must be non-negative ΔE00 values"));

    const QString in = p.positionalArguments().front();
    const auto colour = colourSpaceOptions(p);
    if (!colour) return fail(colour.error());
    auto input = loadDesignInput(in, *colour);
    if (!input) return fail(input.error());
    const auto lutSize = lutSizeFor(p, *input);
    if (!lutSize) return 1;
    const auto strategy = strategyFor(p, *input);
    if (!strategy) return fail(QStringLiteral("unknown --strategy '%1' (use direct, adapted, morph, sgck, hpminde or none)").arg(p.value(QStringLiteral("strategy"))));
    auto device = deviceFor(p, *input);
    if (!device) return fail(device.error());
    auto substrate = substrateFor(p, *input);
    if (!substrate) return fail(substrate.error());
    auto design = std::make_shared<const Image>(std::move(input->design));

    auto palette = DesignPalette::fit(design, po);
    if (!palette) return fail(QStringLiteral("%1: %2").arg(in, QString::fromStdString(palette.error().message)));
    const int K = int(palette->keys().size());
    int picked = -1;
    if (p.isSet(QStringLiteral("key"))) {
        picked = p.value(QStringLiteral("key")).toInt(&ok);
        if (!ok || picked < 0 || picked >= K)
            return fail(QStringLiteral("--key %1 does not exist: the design has %2 key colours (0-%3)").arg(p.value(QStringLiteral("key"))).arg(K).arg(K - 1));
    }
    if (p.isSet(QStringLiteral("pick"))) {
        const QStringList xy = p.value(QStringLiteral("pick")).split(QLatin1Char(','));
        bool okX = false, okY = false;
        const int x = xy.size() == 2 ? xy[0].trimmed().toInt(&okX) : 0, y = xy.size() == 2 ? xy[1].trimmed().toInt(&okY) : 0;
        if (!okX || !okY) return fail(QStringLiteral("--pick needs X,Y in pixels"));
        if (x < 0 || y < 0 || x >= design->width || y >= design->height)
            return fail(QStringLiteral("--pick %1,%2 is outside the %3 × %4 design").arg(x).arg(y).arg(design->width).arg(design->height));
        picked = palette->keyAt(x, y);
        if (picked < 0) return fail(QStringLiteral("the pixel at %1,%2 is transparent (bare skin): pick an inked pixel").arg(x).arg(y));
    }

    // The preview the studio shows (its table, refined where the design's colours are).
    MappingOptions mo;
    auto ctx = PreviewContext::create(*device, *substrate, *strategy, *lutSize, mo);
    ctx->focus = design;
    if (!bakePreviewLut(*ctx, Executor::shared()) || ctx->lut.size == 0) return fail(QStringLiteral("the preview could not be computed"));
    const Lab skin = ctx->pipeline->substrateLab();
    const std::vector<Rgb> colours = palette->originalColours();
    const auto reports = reviewKeys(colours, ctx->lut, skin);
    if (picked < 0) picked = firstProblem(reports);

    std::vector<Proposal> proposals;
    if (picked >= 0) {
        std::vector<Lab> drawn;
        for (const KeyColour& k : palette->keys()) drawn.push_back(k.lab);
        const SkinGamutSamples gamut = sampleGamut(ctx->lut);
        auto r = proposeReplacements(colours, drawn, reports, picked, gamut, skin, prop);
        if (!r) return fail(QString::fromStdString(r.error().message));
        proposals = std::move(*r);
    }
    if (p.isSet(QStringLiteral("apply"))) {
        if (picked < 0) return fail(QStringLiteral("no key is picked and none is a problem: give --key K or --pick X,Y"));
        const int which = p.value(QStringLiteral("apply")).toInt(&ok);
        if (!ok || which < 0 || which >= int(proposals.size()))
            return fail(QStringLiteral("--apply %1: there are %2 proposals (0-%3)").arg(p.value(QStringLiteral("apply"))).arg(proposals.size()).arg(int(proposals.size()) - 1));
        std::vector<Rgb> edited = colours;
        edited[std::size_t(picked)] = proposals[std::size_t(which)].design;
        const QString outPath = p.value(QStringLiteral("output"));
        if (Status s = saveImage(outPath.toStdString(), palette->render(edited), bits); !s) return fail(s.error());
    }

    if (p.isSet(QStringLiteral("json"))) {
        const QJsonArray keys = keysJson(*palette, reports), props = proposalsJson(proposals, picked, K);
        QJsonObject o{{QStringLiteral("substrate"), QString::fromStdString(substrate->id)},
                      {QStringLiteral("strategy"), QString::fromStdString(toString(*strategy))},
                      {QStringLiteral("skin_lab"), labJson(skin)},
                      {QStringLiteral("keys"), keys},
                      {QStringLiteral("picked"), picked >= 0 ? QJsonValue(picked) : QJsonValue()},
                      {QStringLiteral("proposals"), props},
                      {QStringLiteral("triad_fit"), QJsonObject{{QStringLiteral("triads"), int(palette->triads().size())},
                                                                {QStringLiteral("share_over_10"), std::round(palette->shareOver10() * 10000) / 10000},
                                                                {QStringLiteral("mean_delta_e00"), std::round(palette->meanSailDeltaE() * 100) / 100}}}};
        if (p.isSet(QStringLiteral("apply"))) o.insert(QStringLiteral("output"), p.value(QStringLiteral("output")));
        out(QString::fromUtf8(QJsonDocument(o).toJson()));
        return 0;
    }
    out(QStringLiteral("%1 on %2 (%3): %4 key colours in %5 triads (%6 % of pixels over 10 ΔE00 from their sail)\n")
            .arg(in, QString::fromStdString(substrate->id), QString::fromStdString(toString(*strategy))).arg(K)
            .arg(palette->triads().size()).arg(num(palette->shareOver10() * 100, 2)));
    for (int k = 0; k < K; ++k) {
        const KeyColour& key = palette->keys()[std::size_t(k)];
        const KeyReport& r = reports[std::size_t(k)];
        out(QStringLiteral("  key %1 %2 (%3 %): shows as L*a*b* %4 %5 %6, %7 ΔE00 from the skin%8\n")
                .arg(k).arg(QString::fromStdString(hexColour(key.srgb))).arg(num(key.share * 100, 1))
                .arg(num(r.predicted.L, 1), num(r.predicted.a, 1), num(r.predicted.b, 1), num(r.toSkin, 1))
                .arg(r.problem() ? QStringLiteral(" — ") + QString::fromStdString(r.explanation({})) : QString()));
    }
    if (picked < 0) {
        out(QStringLiteral("No key is a problem on this skin.\n"));
        return 0;
    }
    out(QStringLiteral("Replacements for key %1 (Eq. 9 score: harmonious pairs + 0.054 per threshold met):\n").arg(picked));
    for (std::size_t i = 0; i < proposals.size(); ++i) {
        const Proposal& pr = proposals[i];
        out(QStringLiteral("  %1. paint %2 → shows as %3 %4 %5; score %6 (%7 harmonious pairs), %8 ΔE00 from the old colour, %9 from the skin\n")
                .arg(i).arg(QString::fromStdString(hexColour(pr.design)))
                .arg(num(pr.predicted.L, 1), num(pr.predicted.a, 1), num(pr.predicted.b, 1), num(pr.score, 3))
                .arg(pr.harmoniousPairs).arg(num(pr.deltaEOld, 1), num(pr.deltaESkin, 1)));
    }
    if (p.isSet(QStringLiteral("apply"))) err(QStringLiteral("wrote %1\n").arg(p.value(QStringLiteral("output"))));
    return 0;
}

} // namespace skinscreen::app
