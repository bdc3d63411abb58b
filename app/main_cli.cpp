// skinscreen: the command-line tool. Most commands need no GUI at all and run on a plain
// QCoreApplication: no display, no Qt platform plugin. Only what draws text needs fonts, which
// need a QGuiApplication: SVG designs (they may hold text), plots, toolpath previews, target
// layouts and calibration reports. Those get one on the offscreen platform; nothing is shown.
#include "cli.h"

#include <skinscreen/project/project.h>

#include <QDir>
#include <QFile>
#include <QGuiApplication>

#include <memory>

#include <unistd.h>

namespace {

bool isSvg(const std::string& name) {
    const auto dot = name.rfind('.');
    if (dot == std::string::npos) return false;
    std::string ext = name.substr(dot + 1);
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == "svg" || ext == "svgz";
}

// Whether these arguments ask for anything drawn with text.
bool needsFonts(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--plot" || a == "--preview" || a == "--report" || a == "--proof" || (i == 1 && a == "target") || isSvg(a)) return true;
        if (a.size() > 11 && a.compare(a.size() - 11, 11, skinscreen::kProjectSuffix) == 0) {
            auto p = skinscreen::loadProjectFile(a); // a project whose design is an SVG
            if (p && (isSvg(p->design.fileName) || p->design.storage == skinscreen::ProjectDesign::Storage::Sample))
                return true;
        }
    }
    return false;
}

} // namespace

int main(int argc, char** argv) {
    std::unique_ptr<QCoreApplication> app;
    if (needsFonts(argc, argv)) {
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
            qputenv("QT_QPA_PLATFORM", "offscreen");
        if (qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR")) {
            // Headless shells and CI have none; Qt would warn and pick the same private folder.
            const QString dir = QDir::tempPath() + QStringLiteral("/runtime-") + QString::number(getuid());
            QDir().mkpath(dir);
            QFile::setPermissions(dir, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
            qputenv("XDG_RUNTIME_DIR", dir.toLocal8Bit());
        }
        app = std::make_unique<QGuiApplication>(argc, argv);
    } else {
        app = std::make_unique<QCoreApplication>(argc, argv);
    }
    QCoreApplication::setApplicationName(QStringLiteral("skinscreen"));
    QCoreApplication::setOrganizationName(QStringLiteral("Skin-Screen"));
    QCoreApplication::setApplicationVersion(QStringLiteral(SKINSCREEN_VERSION));
    return skinscreen::app::runCli(QCoreApplication::arguments());
}
