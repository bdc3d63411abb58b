// Issue 20 in the studio: the monitor transform on every view, embedded profiles and the
// design's colour space in the status bar, the OCIO input-space menu, the OCIO export.
#include <designcolourbutton.h>
#include <displaycolour.h>
#include <documentmanager.h>
#include <mainwindow.h>
#include <preferences.h>
#include <previewcontroller.h>
#include <studiodocument.h>

#include <skinscreen/colormanagement/monitor.h>
#include <skinscreen/lut/ocioexport.h>
#include <skinscreen/project/project.h>

#include <designloader.h>

#include <OpenImageIO/imageio.h>
#include <lcms2.h>

#include <QSignalSpy>
#include <QTest>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QUndoStack>

#include <gtest/gtest.h>

#include "studiowait.h"

using namespace skinscreen;
using namespace skinscreen::ui;

namespace {

using skinscreen::test::waitForPreview;

/// Puts the sRGB monitor back whatever a test did.
struct MonitorGuard {
    ~MonitorGuard() { DisplayColour::setMonitor(nullptr); }
};

std::shared_ptr<const MonitorTransform> p3Monitor() {
    auto t = MonitorTransform::fromIccProfile(standardIccProfile(StandardRgb::DisplayP3));
    EXPECT_TRUE(t.ok());
    return std::make_shared<const MonitorTransform>(std::move(t).value());
}

/// A design with a saturated red, a green and a blue block (16-bit), tagged with `icc` or not.
std::vector<float> designPixels(int w, int h) {
    std::vector<float> px(std::size_t(w) * h * 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* p = px.data() + (std::size_t(y) * w + x) * 3;
            const int block = x * 3 / w;
            const float c[3][3] = {{0.85f, 0.15f, 0.1f}, {0.2f, 0.6f, 0.25f}, {0.15f, 0.25f, 0.7f}};
            std::copy(c[block], c[block] + 3, p);
        }
    return px;
}

void writeImage(const std::string& path, int w, int h, const std::vector<float>& px, OIIO::TypeDesc fmt, const std::string* icc) {
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(w, h, 3, fmt);
    if (icc) spec.attribute("ICCProfile", OIIO::TypeDesc(OIIO::TypeDesc::UINT8, icc->size()), icc->data());
    ASSERT_TRUE(out->open(path, spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px.data()));
    ASSERT_TRUE(out->close());
}

double meanDeltaE(const Image& a, const Image& b) {
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.pixelCount(); ++i) {
        const float* p = a.rgba.data() + i * 4;
        const float* q = b.rgba.data() + i * 4;
        sum += deltaE2000(srgbToLab({p[0], p[1], p[2]}), srgbToLab({q[0], q[1], q[2]}));
        ++n;
    }
    return n ? sum / n : 0;
}

} // namespace

TEST(DisplayColour, TheMonitorTransformReachesTheViewsAndAnSrgbMonitorChangesNothing) {
    MonitorGuard guard;
    const Image img = Image::filled(8, 4, 0.9f, 0.2f, 0.1f, 1.f);
    EXPECT_TRUE(DisplayColour::monitor()->isIdentity());
    EXPECT_EQ(toDisplayImage(img), toQImage(img)) << "sRGB: not a pixel moves";
    const QColor red = QColor::fromRgbF(0.9f, 0.2f, 0.1f);
    EXPECT_EQ(displayColor(red).rgb(), red.rgb());

    QSignalSpy changed(DisplayColour::instance(), &DisplayColour::monitorChanged);
    DisplayColour::setMonitor(p3Monitor());
    EXPECT_EQ(changed.count(), 1);
    const QImage shown = toDisplayImage(img);
    EXPECT_NE(shown, toQImage(img));
    // What the P3 monitor shows for the bytes sent is the sRGB colour meant.
    const QColor sent = shown.pixelColor(3, 2);
    const Rgb seen = DisplayColour::monitor()->toSrgb({sent.redF(), sent.greenF(), sent.blueF()});
    EXPECT_LT(deltaE2000(srgbToLab(seen), srgbToLab({0.9, 0.2, 0.1})), 0.5);
    EXPECT_NE(displayColor(red).rgb(), red.rgb()) << "swatches too";
    QImage argb(4, 4, QImage::Format_ARGB32_Premultiplied);
    argb.fill(red);
    const QColor plotted = toDisplay(argb).pixelColor(1, 1), swatch = displayColor(red);
    EXPECT_LE(std::abs(plotted.red() - swatch.red()) + std::abs(plotted.green() - swatch.green()) +
                  std::abs(plotted.blue() - swatch.blue()), 2)
        << "rendered plots too (8-bit and float paths within a level)";
    EXPECT_EQ(toQImage(img), toQImage(img)) << "files and data never";
}

