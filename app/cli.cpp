#include "cli.h"

#include <designloader.h>
#include <previewtask.h>

#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/io/cgats.h>
#include <skinscreen/io/csv.h>
#include <skinscreen/io/materialio.h>
#include <skinscreen/library/library.h>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QThread>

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

void out(const QString& s) {
    std::fputs(s.toUtf8().constData(), stdout);
}
void err(const QString& s) {
    std::fputs(s.toUtf8().constData(), stderr);
}
int fail(const QString& message) {
    err(QStringLiteral("skinscreen: %1\n").arg(message));
    return 1;
}
int fail(const Error& e) { return fail(QString::fromStdString(e.message)); }

// Parses a subcommand's options; prints help on --help. Returns false to exit with `code`.
bool parse(QCommandLineParser& p, const QStringList& args, const QString& description, int& code) {
    p.setApplicationDescription(description);
    p.addHelpOption();
    if (!p.parse(args)) {
        err(QStringLiteral("skinscreen: %1\nRun '%2 --help' for usage.\n").arg(p.errorText(), args.value(0)));
        code = 2;
        return false;
    }
    if (p.isSet(QStringLiteral("help"))) {
        out(p.helpText());
        code = 0;
        return false;
    }
    return true;
}

QString num(double v, int prec = 4) { return QString::number(v, 'f', prec); }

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
    auto text = readTextFile(path);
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
    p.addPositionalArgument(QStringLiteral("IN"), QStringLiteral("Design image (PNG, JPEG, TIFF, PSD, EXR, SVG)."));
    p.addOption({{QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("Predicted image to write (.png, .tif)."), QStringLiteral("OUT")});
    p.addOption({QStringLiteral("substrate"), QStringLiteral("Library id (see 'skinscreen substrates') or substrate JSON file. Default: %1.").arg(QLatin1String(kDefaultSubstrateId)), QStringLiteral("NAME|FILE"), QLatin1String(kDefaultSubstrateId)});
    p.addOption({QStringLiteral("device"), QStringLiteral("Device JSON file (default: the reference device)."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("bits"), QStringLiteral("Bits per channel of OUT: 8 (default) or 16."), QStringLiteral("N"), QStringLiteral("8")});
    p.addOption({QStringLiteral("json"), QStringLiteral("Print summary statistics as JSON on stdout.")});
    int code = 0;
    if (!parse(p, args, QStringLiteral("Writes the predicted appearance of a design on a substrate: every pixel "
                                       "separated into inks (Eq. 8) and predicted again (Eq. 1-3)."), code))
        return code;
    if (p.positionalArguments().size() != 1)
        return fail(QStringLiteral("preview needs exactly one input image"));
    if (!p.isSet(QStringLiteral("output")))
        return fail(QStringLiteral("preview needs -o OUT"));
    bool okBits = false;
    const int bits = p.value(QStringLiteral("bits")).toInt(&okBits);
    if (!okBits || (bits != 8 && bits != 16))
        return fail(QStringLiteral("--bits must be 8 or 16"));
    auto device = resolveDevice(p.value(QStringLiteral("device")).toStdString());
    if (!device)
        return fail(device.error());
    auto substrate = resolveSubstrate(p.value(QStringLiteral("substrate")).toStdString());
    if (!substrate)
        return fail(substrate.error());
    const QString in = p.positionalArguments().front();
    ImageInfo info;
    auto design = ui::loadDesign(in, &info);
    if (!design)
        return fail(design.error());
    auto ctx = ui::PreviewContext::create(*device, *substrate);
    auto job = ui::startPreview(ctx, std::make_shared<const Image>(std::move(design).value()));
    job.future.waitForFinished();
    const PreviewStats stats = job.future.result();
    const QString outPath = p.value(QStringLiteral("output"));
    if (Status s = saveImage(outPath.toStdString(), *job.output, bits); !s)
        return fail(s.error());
    if (p.isSet(QStringLiteral("json"))) {
        QJsonObject o{{QStringLiteral("input"), in},
                      {QStringLiteral("output"), outPath},
                      {QStringLiteral("substrate"), QString::fromStdString(substrate->id)},
                      {QStringLiteral("device"), QString::fromStdString(device->name)},
                      {QStringLiteral("width"), job.output->width},
                      {QStringLiteral("height"), job.output->height},
                      {QStringLiteral("ink_pixels"), static_cast<double>(stats.pixels)},
                      {QStringLiteral("distinct_colours"), static_cast<double>(stats.solves)},
                      {QStringLiteral("mean_delta_e00"), stats.meanDeltaE00()},
                      {QStringLiteral("std_delta_e00"), stats.stdDeltaE00()},
                      {QStringLiteral("max_delta_e00"), stats.maxDeltaE00},
                      {QStringLiteral("colour_note"), QString::fromStdString(info.colourNote)}};
        out(QString::fromUtf8(QJsonDocument(o).toJson()));
    } else {
        err(QStringLiteral("%1 → %2 on %3: mean ΔE00 %4, max %5\n")
                .arg(in, outPath, QString::fromStdString(substrate->id), num(stats.meanDeltaE00(), 2),
                     num(stats.maxDeltaE00, 2)));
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
        {"substrates", "list the substrate library with each bare Lab", cmdSubstrates},
        {"colorimetry", "CGATS/.ti3 spectral measurements to CSV id,X,Y,Z,L,a,b", cmdColorimetry},
        {"delta-e", "CIEDE2000 for each row of a CSV of Lab pairs", cmdDeltaE},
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
