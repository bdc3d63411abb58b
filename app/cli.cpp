#include "cli.h"
#include "clisupport.h"

#include <designloader.h>
#include <gamutplot.h>

#include <skinscreen/lut/ocioexport.h>
#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/io/cgats.h>
#include <skinscreen/common/csv.h>
#include <skinscreen/io/files.h>
#include <skinscreen/io/materialio.h>
#include <skinscreen/library/library.h>
#include <skinscreen/lut/iccprofile.h>
#include <skinscreen/preview/previewengine.h>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QFile>
#include <QSaveFile>

#include <cstdio>
#include <functional>
#include <map>

namespace skinscreen::app {
namespace {

struct Command {
    const char* name;
    const char* summary;
    std::function<int(const QStringList&)> run;
};

int cmdDeltaE(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({QStringLiteral("csv"), QStringLiteral("CSV file with columns L1,a1,b1,L2,a2,b2."), QStringLiteral("FILE")});
    int code = 0;
    if (!parse(p, args, QStringLiteral("Prints the CIEDE2000 colour difference of each row's pair of "
                                       "CIELAB colours, one value per line."), code))
        return code;
    if (!p.isSet(QStringLiteral("csv")))
        return fail(QStringLiteral("delta-e needs --csv FILE"));
    const std::string path = p.value(QStringLiteral("csv")).toStdString();
    auto text = readUtf8TextFile(path, 64u << 20);
    if (!text)
        return fail(text.error());
    auto table = parseNumericCsv(*text, path);
    if (!table)
        return fail(table.error());
    int col[6];
    const char* names[6] = {"L1", "a1", "b1", "L2", "a2", "b2"};
    for (int i = 0; i < 6; ++i) {
        col[i] = table->column(names[i]);
        if (col[i] < 0)
            return fail(QStringLiteral("%1: missing column '%2' (need L1,a1,b1,L2,a2,b2)")
                            .arg(QString::fromStdString(path), QLatin1String(names[i])));
    }
    for (std::size_t r = 0; r < table->rows.size(); ++r) {
        const auto& row = table->rows[r];
        for (int i = 0; i < 6; ++i)
            if (!std::isfinite(row[col[i]]))
                return fail(QStringLiteral("%1:%2: column '%3' is empty")
                                .arg(QString::fromStdString(path)).arg(table->lines[r]).arg(QLatin1String(names[i])));
        const Lab a{row[col[0]], row[col[1]], row[col[2]]}, b{row[col[3]], row[col[4]], row[col[5]]};
        out(num(deltaE2000(a, b)) + QLatin1Char('\n'));
    }
    return 0;
}

int cmdColorimetry(const QStringList& args) {
    QCommandLineParser p;
    p.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("CGATS / i1Profiler / ArgyllCMS .ti3 spectral file."));
    p.addOption({QStringLiteral("illuminant"), QStringLiteral("D65 (default), D50, A, F2 or F11."), QStringLiteral("NAME"), QStringLiteral("D65")});
    p.addOption({QStringLiteral("observer"), QStringLiteral("2 (CIE 1931, default) or 10 (CIE 1964)."), QStringLiteral("DEG"), QStringLiteral("2")});
    int code = 0;
    if (!parse(p, args, QStringLiteral("Prints CSV id,X,Y,Z,L,a,b for every spectral sample of a measurement "
                                       "file (Y of the perfect white = 100)."), code))
        return code;
    if (p.positionalArguments().size() != 1)
        return fail(QStringLiteral("colorimetry needs exactly one FILE"));
    const auto ill = parseIlluminant(p.value(QStringLiteral("illuminant")).toStdString());
    const auto obs = parseObserver(p.value(QStringLiteral("observer")).toStdString());
    if (!ill)
        return fail(QStringLiteral("unknown illuminant '%1' (use D65, D50, A, F2 or F11)").arg(p.value(QStringLiteral("illuminant"))));
    if (!obs)
        return fail(QStringLiteral("unknown observer '%1' (use 2 or 10)").arg(p.value(QStringLiteral("observer"))));
    auto m = loadSpectralMeasurements(p.positionalArguments().front().toStdString());
    if (!m)
        return fail(m.error());
    const Colorimeter cm(*obs, *ill);
    out(QStringLiteral("id,X,Y,Z,L,a,b\n"));
    for (const SpectralSample& s : m->samples) {
        const Xyz x = cm.xyz(s.reflectance);
        const Lab l = xyzToLab(x, cm.white());
        out(QStringLiteral("%1,%2,%3,%4,%5,%6,%7\n")
                .arg(QString::fromStdString(s.id), num(x.X), num(x.Y), num(x.Z), num(l.L), num(l.a), num(l.b)));
    }
    return 0;
}

int cmdSubstrates(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({QStringLiteral("json"), QStringLiteral("Print JSON instead of a table.")});
    int code = 0;
    if (!parse(p, args, QStringLiteral("Lists the substrate library with each substrate's bare colour "
                                       "(CIELAB, D65, 2°)."), code))
        return code;
    const Colorimeter cm;
    QJsonArray arr;
    if (!p.isSet(QStringLiteral("json")))
        out(QStringLiteral("%1  %2  %3  %4  %5\n").arg(QStringLiteral("id"), -16).arg(QStringLiteral("L*"), 7)
                .arg(QStringLiteral("a*"), 7).arg(QStringLiteral("b*"), 7).arg(QStringLiteral("name")));
    for (const Substrate& s : substrateLibrary()) {
        const Mixer mixer(referenceDevice(), s, cm);
        const Lab lab = mixer.substrateLab();
        if (p.isSet(QStringLiteral("json"))) {
            arr.append(QJsonObject{{QStringLiteral("id"), QString::fromStdString(s.id)},
                                   {QStringLiteral("name"), QString::fromStdString(s.name)},
                                   {QStringLiteral("L"), lab.L}, {QStringLiteral("a"), lab.a}, {QStringLiteral("b"), lab.b},
                                   {QStringLiteral("provenance"), QString::fromStdString(s.provenance)}});
        } else {
            out(QStringLiteral("%1  %2  %3  %4  %5\n").arg(QString::fromStdString(s.id), -16)
                    .arg(num(lab.L, 2), 7).arg(num(lab.a, 2), 7).arg(num(lab.b, 2), 7)
                    .arg(QString::fromStdString(s.name)));
        }
    }
    if (p.isSet(QStringLiteral("json")))
        out(QString::fromUtf8(QJsonDocument(arr).toJson()));
    return 0;
}

int cmdPreview(const QStringList& args) {
    QCommandLineParser p;
    p.addPositionalArgument(QStringLiteral("IN"), QStringLiteral("Design image (PNG, JPEG, TIFF, PSD, EXR, SVG) or project (.skinscreen: its design and settings, unless an option overrides them)."));
    p.addOption({{QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("Predicted image to write (.png, .tif)."), QStringLiteral("OUT")});
    p.addOption({QStringLiteral("substrate"), QStringLiteral("Library id (see 'skinscreen substrates') or substrate JSON file. Default: %1.").arg(QLatin1String(kDefaultSubstrateId)), QStringLiteral("NAME|FILE"), QLatin1String(kDefaultSubstrateId)});
    p.addOption({QStringLiteral("device"), QStringLiteral("Device JSON file (default: the reference device)."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("strategy"), QStringLiteral("Gamut mapping: direct (default), adapted, morph, sgck, hpminde or none."), QStringLiteral("NAME"), QStringLiteral("direct")});
    p.addOption({QStringLiteral("knee"), QStringLiteral("direct/adapted/morph: knee compression instead of clipping.")});
    p.addOption({QStringLiteral("lut-size"), QStringLiteral("Grid of the baked 3D LUT: 33 (default) or 65."), QStringLiteral("N"), QStringLiteral("33")});
    p.addOption({QStringLiteral("lut"), QStringLiteral("Also write the soft-proof LUT as a .cube file."), QStringLiteral("FILE.cube")});
    p.addOption({QStringLiteral("heatmap"), QStringLiteral("Also write the ΔE00 heat map (intended vs predicted)."), QStringLiteral("FILE.png")});
    p.addOption({QStringLiteral("bits"), QStringLiteral("Bits per channel of OUT: 8 (default) or 16."), QStringLiteral("N"), QStringLiteral("8")});
    p.addOption({QStringLiteral("json"), QStringLiteral("Print summary statistics as JSON on stdout.")});
    addColourSpaceOptions(p);
    int code = 0;
    if (!parse(p, args, QStringLiteral("Writes the predicted healed appearance of a design on a substrate: gamut "
                                       "mapping (method 7), separation (Eq. 8), prediction (Eq. 1-3), baked into a "
                                       "3D LUT and applied to every pixel."), code))
        return code;
    if (p.positionalArguments().size() != 1)
        return fail(QStringLiteral("preview needs exactly one input image"));
    if (!p.isSet(QStringLiteral("output")))
        return fail(QStringLiteral("preview needs -o OUT"));
    bool okBits = false;
    const int bits = p.value(QStringLiteral("bits")).toInt(&okBits);
    if (!okBits || (bits != 8 && bits != 16))
        return fail(QStringLiteral("--bits must be 8 or 16"));
    const QString in = p.positionalArguments().front();
    const auto colour = colourSpaceOptions(p);
    if (!colour)
        return fail(colour.error());
    auto input = loadDesignInput(in, *colour);
    if (!input)
        return fail(input.error());
    const auto lutSizeOpt = lutSizeFor(p, *input);
    if (!lutSizeOpt)
        return 1;
    const int lutSize = *lutSizeOpt;
    const auto strategy = strategyFor(p, *input);
    if (!strategy)
        return fail(QStringLiteral("unknown --strategy '%1' (use direct, adapted, morph, sgck, hpminde or none)")
                        .arg(p.value(QStringLiteral("strategy"))));
    auto device = deviceFor(p, *input);
    if (!device)
        return fail(device.error());
    auto substrate = substrateFor(p, *input);
    if (!substrate)
        return fail(substrate.error());
    const ImageInfo& info = input->info;
    MappingOptions options;
    options.knee = p.isSet(QStringLiteral("knee"));
    auto ctx = PreviewContext::create(*device, *substrate, *strategy, lutSize, options);
    auto designPtr = std::make_shared<const Image>(std::move(input->design));
    ctx->focus = designPtr;
    if (!bakePreviewLut(*ctx, Executor::shared()))
        return fail(QStringLiteral("the preview could not be computed"));
    // The prediction (and heat map) written a band of rows at a time as it is computed: a 48 MP
    // design's prediction is never held whole (issue 29), and the bytes are saveImage's.
    const QString outPath = p.value(QStringLiteral("output"));
    auto writer = ImageWriter::open(outPath.toStdString(), designPtr->width, designPtr->height, bits);
    if (!writer)
        return fail(writer.error());
    const bool wantHeat = p.isSet(QStringLiteral("heatmap"));
    std::unique_ptr<ImageWriter> heatWriter;
    if (wantHeat) {
        auto h = ImageWriter::open(p.value(QStringLiteral("heatmap")).toStdString(), designPtr->width, designPtr->height, 8);
        if (!h)
            return fail(h.error());
        heatWriter = std::move(*h);
    }
    auto streamed = streamPreviewLut(*ctx, *designPtr, wantHeat, [&](const PreviewBand& band) -> Status {
        if (Status s = (*writer)->writeRows(band.predicted); !s)
            return s;
        return heatWriter ? heatWriter->writeRows(*band.heatMap) : Status{};
    });
    if (!streamed)
        return fail(streamed.error());
    if (Status s = (*writer)->commit(); !s)
        return fail(s.error());
    if (heatWriter)
        if (Status s = heatWriter->commit(); !s)
            return fail(s.error());
    const PreviewStats& stats = streamed->stats;
    if (p.isSet(QStringLiteral("lut")))
        if (Status s = writeCubeFile(p.value(QStringLiteral("lut")).toStdString(), ctx->lut,
                                     "Skin-Screen: " + substrate->name + ", " + toString(*strategy)); !s)
            return fail(s.error());
    const std::size_t oog = streamed->outOfGamutPixels;
    if (p.isSet(QStringLiteral("json"))) {
        QJsonObject o{{QStringLiteral("input"), in},
                      {QStringLiteral("output"), outPath},
                      {QStringLiteral("substrate"), QString::fromStdString(substrate->id)},
                      {QStringLiteral("device"), QString::fromStdString(device->name)},
                      {QStringLiteral("strategy"), QString::fromStdString(toString(*strategy))},
                      {QStringLiteral("lut_size"), lutSize},
                      {QStringLiteral("width"), designPtr->width},
                      {QStringLiteral("height"), designPtr->height},
                      {QStringLiteral("ink_pixels"), static_cast<double>(stats.pixels)},
                      {QStringLiteral("out_of_gamut_pixels"), static_cast<double>(oog)},
                      {QStringLiteral("mean_delta_e00"), stats.meanDeltaE00()},
                      {QStringLiteral("std_delta_e00"), stats.stdDeltaE00()},
                      {QStringLiteral("max_delta_e00"), stats.maxDeltaE00},
                      {QStringLiteral("colour_note"), QString::fromStdString(info.colourNote)},
                      {QStringLiteral("colour_space"), QString::fromStdString(info.colourSpace)}};
        out(QString::fromUtf8(QJsonDocument(o).toJson()));
    } else {
        err(QStringLiteral("%1 → %2 on %3 (%4): mean ΔE00 %5, max %6\n")
                .arg(in, outPath, QString::fromStdString(substrate->id), QString::fromStdString(toString(*strategy)),
                     num(stats.meanDeltaE00(), 2), num(stats.maxDeltaE00, 2)));
    }
    return 0;
}

// The skin table of the icc and ocio-config commands: --substrate, --device, --strategy, --knee.
void addSkinTableOptions(QCommandLineParser& p, const QString& strategyHelp) {
    p.addOption({QStringLiteral("substrate"), QStringLiteral("Library id (see 'skinscreen substrates') or substrate JSON file. Default: %1.").arg(QLatin1String(kDefaultSubstrateId)), QStringLiteral("NAME|FILE"), QLatin1String(kDefaultSubstrateId)});
    p.addOption({QStringLiteral("device"), QStringLiteral("Device JSON file (default: the reference device)."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("strategy"), strategyHelp, QStringLiteral("NAME"), QStringLiteral("direct")});
    p.addOption({QStringLiteral("knee"), QStringLiteral("direct/adapted/morph: knee compression instead of clipping.")});
}

struct SkinTable {
    Device device;
    Substrate substrate;
    MappingStrategy strategy = MappingStrategy::Direct;
    MappingOptions mapping;
};

Result<SkinTable> skinTableOptions(const QCommandLineParser& p) {
    const auto strategy = parseMappingStrategy(p.value(QStringLiteral("strategy")).toStdString());
    if (!strategy)
        return makeError(ErrorCode::InvalidArgument, Message("unknown --strategy '" + p.value(QStringLiteral("strategy")).toStdString() +
                                                             "' (use direct, adapted, morph, sgck, hpminde or none)"));
    auto device = resolveDevice(p.value(QStringLiteral("device")).toStdString());
    if (!device)
        return device.error();
    auto substrate = resolveSubstrate(p.value(QStringLiteral("substrate")).toStdString());
    if (!substrate)
        return substrate.error();
    SkinTable t{std::move(device).value(), std::move(substrate).value(), *strategy, {}};
    t.mapping.knee = p.isSet(QStringLiteral("knee"));
    return t;
}

int cmdIcc(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({{QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("ICC profile to write (.icc)."), QStringLiteral("FILE.icc")});
    addSkinTableOptions(p, QStringLiteral("Gamut mapping of the perceptual tables: direct (default), adapted, morph, sgck, hpminde or none."));
    p.addOption({QStringLiteral("grid"), QStringLiteral("Nodes per axis of the inverse (B2A) tables: 9 to 65 (default 33)."), QStringLiteral("N"), QStringLiteral("33")});
    p.addOption({QStringLiteral("icc-version"), QStringLiteral("ICC version to write: 4 (4.3, default) or 2 (2.4, lut16 tables, for ArgyllCMS and other tools that read no version 4)."), QStringLiteral("2|4"), QStringLiteral("4")});
    p.addOption({QStringLiteral("json"), QStringLiteral("Print what was written as JSON.")});
    int code = 0;
    if (!parse(p, args, QStringLiteral("Writes the tattoo on a skin as an ICC output profile (version 4.3, or 2.4 with --icc-version 2; one channel per ink: "
                                       "CMYK for a C, M, Y, K device) for soft-proofing in Krita, Photoshop, GIMP or Affinity: "
                                       "A2B tables of the model (Eq. 1-3, D65 adapted to D50 with Bradford, the bare skin as "
                                       "media white), B2A0 of the mapping and separation of --strategy, B2A1 of the colorimetric "
                                       "separation (Eq. 8), and a gamut tag."), code))
        return code;
    if (!p.positionalArguments().isEmpty())
        return fail(QStringLiteral("icc takes no file argument (the output is -o FILE.icc)"));
    if (!p.isSet(QStringLiteral("output")))
        return fail(QStringLiteral("icc needs -o FILE.icc"));
    const auto table = skinTableOptions(p);
    if (!table)
        return fail(table.error());
    const SkinTable& t = *table;
    bool okGrid = false;
    IccProfileOptions options;
    options.inverseGridPoints = p.value(QStringLiteral("grid")).toInt(&okGrid);
    if (!okGrid || options.inverseGridPoints < 9 || options.inverseGridPoints > 65)
        return fail(QStringLiteral("--grid must be a number from 9 to 65"));
    const QString version = p.value(QStringLiteral("icc-version")).trimmed();
    if (version != QLatin1String("2") && version != QLatin1String("4"))
        return fail(QStringLiteral("--icc-version must be 2 or 4, not '%1'").arg(version));
    options.version = version.toInt();
    const PreviewPipeline pipeline(t.device, t.substrate, t.strategy, t.mapping);
    auto baked = bakeIccProfile(pipeline, options);
    if (!baked)
        return fail(baked.error());
    const QString path = p.value(QStringLiteral("output"));
    if (Status s = writeFileAtomically(path.toStdString(), baked->bytes); !s)
        return fail(s.error());
    if (p.isSet(QStringLiteral("json"))) {
        out(QString::fromUtf8(QJsonDocument(QJsonObject{
            {QStringLiteral("output"), path},
            {QStringLiteral("bytes"), static_cast<double>(baked->bytes.size())},
            {QStringLiteral("description"), QString::fromStdString(baked->description)},
            {QStringLiteral("device"), QString::fromStdString(t.device.name)},
            {QStringLiteral("inks"), t.device.inkCount()},
            {QStringLiteral("substrate"), QString::fromStdString(t.substrate.id)},
            {QStringLiteral("strategy"), QString::fromStdString(toString(t.strategy))},
            {QStringLiteral("media_white_is_bare_skin"), baked->whiteIsBareSkin},
            {QStringLiteral("inverse_grid"), options.inverseGridPoints},
            {QStringLiteral("icc_version"), options.version == 2 ? QStringLiteral("2.4") : QStringLiteral("4.3")}}).toJson()));
    } else {
        err(QStringLiteral("%1: %2 (%3 KB)%4\n").arg(path, QString::fromStdString(baked->description)).arg(baked->bytes.size() / 1024)
                .arg(baked->whiteIsBareSkin ? QString() : QStringLiteral("; inks reach colours lighter than the skin, so the media "
                                                                           "white is the skin made as light as the lightest of them")));
    }
    return 0;
}

int cmdOcioConfig(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({{QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("Folder to write config.ocio and its .cube into (made if missing)."), QStringLiteral("DIR")});
    addSkinTableOptions(p, QStringLiteral("Gamut mapping: direct (default), adapted, morph, sgck, hpminde or none."));
    p.addOption({QStringLiteral("lut-size"), QStringLiteral("Grid of the baked 3D LUT: 33 (default) or 65."), QStringLiteral("N"), QStringLiteral("33")});
    p.addOption({QStringLiteral("json"), QStringLiteral("Print what was written as JSON.")});
    int code = 0;
    if (!parse(p, args, QStringLiteral("Writes the tattoo on a skin as an OpenColorIO config for Krita, Blender and other OCIO "
                                       "tools: DIR/config.ocio with the colour spaces sRGB and Linear Rec.709 and a display sRGB "
                                       "whose views are 'Design' and 'Tattoo on SKIN', the latter through a look named after the "
                                       "skin that applies the baked soft-proof table (DIR/tattoo-on-SKIN.cube). The config is "
                                       "checked with OpenColorIO's own validation before this returns."), code))
        return code;
    if (!p.positionalArguments().isEmpty())
        return fail(QStringLiteral("ocio-config takes no file argument (the output is -o DIR)"));
    if (!p.isSet(QStringLiteral("output")))
        return fail(QStringLiteral("ocio-config needs -o DIR"));
    const auto lutSize = lutSizeOption(p);
    if (!lutSize)
        return 1;
    const auto table = skinTableOptions(p);
    if (!table)
        return fail(table.error());
    const SkinTable& t = *table;
    auto ctx = PreviewContext::create(t.device, t.substrate, t.strategy, *lutSize, t.mapping);
    if (!bakePreviewLut(*ctx, Executor::shared()))
        return fail(QStringLiteral("the soft-proof table could not be baked"));
    const std::string description = "Skin-Screen Studio: " + t.device.name + " on " + t.substrate.name + ", " +
                                    toString(t.strategy) + " mapping";
    auto written = writeOcioConfig(p.value(QStringLiteral("output")).toStdString(), ctx->lut, t.substrate.id, description);
    if (!written)
        return fail(written.error());
    if (p.isSet(QStringLiteral("json"))) {
        out(QString::fromUtf8(QJsonDocument(QJsonObject{
            {QStringLiteral("config"), QString::fromStdString(written->configPath)},
            {QStringLiteral("lut"), QString::fromStdString(written->lutPath)},
            {QStringLiteral("look"), QString::fromStdString(written->lookName)},
            {QStringLiteral("display"), QStringLiteral("sRGB")},
            {QStringLiteral("views"), QJsonArray{QStringLiteral("Design"), QString::fromStdString(written->viewName)}},
            {QStringLiteral("substrate"), QString::fromStdString(t.substrate.id)},
            {QStringLiteral("device"), QString::fromStdString(t.device.name)},
            {QStringLiteral("strategy"), QString::fromStdString(toString(t.strategy))},
            {QStringLiteral("lut_size"), *lutSize},
            {QStringLiteral("validated"), true}}).toJson()));
    } else {
        err(QStringLiteral("%1: display sRGB, views 'Design' and '%2' (look %3, %4); validated by OpenColorIO\n")
                .arg(QString::fromStdString(written->configPath), QString::fromStdString(written->viewName),
                     QString::fromStdString(written->lookName), QFileInfo(QString::fromStdString(written->lutPath)).fileName()));
    }
    return 0;
}

int cmdGamut(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({QStringLiteral("substrate"), QStringLiteral("Library id or substrate file; repeat for several (default: white-silicone)."), QStringLiteral("NAME|FILE")});
    p.addOption({QStringLiteral("device"), QStringLiteral("Device JSON file (default: the reference device)."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("json"), QStringLiteral("Print the figures as JSON.")});
    p.addOption({QStringLiteral("plot"), QStringLiteral("Draw the gamuts (a*b* outline against sRGB, and a*b* slices) to a PNG."), QStringLiteral("FILE.png")});
    int code = 0;
    if (!parse(p, args, QStringLiteral("Samples the device's reachable colours on each substrate (liftoffs 0.5-2.4 mm in "
                                       "0.1 mm steps) and prints L*min, L*max, gamut volume, the white and the share of "
                                       "sRGB inside (method 5)."), code))
        return code;
    auto device = resolveDevice(p.value(QStringLiteral("device")).toStdString());
    if (!device)
        return fail(device.error());
    QStringList ids = p.values(QStringLiteral("substrate"));
    if (ids.isEmpty())
        ids << QStringLiteral("white-silicone");
    std::vector<Substrate> subs;
    for (const QString& id : ids) {
        auto s = resolveSubstrate(id.toStdString());
        if (!s)
            return fail(s.error());
        subs.push_back(*s);
    }
    std::vector<GamutDescriptor> gamuts(subs.size());
    Executor::shared().parallelFor(subs.size(), [&](std::size_t i) { gamuts[i] = GamutDescriptor::fromDevice(*device, subs[i]); });
    QJsonArray arr;
    if (!p.isSet(QStringLiteral("json")))
        out(QStringLiteral("substrate,L_min,L_max,volume,white_L,white_a,white_b,srgb_coverage,white_offset\n"));
    for (std::size_t i = 0; i < subs.size(); ++i) {
        const GamutDescriptor& g = gamuts[i];
        if (p.isSet(QStringLiteral("json"))) {
            arr.append(QJsonObject{{QStringLiteral("substrate"), QString::fromStdString(subs[i].id)},
                                   {QStringLiteral("L_min"), g.lightnessMin()},
                                   {QStringLiteral("L_max"), g.lightnessMax()},
                                   {QStringLiteral("volume"), g.volume()},
                                   {QStringLiteral("white"), QJsonObject{{QStringLiteral("L"), g.white().L}, {QStringLiteral("a"), g.white().a}, {QStringLiteral("b"), g.white().b}}},
                                   {QStringLiteral("srgb_coverage"), g.srgbCoverage()},
                                   {QStringLiteral("white_offset"), g.whiteOffset()}});
        } else {
            out(QStringLiteral("%1,%2,%3,%4,%5,%6,%7,%8,%9").arg(QString::fromStdString(subs[i].id), num(g.lightnessMin(), 2),
                    num(g.lightnessMax(), 2), num(g.volume(), 0), num(g.white().L, 2), num(g.white().a, 2),
                    num(g.white().b, 2), num(g.srgbCoverage(), 4), num(g.whiteOffset(), 3)) +
                QStringLiteral("\n"));
        }
    }
    if (p.isSet(QStringLiteral("json")))
        out(QString::fromUtf8(QJsonDocument(arr).toJson()));
    if (p.isSet(QStringLiteral("plot"))) {
        std::vector<ui::GamutPlotSeries> series;
        for (std::size_t i = 0; i < subs.size(); ++i)
            series.push_back({QString::fromStdString(subs[i].id), &gamuts[i], ui::seriesColour(int(i))});
        const QImage img = ui::renderGamutPlot(series, QSize(1200, 600));
        const QString path = p.value(QStringLiteral("plot"));
        QSaveFile file(path); // written to a temporary file, renamed on commit()
        if (!file.open(QIODevice::WriteOnly) || !img.save(&file, "PNG") || !file.commit())
            return fail(QStringLiteral("cannot write '%1': %2").arg(path, file.errorString()));
    }
    return 0;
}

int cmdMakeLibrary(const QStringList& args) {
    QCommandLineParser p;
    p.addPositionalArgument(QStringLiteral("DIR"), QStringLiteral("Folder to write devices/ and substrates/ into (the repository's resources/)."));
    int code = 0;
    if (!parse(p, args, QStringLiteral("Regenerates the reference device and the substrate library from first "
                                       "principles (the procedure behind the shipped resources/ files)."), code))
        return code;
    if (p.positionalArguments().size() != 1)
        return fail(QStringLiteral("make-library needs DIR"));
    const QDir dir(p.positionalArguments().front());
    if (!dir.mkpath(QStringLiteral("devices")) || !dir.mkpath(QStringLiteral("substrates")))
        return fail(QStringLiteral("cannot create folders in '%1'").arg(dir.path()));
    const ReferenceLibrary lib = buildReferenceLibrary();
    if (Status s = saveDeviceFile(dir.filePath(QStringLiteral("devices/reference-cmyk.json")).toStdString(), lib.device); !s)
        return fail(s.error());
    for (const Substrate& sub : lib.substrates)
        if (Status s = saveSubstrateFile(dir.filePath(QStringLiteral("substrates/%1.json").arg(QString::fromStdString(sub.id))).toStdString(), sub); !s)
            return fail(s.error());
    err(QStringLiteral("wrote 1 device and %1 substrates to %2\n").arg(lib.substrates.size()).arg(dir.path()));
    return 0;
}

const std::vector<Command>& commands() {
    static const std::vector<Command> cmds = {
        {"preview", "predicted appearance of a design on a skin (PNG/TIFF), --json statistics", cmdPreview},
        {"recolour", "key colours, the ones that will not show on a skin, and harmonious replacements (Eq. 9)", cmdRecolour},
        {"coverup", "plan a new design over an old tattoo (Eq. 10) against the rule of thumb", cmdCoverup},
        {"tryon", "the predicted tattoo on a photo of the client's skin, and the client proof (PDF)", cmdTryOn},
        {"age", "how the tattoo will look in years (spreading and fading of each ink) and the details at risk", cmdAge},
        {"icc", "the tattoo on a skin as an ICC output profile (CMYK / n-colour) for soft-proofing in Krita, Photoshop, GIMP", cmdIcc},
        {"ocio-config", "the tattoo on a skin as an OpenColorIO config (display sRGB, views Design and 'Tattoo on SKIN') for Krita, Blender", cmdOcioConfig},
        {"gamut", "gamut figures of a device on substrates (--json), --plot PNG", cmdGamut},
        {"ink-lab", "design a new ink for a skin (Eq. 11): the device with it, the gamut before and after", cmdInkLab},
        {"replicate", "reproduce a photographed skin region on a substrate: prediction, dE00 map, statistics, --job", cmdReplicate},
        {"substrates", "list the substrate library with each bare Lab", cmdSubstrates},
        {"colorimetry", "CGATS/.ti3 spectral measurements to CSV id,X,Y,Z,L,a,b", cmdColorimetry},
        {"delta-e", "CIEDE2000 for each row of a CSV of Lab pairs", cmdDeltaE},
        {"target", "a calibration target: layout picture and CGATS measurement template", cmdTarget},
        {"virtual-lab", "simulate tattooing and measuring the calibration targets (CGATS files)", cmdVirtualLab},
        {"calibrate", "fit a device from measured primaries (and ramps), with cross-validation", cmdCalibrate},
        {"fit-skin", "fit a skin substrate from its five measured patches (Eq. 6)", cmdFitSkin},
        {"gcode", "a design to a tattoo job: liftoff maps, toolpaths, GRBL G-code, time estimate", cmdGcode},
        {"send", "stream a job to a GRBL controller (--port), with ink pauses, Ctrl-C stop and resume; or frame it, run it in the air, or check it in $C mode", cmdSend},
        {"machine-profile", "print the default machine profile JSON (for gcode --profile)", cmdMachineProfile},
        {"probe-grid", "an opt-in surface probe program (G38.2) for a height map", cmdProbeGrid},
        {"project", "new DESIGN -o FILE.skinscreen, show FILE: studio projects on the command line", cmdProject},
        {"make-library", "regenerate the reference device and substrate library files", cmdMakeLibrary},
    };
    return cmds;
}

QString usage() {
    QString s = QStringLiteral("Usage: skinscreen COMMAND [options]\n\n"
                               "Skin-Screen Studio's command line: everything the studio computes, headless.\n\n"
                               "Commands:\n");
    for (const Command& c : commands())
        s += QStringLiteral("  %1 %2\n").arg(QLatin1String(c.name), -14).arg(QLatin1String(c.summary));
    s += QStringLiteral("\nRun 'skinscreen COMMAND --help' for a command's options.\n"
                        "Errors go to stderr; the exit code is 0 on success, 1 on failure, 2 on a usage error.\n");
    return s;
}

} // namespace

int runCli(const QStringList& arguments) {
    if (arguments.size() < 2 || arguments[1] == QLatin1String("--help") || arguments[1] == QLatin1String("-h") ||
        arguments[1] == QLatin1String("help")) {
        out(usage());
        return arguments.size() < 2 ? 2 : 0;
    }
    if (arguments[1] == QLatin1String("--version") || arguments[1] == QLatin1String("-v")) {
        out(QStringLiteral("skinscreen %1\n").arg(QCoreApplication::applicationVersion()));
        return 0;
    }
    for (const Command& c : commands())
        if (arguments[1] == QLatin1String(c.name)) {
            QStringList sub = arguments.mid(1);
            sub[0] = QStringLiteral("skinscreen ") + sub[0];
            return c.run(sub);
        }
    err(QStringLiteral("skinscreen: unknown command '%1'\n\n").arg(arguments[1]) + usage());
    return 2;
}

} // namespace skinscreen::app
