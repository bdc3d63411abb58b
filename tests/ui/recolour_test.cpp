// Click-to-recolour in the studio: the sample fish on Monk 08, its yellow flagged and hatched,
// a click on the belly picks it, a hovered proposal previews on the canvas, accepting is one
// undoable command whose recoloured design the preview, the export and the project use.
#include <mainwindow.h>
#include <recolourcontroller.h>
#include <designloader.h>
#include <recolourpanel.h>

#include <skinscreen/common/embedded.h>
#include <skinscreen/recolour/palette.h>

#include <skinscreen/io/image.h>
#include <skinscreen/project/project.h>

#include <QCoreApplication>
#include <QLocale>
#include <QEvent>
#include <QSettings>
#include <QAction>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <cstdlib>

using namespace skinscreen;
using namespace skinscreen::ui;

namespace {

bool waitForPreview(MainWindow& w) {
    QSignalSpy spy(&w, &MainWindow::previewFinished);
    for (int i = 0; i < 600 && w.isPreviewRunning(); ++i) spy.wait(100);
    return !w.isPreviewRunning() && w.hasPrediction();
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
    const Image drawn = design->toImage();
    QPoint belly(-1, -1);
    for (int y = 0; y < drawn.height && belly.x() < 0; y += 3)
        for (int x = 0; x < drawn.width; x += 3)
            if (rc.keyAt({x, y}) == yellow && drawn.pixel(x, y)[3] == 1.f) {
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
    // Equal scores (Eq. 9 counts pairs) show their tie-break (issue 31, item 4).
    for (int i = 0; i < panel.proposalButtons(); ++i)
        for (int j = 0; j < panel.proposalButtons(); ++j)
            if (i != j && std::abs(rc.proposals()[std::size_t(i)].score - rc.proposals()[std::size_t(j)].score) < 1e-9) {
                EXPECT_TRUE(panel.proposalButton(i)->text().contains(QStringLiteral("Σ"))) << panel.proposalButton(i)->text().toStdString();
                if (i < j) EXPECT_GE(rc.proposals()[std::size_t(i)].harmonySum, rc.proposals()[std::size_t(j)].harmonySum) << "ranked by it";
            }

    // Hovering a proposal previews it on the canvas (a proxy); leaving restores the view.
    const auto [proxyDesign, proxyPredicted] = rc.previewProposal(0);
    ASSERT_FALSE(proxyDesign.isNull());
    EXPECT_LE(std::max(proxyDesign.width(), proxyDesign.height()), 1024);
    // Hover: the canvas shows the proposal on the design (the belly in the proposal's colour);
    // leaving restores the design.
    auto bellyShown = [&] {
        const QImage& img = view->originalImage().full;
        const QPoint at(belly.x() * img.width() / drawn.width, belly.y() * img.height() / drawn.height);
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
    QSignalSpy live(&rc, &RecolourController::livePreviewReady);
    QCoreApplication::sendEvent(panel.proposalButton(0), &enter);
    // Computed on the pool (the GUI thread never waits for a hover's or a drag's preview).
    EXPECT_TRUE(live.wait(5000)) << "the hovered proposal's preview arrives";
    EXPECT_EQ(bellyShown(), hexColour(rc.proposals()[0].design)) << "hovering shows the proposal on the canvas";
    QCoreApplication::sendEvent(panel.proposalButton(0), &leave);
    EXPECT_EQ(bellyShown(), "#ffd500") << "leaving restores the view";
    // A hover left before its preview arrived: the late preview is dropped, never shown.
    QCoreApplication::sendEvent(panel.proposalButton(0), &enter);
    QCoreApplication::sendEvent(panel.proposalButton(0), &leave);
    QTest::qWait(600);
    EXPECT_EQ(bellyShown(), "#ffd500") << "a preview that came after the hover ended is not shown";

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
    const Image recolouredPx = recoloured->toImage();
    const float* b = recolouredPx.pixel(belly.x(), belly.y());
    EXPECT_EQ(hexColour({b[0], b[1], b[2]}), paint);
    std::size_t unchanged = 0, other = 0;
    for (int y = 0; y < drawn.height; ++y)
        for (int x = 0; x < drawn.width; ++x)
            if (drawn.pixel(x, y)[3] > 0 && !rc.palette()->dependsOn(x, y, yellow)) {
                ++other;
                unchanged += std::memcmp(drawn.pixel(x, y), recolouredPx.pixel(x, y), 4 * sizeof(float)) == 0;
            }
    EXPECT_EQ(unchanged, other);
    // The preview follows: the belly now shows as the proposal.
    ASSERT_TRUE(waitForPreview(w));
    ASSERT_TRUE(waitForReview(w));
    const Lab shown = rc.reports()[std::size_t(yellow)].predicted;
    EXPECT_LT(deltaE2000(shown, want), 1.0) << "the recoloured belly previews as the proposal";
    EXPECT_GE(deltaE2000(shown, rc.skinLab()), 20.0 - 1.0) << "the new colour shows on the skin";
    EXPECT_FALSE(rc.reports()[std::size_t(yellow)].reasons.size() && rc.reports()[std::size_t(yellow)].reasons[0] == "invisible");
    // The panel after the apply (issue 31, item 3): the key is its new colour, its replacements
    // are measured from that colour and never list it.
    EXPECT_EQ(rc.picked(), yellow);
    EXPECT_FALSE(rc.reports()[std::size_t(yellow)].problem()) << "the applied colour shows";
    EXPECT_FALSE(panel.keyRowText(yellow).contains(QStringLiteral("⚠"))) << panel.keyRowText(yellow).toStdString();
    const Lab applied = srgbToLab(*parseHexColour(paint));
    for (const Proposal& p : rc.proposals()) {
        EXPECT_NE(hexColour(p.design), paint) << "the applied colour is not its own replacement";
        EXPECT_NEAR(p.deltaEOld, deltaE2000(p.predicted, applied), 1e-6) << "ΔE00 from the colour as drawn now";
        EXPECT_GE(p.deltaEOld, rc.proposalOptions().tOld);
    }
    // Exported at the design's size, with its alpha.
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("recoloured.png"));
    ASSERT_TRUE(w.files()->exportRecolouredDesign(out));
    auto back = loadImage(out.toStdString());
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back->width, drawn.width);
    EXPECT_EQ(back->height, drawn.height);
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
    const Image again = w2.document()->effectiveDesign()->toImage();
    const float* b2 = again.pixel(belly.x(), belly.y());
    EXPECT_EQ(hexColour({b2[0], b2[1], b2[2]}), paint);
}

// Issue 31, item 2: in the studio, recolouring the sample's #006f99 changed anti-aliased pixels
// along every black/cyan edge. The oracle is the drawing itself: the sample SVG rasterised with a
// key's colour replaced by magenta and by green differs exactly where that key covers a part of a
// pixel. Recolouring the key changes no pixel outside that set, and every pixel of it the key
// covers by a tenth or more.
TEST(Recolour, RecolouringAKeyOfTheSampleChangesOnlyWhatTheKeyIsPartOf) {
    const auto svg = embeddedResource("samples/fish.svg");
    ASSERT_TRUE(svg);
    const QByteArray source(svg->data(), qsizetype(svg->size()));
    auto render = [&](const char* from, const char* to) {
        QByteArray text = source;
        text.replace(from, to);
        auto img = rasteriseSvg(text, QStringLiteral("fish.svg"), 960);
        EXPECT_TRUE(img.ok());
        return img.ok() ? std::move(img).value() : Image{};
    };
    const auto design = std::make_shared<const Image>(render("#", "#"));
    auto palette = DesignPalette::fit(design);
    ASSERT_TRUE(palette.ok()) << palette.error().message;
    for (const char* hex : {"#111111", "#00a8e0", "#ffd500", "#006f99", "#ffffff"}) {
        int key = -1;
        for (std::size_t k = 0; k < palette->keys().size(); ++k)
            if (hexColour(palette->keys()[k].srgb) == hex) key = int(k);
        ASSERT_GE(key, 0) << hex << " is a key of the sample";
        const Image magenta = render(hex, "#ff00ff"), green = render(hex, "#00ff00");
        std::vector<Rgb> edited = palette->originalColours();
        edited[std::size_t(key)] = {1.0, 0.0, 1.0};
        const Image out = palette->render(edited);
        int outside = 0, missed = 0, part = 0;
        QString first;
        for (int y = 0; y < design->height; ++y)
            for (int x = 0; x < design->width; ++x) {
                // Premultiplied, so that a faint edge pixel's difference is its share of the key.
                auto premul = [&](const Image& im, int c) { return im.pixel(x, y)[c] * im.pixel(x, y)[3]; };
                double spread = 0;
                for (int c = 0; c < 3; ++c) spread = std::max(spread, double(std::abs(premul(magenta, c) - premul(green, c))));
                const bool isPart = std::memcmp(magenta.pixel(x, y), green.pixel(x, y), 4 * sizeof(float)) != 0;
                const bool changed = std::memcmp(design->pixel(x, y), out.pixel(x, y), 4 * sizeof(float)) != 0;
                part += isPart;
                if (changed && !isPart) {
                    if (!outside++) first = QStringLiteral("%1,%2").arg(x).arg(y);
                }
                if (!changed && spread >= 0.1) ++missed; // the key covers a tenth of it or more
            }
        EXPECT_GT(part, 200) << hex;
        EXPECT_EQ(outside, 0) << hex << ": pixels it is no part of changed, the first at " << first.toStdString();
        EXPECT_EQ(missed, 0) << hex << ": pixels it covers by a tenth or more stayed";
    }
}

// Issue 31, item 4: "Every key colour shows on this skin" stood beside "99.9 % of the inked area is
// outside this skin's gamut" with nothing to say how both hold. On the white sheet no key is a
// problem: the panel says they show as mapped into the gamut, with the largest move.
TEST(Recolour, WhenEveryKeyShowsThePanelSaysHowFarTheMappingMovedThem) {
    MainWindow w;
    ASSERT_TRUE(w.selectSubstrate(QStringLiteral("white-silicone")));
    ASSERT_TRUE(waitForPreview(w));
    ASSERT_TRUE(waitForReview(w));
    RecolourController& rc = *w.recolour();
    double largest = 0;
    for (const KeyReport& r : rc.reports()) {
        EXPECT_FALSE(r.problem());
        largest = std::max(largest, r.shift);
    }
    const QString text = w.recolourPanel()->statusText();
    EXPECT_TRUE(text.contains(QStringLiteral("Every key colour shows"))) << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("maps it into"))) << text.toStdString();
    EXPECT_TRUE(text.contains(QLocale().toString(largest, 'f', 1))) << text.toStdString();
}