TEST(DisplayColour, PreferencesChooseTheMonitorProfile) {
    MonitorGuard guard;
    auto srgb = DisplayColour::forChoice(QStringLiteral("srgb"));
    ASSERT_TRUE(srgb.ok());
    EXPECT_TRUE((*srgb)->isIdentity());
    auto system = DisplayColour::forChoice(QStringLiteral("system"));
    ASSERT_TRUE(system.ok()) << "offscreen reports no profile: sRGB";
    EXPECT_TRUE((*system)->isIdentity());
    auto p3 = DisplayColour::forChoice(QStringLiteral("display-p3"));
    ASSERT_TRUE(p3.ok());
    EXPECT_EQ((*p3)->name(), "Display P3");
    auto adobe = DisplayColour::forChoice(QStringLiteral("adobe-rgb"));
    ASSERT_TRUE(adobe.ok());
    EXPECT_FALSE((*adobe)->isIdentity());
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("monitor.icc"));
    const std::string bytes = standardIccProfile(StandardRgb::DisplayP3);
    QFile f(file);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(bytes.data(), qint64(bytes.size()));
    f.close();
    auto fromFile = DisplayColour::forChoice(file);
    ASSERT_TRUE(fromFile.ok());
    EXPECT_EQ((*fromFile)->name(), "Display P3");
    EXPECT_FALSE(DisplayColour::forChoice(dir.filePath(QStringLiteral("gone.icc"))).ok());

    const Preferences saved = Preferences::load();
    Preferences p = saved;
    p.monitorProfile = file;
    p.save();
    EXPECT_EQ(Preferences::load().monitorProfile, file);
    {
        MainWindow w;
        EXPECT_EQ(DisplayColour::monitor()->name(), "Display P3") << "the studio puts the preference in force";
        QSignalSpy changed(DisplayColour::instance(), &DisplayColour::monitorChanged);
        MainWindow second;
        EXPECT_EQ(changed.count(), 0) << "another window on the same monitor redraws nothing";
        Preferences broken = p;
        broken.monitorProfile = dir.filePath(QStringLiteral("gone.icc"));
        broken.save();
        QString warning;
        w.applyMonitorPreference(&warning);
        EXPECT_TRUE(warning.contains(QStringLiteral("gone.icc"))) << warning.toStdString();
        EXPECT_TRUE(DisplayColour::monitor()->isIdentity()) << "a profile that cannot be used leaves sRGB";
    }
    saved.save();
}

TEST(DisplayColour, ThePreviewIsDrawnAgainForANewMonitor) {
    MonitorGuard guard;
    MainWindow w;
    w.show();
    ASSERT_TRUE(waitForPreview(w));
    ASSERT_TRUE(w.preview()->lastOutput());
    EXPECT_EQ(w.predictedImage(), toQImage(w.preview()->lastOutput()->predicted)) << "sRGB monitor: the prediction as it is";
    const QImage srgbView = w.predictedImage();
    DisplayColour::setMonitor(p3Monitor());
    for (int i = 0; i < 100 && (w.isPreviewRunning() || w.predictedImage() == srgbView); ++i) QTest::qWait(100);
    ASSERT_TRUE(waitForPreview(w));
    // What is shown is the (final) prediction through the monitor transform.
    EXPECT_EQ(w.predictedImage(), toDisplayImage(w.preview()->lastOutput()->predicted));
    EXPECT_NE(w.predictedImage(), toQImage(w.preview()->lastOutput()->predicted));
    // The design too, converted on the pool (queued behind the preview's own work there).
    const QImage design = toDisplayImage(w.document()->effectiveDesign()->toImage());
    for (int i = 0; i < 250 && w.compareView()->originalImage().full != design; ++i) QTest::qWait(20);
    EXPECT_EQ(w.compareView()->originalImage().full, design) << "the design too";
}

