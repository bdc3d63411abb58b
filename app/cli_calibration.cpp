// The calibration commands: target, virtual-lab, calibrate, fit-skin (issue: method §3, §4, §6).

#include "clisupport.h"

#include <calibrationplots.h>

#include <skinscreen/calibration/fit.h>
#include <skinscreen/calibration/virtuallab.h>
#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/io/files.h>
#include <skinscreen/io/materialio.h>
#include <skinscreen/library/library.h>

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <csignal>

namespace skinscreen::app {
namespace {

// Ctrl-C cancels the fit: RunControl::cancel() is one store to a lock-free atomic, safe in a
// signal handler.
RunControl g_run;
extern "C" void onInterrupt(int) { g_run.cancel(); }

QString q(const std::string& s) { return QString::fromStdString(s); }

QJsonObject statsJson(const ErrorStats& s) {
    return {{QStringLiteral("mean"), s.mean}, {QStringLiteral("std"), s.std}, {QStringLiteral("max"), s.max},
            {QStringLiteral("count"), double(s.count)}};
}

QJsonArray patchesJson(const std::vector<PatchError>& errors) {
    QJsonArray a;
    for (const PatchError& e : errors)
        a.append(QJsonObject{{QStringLiteral("id"), q(e.id)}, {QStringLiteral("label"), q(e.label)},
                             {QStringLiteral("dE00"), e.deltaE00},
                             {QStringLiteral("measured"), QJsonArray{e.measured.L, e.measured.a, e.measured.b}},
                             {QStringLiteral("predicted"), QJsonArray{e.predicted.L, e.predicted.a, e.predicted.b}}});
    return a;
}

QString statsLine(const QString& what, const ErrorStats& s) {
    return QStringLiteral("%1: mean %2, std %3, max %4 dE00 over %5 patches (D65, 2 deg)\n")
        .arg(what, num(s.mean, 2), num(s.std, 2), num(s.max, 2))
        .arg(s.count);
}

Status writeText(const QString& path, const std::string& text) { return writeFileAtomically(path.toStdString(), text); }

Status writeImage(const QString& path, const QImage& img) {
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly) || !img.save(&f, "PNG") || !f.commit())
        return makeError(ErrorCode::IoError, "cannot write '" + path.toStdString() + "': " + f.errorString().toStdString());
    return {};
}

// Reads a measurement file and matches it to a target; the error names the file.
Result<MatchedMeasurements> load(const QString& path, const CalibrationTarget& target,
                                 std::vector<std::unique_ptr<SpectralMeasurements>>& keep) {
    auto m = loadSpectralMeasurements(path.toStdString());
    if (!m)
        return m.error();
    keep.push_back(std::make_unique<SpectralMeasurements>(std::move(*m)));
    return matchMeasurements(target, *keep.back(), path.toStdString());
}

CalibrationOptions cliOptions(bool quiet) {
    CalibrationOptions o;
    o.threads = 2;
    if (!quiet)
        g_run = RunControl([last = -1](double x, const Message& what) mutable {
            const int pct = int(x * 100);
            if (pct / 5 != last / 5) {
                err(QStringLiteral("\r%1 %  %2").arg(pct, 3).arg(q(what.english()).left(70), -70));
                last = pct;
            }
        });
    else
        g_run = RunControl();
    o.run = g_run;
    return o;
}

void addPriorOption(QCommandLineParser& p) {
    p.addOption({QStringLiteral("prior"), QStringLiteral("Device JSON whose liftoff models place the coverage levels (default: the reference device)."), QStringLiteral("FILE")});
}

} // namespace

