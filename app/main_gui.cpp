// skinscreen-studio: the design studio.
#include <compareview.h>
#include <coverupcontroller.h>
#include <mainwindow.h>
#include <recolourcontroller.h>
#include <studiotranslations.h>
#include <tryonpanel.h>
#include <ageingpanel.h>

#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QLocale>
#include <QSettings>
#include <QTimer>

#include <cstdio>
#include <memory>
#include <optional>
#include <utility>
#include <string_view>

namespace {

struct StudioOptions {
    QCommandLineOption substrate{QStringLiteral("substrate"), QCoreApplication::translate("main", "Skin to start on (library id)."),
                                 QStringLiteral("id")};
    QCommandLineOption screenshot{QStringLiteral("screenshot"),
                                  QCoreApplication::translate("main", "Save a screenshot of the window "
                                                                      "once the preview is ready, then quit."),
                                  QStringLiteral("png")};
    QCommandLineOption pick{QStringLiteral("pick"),
                            QCoreApplication::translate("main", "Pick the key colour at design pixel X,Y in the Recolour "
                                                                "panel once the preview is ready (for --screenshot)."),
                            QStringLiteral("x,y")};
    QCommandLineOption coverup{QStringLiteral("coverup"),
                               QCoreApplication::translate("main", "Plan a cover-up over this old tattoo (its design, a job "
                                                                   "file, or with --old-photo a photo of it healed)."),
                               QStringLiteral("old")};
    QCommandLineOption oldPhoto{QStringLiteral("old-photo"),
                                QCoreApplication::translate("main", "The --coverup file is a photo of the healed tattoo.")};
    QCommandLineOption viewMode{QStringLiteral("view-mode"),
                                QCoreApplication::translate("main", "Start in this view mode: side-by-side, split, toggle, out-of-gamut, "
                                                                    "heat-map, coverup-align, coverup-plan, coverup-rule, try-on or ageing."),
                                QStringLiteral("mode")};
    QCommandLineOption tryOn{QStringLiteral("try-on"),
                             QCoreApplication::translate("main", "Try the design on this photo of the client's skin (Tools ▸ Try On…)."),
                             QStringLiteral("photo")};

    void describe(QCommandLineParser& parser) const {
        parser.setApplicationDescription(QCoreApplication::translate(
            "main", "Skin-Screen Studio: predict and fabricate colour tattoos on any skin.\n"
                    "For the headless tools, run 'skinscreen --help'."));
        parser.addHelpOption();
        parser.addVersionOption();
        parser.addPositionalArgument(QStringLiteral("file"),
                                     QCoreApplication::translate("main", "Design, project (.skinscreen) or tattoo job to open (optional)."));
        for (const QCommandLineOption* o : {&substrate, &screenshot, &pick, &coverup, &oldPhoto, &viewMode, &tryOn}) parser.addOption(*o);
    }
};

void nameTheApplication() {
    QCoreApplication::setApplicationName(QStringLiteral("Skin-Screen Studio"));
    QCoreApplication::setOrganizationName(QStringLiteral("Skin-Screen"));
    QCoreApplication::setApplicationVersion(QStringLiteral(SKINSCREEN_VERSION));
}

// The language chosen in Preferences, else the system's (text for people only: numbers in
// files and G-code never follow the locale).
void setUpLanguage(QCoreApplication& app) {
    const QString language = QSettings().value(QStringLiteral("language")).toString();
    const QLocale uiLocale = language.isEmpty() ? QLocale() : QLocale(language);
    QLocale::setDefault(uiLocale);
    skinscreen::ui::installStudioTranslations(app, uiLocale);
}

// --help and --version print and exit: they need no window, so they must not need a display
// (QApplication aborts without one).
bool onlyPrints(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const std::string_view a(argv[i]);
        if (a == "-h" || a == "--help" || a == "--help-all" || a == "-?" || a == "-v" || a == "--version") return true;
    }
    return false;
}

} // namespace

int main(int argc, char** argv) {
    if (onlyPrints(argc, argv)) {
        QCoreApplication app(argc, argv);
        nameTheApplication();
        setUpLanguage(app);
        QCommandLineParser parser;
        const StudioOptions options;
        options.describe(parser);
        parser.process(app); // prints and exits
        return 0;
    }
    QApplication app(argc, argv);
    nameTheApplication();
    QGuiApplication::setDesktopFileName(QStringLiteral("org.skinscreen.studio"));
    // The theme's icon where the desktop has it installed, else the one compiled in.
    QApplication::setWindowIcon(QIcon::fromTheme(QStringLiteral("org.skinscreen.studio"),
                                                 QIcon(QStringLiteral(":/icons/org.skinscreen.studio.svg"))));
    setUpLanguage(app);

    QCommandLineParser parser;
    const StudioOptions options;
    options.describe(parser);
    parser.process(app);
    const QCommandLineOption &substrate = options.substrate, &screenshot = options.screenshot, &pick = options.pick,
                             &coverup = options.coverup, &oldPhoto = options.oldPhoto, &viewMode = options.viewMode,
                             &tryOn = options.tryOn;
    using Mode = skinscreen::ui::CompareView::Mode;
    static const std::pair<const char*, Mode> modes[] = {
        {"side-by-side", Mode::SideBySide}, {"split", Mode::Split},          {"toggle", Mode::Toggle},
        {"out-of-gamut", Mode::OutOfGamut}, {"heat-map", Mode::HeatMap},     {"coverup-align", Mode::CoverupAlign},
        {"coverup-plan", Mode::CoverupPlan}, {"coverup-rule", Mode::CoverupRule}};
    std::optional<Mode> startMode;
    const bool startOnTryOn = parser.isSet(viewMode) && parser.value(viewMode) == QLatin1String("try-on");
    const bool startOnAgeing = parser.isSet(viewMode) && parser.value(viewMode) == QLatin1String("ageing");
    if (parser.isSet(viewMode) && !startOnTryOn && !startOnAgeing) {
        for (const auto& [name, m] : modes)
            if (parser.value(viewMode) == QLatin1String(name)) startMode = m;
        if (!startMode) {
            std::fprintf(stderr, "skinscreen-studio: unknown --view-mode '%s' (side-by-side, split, toggle, out-of-gamut, heat-map, "
                                 "coverup-align, coverup-plan, coverup-rule, try-on, ageing)\n", qPrintable(parser.value(viewMode)));
            return 2;
        }
    }

    skinscreen::ui::MainWindow window;
    if (parser.isSet(substrate) && !window.selectSubstrate(parser.value(substrate)))
        qWarning("unknown substrate '%s'", qPrintable(parser.value(substrate)));
    if (!parser.positionalArguments().isEmpty())
        window.openFile(parser.positionalArguments().front());
    if (startMode) window.setViewMode(*startMode);
    window.show();
    if (parser.isSet(tryOn)) window.openTryOn()->openPhoto(parser.value(tryOn));
    else if (startOnTryOn) window.openTryOn();
    if (startOnAgeing) window.showAgeing();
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
        if (startOnAgeing) {
            // Once the aged tattoo is on the canvas.
            QObject::connect(window.ageingPanel(), &skinscreen::ui::AgeingPanel::aged, &window, [grab] { QTimer::singleShot(400, grab); });
        } else if (window.document()->tryOn()) {
            // Once the try-on shows the prediction on the photo.
            QObject::connect(window.tryOnPanel(), &skinscreen::ui::TryOnPanel::layerReady, &window, [grab] { QTimer::singleShot(400, grab); });
        } else if (window.document()->coverup()) {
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