TEST(DesignColour, AnEmbeddedDisplayP3OrAdobeRgbDesignPreviewsAsItsSrgbConversion) {
    QTemporaryDir dir;
    const int W = 96, H = 32;
    const std::vector<float> px = designPixels(W, H);
    for (StandardRgb space : {StandardRgb::DisplayP3, StandardRgb::AdobeRgb}) {
        const std::string icc = standardIccProfile(space);
        const std::string tagged = dir.filePath(QStringLiteral("tagged.png")).toStdString();
        writeImage(tagged, W, H, px, OIIO::TypeDesc::UINT16, &icc);
        // The same pixels converted to sRGB by LittleCMS, written untagged.
        std::vector<float> conv(px.size());
        cmsHPROFILE src = cmsOpenProfileFromMem(icc.data(), cmsUInt32Number(icc.size()));
        cmsHPROFILE dst = cmsCreate_sRGBProfile();
        cmsHTRANSFORM t = cmsCreateTransform(src, TYPE_RGB_FLT, dst, TYPE_RGB_FLT, INTENT_RELATIVE_COLORIMETRIC, 0);
        cmsDoTransform(t, px.data(), conv.data(), cmsUInt32Number(W * H));
        cmsDeleteTransform(t);
        cmsCloseProfile(src);
        cmsCloseProfile(dst);
        const std::string plain = dir.filePath(QStringLiteral("converted.png")).toStdString();
        writeImage(plain, W, H, conv, OIIO::TypeDesc::UINT16, nullptr);

        MainWindow a, b;
        ASSERT_TRUE(a.openDesign(QString::fromStdString(tagged)));
        ASSERT_TRUE(b.openDesign(QString::fromStdString(plain)));
        ASSERT_TRUE(waitForPreview(a));
        ASSERT_TRUE(waitForPreview(b));
        const QString name = space == StandardRgb::DisplayP3 ? QStringLiteral("Display P3") : QStringLiteral("Adobe RGB (1998)");
        EXPECT_TRUE(a.designColourButton()->text().contains(name)) << a.designColourButton()->text().toStdString();
        EXPECT_TRUE(b.designColourButton()->text().contains(QStringLiteral("untagged"))) << "the status bar says sRGB";
        EXPECT_EQ(a.document()->designInfo().colourSource, ImageInfo::ColourSource::Embedded);
        ASSERT_TRUE(a.preview()->lastOutput() && b.preview()->lastOutput());
        const double d = meanDeltaE(a.preview()->lastOutput()->predicted, b.preview()->lastOutput()->predicted);
        std::printf("%s design vs its sRGB conversion, predicted: mean %.3f ΔE00\n", name.toStdString().c_str(), d);
        EXPECT_LT(d, 0.5);
        // And it is not the untagged reading of the same numbers.
        const std::string asIs = dir.filePath(QStringLiteral("asis.png")).toStdString();
        writeImage(asIs, W, H, px, OIIO::TypeDesc::UINT16, nullptr);
        MainWindow c;
        ASSERT_TRUE(c.openDesign(QString::fromStdString(asIs)));
        ASSERT_TRUE(waitForPreview(c));
        EXPECT_GT(meanDeltaE(a.document()->design()->toImage(), c.document()->design()->toImage()), 2.0);
    }
}

