#pragma once
// Helpers shared by the CLI's command files: output, failure and option parsing.

#include <skinscreen/colorimetry/color.h>
#include <skinscreen/common/result.h>
#include <skinscreen/io/image.h>
#include <skinscreen/km/device.h>
#include <skinscreen/project/project.h>

#include <skinscreen/fabrication/timeestimate.h>

#include <QCommandLineParser>
#include <QJsonArray>
#include <QString>
#include <QStringList>

#include <cmath>
#include <cstdio>
#include <optional>

namespace skinscreen::app {

inline void out(const QString& s) {
    std::fputs(s.toUtf8().constData(), stdout);
}
inline void err(const QString& s) {
    std::fputs(s.toUtf8().constData(), stderr);
}
inline int fail(const QString& message) {
    err(QStringLiteral("skinscreen: %1\n").arg(message));
    return 1;
}
inline int fail(const Error& e) { return fail(QString::fromStdString(e.message)); }

// Parses a subcommand's options; prints help on --help. Returns false to exit with `code`.
inline bool parse(QCommandLineParser& p, const QStringList& args, const QString& description, int& code) {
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

inline QString num(double v, int prec = 4) { return QString::number(v, 'f', prec); }
/// A duration for the reader ("17 min"): the core's words, in English.
inline QString duration(double seconds) { return QString::fromStdString(durationText(seconds).english()); }

/// A CIELAB colour for JSON output, rounded to 0.01.
inline QJsonArray labJson(const Lab& l) {
    auto r = [](double v) { return std::round(v * 100) / 100; };
    return {r(l.L), r(l.a), r(l.b)};
}

// The --lut-size option of preview and gcode: a grid from 2 to 129; nullopt (after printing the
// error) otherwise.
inline std::optional<int> lutSizeOption(const QCommandLineParser& p) {
    bool ok = false;
    const int size = p.value(QStringLiteral("lut-size")).toInt(&ok);
    if (ok && size >= 2 && size <= 129)
        return size;
    fail(QStringLiteral("--lut-size must be a number from 2 to 129 (33 or 65 are usual)"));
    return std::nullopt;
}

// IN of a design-taking command: a design file or a project (*.skinscreen). With a project, the
// design is its design and the settings below default to the project's.
struct DesignInput {
    Image design;
    ImageInfo info;
    std::optional<Project> project;
    QString source;  ///< the design's path (a project's design path when it has one)
    QString warning; ///< e.g. a linked design that changed (already printed)
};
/// `colour`: the --ocio-config/--input-space choice (colourSpaceOptions), which overrides a
/// project's own.
Result<DesignInput> loadDesignInput(const QString& in, const ImageLoadOptions& colour = {});
/// --ocio-config FILE and --input-space NAME, for every command that reads a design.
void addColourSpaceOptions(QCommandLineParser& p);
/// Their load options: the space of the config given, else of $OCIO when set, else of the
/// built-in config. An error when the config cannot be used, the space is not in it, or
/// --ocio-config is given without --input-space.
Result<ImageLoadOptions> colourSpaceOptions(const QCommandLineParser& p);
/// --substrate, --device, --strategy, --lut-size: the option when given, else the project's, else
/// the option's default.
Result<Substrate> substrateFor(const QCommandLineParser& p, const DesignInput& in);
Result<Device> deviceFor(const QCommandLineParser& p, const DesignInput& in);
std::optional<MappingStrategy> strategyFor(const QCommandLineParser& p, const DesignInput& in);
std::optional<int> lutSizeFor(const QCommandLineParser& p, const DesignInput& in);

// The cover-up command (cli_coverup.cpp).
int cmdCoverup(const QStringList& args);
// The try-on and its client proof (cli_tryon.cpp).
int cmdTryOn(const QStringList& args);
// How the tattoo ages (cli_age.cpp).
int cmdAge(const QStringList& args);
// The recolour command (cli_recolour.cpp).
int cmdRecolour(const QStringList& args);
// The project command (cli_project.cpp).
int cmdProject(const QStringList& args);
// The calibration commands (cli_calibration.cpp).
int cmdTarget(const QStringList& args);
int cmdVirtualLab(const QStringList& args);
int cmdCalibrate(const QStringList& args);
int cmdFitSkin(const QStringList& args);
// The fabrication commands (cli_fabrication.cpp).
int cmdGcode(const QStringList& args);
int cmdProbeGrid(const QStringList& args);
int cmdMachineProfile(const QStringList& args);
// The machine command (cli_machine.cpp).
int cmdSend(const QStringList& args);
// The lab (cli_lab.cpp).
int cmdInkLab(const QStringList& args);
int cmdReplicate(const QStringList& args);

} // namespace skinscreen::app
