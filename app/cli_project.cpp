// The project command (project new, project show) and the loader every design-taking command
// uses, so that a project works wherever a design does.

#include "clisupport.h"

#include <designloader.h>

#include <skinscreen/colormanagement/ocio.h>
#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/fabrication/job.h>
#include <skinscreen/io/files.h>
#include <skinscreen/km/mixing.h>
#include <skinscreen/library/library.h>
#include <skinscreen/recolour/recolour.h>

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace skinscreen::app {

void addColourSpaceOptions(QCommandLineParser& p) {
    p.addOption({QStringLiteral("ocio-config"), QStringLiteral("OpenColorIO config that --input-space is in (default: $OCIO when set, else the built-in config: sRGB, Linear Rec.709, Display P3, ACEScg, ACES2065-1)."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("input-space"), QStringLiteral("Read the design's pixels as this colour space of the OCIO config (EXR and 16-bit TIFF from a colour-managed pipeline) and convert them to sRGB. Default: the file's embedded profile, else sRGB (float data: Linear Rec.709)."), QStringLiteral("NAME")});
}

Result<ImageLoadOptions> colourSpaceOptions(const QCommandLineParser& p) {
    ImageLoadOptions o;
    const bool hasConfig = p.isSet(QStringLiteral("ocio-config"));
    if (!p.isSet(QStringLiteral("input-space"))) {
        if (hasConfig)
            return makeError(ErrorCode::InvalidArgument, Message("--ocio-config needs --input-space NAME (the colour space the design is in)"));
        return o;
    }
    o.inputColourSpace = p.value(QStringLiteral("input-space")).toStdString();
    std::optional<OcioConfig> config;
    if (hasConfig) {
        auto c = OcioConfig::fromFile(p.value(QStringLiteral("ocio-config")).toStdString());
        if (!c) return c.error();
        config = *c;
    } else if (!OcioConfig::environmentPath().empty()) {
        auto c = OcioConfig::fromEnvironment();
        if (!c) return c.error();
        config = *c;
    }
    const OcioConfig& use = config ? *config : OcioConfig::builtin();
    if (!use.hasSpace(o.inputColourSpace)) {
        std::string list;
        for (const std::string& s : use.inputSpaces()) list += (list.empty() ? "" : ", ") + s;
        return makeError(ErrorCode::InvalidArgument,
                         Message("--input-space '" + o.inputColourSpace + "' is not a colour space of " +
                                 (use.isBuiltin() ? std::string("the built-in config") : "'" + use.path() + "'") + " (it has: " + list + ")"));
    }
    if (config) o.ocio = std::make_shared<const OcioConfig>(*config);
    return o;
}

Result<DesignInput> loadDesignInput(const QString& in, const ImageLoadOptions& colour) {
    DesignInput d;
    d.source = in;
    if (ui::isProjectFile(in)) {
        auto project = loadProjectFile(in.toStdString());
        if (!project) return project.error();
        if (!colour.inputColourSpace.empty()) {
            project->design.inputColourSpace = colour.inputColourSpace;
            project->design.ocioConfig = colour.ocio ? colour.ocio->path() : std::string();
        }
        auto design = ui::loadProjectDesign(*project, in, &d.info, &d.warning);
        if (!design) return design.error();
        d.design = std::move(design).value();
        // The project's recoloured keys: what the studio previews and tattoos.
        if (!project->colourEdits.empty()) {
            std::vector<std::string> unmatched;
            auto recoloured = applyColourEdits(std::make_shared<const Image>(std::move(d.design)), project->colourEdits, &unmatched);
            if (!recoloured) return recoloured.error();
            d.design = std::move(recoloured).value();
            for (const std::string& u : unmatched)
                err(QStringLiteral("skinscreen: warning: the project recolours %1, which is no key colour of its design any more\n")
                        .arg(QString::fromStdString(u)));
        }
        if (!project->design.path.empty()) d.source = QString::fromStdString(project->design.path);
        d.project = std::move(project).value();
        if (!d.warning.isEmpty()) err(QStringLiteral("skinscreen: warning: %1\n").arg(d.warning));
        return d;
    }
    auto design = ui::loadDesign(in, &d.info, colour);
    if (!design) return design.error();
    d.design = std::move(design).value();
    return d;
}

Result<Substrate> substrateFor(const QCommandLineParser& p, const DesignInput& in) {
    if (in.project && !p.isSet(QStringLiteral("substrate"))) return *in.project->substrate();
    const std::string id = p.value(QStringLiteral("substrate")).toStdString();
    if (in.project)
        for (const Substrate& s : in.project->userSubstrates)
            if (s.id == id) return s;
    return resolveSubstrate(id);
}

Result<Device> deviceFor(const QCommandLineParser& p, const DesignInput& in) {
    if (in.project && !p.isSet(QStringLiteral("device"))) return in.project->device;
    return resolveDevice(p.value(QStringLiteral("device")).toStdString());
}

std::optional<MappingStrategy> strategyFor(const QCommandLineParser& p, const DesignInput& in) {
    if (in.project && !p.isSet(QStringLiteral("strategy"))) return in.project->strategy;
    return parseMappingStrategy(p.value(QStringLiteral("strategy")).toStdString());
}

std::optional<int> lutSizeFor(const QCommandLineParser& p, const DesignInput& in) {
    if (in.project && !p.isSet(QStringLiteral("lut-size"))) return in.project->lutSize;
    return lutSizeOption(p);
}

namespace {

std::optional<double> numberOption(const QCommandLineParser& p, const QString& name) {
    bool ok = false;
    const double v = p.value(name).toDouble(&ok); // QString::toDouble is always the C locale
    if (!ok || !std::isfinite(v)) return std::nullopt;
    return v;
}

int projectNew(const QStringList& args) {
    QCommandLineParser p;
    p.addPositionalArgument(QStringLiteral("DESIGN"), QStringLiteral("The design (PNG, JPEG, TIFF, PSD, EXR, SVG)."));
    p.addOption({{QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("The project file to write (.skinscreen)."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("substrate"), QStringLiteral("Skin: library id, or a substrate file (stored in the project). Default %1.").arg(QLatin1String(kDefaultSubstrateId)), QStringLiteral("ID|FILE"), QLatin1String(kDefaultSubstrateId)});
    p.addOption({QStringLiteral("strategy"), QStringLiteral("Gamut mapping: direct (default), adapted, morph, sgck, hpminde or none."), QStringLiteral("NAME"), QStringLiteral("direct")});
    p.addOption({QStringLiteral("device"), QStringLiteral("Device JSON (stored in the project; default: the reference device)."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("width-mm"), QStringLiteral("Physical width of the tattoo (default 50)."), QStringLiteral("MM"), QStringLiteral("50")});
    p.addOption({QStringLiteral("x-mm"), QStringLiteral("Left edge on the bed (default 10)."), QStringLiteral("MM"), QStringLiteral("10")});
    p.addOption({QStringLiteral("y-mm"), QStringLiteral("Top edge on the bed (default 10)."), QStringLiteral("MM"), QStringLiteral("10")});
    p.addOption({QStringLiteral("lut-size"), QStringLiteral("Preview LUT grid: 33 (default) or 65."), QStringLiteral("N"), QStringLiteral("33")});
    p.addOption({QStringLiteral("profile"), QStringLiteral("Machine profile JSON (default: the studio's)."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("link"), QStringLiteral("Link the design (its path and SHA-1) instead of embedding it.")});
    int code = 0;
    if (!parse(p, args, QStringLiteral("Writes a new project: the design (embedded, or linked with --link), the skin, "
                                       "device, strategy, LUT size, placement and machine profile."), code))
        return code;
    if (p.positionalArguments().size() != 1 || !p.isSet(QStringLiteral("output")))
        return fail(QStringLiteral("project new needs DESIGN and -o FILE.skinscreen"));
    const QString in = p.positionalArguments().front();
    auto design = ui::loadDesign(in); // refuse what the studio could not open
    if (!design) return fail(design.error());
    auto bytes = readTextFile(in.toStdString(), std::size_t(64) << 20);
    if (!bytes) return fail(bytes.error());
    Project project = newProject(QFileInfo(in).fileName().toStdString(), QFileInfo(in).absoluteFilePath().toStdString(),
                                 std::move(bytes).value());
    if (p.isSet(QStringLiteral("link"))) {
        project.design.storage = ProjectDesign::Storage::Linked;
        project.design.bytes.clear();
    }
    auto substrate = resolveSubstrate(p.value(QStringLiteral("substrate")).toStdString());
    if (!substrate) return fail(substrate.error());
    if (!findSubstrate(substrate->id)) project.userSubstrates.push_back(*substrate);
    project.substrateId = substrate->id;
    const auto strategy = parseMappingStrategy(p.value(QStringLiteral("strategy")).toStdString());
    if (!strategy) return fail(QStringLiteral("unknown --strategy '%1' (use direct, adapted, morph, sgck, hpminde or none)").arg(p.value(QStringLiteral("strategy"))));
    project.strategy = *strategy;
    auto device = resolveDevice(p.value(QStringLiteral("device")).toStdString());
    if (!device) return fail(device.error());
    project.device = *device;
    const auto lut = lutSizeOption(p);
    if (!lut) return 1;
    if (*lut != 33 && *lut != 65) return fail(QStringLiteral("a project's --lut-size is 33 or 65"));
    project.lutSize = *lut;
    const auto w = numberOption(p, QStringLiteral("width-mm")), x = numberOption(p, QStringLiteral("x-mm")),
               y = numberOption(p, QStringLiteral("y-mm"));
    if (!w || !x || !y || *w <= 0) return fail(QStringLiteral("--width-mm (> 0), --x-mm and --y-mm take numbers of mm"));
    project.placement = {*w, *x, *y};
    if (p.isSet(QStringLiteral("profile"))) {
        auto prof = loadMachineProfileFile(p.value(QStringLiteral("profile")).toStdString());
        if (!prof) return fail(prof.error());
        project.profile = *prof;
    }
    const QString outPath = p.value(QStringLiteral("output"));
    if (Status s = saveProjectFile(outPath.toStdString(), project); !s) return fail(s.error());
    err(QStringLiteral("wrote %1 (%2 design %3, %4, %5)\n")
            .arg(outPath, QString::fromStdString(toString(project.design.storage)), QFileInfo(in).fileName(),
                 QString::fromStdString(project.substrateId), QString::fromStdString(toString(project.strategy))));
    return 0;
}

int projectShow(const QStringList& args) {
    QCommandLineParser p;
    p.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("A project (.skinscreen)."));
    p.addOption({QStringLiteral("json"), QStringLiteral("Print JSON.")});
    int code = 0;
    if (!parse(p, args, QStringLiteral("Prints what a project holds: its design, skin, device, strategy, placement and "
                                       "machine profile."), code))
        return code;
    if (p.positionalArguments().size() != 1) return fail(QStringLiteral("project show needs FILE"));
    const QString path = p.positionalArguments().front();
    auto project = loadProjectFile(path.toStdString());
    if (!project) return fail(project.error());
    QString warning;
    auto design = ui::loadProjectDesign(*project, path, nullptr, &warning);
    if (!design) return fail(design.error());
    const Substrate& skin = *project->substrate();
    const Lab skinLab = Mixer(project->device, skin, Colorimeter()).substrateLab();
    const ProjectDesign& d = project->design;
    if (p.isSet(QStringLiteral("json"))) {
        QJsonArray users;
        for (const Substrate& s : project->userSubstrates) users.append(QString::fromStdString(s.id));
        const QJsonObject o{
            {QStringLiteral("version"), kProjectFormatVersion},
            {QStringLiteral("design"), QJsonObject{{QStringLiteral("storage"), QString::fromStdString(toString(d.storage))},
                                                   {QStringLiteral("file_name"), QString::fromStdString(d.fileName)},
                                                   {QStringLiteral("path"), QString::fromStdString(d.path)},
                                                   {QStringLiteral("sha1"), QString::fromStdString(d.sha1)},
                                                   {QStringLiteral("width"), design->width},
                                                   {QStringLiteral("height"), design->height},
                                                   {QStringLiteral("changed"), !warning.isEmpty()}}},
            {QStringLiteral("substrate"), QString::fromStdString(skin.id)},
            {QStringLiteral("substrate_name"), QString::fromStdString(skin.name)},
            {QStringLiteral("skin_lab"), QJsonArray{skinLab.L, skinLab.a, skinLab.b}},
            {QStringLiteral("user_substrates"), users},
            {QStringLiteral("device"), QString::fromStdString(project->device.name)},
            {QStringLiteral("strategy"), QString::fromStdString(toString(project->strategy))},
            {QStringLiteral("lut_size"), project->lutSize},
            {QStringLiteral("placement"), QJsonObject{{QStringLiteral("width_mm"), project->placement.widthMm},
                                                      {QStringLiteral("x_mm"), project->placement.xMm},
                                                      {QStringLiteral("y_mm"), project->placement.yMm}}},
            {QStringLiteral("machine_profile"), QString::fromStdString(project->profile.name)}};
        out(QString::fromUtf8(QJsonDocument(o).toJson()));
        return 0;
    }
    out(QStringLiteral("design     %1 (%2, %3 x %4 px, sha1 %5)%6\n")
            .arg(QString::fromStdString(d.fileName.empty() ? "sample" : d.fileName), QString::fromStdString(toString(d.storage)))
            .arg(design->width).arg(design->height).arg(QString::fromStdString(d.sha1.substr(0, 12)),
                                                        warning.isEmpty() ? QString() : QStringLiteral(" — changed since saved")));
    out(QStringLiteral("skin       %1 (%2), L* %3 a* %4 b* %5\n")
            .arg(QString::fromStdString(skin.id), QString::fromStdString(skin.name), num(skinLab.L, 1), num(skinLab.a, 1), num(skinLab.b, 1)));
    out(QStringLiteral("device     %1\n").arg(QString::fromStdString(project->device.name)));
    out(QStringLiteral("strategy   %1, LUT grid %2\n").arg(QString::fromStdString(toString(project->strategy)), QString::number(project->lutSize)));
    out(QStringLiteral("placement  %1 mm wide at X %2, Y %3 mm on %4\n")
            .arg(num(project->placement.widthMm, 2), num(project->placement.xMm, 2), num(project->placement.yMm, 2),
                 QString::fromStdString(project->profile.name)));
    return 0;
}

} // namespace

int cmdProject(const QStringList& args) {
    const QString sub = args.value(1);
    QStringList rest = args.mid(1);
    if (!rest.isEmpty()) rest[0] = args[0] + QLatin1Char(' ') + sub;
    if (sub == QLatin1String("new")) return projectNew(rest);
    if (sub == QLatin1String("show")) return projectShow(rest);
    if (sub == QLatin1String("--help") || sub == QLatin1String("-h")) {
        out(QStringLiteral("Usage: skinscreen project new DESIGN -o FILE.skinscreen [options]\n"
                           "       skinscreen project show FILE [--json]\n\n"
                           "Every command that takes a design (preview, gcode) also takes a project: its design\n"
                           "and settings are used unless an option overrides them.\n"));
        return 0;
    }
    err(QStringLiteral("skinscreen: project needs 'new' or 'show' (see 'skinscreen project --help')\n"));
    return 2;
}

} // namespace skinscreen::app