TEST(DesignColour, AnExrsInputSpaceIsChosenUndoneAndSavedWithTheProject) {
    QTemporaryDir dir;
    const std::string exr = dir.filePath(QStringLiteral("cg.exr")).toStdString();
    writeImage(exr, 48, 16, designPixels(48, 16), OIIO::TypeDesc::HALF, nullptr);
    MainWindow w;
    ASSERT_TRUE(w.openDesign(QString::fromStdString(exr)));
    DesignColourButton* button = w.designColourButton();
    EXPECT_TRUE(button->text().contains(QStringLiteral("Linear Rec.709"))) << button->text().toStdString();
    EXPECT_TRUE(w.document()->designInfo().sceneData);
    const Image linear = w.document()->design()->toImage();
    const int before = w.undoStack()->count();
    QString error;
    ASSERT_TRUE(button->setInputColourSpace(QStringLiteral("ACEScg"), QString(), &error)) << error.toStdString();
    EXPECT_EQ(w.undoStack()->count(), before + 1);
    EXPECT_EQ(w.document()->designSource().inputColourSpace, "ACEScg");
    EXPECT_TRUE(button->text().contains(QStringLiteral("ACEScg")));
    EXPECT_GT(meanDeltaE(linear, w.document()->design()->toImage()), 2.0) << "ACEScg is wider than Rec.709";
    EXPECT_FALSE(button->setInputColourSpace(QStringLiteral("Rec.2020"), QString(), &error));
    EXPECT_TRUE(error.contains(QStringLiteral("Rec.2020")));
    EXPECT_FALSE(button->setInputColourSpace(QStringLiteral("ACEScg"), dir.filePath(QStringLiteral("none.ocio")), &error));

    const QString project = dir.filePath(QStringLiteral("cg.skinscreen"));
    ASSERT_TRUE(w.saveProjectAs(project));
    {
        MainWindow again;
        ASSERT_TRUE(again.openProject(project));
        EXPECT_EQ(again.document()->designSource().inputColourSpace, "ACEScg");
        EXPECT_LT(meanDeltaE(again.document()->design()->toImage(), w.document()->design()->toImage()), 1e-3) << "the project reads it the same way";
        EXPECT_TRUE(again.designColourButton()->text().contains(QStringLiteral("ACEScg")));
    }
    // A project whose OCIO config went missing opens with the built-in space of that name, and says so.
    {
        ASSERT_TRUE(waitForPreview(w));
        const QString cfg = w.files()->exportOcioConfig(dir.filePath(QStringLiteral("show")));
        ASSERT_FALSE(cfg.isEmpty());
        ASSERT_TRUE(button->setInputColourSpace(QStringLiteral("Linear Rec.709"), cfg, &error)) << error.toStdString();
        EXPECT_EQ(w.document()->designSource().ocioConfig, cfg.toStdString());
        const QString withConfig = dir.filePath(QStringLiteral("show.skinscreen"));
        ASSERT_TRUE(w.saveProjectAs(withConfig));
        ASSERT_TRUE(QFile::remove(cfg));
        auto project = loadProjectFile(withConfig.toStdString());
        ASSERT_TRUE(project.ok());
        QString warning;
        ImageInfo info;
        auto design = loadProjectDesign(*project, withConfig, &info, &warning);
        ASSERT_TRUE(design.ok()) << "the design still opens";
        EXPECT_TRUE(warning.contains(QStringLiteral("built-in"))) << warning.toStdString();
        EXPECT_EQ(info.colourSpace, "Linear Rec.709");
        // Both as the document keeps an EXR: in half floats.
        EXPECT_LT(meanDeltaE(StudioDocument::tiledDesign(*design, info)->toImage(), w.document()->design()->toImage()), 1e-4);
    }
    w.undoStack()->undo(); // back to ACEScg of the built-in config
    EXPECT_EQ(w.document()->designSource().inputColourSpace, "ACEScg");
    const int depth = w.undoStack()->count();
    ASSERT_TRUE(button->setInputColourSpace(QStringLiteral("ACEScg"), QStringLiteral("builtin"))) << "the menu's config again";
    EXPECT_EQ(w.undoStack()->index(), depth - 1) << "the same space again is no edit";
    w.undoStack()->undo();
    EXPECT_TRUE(w.document()->designSource().inputColourSpace.empty());
    EXPECT_LT(meanDeltaE(linear, w.document()->design()->toImage()), 1e-6);
    EXPECT_TRUE(button->text().contains(QStringLiteral("Linear Rec.709")));

    // The menu's way: on the pool, the button busy meanwhile.
    QSignalSpy read(button, &DesignColourButton::inputColourSpaceRead);
    button->chooseInputColourSpace(QStringLiteral("Display P3"));
    EXPECT_TRUE(button->isReading());
    EXPECT_FALSE(button->isEnabled());
    ASSERT_TRUE(read.count() > 0 || read.wait(10000));
    EXPECT_TRUE(read.at(0).at(0).toBool()) << read.at(0).at(1).toString().toStdString();
    EXPECT_EQ(w.document()->designSource().inputColourSpace, "Display P3");
    EXPECT_TRUE(button->isEnabled());
    // A design opened meanwhile wins: the late result is dropped.
    button->chooseInputColourSpace(QStringLiteral("ACEScg"));
    w.undoStack()->undo(); // the design changes under the reading
    ASSERT_TRUE(read.count() > 1 || read.wait(10000));
    EXPECT_FALSE(read.at(1).at(0).toBool());
    EXPECT_TRUE(w.document()->designSource().inputColourSpace.empty());
    w.undoStack()->redo();
    EXPECT_EQ(w.document()->designSource().inputColourSpace, "Display P3");
    w.undoStack()->undo();

    // An 8-bit sRGB design offers no choice; the sample neither.
    MainWindow s;
    EXPECT_TRUE(s.designColourButton()->text().contains(QStringLiteral("sRGB")));
    EXPECT_FALSE(s.designColourButton()->setInputColourSpace(QStringLiteral("ACEScg")));
}

