// Tools ▸ Ageing…: the canvas shows today's tattoo beside the aged one, the slider's age is one
// undo step (merged while dragged) and saved in the project, year 0 is today's, and the details
// at risk are listed as the view marks them.
#include <ageingpanel.h>
#include <ageingview.h>
#include <mainwindow.h>
#include <previewcontroller.h>
#include <studiodocument.h>

#include <skinscreen/ageing/ageing.h>
#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/io/image.h>
#include <skinscreen/km/mixing.h>
#include <skinscreen/library/library.h>
#include <skinscreen/project/project.h>

#include <QTemporaryDir>

#include <QListWidget>
#include <QSettings>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

#include <gtest/gtest.h>

using namespace skinscreen;
using namespace skinscreen::ui;

namespace {
int maxDifference(const QImage& a, const QImage& b) {
    const QImage x = a.convertToFormat(QImage::Format_RGBA8888), y = b.convertToFormat(QImage::Format_RGBA8888);
    if (x.size() != y.size()) return 255;
    int worst = 0;
    for (int r = 0; r < x.height(); ++r) {
        const uchar* p = x.constScanLine(r);
        const uchar* q = y.constScanLine(r);
        for (int i = 0; i < x.width() * 4; ++i) worst = std::max(worst, std::abs(int(p[i]) - int(q[i])));
    }
    return worst;
}
} // namespace

TEST(Ageing, TheStudioShowsTheTattooAgedUndoablyWithTheDetailsAtRisk) {
    QSettings().clear();
    MainWindow w;
    w.resize(1280, 800);
    w.show();
    ASSERT_TRUE(w.selectSubstrate(QStringLiteral("monk-05")));
    QSignalSpy done(&w, &MainWindow::previewFinished);
    for (int i = 0; i < 600 && (w.isPreviewRunning() || !w.preview()->isBaked()); ++i) done.wait(100);
    AgeingPanel* panel = w.showAgeing();
    EXPECT_TRUE(w.isShowingAgeing());
    QSignalSpy aged(panel, &AgeingPanel::aged);
    ASSERT_TRUE(aged.wait(60000)) << "the first look at 10 years";
    AgeingView* view = w.findChild<AgeingView*>();
    ASSERT_NE(view, nullptr);
    ASSERT_FALSE(view->aged().isNull());
    const QImage tenYears = view->aged();
    EXPECT_GT(maxDifference(view->today(), tenYears), 20) << "ten years show";
    EXPECT_EQ(panel->detailsList()->count(), int(view->atRisk().size()));
    // The slider's age: one undo step for a drag, kept in the project.
    QUndoStack* undo = w.document()->undoStack();
    const int before = undo->count();
    aged.clear();
    panel->setYears(15, true);
    panel->setYears(20, true);
    EXPECT_EQ(undo->count(), before + 1);
    ASSERT_TRUE(w.document()->ageing().has_value());
    EXPECT_EQ(w.document()->ageing()->years, 20);
    for (int i = 0; i < 600 && (panel->isWorking() || aged.isEmpty()); ++i) QTest::qWait(50);
    for (int i = 0; i < 100 && panel->isWorking(); ++i) QTest::qWait(50);
    EXPECT_GT(maxDifference(tenYears, view->aged()), 3) << "twenty years are not ten";
    auto back = parseProjectJson(projectToJson(w.document()->project()), "t");
    ASSERT_TRUE(back && back->ageing);
    EXPECT_EQ(back->ageing->years, 20);
    undo->undo();
    EXPECT_FALSE(w.document()->ageing().has_value()) << "back to the defaults";
    // Fitted to the client's own old tattoo: a "photo" of the sample aged 12 years with σ₁₀
    // 0.7 mm, written by the CLI's engine here (the same core), framed as its design.
    {
        QTemporaryDir dir;
        const QString designPath = dir.filePath(QStringLiteral("old.png")), photoPath = dir.filePath(QStringLiteral("old-photo.png"));
        const Image design = w.document()->effectiveDesign()->toImage();
        ASSERT_TRUE(saveImage(designPath.toStdString(), design, 8));
        const Image small = downscaleToFit(design, 512);
        const auto ctx = w.preview()->context();
        auto in = ageingInput(small, ctx->lut, ctx->device, ctx->pipeline->substrateLab(), w.document()->placement().widthMm);
        ASSERT_TRUE(in);
        AgeingSettings truth;
        truth.sigma10Mm = 0.7;
        auto old = ageDesign(*in, ctx->device, ConcentrationColours(Mixer(ctx->device, ctx->substrate, Colorimeter())), 12, truth);
        ASSERT_TRUE(old);
        ASSERT_TRUE(saveImage(photoPath.toStdString(), old->image, 8));
        QSignalSpy fitted(panel, &AgeingPanel::fitted);
        const int steps = undo->index();
        panel->fitToOldTattoo(designPath, photoPath, 12);
        ASSERT_TRUE(fitted.wait(120000));
        EXPECT_TRUE(fitted.front().at(0).toString().isEmpty()) << fitted.front().at(0).toString().toStdString();
        ASSERT_TRUE(w.document()->ageing().has_value());
        EXPECT_NEAR(w.document()->ageing()->settings.sigma10Mm, 0.7, 0.1);
        EXPECT_EQ(undo->index(), steps + 1) << "one undo step";
        undo->undo();
    }
    // The skin asked to change by then (Skin then: Monk 08): the bare skin of the aged tattoo is
    // that skin's.
    {
        ProjectAgeing later;
        later.years = 10;
        later.settings.agedSkinId = "monk-08";
        aged.clear();
        w.document()->editAgeing(later, QStringLiteral("Skin then"));
        for (int i = 0; i < 600 && (panel->isWorking() || aged.isEmpty()); ++i) QTest::qWait(50);
        for (int i = 0; i < 100 && panel->isWorking(); ++i) QTest::qWait(50);
        const QColor corner = view->aged().pixelColor(0, 0);
        const Lab want = Mixer(w.document()->device(), *findSubstrate("monk-08"), Colorimeter()).substrateLab();
        EXPECT_LT(deltaE2000(srgbToLab(Rgb{corner.redF(), corner.greenF(), corner.blueF()}), want), 1.5);
        undo->undo();
    }
    // Year 0 is today's preview.
    aged.clear();
    panel->setYears(0);
    for (int i = 0; i < 600 && (panel->isWorking() || aged.isEmpty()); ++i) QTest::qWait(50);
    EXPECT_LE(maxDifference(view->today(), view->aged()), 1);
    EXPECT_TRUE(view->atRisk().empty());
}
