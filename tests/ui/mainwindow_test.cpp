#include <designloader.h>
#include <inklabdialog.h>
#include <replicatedialog.h>
#include <machinepanel.h>
#include <mainwindow.h>
#include <previewtask.h>

#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/colorimetry/color.h>
#include <skinscreen/km/mixing.h>
#include <skinscreen/io/image.h>
#include <skinscreen/library/library.h>

#include <QAction>
#include <QDir>
#include <QScopeGuard>
#include <QDockWidget>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QTextBrowser>
#include <QThread>
#include <QTest>
#include <QMimeData>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QUrl>

#include <gtest/gtest.h>
#include <random>

#include "fishdesign.h"
#include "studiowait.h"

using namespace skinscreen;
using namespace skinscreen::ui;

namespace {

using skinscreen::test::waitForPreview;

Lab labAt(const QImage& img, int x, int y) {
    const QColor c = img.pixelColor(x, y);
    return srgbToLab({c.redF(), c.greenF(), c.blueF()});
}

} // namespace

TEST(MainWindow, StartsWithTheSampleOnTheDefaultSkinAndPredictsOffTheGuiThread) {
    QSettings().clear();
    MainWindow w;
    w.show();
    EXPECT_EQ(w.currentSubstrateId(), QStringLiteral("monk-03"));
    EXPECT_TRUE(w.designPath().isEmpty());
    EXPECT_TRUE(w.isPreviewRunning()) << "the preview starts without blocking the constructor";
    ASSERT_TRUE(waitForPreview(w));
    EXPECT_EQ(w.predictedImage().size(), toQImage(sampleDesign()).size());
    EXPECT_GT(w.lastStats().pixels, 1000u);
    EXPECT_EQ(w.currentStrategy(), MappingStrategy::Direct);
    EXPECT_EQ(w.heatMapImage().size(), w.predictedImage().size());
    EXPECT_EQ(w.outOfGamutImage().size(), w.predictedImage().size());
    // A transparent corner shows the bare skin, not the design.
    const Lab corner = labAt(w.predictedImage(), 1, w.predictedImage().height() - 2);
    EXPECT_GT(corner.L, 85.0);
}

TEST(MainWindow, ChangingTheSkinIsUndoableAndRecomputes) {
    MainWindow w;
    ASSERT_TRUE(waitForPreview(w));
    const QImage before = w.predictedImage();
    ASSERT_TRUE(w.selectSubstrate(QStringLiteral("monk-09")));
    EXPECT_EQ(w.currentSubstrateId(), QStringLiteral("monk-09"));
    ASSERT_TRUE(waitForPreview(w));
    const Lab darkCorner = labAt(w.predictedImage(), 1, w.predictedImage().height() - 2);
    EXPECT_LT(darkCorner.L, 30.0) << "monk-09 is a dark skin";
    EXPECT_NE(before, w.predictedImage());
    EXPECT_TRUE(w.undoStack()->canUndo());
    w.undoStack()->undo();
    EXPECT_EQ(w.currentSubstrateId(), QStringLiteral("monk-03"));
    ASSERT_TRUE(waitForPreview(w));
    EXPECT_LT(deltaE2000(labAt(w.predictedImage(), 1, w.predictedImage().height() - 2),
                         labAt(before, 1, before.height() - 2)), 0.5);
    w.undoStack()->redo();
    EXPECT_EQ(w.currentSubstrateId(), QStringLiteral("monk-09"));
    EXPECT_FALSE(w.selectSubstrate(QStringLiteral("no-such-skin")));
}

