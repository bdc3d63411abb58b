// Cover-ups in the studio: the old tattoo loaded (an image of its outline), planned under the
// fish on the pool, the four pictures and the figures shown, alignment undoable, the plan's
// added ink as the tattoo job (the outline that is already there is not tattooed again), the
// cover-up saved with the project, and bad files refused.
#include <compareview.h>
#include <coverupcontroller.h>
#include <coveruppanel.h>
#include <fabricationdialog.h>
#include <mainwindow.h>
#include <designloader.h>
#include <previewcontroller.h>

#include <skinscreen/fabrication/jobbuilder.h>
#include <skinscreen/library/library.h>
#include <skinscreen/project/project.h>

#include <QBuffer>
#include <QMouseEvent>
#include <QDoubleSpinBox>
#include <QFile>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <gtest/gtest.h>

using namespace skinscreen;
using namespace skinscreen::ui;

namespace {

bool waitForPlan(CoverupController& c, int seconds = 120) {
    for (int i = 0; i < seconds * 20; ++i) {
        if (!c.isPlanning() && (c.outcome() || !c.lastError().isEmpty())) return true;
        QTest::qWait(50);
    }
    return false;
}

// The fish's dark outline alone: the old tattoo an artist goes over with the whole fish.
QImage outlineOf(const Image& design) {
    QImage img(design.width, design.height, QImage::Format_ARGB32);
    img.fill(Qt::transparent);
    for (int y = 0; y < design.height; ++y)
        for (int x = 0; x < design.width; ++x) {
            const float* p = design.pixel(x, y);
            if (p[3] > 0.99f && p[0] < 0.15f && p[1] < 0.15f && p[2] < 0.15f)
                img.setPixelColor(x, y, QColor::fromRgbF(p[0], p[1], p[2], 1));
        }
    return img;
}

std::size_t inkPixels(const TattooJob& job, const char* id) {
    for (const JobInk& i : job.inks)
        if (i.id == id) return i.pixels;
    return 0;
}

} // namespace