int cmdTarget(const QStringList& args) {
    QCommandLineParser p;
    p.addPositionalArgument(QStringLiteral("KIND"), QStringLiteral("primaries, ramps or skin."));
    p.addOption({{QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("Folder for KIND-template.txt and KIND-layout.png."), QStringLiteral("DIR")});
    addPriorOption(p);
    p.addOption({QStringLiteral("patch-mm"), QStringLiteral("Patch size (default 6)."), QStringLiteral("MM"), QStringLiteral("6")});
    p.addOption({QStringLiteral("gap-mm"), QStringLiteral("Gap between patches (default 2)."), QStringLiteral("MM"), QStringLiteral("2")});
    int code = 0;
    if (!parse(p, args, QStringLiteral("Writes a calibration target: its layout on the bed as a picture and a CGATS "
                                       "measurement template with one SAMPLE_ID per patch (method 3, 4, 6)."), code))
        return code;
    if (p.positionalArguments().size() != 1 || !p.isSet(QStringLiteral("output")))
        return fail(QStringLiteral("target needs KIND and -o DIR"));
    const auto kind = parseTargetKind(p.positionalArguments().front().toStdString());
    if (!kind)
        return fail(QStringLiteral("unknown target '%1': use primaries, ramps or skin").arg(p.positionalArguments().front()));
    auto prior = resolveDevice(p.value(QStringLiteral("prior")).toStdString());
    if (!prior)
        return fail(prior.error());
    TargetLayoutOptions layout;
    bool ok1 = false, ok2 = false;
    layout.patchMm = p.value(QStringLiteral("patch-mm")).toDouble(&ok1);
    layout.gapMm = p.value(QStringLiteral("gap-mm")).toDouble(&ok2);
    if (!ok1 || !ok2)
        return fail(QStringLiteral("--patch-mm and --gap-mm take numbers"));
    auto t = makeTarget(*kind, *prior, layout);
    if (!t)
        return fail(t.error());
    const QDir dir(p.value(QStringLiteral("output")));
    if (!dir.mkpath(QStringLiteral(".")))
        return fail(QStringLiteral("cannot create '%1'").arg(dir.path()));
    const QString name = q(toString(*kind));
    if (Status s = writeText(dir.filePath(name + QStringLiteral("-template.txt")), measurementTemplate(*t)); !s)
        return fail(s.error());
    if (Status s = writeImage(dir.filePath(name + QStringLiteral("-layout.png")), ui::renderTargetPicture(*t, *prior)); !s)
        return fail(s.error());
    out(QStringLiteral("%1 target: %2 patches of %3 mm, %4 x %5 mm on the bed; wrote %6-template.txt and %6-layout.png\n")
            .arg(name).arg(t->patches.size()).arg(layout.patchMm).arg(t->widthMm(), 0, 'f', 0).arg(t->heightMm(), 0, 'f', 0).arg(name));
    return 0;
}

int cmdVirtualLab(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({{QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("Folder for the measurement files."), QStringLiteral("DIR")});
    p.addOption({QStringLiteral("noise"), QStringLiteral("realistic (default) or none."), QStringLiteral("MODE"), QStringLiteral("realistic")});
    p.addOption({QStringLiteral("seed"), QStringLiteral("Random seed (default 1)."), QStringLiteral("N"), QStringLiteral("1")});
    p.addOption({QStringLiteral("depth-offset-um"), QStringLiteral("Systematic needle depth offset, positive = deeper (default 0)."), QStringLiteral("UM"), QStringLiteral("0")});
    p.addOption({QStringLiteral("skin"), QStringLiteral("Also tattoo the skin target on this library skin; repeatable (default monk-05)."), QStringLiteral("ID")});
    addPriorOption(p);
    p.addOption({QStringLiteral("json"), QStringLiteral("Print the noise floor as JSON.")});
    int code = 0;
    if (!parse(p, args, QStringLiteral("Simulates tattooing the calibration targets with the virtual lab's machine and "
                                       "measuring them (spectrometer noise, needle-depth variance, optional depth "
                                       "offset). Writes CGATS files as a spectrometer exports them, and the lab's "
                                       "true device for comparison."), code))
        return code;
    if (!p.isSet(QStringLiteral("output")))
        return fail(QStringLiteral("virtual-lab needs -o DIR"));
    auto prior = resolveDevice(p.value(QStringLiteral("prior")).toStdString());
    if (!prior)
        return fail(prior.error());
    VirtualLabOptions o;
    const QString noise = p.value(QStringLiteral("noise"));
    if (noise == QLatin1String("none"))
        o = VirtualLabOptions::noiseFree();
    else if (noise != QLatin1String("realistic"))
        return fail(QStringLiteral("--noise takes realistic or none"));
    bool ok = false;
    o.seed = p.value(QStringLiteral("seed")).toULongLong(&ok);
    if (!ok)
        return fail(QStringLiteral("--seed takes a non-negative integer"));
    const double offsetUm = p.value(QStringLiteral("depth-offset-um")).toDouble(&ok);
    if (!ok || std::abs(offsetUm) > 1000)
        return fail(QStringLiteral("--depth-offset-um takes a number of micrometres within +-1000"));
    o.depthOffsetMm = offsetUm / 1000.0;
    QStringList skins = p.values(QStringLiteral("skin"));
    if (skins.isEmpty())
        skins << QStringLiteral("monk-05");
    const QDir dir(p.value(QStringLiteral("output")));
    if (!dir.mkpath(QStringLiteral(".")))
        return fail(QStringLiteral("cannot create '%1'").arg(dir.path()));
    const Device truth = virtualLabDevice();
    const Colorimeter cm;
    QJsonObject report;
    auto run = [&](TargetKind kind, const Substrate& on, const QString& file) -> Status {
        auto t = makeTarget(kind, *prior);
        if (!t)
            return t.error();
        const auto m = simulateMeasurements(*t, truth, on, o);
        const auto ideal = idealMeasurements(*t, truth, on);
        double floor = 0;
        for (std::size_t i = 0; i < m.samples.size(); ++i)
            floor += deltaE2000(cm.lab(m.samples[i].reflectance), cm.lab(ideal.samples[i].reflectance)) / m.samples.size();
        report.insert(file, floor);
        if (!p.isSet(QStringLiteral("json")))
            out(QStringLiteral("%1: %2 patches, noise floor %3 dE00 (measured vs. noise-free)\n").arg(file).arg(m.samples.size()).arg(num(floor, 2)));
        return writeText(dir.filePath(file), measurementsToCgats(*t, m, "virtual lab, " + toString(kind) + " on " + on.id));
    };
    if (Status s = run(TargetKind::Primaries, truth.base, QStringLiteral("primaries.txt")); !s)
        return fail(s.error());
    if (Status s = run(TargetKind::Ramps, truth.base, QStringLiteral("ramps.txt")); !s)
        return fail(s.error());
    for (const QString& id : skins) {
        auto sub = resolveSubstrate(id.toStdString());
        if (!sub)
            return fail(sub.error());
        if (Status s = run(TargetKind::Skin, *sub, QStringLiteral("skin-%1.txt").arg(id)); !s)
            return fail(s.error());
    }
    if (Status s = saveDeviceFile(dir.filePath(QStringLiteral("truth-device.json")).toStdString(), truth); !s)
        return fail(s.error());
    if (p.isSet(QStringLiteral("json")))
        out(QString::fromUtf8(QJsonDocument(QJsonObject{{QStringLiteral("noise_floor_dE00"), report}}).toJson()));
    return 0;
}

int cmdCalibrate(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({QStringLiteral("primaries"), QStringLiteral("Measurements of the primaries target (CGATS, .ti3 or CSV)."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("ramps"), QStringLiteral("Measurements of the ramps target (optional: without it the liftoff models go through the four coverage levels)."), QStringLiteral("FILE")});
    p.addOption({{QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("Device JSON to write (only when the fit succeeds)."), QStringLiteral("FILE")});
    addPriorOption(p);
    p.addOption({QStringLiteral("folds"), QStringLiteral("Cross-validation folds, 0 to skip (default 5)."), QStringLiteral("K"), QStringLiteral("5")});
    p.addOption({QStringLiteral("name"), QStringLiteral("Name of the new device."), QStringLiteral("NAME"), QStringLiteral("Calibrated device")});
    p.addOption({QStringLiteral("report"), QStringLiteral("Also write review pictures (spectra, swatches, histogram) with this file prefix."), QStringLiteral("PREFIX")});
    p.addOption({QStringLiteral("json"), QStringLiteral("Print the statistics and per-patch errors as JSON.")});
    int code = 0;
    if (!parse(p, args, QStringLiteral("Fits K and S of the inks and the base sheet and the per-level concentrations "
                                       "(method Eq. 4, Ceres), cross-validates it, and fits the liftoff models from "
                                       "the ramps (Eq. 5). Ctrl-C cancels; nothing is written unless the fit succeeds."), code))
        return code;
    if (!p.isSet(QStringLiteral("primaries")) || !p.isSet(QStringLiteral("output")))
        return fail(QStringLiteral("calibrate needs --primaries FILE and -o device.json"));
    auto prior = resolveDevice(p.value(QStringLiteral("prior")).toStdString());
    if (!prior)
        return fail(prior.error());
    bool ok = false;
    const int folds = p.value(QStringLiteral("folds")).toInt(&ok);
    if (!ok || folds < 0 || folds == 1 || folds > 20)
        return fail(QStringLiteral("--folds takes 0 or 2-20"));
    const std::string primariesPath = p.value(QStringLiteral("primaries")).toStdString();
    auto pm = loadSpectralMeasurements(primariesPath);
    if (!pm)
        return fail(pm.error());
    std::optional<SpectralMeasurements> rm;
    const std::string rampsPath = p.value(QStringLiteral("ramps")).toStdString();
    if (p.isSet(QStringLiteral("ramps"))) {
        auto r = loadSpectralMeasurements(rampsPath);
        if (!r)
            return fail(r.error());
        rm = std::move(r).value();
    }
    const bool json = p.isSet(QStringLiteral("json"));
    g_run = RunControl();
    auto previous = std::signal(SIGINT, onInterrupt);
    const NamedMeasurements primaries{&*pm, primariesPath}, ramps{rm ? &*rm : nullptr, rampsPath};
    auto cal = calibrateDeviceFromMeasurements(primaries, rm ? &ramps : nullptr, *prior, folds, cliOptions(json));
    std::signal(SIGINT, previous);
    if (!json)
        err(QStringLiteral("\n"));
    if (!cal)
        return fail(cal.error());
    cal->device.name = p.value(QStringLiteral("name")).toStdString();
    if (Status s = saveDeviceFile(p.value(QStringLiteral("output")).toStdString(), cal->device); !s)
        return fail(s.error());
    const ErrorStats train = ErrorStats::of(cal->primaries.training);
    if (json) {
        QJsonObject o{{QStringLiteral("device"), p.value(QStringLiteral("output"))},
                      {QStringLiteral("training"), statsJson(train)},
                      {QStringLiteral("training_patches"), patchesJson(cal->primaries.training)}};
        if (cal->crossValidation) {
            o.insert(QStringLiteral("cross_validation"), statsJson(cal->crossValidation->stats));
            o.insert(QStringLiteral("folds"), cal->crossValidation->folds);
            o.insert(QStringLiteral("held_out_patches"), patchesJson(cal->crossValidation->heldOut));
        }
        QJsonArray inks;
        for (const Ink& ink : cal->device.inks)
            inks.append(QJsonObject{{QStringLiteral("id"), q(ink.id)}, {QStringLiteral("slope_per_mm"), ink.liftoff.slopePerMm},
                                    {QStringLiteral("intercept"), ink.liftoff.intercept},
                                    {QStringLiteral("max_concentration"), ink.liftoff.maxConcentration}});
        o.insert(QStringLiteral("liftoff_models"), inks);
        if (cal->ramps) {
            o.insert(QStringLiteral("ramps"), statsJson(ErrorStats::of(cal->ramps->errors)));
            o.insert(QStringLiteral("ramp_patches"), patchesJson(cal->ramps->errors));
        }
        out(QString::fromUtf8(QJsonDocument(o).toJson()));
    } else {
        out(statsLine(QStringLiteral("fit (Eq. 4)"), train));
        if (cal->crossValidation)
            out(statsLine(QStringLiteral("%1-fold cross-validation").arg(cal->crossValidation->folds), cal->crossValidation->stats));
        if (cal->ramps)
            out(statsLine(QStringLiteral("ramps against the liftoff model (Eq. 5)"), ErrorStats::of(cal->ramps->errors)));
        for (const Ink& ink : cal->device.inks)
            out(QStringLiteral("ink %1: c(l) = clamp(%2 %3 l, 0, %4)\n").arg(q(ink.id), num(ink.liftoff.intercept, 4),
                    num(ink.liftoff.slopePerMm, 4), num(ink.liftoff.maxConcentration, 4)));
        out(QStringLiteral("wrote %1\n").arg(p.value(QStringLiteral("output"))));
    }
    if (p.isSet(QStringLiteral("report"))) {
        const QString pre = p.value(QStringLiteral("report"));
        const auto& shown = cal->crossValidation ? cal->crossValidation->heldOut : cal->primaries.training;
        for (auto [file, img] : {std::pair{pre + QStringLiteral("-spectra.png"), ui::renderSpectraPlot(cal->device, {900, 360})},
                                 std::pair{pre + QStringLiteral("-swatches.png"), ui::renderSwatches(shown, {900, 600})},
                                 std::pair{pre + QStringLiteral("-histogram.png"), ui::renderErrorHistogram(shown, {600, 300})}})
            if (Status s = writeImage(file, img); !s)
                return fail(s.error());
    }
    return 0;
}

int cmdFitSkin(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({QStringLiteral("measurements"), QStringLiteral("Measurements of the skin target (bare sheet plus each ink at its strongest)."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("device"), QStringLiteral("The calibrated device whose inks are held fixed (default: the reference device)."), QStringLiteral("FILE")});
    addPriorOption(p);
    p.addOption({QStringLiteral("id"), QStringLiteral("Library id of the new skin, e.g. client-0412."), QStringLiteral("ID")});
    p.addOption({QStringLiteral("name"), QStringLiteral("Display name (default: the id)."), QStringLiteral("NAME")});
    p.addOption({{QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("Substrate JSON to write."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("json"), QStringLiteral("Print the statistics as JSON.")});
    int code = 0;
    if (!parse(p, args, QStringLiteral("Fits a skin substrate's K and S from its five measured patches with the inks "
                                       "fixed (method Eq. 6)."), code))
        return code;
    if (!p.isSet(QStringLiteral("measurements")) || !p.isSet(QStringLiteral("id")) || !p.isSet(QStringLiteral("output")))
        return fail(QStringLiteral("fit-skin needs --measurements FILE, --id ID and -o skin.json"));
    auto device = resolveDevice(p.value(QStringLiteral("device")).toStdString());
    if (!device)
        return fail(device.error());
    auto prior = p.isSet(QStringLiteral("prior")) ? resolveDevice(p.value(QStringLiteral("prior")).toStdString())
                                                  : Result<Device>(*device);
    if (!prior)
        return fail(prior.error());
    auto t = skinTarget(*prior);
    if (!t)
        return fail(t.error());
    std::vector<std::unique_ptr<SpectralMeasurements>> keep;
    auto m = load(p.value(QStringLiteral("measurements")), *t, keep);
    if (!m)
        return fail(m.error());
    const QString id = p.value(QStringLiteral("id"));
    auto fit = fitSkin(*m, *device, id.toStdString(), p.value(QStringLiteral("name")).isEmpty() ? id.toStdString()
                                                                                             : p.value(QStringLiteral("name")).toStdString(),
                       cliOptions(true));
    if (!fit)
        return fail(fit.error());
    if (Status s = saveSubstrateFile(p.value(QStringLiteral("output")).toStdString(), fit->substrate); !s)
        return fail(s.error());
    if (p.isSet(QStringLiteral("json"))) {
        out(QString::fromUtf8(QJsonDocument(QJsonObject{{QStringLiteral("substrate"), p.value(QStringLiteral("output"))},
                                                        {QStringLiteral("fit"), statsJson(fit->stats)},
                                                        {QStringLiteral("patches"), patchesJson(fit->errors)}})
                                  .toJson()));
    } else {
        out(statsLine(QStringLiteral("skin fit (Eq. 6)"), fit->stats));
        out(QStringLiteral("wrote %1\n").arg(p.value(QStringLiteral("output"))));
    }
    return 0;
}

} // namespace skinscreen::app