TEST(MainWindow, OpensDropsAndRemembersDesignsAndKeepsTheDesignOnBadFiles) {
    QSettings().clear();
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("red.png"));
    ASSERT_TRUE(saveImage(png.toStdString(), Image::filled(40, 30, 0.9f, 0.1f, 0.1f), 8).ok());
    const QString bad = dir.filePath(QStringLiteral("bad.png"));
    {
        QFile f(bad);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("not an image");
    }
    MainWindow w;
    ASSERT_TRUE(waitForPreview(w));
    EXPECT_FALSE(w.openDesign(bad));
    EXPECT_TRUE(w.designPath().isEmpty()) << "a bad file must not replace the design";
    ASSERT_TRUE(w.openDesign(png));
    EXPECT_EQ(w.designPath(), png);
    ASSERT_TRUE(waitForPreview(w));
    EXPECT_EQ(w.predictedImage().size(), QSize(40, 30));
    EXPECT_EQ(w.recentFiles().value(0), QFileInfo(png).absoluteFilePath());
    w.undoStack()->undo();
    EXPECT_TRUE(w.designPath().isEmpty()) << "undo brings the sample back";

    // Drag and drop of a design file (what dragEnterEvent / dropEvent call).
    EXPECT_FALSE(MainWindow::canAcceptUrls({QUrl::fromLocalFile(dir.filePath(QStringLiteral("notes.txt")))}));
    EXPECT_TRUE(MainWindow::canAcceptUrls({QUrl::fromLocalFile(png)}));
    EXPECT_TRUE(w.openDroppedUrls({QUrl(QStringLiteral("https://example.invalid/a.png")), QUrl::fromLocalFile(png)}));
    EXPECT_EQ(w.designPath(), png);
}

TEST(MainWindow, StrategiesAreUndoableAndChangeThePrediction) {
    MainWindow w;
    ASSERT_TRUE(waitForPreview(w));
    ASSERT_TRUE(w.selectSubstrate(QStringLiteral("monk-06")));
    ASSERT_TRUE(waitForPreview(w));
    const QImage direct = w.predictedImage();
    const double directMean = w.lastStats().meanDeltaE00();
    w.selectStrategy(MappingStrategy::Morph);
    EXPECT_EQ(w.currentStrategy(), MappingStrategy::Morph);
    ASSERT_TRUE(waitForPreview(w));
    EXPECT_NE(direct, w.predictedImage());
    EXPECT_NE(directMean, w.lastStats().meanDeltaE00());
    w.undoStack()->undo();
    EXPECT_EQ(w.currentStrategy(), MappingStrategy::Direct);
    ASSERT_TRUE(waitForPreview(w));
    EXPECT_EQ(direct, w.predictedImage()) << "the LUT is rebuilt identically";
}

TEST(MainWindow, ViewModesShowTheOverlayAndHeatMap) {
    MainWindow w;
    w.resize(1000, 700);
    w.show();
    ASSERT_TRUE(w.selectSubstrate(QStringLiteral("monk-08")));
    ASSERT_TRUE(waitForPreview(w));
    // On a dark skin the yellow belly cannot show: the overlay hatches it, the heat map is hot.
    const QImage& overlay = w.outOfGamutImage();
    int hatched = 0;
    for (int y = 0; y < overlay.height(); y += 2)
        for (int x = 0; x < overlay.width(); x += 2)
            hatched += overlay.pixelColor(x, y) == QColor(255, 0, 255) ? 1 : 0;
    EXPECT_GT(hatched, 100);
    EXPECT_GT(w.lastStats().meanDeltaE00(), 5.0);
    for (auto mode : {CompareView::Mode::Split, CompareView::Mode::Toggle, CompareView::Mode::OutOfGamut,
                      CompareView::Mode::HeatMap, CompareView::Mode::SideBySide}) {
        w.setViewMode(mode);
        EXPECT_EQ(w.compareView()->mode(), mode);
        const QImage shot = w.compareView()->grab().toImage();
        EXPECT_FALSE(shot.isNull());
    }
    w.setViewMode(CompareView::Mode::Toggle);
    EXPECT_FALSE(w.compareView()->showingOriginal());
    QTest::keyClick(&w, Qt::Key_T);
    EXPECT_TRUE(w.compareView()->showingOriginal());
}

TEST(MainWindow, LargeDesignsShowAProxyFirst) {
    QTemporaryDir dir;
    const QString big = dir.filePath(QStringLiteral("big.png"));
    ASSERT_TRUE(saveImage(big.toStdString(), Image::filled(1800, 1000, 0.3f, 0.5f, 0.7f), 8).ok());
    MainWindow w;
    ASSERT_TRUE(waitForPreview(w));
    const int before = w.proxyPreviewsShown();
    ASSERT_TRUE(w.openDesign(big));
    ASSERT_TRUE(waitForPreview(w));
    EXPECT_EQ(w.proxyPreviewsShown(), before + 1);
    EXPECT_EQ(w.predictedImage().size(), QSize(1800, 1000)) << "full resolution after the proxy";
}