TEST(Coverup, TheStudioPlansACoverupUndoablyAndTattoosTheAddedInkOnly) {
    QSettings().clear();
    MainWindow w;
    w.resize(1400, 900);
    w.show();
    ASSERT_TRUE(w.selectSubstrate(QStringLiteral("monk-02")));
    QTemporaryDir dir;
    const Image design = w.document()->effectiveDesign()->toImage();
    const QString oldPath = dir.filePath(QStringLiteral("old-outline.png"));
    ASSERT_TRUE(outlineOf(design).save(oldPath));
    CoverupController& c = *w.coverup();
    CoverupPanel& panel = *w.coverupPanel();
    QUndoStack* undo = w.undoStack();
    const int before = undo->count();
    QSignalSpy started(&c, &CoverupController::planningStarted);
    QString error;
    ASSERT_TRUE(c.loadOld(oldPath, std::nullopt, &error)) << error.toStdString();
    EXPECT_EQ(undo->count(), before + 1);
    ASSERT_TRUE(w.document()->coverup().has_value());
    EXPECT_EQ(w.document()->coverup()->fileName, "old-outline.png");
    EXPECT_TRUE(c.isPlanning());
    ASSERT_TRUE(waitForPlan(c));
    EXPECT_GE(started.count(), 1) << "planned on the pool";
    ASSERT_TRUE(c.outcome()) << c.lastError().toStdString();
    EXPECT_TRUE(c.isCurrent());
    const CoverupPlan& plan = *c.outcome()->plan;
    EXPECT_LE(plan.meanDeltaE, plan.naiveMeanDeltaE + 0.05) << "never worse than the rule";
    for (int i = 0; i < 4; ++i) EXPECT_EQ(panel.pane(i)->image().size(), QSize(design.width, design.height)) << "pane " << i;
    EXPECT_TRUE(panel.figuresText().contains(QStringLiteral("Eq. 10"))) << panel.figuresText().toStdString();
    EXPECT_GT(panel.pairRows(), 1);
    EXPECT_FALSE(panel.cancelButton()->isEnabled());

    // Aligning is undoable; a spin box's steps merge into one command.
    const auto planned = c.outcome();
    panel.offsetX()->setValue(3);
    panel.offsetX()->setValue(5);
    EXPECT_DOUBLE_EQ(w.document()->coverup()->dx, 5);
    EXPECT_EQ(undo->count(), before + 2);
    EXPECT_TRUE(c.isPlanning());
    EXPECT_FALSE(c.isCurrent());
    ASSERT_TRUE(waitForPlan(c));
    EXPECT_NE(c.outcome(), planned) << "replanned for the new alignment: " << c.lastError().toStdString();
    undo->undo();
    EXPECT_DOUBLE_EQ(w.document()->coverup()->dx, 0);
    EXPECT_DOUBLE_EQ(panel.offsetX()->value(), 0);
    ASSERT_TRUE(waitForPlan(c));
    // The opacity is drawn, not planned.
    const auto current = c.outcome();
    panel.opacitySlider()->setValue(80);
    EXPECT_DOUBLE_EQ(w.document()->coverup()->opacity, 0.8);
    EXPECT_FALSE(c.isPlanning());
    EXPECT_EQ(c.outcome(), current);
    EXPECT_TRUE(c.isCurrent());

    // Prepare Tattoo Job writes the added ink only: the outline already in the skin is not
    // tattooed again, the rest of the fish is.
    FabricationDialog* d = w.openFabricationDialog();
    ASSERT_NE(d, nullptr);
    EXPECT_TRUE(d->isCoverup());
    d->setWidthMm(40);
    QSignalSpy prepared(d, &FabricationDialog::prepared);
    d->prepare();
    ASSERT_TRUE(prepared.wait(120000));
    ASSERT_TRUE(prepared.takeFirst().at(0).toBool()) << d->lastError().toStdString();
    ASSERT_NE(d->job(), nullptr);
    EXPECT_EQ(d->job()->strategy, "coverup");
    EXPECT_TRUE(d->summaryText().contains(QStringLiteral("Cover-up"))) << d->summaryText().toStdString();
    JobRequest plain;
    plain.device = w.document()->device();
    plain.substrate = w.document()->substrate();
    plain.placement = d->job()->placement;
    plain.placement.widthMm = 40;
    auto full = buildJobFromDesign(design, plain);
    ASSERT_TRUE(full.ok()) << full.error().message;
    // Machine pixels over the old outline's core (its design pixel and neighbours are outline):
    // the whole fish inks them all, the cover-up (almost) none.
    const QImage outline = outlineOf(design);
    auto cb = liftoffMapsFromJob(*d->job());
    auto fb = liftoffMapsFromJob(*full);
    ASSERT_TRUE(cb.ok() && fb.ok());
    ASSERT_EQ(cb->width, fb->width);
    std::size_t core = 0, coreFull = 0, coreCover = 0;
    auto inked = [](const LiftoffMaps& m, std::size_t i) {
        for (const auto& l : m.liftoffMm)
            if (!std::isnan(l[i])) return true;
        return false;
    };
    for (int r = 0; r < cb->height; ++r)
        for (int col = 0; col < cb->width; ++col) {
            const int x = int((col + 0.5) * design.width / cb->width), y = int((r + 0.5) * design.height / cb->height);
            bool all = true;
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx) all = all && outline.valid(x + dx, y + dy) && qAlpha(outline.pixel(x + dx, y + dy)) == 255;
            if (!all) continue;
            const std::size_t i = std::size_t(r) * cb->width + col;
            ++core;
            coreFull += inked(*fb, i);
            coreCover += inked(*cb, i);
        }
    std::printf("over the old outline's core (%zu machine pixels): whole fish inks %zu, the cover-up %zu; all inks %zu vs %zu\n", core,
                coreFull, coreCover, d->job()->inkedPixels(), full->inkedPixels());
    ASSERT_GT(core, 50u);
    EXPECT_EQ(coreFull, core);
    EXPECT_LT(double(coreCover), 0.05 * double(core)) << "the old outline is not tattooed again";
    EXPECT_GT(inkPixels(*d->job(), "C"), inkPixels(*full, "C") / 2) << "the body still is";
    d->close();

    // Saved with the project and back.
    const QString project = dir.filePath(QStringLiteral("coverup.skinscreen"));
    ASSERT_TRUE(w.saveProjectAs(project));
    auto loaded = loadProjectFile(project.toStdString());
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    ASSERT_TRUE(loaded->coverup.has_value());
    EXPECT_EQ(*loaded->coverup, *w.document()->coverup());

    // Removing is undoable too.
    c.remove();
    EXPECT_FALSE(w.document()->coverup().has_value());
    EXPECT_EQ(c.outcome(), nullptr);
    undo->undo();
    ASSERT_TRUE(w.document()->coverup().has_value());
    ASSERT_TRUE(waitForPlan(c));
    EXPECT_TRUE(c.outcome());

    // A file that is not an old tattoo: refused, nothing changes.
    const QString bad = dir.filePath(QStringLiteral("bad.png"));
    {
        QFile f(bad);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("not a PNG at all");
    }
    const int count = undo->count();
    EXPECT_FALSE(c.loadOld(bad, std::nullopt, &error));
    EXPECT_FALSE(error.isEmpty());
    EXPECT_EQ(undo->count(), count);
    const QString badJob = dir.filePath(QStringLiteral("bad.json"));
    {
        QFile f(badJob);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("{\"format\": \"skinscreen.job\", \"version\": 1}");
    }
    EXPECT_FALSE(c.loadOld(badJob, std::nullopt, &error));
    EXPECT_TRUE(error.contains(QStringLiteral("bad.json"))) << error.toStdString();
    EXPECT_EQ(undo->count(), count);
}