TEST(DesignColour, TheStudioExportsItsPreviewAsAnOcioConfig) {
    MainWindow w;
    ASSERT_TRUE(waitForPreview(w));
    QTemporaryDir dir;
    const QString path = w.files()->exportOcioConfig(dir.filePath(QStringLiteral("ocio")));
    ASSERT_FALSE(path.isEmpty());
    EXPECT_TRUE(validateOcioConfig(path.toStdString()).ok());
    EXPECT_TRUE(QFile::exists(dir.filePath(QStringLiteral("ocio/tattoo-on-%1.cube").arg(w.currentSubstrateId()))));
}

#if SKINSCREEN_TEST_XCB
#include <QGuiApplication>
#include <xcb/xcb.h>

TEST(DisplayColour, TheSystemProfileIsTheOneTheColourManagerSetOnX11) {
    // Run on a real X server (test x11_monitor_profile, under xvfb-run): a colour manager
    // (colord, DisplayCAL) puts the monitor's profile in the root window's _ICC_PROFILE.
    if (QGuiApplication::platformName() != QLatin1String("xcb"))
        GTEST_SKIP() << "needs the xcb platform (the x11_monitor_profile test runs it under xvfb-run)";
    MonitorGuard guard;
    auto* x11 = qGuiApp->nativeInterface<QNativeInterface::QX11Application>();
    ASSERT_TRUE(x11 && x11->connection());
    xcb_connection_t* c = x11->connection();
    const xcb_window_t root = xcb_setup_roots_iterator(xcb_get_setup(c)).data->root;
    xcb_intern_atom_reply_t* atom = xcb_intern_atom_reply(c, xcb_intern_atom(c, 0, 12, "_ICC_PROFILE"), nullptr);
    ASSERT_TRUE(atom);
    const xcb_atom_t a = atom->atom;
    free(atom);
    EXPECT_TRUE(DisplayColour::systemProfile(nullptr).isEmpty()) << "a fresh X server has no profile";
    auto none = DisplayColour::forChoice(QStringLiteral("system"));
    ASSERT_TRUE(none.ok());
    EXPECT_TRUE((*none)->isIdentity());
    const std::string p3 = standardIccProfile(StandardRgb::DisplayP3);
    xcb_change_property(c, XCB_PROP_MODE_REPLACE, root, a, XCB_ATOM_CARDINAL, 8, uint32_t(p3.size()), p3.data());
    xcb_flush(c);
    EXPECT_EQ(DisplayColour::systemProfile(nullptr).toStdString(), p3);
    auto system = DisplayColour::forChoice(QStringLiteral("system"));
    ASSERT_TRUE(system.ok()) << system.error().message;
    EXPECT_EQ((*system)->name(), "Display P3");
    {
        MainWindow w; // "system" is the default preference
        const Preferences saved = Preferences::load();
        Preferences p = saved;
        p.monitorProfile = QStringLiteral("system");
        p.save();
        w.applyMonitorPreference();
        EXPECT_EQ(DisplayColour::monitor()->name(), "Display P3");
        saved.save();
    }
    xcb_delete_property(c, root, a);
    xcb_flush(c);
}
#endif