// A large design shows while it decodes (File ▸ Open): the rows read so far as a view-sized
// proxy and their look through the table already baked for the skin, before the open returns;
// then the design pane draws from the preview's tiles, not from a whole image.
TEST(MainWindow, ALargeDesignShowsWhileItDecodesThenFromTiles) {
    QTemporaryDir dir;
    const QString big = dir.filePath(QStringLiteral("big.png"));
    Image design = *skinscreen::testing::fishDesign(3000, 2000, 1);
    std::mt19937 rng(5); // texture: a file that takes a moment to decode, as artwork does
    for (std::size_t i = 0; i < design.pixelCount() * 4; ++i)
        if (i % 4 != 3) design.rgba[i] = std::clamp(design.rgba[i] + float(int(rng() % 9) - 4) / 255.f, 0.f, 1.f);
    ASSERT_TRUE(saveImage(big.toStdString(), design, 8).ok());
    MainWindow w;
    w.resize(1200, 800);
    w.show();
    ASSERT_TRUE(waitForPreview(w));
    std::vector<QSize> proxies, designSizes;
    QObject::connect(w.files(), &DocumentManager::designDecoding, &w,
                     [&](std::shared_ptr<const Image> proxy, const QSize& size) {
                         proxies.emplace_back(proxy->width, proxy->height);
                         designSizes.push_back(size);
                     });
    int looks = 0;
    QObject::connect(w.preview(), &PreviewController::imagesReady, &w, [&](const ViewImage& p, const ViewImage&, const ViewImage&, bool final) {
        if (!final && !p.tiles) ++looks; // a decoding look is a small image, not tiles
    });
    ASSERT_TRUE(w.openDesign(big));
    ASSERT_FALSE(proxies.empty()) << "shown while it decodes";
    EXPECT_EQ(proxies.back(), QSize(1000, 667)) << "a view-sized proxy (factor 3)";
    EXPECT_EQ(designSizes.back(), QSize(3000, 2000));
    for (int i = 0; i < 100 && looks == 0; ++i) QTest::qWait(20);
    EXPECT_GE(looks, 1) << "its look on the skin through the baked table";
    ASSERT_TRUE(waitForPreview(w));
    EXPECT_TRUE(w.compareView()->originalImage().tiles) << "the design pane draws from tiles";
    EXPECT_EQ(w.compareView()->originalImage().size(), QSize(3000, 2000));
    EXPECT_EQ(w.predictedImage().size(), QSize(3000, 2000));
    const QImage shot = w.compareView()->grab().toImage();
    EXPECT_FALSE(shot.isNull());
}

TEST(MainWindow, HighAccuracyPreviewUsesA65GridAndIsRemembered) {
    QSettings().clear();
    {
        MainWindow w;
        ASSERT_TRUE(waitForPreview(w));
        EXPECT_EQ(w.lutSize(), 33);
        w.setLutSize(65);
        ASSERT_TRUE(waitForPreview(w));
        EXPECT_EQ(w.lutSize(), 65);
        w.setLutSize(33);
    }
    QSettings().setValue(QStringLiteral("highAccuracyPreview"), true);
    MainWindow again;
    EXPECT_EQ(again.lutSize(), 65);
    QSettings().clear();
}

TEST(MainWindow, ANewDesignRefinesTheTableForItsColoursWithoutRebakingTheGrid) {
    QSettings().clear();
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("teal.png"));
    Image teal = Image::filled(40, 30, 0.46f, 0.61f, 0.56f);
    for (int x = 0; x < 40; ++x) // a ramp, so that it spans several cells
        teal.pixel(x, 0)[0] = 0.3f + 0.01f * x;
    ASSERT_TRUE(saveImage(png.toStdString(), teal, 8).ok());
    MainWindow w;
    ASSERT_TRUE(waitForPreview(w));
    const auto first = w.previewContext();
    ASSERT_TRUE(first && first->focusTiles) << "refined for the document's design, read from its tiles";
    EXPECT_EQ(first->focusTiles, w.document()->design());
    EXPECT_EQ(first->focusTiles->width(), sampleDesign().width) << "the first table is refined for the sample";
    ASSERT_TRUE(w.openDesign(png));
    ASSERT_TRUE(waitForPreview(w));
    const auto second = w.previewContext();
    ASSERT_NE(second, first) << "a refocused copy: whoever still reads the first keeps it";
    ASSERT_TRUE(second->focusTiles);
    EXPECT_EQ(second->focusTiles->width(), 40);
    EXPECT_EQ(second->lut.display, first->lut.display) << "the grid is kept";
    const LutFocus focus = focusOfTiles(*second->focusTiles, second->lutSize);
    EXPECT_EQ(focus.used, LutFocus::ofImage(second->focusTiles->toImage(), second->lutSize).used) << "the tiles' footprint is the whole's";
    for (std::size_t cell = 0; cell < second->lut.cellBlock.size(); ++cell)
        if (second->lut.cellBlock[cell] >= 0)
            EXPECT_TRUE(focus.covers(cell)) << cell;
}