// The planning work stops when asked (the panel's Cancel), with a message and no outcome; an old
// job of another device gives the reason.
TEST(Coverup, PlanningIsCancellableAndAWrongJobSaysWhy) {
    CoverupRequest r;
    r.device = referenceDevice();
    r.skin = r.oldSkin = *findSubstrate("monk-03");
    r.design = StudioDocument::tiledDesign(sampleDesign());
    QImage old = outlineOf(r.design->toImage());
    QByteArray png;
    {
        QBuffer buf(&png);
        buf.open(QIODevice::WriteOnly);
        old.save(&buf, "PNG");
    }
    r.setup.fileName = "old.png";
    r.setup.bytes = png.toStdString();
    r.setup.sha1 = sha1Hex(r.setup.bytes);
    RunControl cancelled;
    cancelled.cancel();
    auto stopped = planStudioCoverup(r, cancelled);
    ASSERT_FALSE(stopped.ok());
    EXPECT_EQ(stopped.error().code, ErrorCode::Cancelled);
    std::vector<double> seen;
    auto done = planStudioCoverup(r, RunControl([&](double x, const Message&) { seen.push_back(x); }));
    ASSERT_TRUE(done.ok()) << done.error().message;
    ASSERT_GE(seen.size(), 3u);
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end())) << "progress only goes forward";
    EXPECT_DOUBLE_EQ(seen.back(), 1.0);
    // An old job from another device.
    JobRequest jr;
    jr.device = referenceDevice();
    jr.device.name = "Another ink set";
    jr.substrate = r.skin;
    jr.placement.widthMm = 20;
    auto job = buildJobFromDesign(r.design->toImage(), jr);
    ASSERT_TRUE(job.ok());
    r.setup.oldKind = ProjectCoverup::OldKind::Job;
    r.setup.bytes = jobToJson(*job);
    r.setup.fileName = "old.job.json";
    auto wrong = planStudioCoverup(r);
    ASSERT_FALSE(wrong.ok());
    EXPECT_NE(wrong.error().message.find("Another ink set"), std::string::npos) << wrong.error().message;
}

