// Click-to-recolour in the studio: the sample fish on Monk 08, its yellow flagged and hatched,
// a click on the belly picks it, a hovered proposal previews on the canvas, accepting is one
// undoable command whose recoloured design the preview, the export and the project use.
#include <mainwindow.h>
#include <recolourcontroller.h>
#include <recolourpanel.h>

#include <skinscreen/io/image.h>
#include <skinscreen/project/project.h>

#include <QCoreApplication>
#include <QEvent>
#include <QSettings>
#include <QAction>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <cstring>

using namespace skinscreen;
using namespace skinscreen::ui;

namespace {

bool waitForPreview(MainWindow& w) {
    QSignalSpy spy(&w, &MainWindow::previewFinished);
    for (int i = 0; i < 600 && w.isPreviewRunning(); ++i) spy.wait(100);
    return !w.isPreviewRunning() && !w.predictedImage().isNull();
}

// Waits until the recolour controller has reviewed the keys against the current preview.
bool waitForReview(MainWindow& w) {
    for (int i = 0; i < 600; ++i) {
        if (!w.isPreviewRunning() && w.recolour()->palette() && w.recolour()->reports().size() == w.recolour()->palette()->keys().size())
            return true;
        QTest::qWait(50);
    }
    return false;
}

int keyOf(const RecolourController& c, const char* hex) {
    const auto p = c.palette();
    for (std::size_t k = 0; p && k < p->keys().size(); ++k)
        if (hexColour(p->keys()[k].srgb) == hex) return int(k);
    return -1;
}

} // namespace