TEST(PreviewTask, TheStudioBakeRefinesTheTableLikeTheCore) {
    // The pool's bake (blue slices, then the refinement's chunks on several threads) gives the
    // table the core bakes on one thread, refined cells included.
    const Device& device = referenceDevice();
    const Substrate& skin = *findSubstrate("monk-08");
    auto ctx = PreviewContext::create(device, skin, MappingStrategy::Direct, 33);
    startLutBake(ctx).waitForFinished();
    const PreviewPipeline pipe(device, skin, MappingStrategy::Direct);
    const SeparationLut core = *bakeLut(pipe, 33);
    ASSERT_GT(core.refinedCells(), 0u);
    EXPECT_EQ(ctx->lut.refinedCells(), core.refinedCells());
    EXPECT_EQ(ctx->lut.cellBlock, core.cellBlock);
    ASSERT_EQ(ctx->lut.blocks.size(), core.blocks.size());
    for (std::size_t i = 0; i < core.blocks.size(); ++i)
        ASSERT_NEAR(ctx->lut.blocks[i], core.blocks[i], 1e-6) << i;
}

TEST(PreviewTask, ARefocusedBakeRefinesForTheNewDesignOnTheSameGrid) {
    const Device& device = referenceDevice();
    const Substrate& skin = *findSubstrate("monk-10");
    const PreviewPipeline pipe(device, skin, MappingStrategy::Sgck);
    auto design = [](float g) {
        Image img = Image::filled(64, 8, 0.8f, g, 0.6f);
        for (int x = 0; x < 64; ++x)
            for (int y = 0; y < 8; ++y) {
                img.pixel(x, y)[0] = 0.5f + 0.5f * x / 63.f;
                img.pixel(x, y)[2] = 0.3f + 0.08f * y;
            }
        return std::make_shared<const Image>(img);
    };
    const auto a = design(0.55f), b = design(0.75f);
    auto ctx = PreviewContext::create(device, skin, MappingStrategy::Sgck, 33);
    ctx->focus = a;
    startLutBake(ctx).waitForFinished();
    ASSERT_TRUE(ctx->gridBaked);
    auto again = refocusedContext(*ctx, b);
    startLutBake(again).waitForFinished();
    for (const auto& [c, img] : {std::pair{ctx, a}, std::pair{again, b}}) {
        const LutFocus f = LutFocus::ofImage(*img, 33);
        const SeparationLut core = *bakeLut(pipe, 33, nullptr, &f);
        ASSERT_GT(core.refinedCells(), 0u);
        EXPECT_EQ(c->lut.display, core.display);
        EXPECT_EQ(c->lut.cellBlock, core.cellBlock);
        ASSERT_EQ(c->lut.blocks.size(), core.blocks.size());
        for (std::size_t i = 0; i < core.blocks.size(); ++i)
            ASSERT_NEAR(c->lut.blocks[i], core.blocks[i], 1e-6) << i;
    }
    EXPECT_NE(ctx->lut.cellBlock, again->lut.cellBlock) << "each design its own cells";
}

