// skinscreen-studio: the design studio.
#include <coverupcontroller.h>
#include <mainwindow.h>
#include <recolourcontroller.h>

#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTimer>
#include <QTranslator>

#include <memory>

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("Skin-Screen Studio"));
    QCoreApplication::setOrganizationName(QStringLiteral("Skin-Screen"));
    QCoreApplication::setApplicationVersion(QStringLiteral(SKINSCREEN_VERSION));
    QGuiApplication::setDesktopFileName(QStringLiteral("org.skinscreen.studio"));
    // The theme's icon where the desktop has it installed, else the one compiled in.
    QApplication::setWindowIcon(QIcon::fromTheme(QStringLiteral("org.skinscreen.studio"),
                                                 QIcon(QStringLiteral(":/icons/org.skinscreen.studio.svg"))));

    // The language chosen in Preferences, else the system's (text for people only: numbers in
    // files and G-code never follow the locale).
    const QString language = QSettings().value(QStringLiteral("language")).toString();
    const QLocale uiLocale = language.isEmpty() ? QLocale() : QLocale(language);
    QLocale::setDefault(uiLocale);
    QTranslator qtTranslator, appTranslator;
    if (qtTranslator.load(uiLocale, QStringLiteral("qtbase"), QStringLiteral("_"),
                          QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        app.installTranslator(&qtTranslator);
    if (appTranslator.load(uiLocale, QStringLiteral("skinscreen"), QStringLiteral("_"),
                           QStringLiteral(":/i18n")))
        app.installTranslator(&appTranslator);

    QCommandLineParser parser;
    parser.setApplicationDescription(QCoreApplication::translate(
        "main", "Skin-Screen Studio: predict and fabricate colour tattoos on any skin.\n"
                "For the headless tools, run 'skinscreen --help'."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("file"),
                                 QCoreApplication::translate("main", "Design, project (.skinscreen) or tattoo job to open (optional)."));
    const QCommandLineOption substrate(QStringLiteral("substrate"),
                                       QCoreApplication::translate("main", "Skin to start on (library id)."),
                                       QStringLiteral("id"));
    const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                        QCoreApplication::translate("main", "Save a screenshot of the window "
                                                                            "once the preview is ready, then quit."),
                                        QStringLiteral("png"));
    const QCommandLineOption pick(QStringLiteral("pick"),
                                  QCoreApplication::translate("main", "Pick the key colour at design pixel X,Y in the Recolour "
                                                                      "panel once the preview is ready (for --screenshot)."),
                                  QStringLiteral("x,y"));
    const QCommandLineOption coverup(QStringLiteral("coverup"),
                                     QCoreApplication::translate("main", "Plan a cover-up over this old tattoo (its design, a job "
                                                                         "file, or with --old-photo a photo of it healed)."),
                                     QStringLiteral("old"));
    const QCommandLineOption oldPhoto(QStringLiteral("old-photo"),
                                      QCoreApplication::translate("main", "The --coverup file is a photo of the healed tattoo."));
    parser.addOption(substrate);
    parser.addOption(screenshot);
    parser.addOption(pick);
    parser.addOption(coverup);
    parser.addOption(oldPhoto);
    parser.process(app);

    skinscreen::ui::MainWindow window;
    if (parser.isSet(substrate) && !window.selectSubstrate(parser.value(substrate)))
        qWarning("unknown substrate '%s'", qPrintable(parser.value(substrate)));
    if (!parser.positionalArguments().isEmpty())
        window.openFile(parser.positionalArguments().front());
    window.show();
    if (parser.isSet(coverup)) {
        QString error;
        const auto kind = parser.isSet(oldPhoto) ? std::optional(skinscreen::ProjectCoverup::OldKind::Photo) : std::nullopt;
        if (!window.coverup()->loadOld(parser.value(coverup), kind, &error))
            qWarning("%s", qPrintable(error));
    }
    // Work a crashed studio left behind is offered back once the window is up.
    if (!parser.isSet(screenshot))
        QTimer::singleShot(0, &window, [&window] { window.offerRecovery(); });
    if (parser.isSet(screenshot)) {
        const QString path = parser.value(screenshot);
        auto grab = [&window, path] {
            window.grab().save(path);
            QCoreApplication::exit(0); // not quit(): that asks each window, and an edited document would ask to be saved
        };
        const QStringList xy = parser.value(pick).split(QLatin1Char(','));
        if (window.document()->coverup()) {
            // Once the cover-up has been planned (and the preview under it is ready).
            auto* c = window.coverup();
            QObject::connect(c, &skinscreen::ui::CoverupController::outcomeChanged, &window, [c, grab] {
                if (c->outcome() && !c->isPlanning()) QTimer::singleShot(600, grab);
            });
        } else
        if (xy.size() == 2) {
            // Once the key colours are reviewed on this skin, pick one; grab once its
            // replacements are proposed.
            auto* rc = window.recolour();
            auto picked = std::make_shared<bool>(false);
            QObject::connect(rc, &skinscreen::ui::RecolourController::reportsChanged, &window, [rc, xy, picked] {
                if (*picked) return;
                const int key = rc->keyAt({xy[0].toInt(), xy[1].toInt()});
                if (key < 0) return;
                *picked = true;
                rc->pick(key);
            });
            QObject::connect(rc, &skinscreen::ui::RecolourController::proposalsChanged, &window, [grab, picked] {
                if (*picked) QTimer::singleShot(400, grab);
            });
        } else {
            QObject::connect(&window, &skinscreen::ui::MainWindow::previewFinished, &window,
                             [grab] { QTimer::singleShot(400, grab); });
        }
        QTimer::singleShot(60000, grab); // never hang a headless run
    }
    return app.exec();
}