TEST(Recolour, TheStudioFlagsTheYellowAndRecoloursItUndoably) {
    QSettings().clear();
    MainWindow w;
    w.resize(1400, 900);
    w.show();
    ASSERT_TRUE(w.selectSubstrate(QStringLiteral("monk-08")));
    w.selectStrategy(MappingStrategy::Adapted);
    ASSERT_TRUE(waitForPreview(w));
    ASSERT_TRUE(waitForReview(w));
    RecolourController& rc = *w.recolour();
    const int yellow = keyOf(rc, "#ffd500");
    ASSERT_GE(yellow, 0);
    EXPECT_TRUE(rc.reports()[std::size_t(yellow)].problem());
    // Listed in the panel and hatched on the canvas.
    RecolourPanel& panel = *w.recolourPanel();
    ASSERT_EQ(panel.keyRows(), int(rc.palette()->keys().size()));
    EXPECT_TRUE(panel.keyRowText(yellow).contains(QStringLiteral("⚠"))) << panel.keyRowText(yellow).toStdString();
    EXPECT_FALSE(rc.problemMarks().isNull());
    EXPECT_TRUE(w.compareView()->hasMarks());

    // A click on the belly, in the prediction pane, picks the yellow.
    const auto design = w.document()->design();
    QPoint belly(-1, -1);
    for (int y = 0; y < design->height && belly.x() < 0; y += 3)
        for (int x = 0; x < design->width; x += 3)
            if (rc.keyAt({x, y}) == yellow && design->pixel(x, y)[3] == 1.f) {
                belly = {x, y};
                break;
            }
    ASSERT_GE(belly.x(), 0);
    CompareView* view = w.compareView();
    QPoint at;
    for (int y = 0; y < view->height() && at.isNull(); ++y)
        for (int x = view->width() / 2; x < view->width(); ++x)
            if (const QPoint px = view->designPixelAt(QPointF(x, y)); px.x() >= 0 && rc.keyAt(px) == yellow) {
                at = {x, y};
                break;
            }
    ASSERT_FALSE(at.isNull()) << "the belly is on screen";
    QSignalSpy proposals(&rc, &RecolourController::proposalsChanged);
    QTest::mouseClick(view, Qt::LeftButton, {}, at);
    ASSERT_GE(proposals.count(), 1);
    EXPECT_EQ(rc.picked(), yellow);
    ASSERT_FALSE(rc.proposals().empty()) << rc.lastError().toStdString();
    ASSERT_EQ(panel.proposalButtons(), int(rc.proposals().size()));

    // Hovering a proposal previews it on the canvas (a proxy); leaving restores the view.
    const auto [proxyDesign, proxyPredicted] = rc.previewProposal(0);
    ASSERT_FALSE(proxyDesign.isNull());
    EXPECT_LE(std::max(proxyDesign.width(), proxyDesign.height()), 1024);
    // Hover: the canvas shows the proposal on the design (the belly in the proposal's colour);
    // leaving restores the design.
    auto bellyShown = [&] {
        const QImage& img = view->originalImage().full;
        const QPoint at(belly.x() * img.width() / design->width, belly.y() * img.height() / design->height);
        return QColor(img.pixel(at)).name().toStdString();
    };
    EXPECT_EQ(bellyShown(), "#ffd500");
    // The artist zoomed in and panned: hovering, leaving and applying keep the view (issue 31,
    // item 3: applying reset it to Fit, as the proposal's smaller proxy looked like another design).
    view->setZoom(1.7);
    view->panBy(QPointF(25, -15));
    const double zoomed = view->zoom();
    const QPointF centred = view->centre();
    QEvent enter(QEvent::Enter), leave(QEvent::Leave);
    QCoreApplication::sendEvent(panel.proposalButton(0), &enter);
    EXPECT_EQ(bellyShown(), hexColour(rc.proposals()[0].design)) << "hovering shows the proposal on the canvas";
    QCoreApplication::sendEvent(panel.proposalButton(0), &leave);
    EXPECT_EQ(bellyShown(), "#ffd500") << "leaving restores the view";

    // Accept: one undoable command; the recoloured design follows; other keys' pixels are the same.
    const int commands = w.undoStack()->count();
    const std::string paint = hexColour(rc.proposals()[0].design);
    const Lab want = rc.proposals()[0].predicted;
    QSignalSpy effective(w.document(), &StudioDocument::effectiveDesignChanged);
    auto* exportRecoloured = w.findChild<QAction*>(QStringLiteral("exportRecolouredAction"));
    ASSERT_NE(exportRecoloured, nullptr);
    EXPECT_FALSE(exportRecoloured->isEnabled()) << "nothing to export before a colour is changed (issue 31, item 9)";
    panel.proposalButton(0)->click();
    EXPECT_EQ(w.undoStack()->count(), commands + 1);
    ASSERT_EQ(w.document()->colourEdits().size(), 1u);
    EXPECT_EQ(w.document()->colourEdits()[0].from, "#ffd500");
    EXPECT_EQ(w.document()->colourEdits()[0].to, paint);
    for (int i = 0; i < 100 && !w.document()->hasRecolouredDesign(); ++i) QTest::qWait(20);
    ASSERT_TRUE(w.document()->hasRecolouredDesign());
    EXPECT_TRUE(exportRecoloured->isEnabled());
    QTest::qWait(20);
    EXPECT_FALSE(view->isFitted()) << "the view stayed where the artist put it";
    EXPECT_DOUBLE_EQ(view->zoom(), zoomed);
    EXPECT_EQ(view->centre(), centred);
    const auto recoloured = w.document()->effectiveDesign();
    ASSERT_NE(recoloured, design);
    const float* b = recoloured->pixel(belly.x(), belly.y());
    EXPECT_EQ(hexColour({b[0], b[1], b[2]}), paint);
    std::size_t unchanged = 0, other = 0;
    for (int y = 0; y < design->height; ++y)
        for (int x = 0; x < design->width; ++x)
            if (design->pixel(x, y)[3] > 0 && !rc.palette()->dependsOn(x, y, yellow)) {
                ++other;
                unchanged += std::memcmp(design->pixel(x, y), recoloured->pixel(x, y), 4 * sizeof(float)) == 0;
            }
    EXPECT_EQ(unchanged, other);
    // The preview follows: the belly now shows as the proposal.
    ASSERT_TRUE(waitForPreview(w));
    ASSERT_TRUE(waitForReview(w));
    const Lab shown = rc.reports()[std::size_t(yellow)].predicted;
    EXPECT_LT(deltaE2000(shown, want), 1.0) << "the recoloured belly previews as the proposal";
    EXPECT_GE(deltaE2000(shown, rc.skinLab()), 20.0 - 1.0) << "the new colour shows on the skin";
    EXPECT_FALSE(rc.reports()[std::size_t(yellow)].reasons.size() && rc.reports()[std::size_t(yellow)].reasons[0] == "invisible");
    // Exported at the design's size, with its alpha.
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("recoloured.png"));
    ASSERT_TRUE(w.files()->exportRecolouredDesign(out));
    auto back = loadImage(out.toStdString());
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back->width, design->width);
    EXPECT_EQ(back->height, design->height);
    EXPECT_EQ(back->pixel(1, 1)[3], 0.f) << "transparency kept";
    // The project keeps the edit.
    const QString project = dir.filePath(QStringLiteral("fish.skinscreen"));
    ASSERT_TRUE(w.saveProjectAs(project));
    auto loaded = loadProjectFile(project.toStdString());
    ASSERT_TRUE(loaded.ok());
    ASSERT_EQ(loaded->colourEdits.size(), 1u);
    EXPECT_EQ(loaded->colourEdits[0].to, paint);

    // Undo: the design's own colours again; redo brings the edit back; Reset Colours clears it.
    w.undoStack()->undo();
    EXPECT_TRUE(w.document()->colourEdits().empty());
    EXPECT_EQ(w.document()->effectiveDesign(), design);
    w.undoStack()->redo();
    EXPECT_EQ(w.document()->colourEdits().size(), 1u);
    rc.resetColours();
    EXPECT_TRUE(w.document()->colourEdits().empty());
    EXPECT_EQ(w.undoStack()->count(), commands + 2);
    // A second key in turn, and the manual picker's nearest colour lies in the skin's gamut.
    ASSERT_TRUE(waitForReview(w));
    const auto near = rc.nearestInGamut({1, 0, 1});
    ASSERT_TRUE(near);
    rc.setKeyColour(yellow, near->design);
    rc.setKeyColour(keyOf(rc, "#00a8e0"), {0.2, 0.3, 0.9});
    EXPECT_EQ(w.document()->colourEdits().size(), 2u);
    // Opening the project again restores the recoloured design.
    MainWindow w2;
    ASSERT_TRUE(w2.openProject(project));
    for (int i = 0; i < 200 && !w2.document()->hasRecolouredDesign(); ++i) QTest::qWait(25);
    ASSERT_TRUE(w2.document()->hasRecolouredDesign()) << w2.document()->colourEdits().size() << " edits, palette "
                                                       << (w2.recolour()->palette() != nullptr) << " fitting " << w2.recolour()->isFitting();
    const float* b2 = w2.document()->effectiveDesign()->pixel(belly.x(), belly.y());
    EXPECT_EQ(hexColour({b2[0], b2[1], b2[2]}), paint);
}