// Tools ▸ Ink Lab…: on a dark skin, the design's missed colours give a fifth ink; running is off
// the GUI thread with progress, Cancel stops it and changes nothing, "Use This Device" makes the
// five-ink device current (undoable) and the preview uses it.
TEST(MainWindow, TheInkLabDesignsAFifthInkForTheSkinAndItsDeviceIsUndoable) {
    MainWindow w;
    ASSERT_TRUE(waitForPreview(w));
    ASSERT_TRUE(w.selectSubstrate(QStringLiteral("monk-08")));
    ASSERT_TRUE(waitForPreview(w));
    InkLabDialog* lab = w.openInkLab();
    ASSERT_NE(lab, nullptr);
    QSignalSpy done(lab, &InkLabDialog::runFinished);
    // Cancel at once: nothing changes.
    lab->setTargets(InkLabDialog::Targets::ColorChecker);
    lab->run();
    EXPECT_TRUE(lab->isRunning());
    lab->cancel();
    ASSERT_TRUE(done.wait(60000));
    EXPECT_FALSE(lab->result().has_value());
    EXPECT_TRUE(lab->resultText().contains(QStringLiteral("Cancelled"))) << lab->resultText().toStdString();
    // The design's colours this skin misses.
    lab->setTargets(InkLabDialog::Targets::Design);
    lab->run();
    ASSERT_TRUE(done.wait(120000));
    ASSERT_TRUE(lab->result().has_value()) << lab->resultText().toStdString();
    const InkLabResult& r = *lab->result();
    EXPECT_FALSE(r.nothingToGain);
    EXPECT_GT(r.after.volume, r.before.volume);
    EXPECT_LT(r.meanAfter, r.meanBefore);
    EXPECT_FALSE(lab->plot().isNull());
    EXPECT_TRUE(lab->resultText().contains(QStringLiteral("→")));
    lab->useResult();
    EXPECT_EQ(w.device().inkCount(), 5);
    ASSERT_TRUE(waitForPreview(w));
    w.undoStack()->undo();
    EXPECT_EQ(w.device().inkCount(), 4);
    lab->close();
}

// Tools ▸ Replicate Skin…: a photo of model skin (a mottled birthmark with a dark crease under a
// warm light, a white card in the corner), white-balanced on the card, replicates outside the
// crease within 1 ΔE00; "Use as Design" makes it the design with the colorimetric mapping, in one
// undo step.
TEST(MainWindow, ReplicateSkinShowsThePredictionAndHeatMapAndUsesThePhotoAsTheDesign) {
    MainWindow w;
    ASSERT_TRUE(waitForPreview(w));
    const QSize sampleSize = w.predictedImage().size();
    const Substrate& skin = *findSubstrate("monk-03");
    const Mixer mixer(referenceDevice(), skin, Colorimeter());
    const Rgb card{0.93, 0.86, 0.72};
    const Xyz cx = linearSrgbToXyz(srgbDecode(card));
    const Xyz warm{cx.X / cx.Y * 100, 100, cx.Z / cx.Y * 100};
    Image photo = Image::filled(100, 80, 0, 0, 0, 1);
    for (int y = 0; y < 80; ++y)
        for (int x = 0; x < 100; ++x) {
            const double r = std::hypot(x - 50.0, (y - 40.0) * 1.2) / 28.0, m = std::max(0.0, 1 - r * r);
            Concentrations c(4);
            c << 0.004 + 0.01 * m, 0.01 + 0.03 * m, 0.02 + 0.05 * m, 0.005 + 0.02 * m * m;
            Lab lab = mixer.lab(c);
            if (x > 90) lab.L *= 0.15 + 0.03 * (100 - x);
            if (x < 8 && y < 8) lab = {92, 0, 0};
            const Rgb e = srgbEncode(xyzToLinearSrgb(bradfordAdapt(labToXyz(lab, kD65WhiteSrgb), kD65WhiteSrgb, warm)));
            float* p = photo.pixel(x, y);
            p[0] = float(std::clamp(e.r, 0.0, 1.0)), p[1] = float(std::clamp(e.g, 0.0, 1.0)), p[2] = float(std::clamp(e.b, 0.0, 1.0));
        }
    ReplicateDialog* d = w.openReplicateSkin();
    d->setPhoto(photo, QStringLiteral("birthmark.png"));
    EXPECT_FALSE(d->setWhiteReference(QPoint(200, 3)));
    ASSERT_TRUE(d->setWhiteReference(QPoint(3, 3)));
    QSignalSpy done(d, &ReplicateDialog::runFinished);
    d->run();
    EXPECT_TRUE(d->isRunning());
    ASSERT_TRUE(done.wait(60000));
    ASSERT_TRUE(d->result().has_value()) << d->statsText().toStdString();
    const ReplicationStats& s = d->result()->stats;
    EXPECT_LT(s.meanReachable, 1.0);
    EXPECT_GT(s.unreachableShare, 0.02);
    EXPECT_GT(s.mean, s.meanReachable);
    EXPECT_TRUE(d->statsText().contains(QStringLiteral("no ink reaches"))) << d->statsText().toStdString();
    // SKINSCREEN_DOC_IMAGES=DIR regenerates the user guide's picture of the dialog.
    if (const QString docs = qEnvironmentVariable("SKINSCREEN_DOC_IMAGES"); !docs.isEmpty()) {
        d->show();
        QTest::qWait(100);
        d->grab().save(docs + QStringLiteral("/replicate-skin.png"));
    }
    const MappingStrategy before = w.currentStrategy();
    d->useResult();
    EXPECT_EQ(w.currentStrategy(), MappingStrategy::Hpminde);
    ASSERT_TRUE(waitForPreview(w));
    EXPECT_EQ(w.predictedImage().size(), QSize(100, 80));
    w.undoStack()->undo(); // one step: design and strategy
    EXPECT_EQ(w.currentStrategy(), before);
    ASSERT_TRUE(waitForPreview(w));
    EXPECT_EQ(w.predictedImage().size(), sampleSize);
    d->close();
}