// Issue 31, item 10: the cover-up on the main canvas. The old tattoo under the new design (drag
// it there to align: one undoable step, replanned), the plan and the rule of thumb as view modes,
// at the canvas's size rather than the panel's thumbnails; and the figure that tells the old
// ink's effect from the skin's gamut.
TEST(Coverup, TheMainCanvasShowsTheCoverupAndADragAlignsIt) {
    QSettings().clear();
    MainWindow w;
    w.resize(1400, 900);
    w.show();
    ASSERT_TRUE(w.selectSubstrate(QStringLiteral("monk-08")));
    QTemporaryDir dir;
    const Image design = w.document()->effectiveDesign()->toImage();
    const QString oldPath = dir.filePath(QStringLiteral("old-outline.png"));
    ASSERT_TRUE(outlineOf(design).save(oldPath));
    CoverupController& c = *w.coverup();
    CompareView* view = w.compareView();
    EXPECT_FALSE(view->hasCoverup());
    ASSERT_TRUE(c.loadOld(oldPath));
    ASSERT_TRUE(waitForPlan(c));
    ASSERT_TRUE(c.outcome()) << c.lastError().toStdString();
    QTest::qWait(20);
    ASSERT_TRUE(view->hasCoverup());
    // Show on Canvas switches the canvas to the alignment view.
    w.coverupPanel()->findChild<QPushButton*>(QStringLiteral("coverupShowOnCanvas"))->click();
    EXPECT_EQ(view->mode(), CompareView::Mode::CoverupAlign);
    const QImage shot = view->grab().toImage();
    if (const QByteArray keep = qgetenv("SKINSCREEN_KEEP_SHOT"); !keep.isEmpty()) shot.save(QString::fromLocal8Bit(keep));
    EXPECT_GT(view->zoom() * design.width, 500) << "the canvas's size, not a thumbnail";
    // The old outline is drawn where the design's outline is (aligned by default): a pixel of the
    // outline's core shows dark in the alignment view.
    const QImage outline = outlineOf(design);
    QPoint core(-1, -1);
    for (int y = 3; y < design.height - 3 && core.x() < 0; ++y)
        for (int x = 3; x < design.width - 3 && core.x() < 0; ++x) {
            bool all = true;
            for (int dy = -3; dy <= 3; ++dy)
                for (int dx = -3; dx <= 3; ++dx) all = all && qAlpha(outline.pixel(x + dx, y + dy)) == 255;
            if (all) core = {x, y};
        }
    ASSERT_GE(core.x(), 0);
    // A drag of 40 screen pixels to the right moves the old tattoo by 40 / zoom design pixels.
    const QImage oldBefore = c.outcome()->oldOnSkin;
    const int before = w.undoStack()->count();
    const double z = view->zoom();
    const QPoint from = view->rect().center();
    QTest::mousePress(view, Qt::LeftButton, {}, from);
    QMouseEvent move(QEvent::MouseMove, QPointF(from + QPoint(40, 0)), view->mapToGlobal(QPointF(from + QPoint(40, 0))), Qt::NoButton,
                     Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(view, &move);
    EXPECT_NEAR(view->alignDrag().x(), 40 / z, 1e-6) << "drawn where it is dragged while dragging";
    QTest::mouseRelease(view, Qt::LeftButton, {}, from + QPoint(40, 0));
    EXPECT_EQ(w.undoStack()->count(), before + 1) << "one undoable step";
    EXPECT_NEAR(w.document()->coverup()->dx, std::round(40 / z), 1e-9);
    EXPECT_DOUBLE_EQ(w.document()->coverup()->dy, 0);
    EXPECT_DOUBLE_EQ(w.coverupPanel()->offsetX()->value(), w.document()->coverup()->dx) << "the panel follows";
    ASSERT_TRUE(waitForPlan(c));
    QTest::qWait(20);
    EXPECT_TRUE(view->alignDrag().isNull()) << "the new plan has the alignment in it";
    // The old ink moved with the drag: what was at the outline's core is now k pixels right.
    const int k = int(std::round(40 / z));
    const QImage oldNow = c.outcome()->oldOnSkin;
    auto dist = [](const QColor& a, const QColor& b) { return std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) + std::abs(a.blue() - b.blue()); };
    const QColor inkBefore = oldBefore.pixelColor(core), bareSkin = oldBefore.pixelColor(0, 0);
    ASSERT_GT(dist(inkBefore, bareSkin), 15) << "the old black shows on the skin";
    EXPECT_LE(dist(oldNow.pixelColor(core + QPoint(k, 0)), inkBefore), 6) << "the old ink is k pixels right now";
    w.undoStack()->undo();
    EXPECT_DOUBLE_EQ(w.document()->coverup()->dx, 0);
    ASSERT_TRUE(waitForPlan(c));
    // The plan and the rule as view modes of the canvas.
    for (CompareView::Mode m : {CompareView::Mode::CoverupPlan, CompareView::Mode::CoverupRule}) {
        w.setViewMode(m);
        EXPECT_EQ(view->mode(), m);
        const QImage img = view->grab().toImage();
        EXPECT_FALSE(img.isNull());
    }
    // The second figure: the old ink's effect told from the skin's gamut.
    EXPECT_TRUE(w.coverupPanel()->figuresText().contains(QStringLiteral("worse than the same colours on bare skin")))
        << w.coverupPanel()->figuresText().toStdString();
    const CoverupPlan& plan = *c.outcome()->plan;
    EXPECT_LT(plan.worseThanBarePixels, plan.unreachablePixels) << "on Monk 08 most of the unreachable is the skin's, not the old outline's";
    // Removing the cover-up clears the canvas's cover-up.
    c.remove();
    QTest::qWait(20);
    EXPECT_FALSE(view->hasCoverup());
}
