// skinscreen: the command-line tool. A QGuiApplication on the offscreen platform, because SVG
// designs are rasterised with QPainter (fonts need a GUI application); nothing is shown.
#include "cli.h"

#include <QDir>
#include <QFile>
#include <QGuiApplication>

#include <unistd.h>

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    if (qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR")) {
        // Headless shells and CI have none; Qt would warn and pick the same private folder.
        const QString dir = QDir::tempPath() + QStringLiteral("/runtime-") + QString::number(getuid());
        QDir().mkpath(dir);
        QFile::setPermissions(dir, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
        qputenv("XDG_RUNTIME_DIR", dir.toLocal8Bit());
    }
    QGuiApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("skinscreen"));
    QCoreApplication::setOrganizationName(QStringLiteral("Skin-Screen"));
    QCoreApplication::setApplicationVersion(QStringLiteral(SKINSCREEN_VERSION));
    return skinscreen::app::runCli(QCoreApplication::arguments());
}