namespace {
QAction* menuAction(QWidget* w, const QStringList& path) {
    QList<QAction*> actions = static_cast<QMainWindow*>(w)->menuBar()->actions();
    QAction* found = nullptr;
    for (const QString& name : path) {
        found = nullptr;
        for (QAction* a : actions)
            if (a->text().remove(QLatin1Char('&')) == name) found = a;
        if (!found) return nullptr;
        if (found->menu()) actions = found->menu()->actions();
    }
    return found;
}
} // namespace

// Issue 31, items 5 and 9: the window's layout is remembered, View ▸ Panels brings a closed dock
// back, the view modes are menu items with shortcuts, File ▸ New starts again, Help has the
// user guide and the shortcuts.
TEST(MainWindow, RemembersItsLayoutAndOffersPanelsModesNewProjectAndHelp) {
    // Settings of its own: another test closing a window meanwhile saves its layout elsewhere.
    const QString app = QCoreApplication::applicationName();
    QCoreApplication::setApplicationName(app + QStringLiteral("-layout"));
    const auto restoreName = qScopeGuard([&] { QCoreApplication::setApplicationName(app); });
    QSettings().remove(QStringLiteral("window"));
    QSize closedAt;
    {
        MainWindow a;
        a.show();
        a.resize(1530, 980); // not the 1280 × 760 a new window opens at (and above its minimum)
        QTest::qWait(20);
        closedAt = a.size();
        EXPECT_NE(closedAt, QSize(1280, 760));
        auto* machine = a.findChild<QDockWidget*>(QStringLiteral("machineDock"));
        ASSERT_NE(machine, nullptr);
        machine->close();
        QTest::qWait(20);
        EXPECT_TRUE(a.close());
    }
    {
        MainWindow b;
        b.show();
        QTest::qWait(20);
        EXPECT_EQ(b.size(), closedAt);
        auto* machine = b.findChild<QDockWidget*>(QStringLiteral("machineDock"));
        EXPECT_FALSE(machine->isVisible()) << "the closed dock stays closed";
        QAction* panel = menuAction(&b, {QStringLiteral("View"), QStringLiteral("Panels"), QStringLiteral("Machine")});
        ASSERT_NE(panel, nullptr);
        panel->trigger();
        EXPECT_TRUE(machine->isVisible()) << "View ▸ Panels brings it back";
        // View ▸ View Mode: the heat map by its shortcut's action; the toolbar's box follows.
        QAction* heat = menuAction(&b, {QStringLiteral("View"), QStringLiteral("View Mode"), QStringLiteral("ΔE00 heat map")});
        ASSERT_NE(heat, nullptr);
        EXPECT_EQ(heat->shortcut(), QKeySequence(QStringLiteral("Alt+5")));
        heat->trigger();
        EXPECT_EQ(b.compareView()->mode(), CompareView::Mode::HeatMap);
        // Help: the shortcuts read from the menus, and the guide compiled in.
        const QString keys = b.shortcutsText();
        for (const QKeySequence& k : {QKeySequence(QKeySequence::New), QKeySequence(QKeySequence::Open), QKeySequence(QKeySequence::Undo),
                                      QKeySequence(QKeySequence::HelpContents), QKeySequence(QStringLiteral("Alt+5"))})
            EXPECT_TRUE(keys.contains(k.toString(QKeySequence::NativeText).toHtmlEscaped())) << k.toString().toStdString();
        EXPECT_TRUE(keys.contains(QStringLiteral("File ▸ New Project")));
        b.showUserGuide();
        auto* guide = b.findChild<QTextBrowser*>(QStringLiteral("userGuideText"));
        ASSERT_NE(guide, nullptr);
        EXPECT_TRUE(guide->toPlainText().contains(QStringLiteral("Pick from Photo"))) << "the user guide is there";
        // File ▸ New: asks about the changes, then the sample, untitled, nothing to undo.
        ASSERT_TRUE(b.selectSubstrate(QStringLiteral("monk-08")));
        QStringList asked;
        b.setPromptAnswer([&](const QString& q) { asked << q; return QMessageBox::Discard; });
        QAction* fresh = menuAction(&b, {QStringLiteral("File"), QStringLiteral("New Project")});
        ASSERT_NE(fresh, nullptr);
        EXPECT_EQ(fresh->shortcut(), QKeySequence(QKeySequence::New));
        fresh->trigger();
        EXPECT_EQ(asked.size(), 1);
        EXPECT_EQ(b.document()->designSource().storage, ProjectDesign::Storage::Sample);
        EXPECT_TRUE(b.document()->filePath().isEmpty());
        EXPECT_EQ(b.undoStack()->count(), 0);
        EXPECT_FALSE(b.document()->isModified());
        EXPECT_NE(menuAction(&b, {QStringLiteral("File"), QStringLiteral("Close Window")}), nullptr);
    }
    QSettings().remove(QStringLiteral("window"));
}

