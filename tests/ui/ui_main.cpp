// GoogleTest main for widget tests: a QApplication on the offscreen platform.
//
// CTest runs the discovered tests as separate processes, two at a time. They would all share one
// settings file (~/.config/Skin-Screen-Tests/ui_tests.conf) and one autosave folder, so a test
// that saves preferences (the monitor profile, say) would change what a window in the test next
// to it reads. Each process therefore gets folders of its own, inherited by the child processes it
// starts (which set their own where they need to).
#include <QApplication>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cstdio>
#include <optional>

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    std::optional<QTemporaryDir> home;
    if (qEnvironmentVariableIsEmpty("SKINSCREEN_TEST_HOME")) {
        home.emplace(); // QTemporaryDir needs no QCoreApplication
        if (!home->isValid()) {
            std::fprintf(stderr, "ui_tests: cannot make a temporary folder for the settings\n");
            return 2;
        }
        const QByteArray root = QFile::encodeName(home->path());
        qputenv("SKINSCREEN_TEST_HOME", root);
        qputenv("XDG_CONFIG_HOME", root + "/config");
        qputenv("XDG_DATA_HOME", root + "/data");
        qputenv("XDG_CACHE_HOME", root + "/cache");
    }
    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("Skin-Screen-Tests"));
    QCoreApplication::setApplicationName(QStringLiteral("ui_tests"));
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