// A preview task that has finished on the pool while the window was busy has its finished()
// still queued. A change then must not start the next job at once: the queued notification
// acted on the new job's stage, and a table that was never baked was applied (a crash seen
// under load in DesignColour.AnEmbeddedDisplayP3OrAdobeRgbDesignPreviewsAsItsSrgbConversion).
// On a tiny design the first look's apply finishes at once: the window is made to look away
// right after it starts (gamutsReady), then the skin changes.
TEST(MainWindow, AChangeWhileAFinishedTaskIsUnnoticedRestartsThePreviewSafely) {
    QTemporaryDir dir;
    const QString tiny = dir.filePath(QStringLiteral("tiny.png"));
    QImage img(48, 24, QImage::Format_ARGB32);
    img.fill(QColor(20, 120, 200));
    ASSERT_TRUE(img.save(tiny));
    MainWindow w;
    ASSERT_TRUE(w.openDesign(tiny));
    ASSERT_TRUE(waitForPreview(w));
    QStringList skins{QStringLiteral("monk-02"), QStringLiteral("monk-07"), QStringLiteral("monk-05"), QStringLiteral("monk-09"),
                      QStringLiteral("monk-03")};
    skins.removeAll(w.document()->substrateId()); // each selection a change
    for (int round = 0; round < 4; ++round) {
        QSignalSpy firstLook(w.preview(), &PreviewController::gamutsReady);
        ASSERT_TRUE(w.selectSubstrate(skins[(2 * round) % skins.size()]));
        // Returns as it is emitted, the first look just started (at once for a skin whose quick
        // table is kept: a neighbour baked while idle; for a skin not seen, after its sketch,
        // as the full table's look starts).
        ASSERT_TRUE(!firstLook.isEmpty() || firstLook.wait(60000));
        QThread::msleep(100); // the first look's apply finishes; its finished() waits in the queue
        const QString next = skins[(2 * round + 1) % skins.size()];
        ASSERT_TRUE(w.selectSubstrate(next));
        ASSERT_TRUE(waitForPreview(w)) << round;
        ASSERT_TRUE(w.preview()->lastOutput());
        ASSERT_TRUE(w.preview()->context() && w.preview()->context()->pipeline);
        EXPECT_EQ(w.preview()->context()->substrate.id, next.toStdString()) << round;
    }
}

// Issue 29: a skin the studio has not seen (its gamut takes about 0.4 s to build) is shown first
// as a sketch, whose gamut is built from a tenth of the mixtures, then by the full table; the
// full gamut, not the sketch's, is what the gamut panel is given and the next contexts reuse.
TEST(MainWindow, ASkinNotSeenIsSketchedFirstThenTheFullTableAndItsGamutAreKept) {
    MainWindow w;
    ASSERT_TRUE(waitForPreview(w));
    const QString far = w.document()->substrateId() == QStringLiteral("monk-10") ? QStringLiteral("monk-01") : QStringLiteral("monk-10");
    std::vector<bool> looks; // each look shown: final or not
    QObject::connect(w.preview(), &PreviewController::imagesReady, &w,
                     [&](const ViewImage&, const ViewImage&, const ViewImage&, bool final) { looks.push_back(final); });
    std::vector<std::shared_ptr<const GamutDescriptor>> shown;
    QObject::connect(w.preview(), &PreviewController::gamutsReady, &w,
                     [&](std::shared_ptr<const GamutDescriptor> skin, const QString&, std::shared_ptr<const GamutDescriptor>) { shown.push_back(skin); });
    ASSERT_TRUE(w.selectSubstrate(far));
    ASSERT_TRUE(waitForPreview(w));
    ASSERT_GE(looks.size(), 2u);
    EXPECT_FALSE(looks.front()) << "a first look before the full table";
    EXPECT_TRUE(looks.back());
    const auto ctx = w.preview()->context();
    ASSERT_TRUE(ctx && ctx->pipeline);
    EXPECT_FALSE(ctx->sketch);
    const GamutDescriptor full = GamutDescriptor::fromDevice(ctx->device, ctx->substrate);
    EXPECT_EQ(ctx->pipeline->gamut().volume(), full.volume()) << "the full table's gamut is the full sampling's";
    ASSERT_EQ(shown.size(), 1u) << "the panel is given the skin's gamut once, not the sketch's";
    EXPECT_EQ(shown.front()->volume(), full.volume());
    // Back and forth: the skin's gamut is kept, so its next first look is no sketch but the 17³
    // table over the full gamut (whose volume it shares).
    ASSERT_TRUE(w.selectSubstrate(QStringLiteral("monk-05") == far ? QStringLiteral("monk-06") : QStringLiteral("monk-05")));
    ASSERT_TRUE(waitForPreview(w));
    shown.clear();
    ASSERT_TRUE(w.selectSubstrate(far));
    ASSERT_TRUE(waitForPreview(w));
    ASSERT_FALSE(shown.empty());
    EXPECT_EQ(shown.front()->volume(), full.volume());
}

// Issue 31, item 5: at 1600 px wide the canvas got ~400 px and the gamut plot ~570. A new
// window gives the canvas most of its width, the panels a fifth each.
TEST(MainWindow, TheCanvasComesFirstInANewWindow) {
    QSettings().remove(QStringLiteral("window"));
    MainWindow w;
    w.resize(1600, 1000);
    w.show();
    QTest::qWait(50);
    const int canvas = w.compareView()->width();
    std::printf("at %d px: canvas %d px", w.width(), canvas);
    for (QDockWidget* d : w.findChildren<QDockWidget*>(QString(), Qt::FindDirectChildrenOnly))
        if (d->isVisible() && !d->visibleRegion().isEmpty()) { // the front tab of each group
            std::printf(", %s %d px (min %d)", d->objectName().toStdString().c_str(), d->width(), d->minimumSizeHint().width());
            EXPECT_LE(d->width(), 1600 / 4) << d->objectName().toStdString();
        }
    std::printf("\n");
    EXPECT_GE(canvas, 1600 / 2) << "the canvas first";
    // At the machine its panel is what matters: raised, the Machine dock is wide enough for its
    // controls (a fifth of the window cut off the jog pad), and the canvas still has room.
    QDockWidget* machine = w.findChild<QDockWidget*>(QStringLiteral("machineDock"));
    ASSERT_NE(machine, nullptr);
    machine->raise();
    machine->show();
    QTest::qWait(50);
    auto* panel = w.machinePanel();
    std::printf("machine dock %d px, its panel needs %d px; canvas %d px\n", machine->width(), panel->minimumSizeHint().width(),
                w.compareView()->width());
    EXPECT_GE(machine->width(), panel->minimumSizeHint().width()) << "no control cut off";
    EXPECT_LE(panel->minimumSizeHint().width(), 480) << "the panel fits a narrow dock";
    EXPECT_GE(w.compareView()->width(), 1600 / 3);
}
