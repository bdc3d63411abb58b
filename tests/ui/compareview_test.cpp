// The canvas: zoom (wheel about the cursor, keys), pan (drag, arrows), fit, 1:1, and the ruler's
// scale in mm.
#include <compareview.h>

#include <QTest>
#include <QWheelEvent>

#include <gtest/gtest.h>

#include <algorithm>

using namespace skinscreen::ui;

namespace {

struct View {
    CompareView v;
    View() {
        v.resize(1000, 600);
        QImage img(800, 500, QImage::Format_RGBA8888);
        img.fill(Qt::cyan);
        v.setOriginal(img, Qt::darkGray);
        v.setPrediction(img, img, img);
        v.setMode(CompareView::Mode::HeatMap); // one pane
        v.show();
    }
};

// The design pixel drawn at a screen point (one-pane modes; body centred in the widget).
QPointF designPixelAt(const CompareView& v, const QPointF& screen, const QPointF& bodyCentre) {
    return v.centre() + (screen - bodyCentre) / v.zoom();
}

} // namespace

TEST(CompareView, ZoomFitAndActualSize) {
    View t;
    EXPECT_TRUE(t.v.isFitted());
    const double fit = t.v.zoom();
    EXPECT_GT(fit, 0.5);
    EXPECT_LT(fit, 1.2);
    t.v.zoomIn();
    EXPECT_FALSE(t.v.isFitted());
    EXPECT_NEAR(t.v.zoom(), fit * 1.25, 1e-9);
    t.v.zoomOut();
    t.v.zoomOut();
    EXPECT_NEAR(t.v.zoom(), fit / 1.25, 1e-9);
    t.v.actualSize();
    EXPECT_DOUBLE_EQ(t.v.zoom(), 1.0);
    t.v.setZoom(1e6);
    EXPECT_DOUBLE_EQ(t.v.zoom(), 64.0) << "clamped";
    t.v.fitToWindow();
    EXPECT_TRUE(t.v.isFitted());
    EXPECT_DOUBLE_EQ(t.v.zoom(), fit);
}

TEST(CompareView, TheWheelZoomsAboutTheCursorAndKeysPan) {
    View t;
    t.v.actualSize();
    // The picture's area: below the caption line, 8 px margins (no ruler here).
    const int caption = t.v.fontMetrics().height() + 8;
    const QPointF bodyCentre = QRect(t.v.rect().adjusted(8, caption, -8, -8)).center();
    const QPointF cursor(700, 200);
    const QPointF before = designPixelAt(t.v, cursor, bodyCentre);
    QWheelEvent wheel(cursor, t.v.mapToGlobal(cursor), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(&t.v, &wheel);
    EXPECT_NEAR(t.v.zoom(), 1.25, 1e-9);
    // The same design pixel stays under the cursor.
    const QPointF after = designPixelAt(t.v, cursor, bodyCentre);
    EXPECT_LT(std::hypot(after.x() - before.x(), after.y() - before.y()), 1.0);
    // Arrow keys move the view by 40 screen pixels.
    const QPointF c0 = t.v.centre();
    QTest::keyClick(&t.v, Qt::Key_Right);
    EXPECT_NEAR(t.v.centre().x() - c0.x(), 40.0 / 1.25, 1e-6);
    QTest::keyClick(&t.v, Qt::Key_Up);
    EXPECT_NEAR(t.v.centre().y() - c0.y(), -40.0 / 1.25, 1e-6);
    // A drag pans the other way round: the picture follows the hand.
    const QPointF c1 = t.v.centre();
    QTest::mousePress(&t.v, Qt::LeftButton, {}, QPoint(400, 300));
    QMouseEvent move(QEvent::MouseMove, QPointF(450, 320), t.v.mapToGlobal(QPointF(450, 320)), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(&t.v, &move);
    QTest::mouseRelease(&t.v, Qt::LeftButton, {}, QPoint(450, 320));
    EXPECT_NEAR(t.v.centre().x() - c1.x(), -50.0 / 1.25, 1e-6);
    EXPECT_NEAR(t.v.centre().y() - c1.y(), -20.0 / 1.25, 1e-6);
}

TEST(CompareView, RulerStepsAreOneTwoFiveAndAtLeastEightPixelsApart) {
    EXPECT_DOUBLE_EQ(CompareView::rulerStepMm(10.0), 1.0);
    EXPECT_DOUBLE_EQ(CompareView::rulerStepMm(5.0), 2.0);
    EXPECT_DOUBLE_EQ(CompareView::rulerStepMm(2.0), 5.0);
    EXPECT_DOUBLE_EQ(CompareView::rulerStepMm(0.5), 20.0);
    EXPECT_NEAR(CompareView::rulerStepMm(100.0), 0.1, 1e-12);
    for (double s = 0.01; s < 1000; s *= 1.37) {
        const double step = CompareView::rulerStepMm(s);
        EXPECT_GE(step * s, 8.0 - 1e-9) << s;
        EXPECT_LT(step * s, 8.0 * 2.5 + 1e-9) << s;
    }
    View t;
    t.v.setPhysicalWidthMm(60);
    EXPECT_DOUBLE_EQ(t.v.physicalWidthMm(), 60);
    const QImage shot = t.v.grab().toImage();
    // The ruler strip above the picture is drawn (not the canvas background), and not without it.
    const int caption = t.v.fontMetrics().height() + 8;
    EXPECT_NE(shot.pixelColor(300, caption + 12), QColor(45, 45, 48));
    t.v.setPhysicalWidthMm(0);
    EXPECT_EQ(t.v.grab().toImage().pixelColor(300, caption + 12).rgb(), QColor(Qt::cyan).rgb()) << "the picture moved up";
    t.v.setPhysicalWidthMm(std::nan(""));
    EXPECT_DOUBLE_EQ(t.v.physicalWidthMm(), 0);
}

// Issue 31, item 6: the problem hatching was drawn in the marks image's own pixels and so grew
// into thick red bands when zoomed in, looking like part of the design, and could not be hidden.
// Now the mask is hatched at the screen's resolution: every red run along a row is two pixels
// (three where a stripe meets the mask's edge) at every zoom, and View ▸ Problem Marks hides it.
TEST(CompareView, ProblemMarksAreCrispAtEveryZoomAndCanBeHidden) {
    View t;
    QImage mask(80, 50, QImage::Format_ARGB32_Premultiplied); // a tenth of the design's size
    mask.fill(Qt::transparent);
    for (int y = 10; y < 40; ++y)
        for (int x = 20; x < 60; ++x) mask.setPixel(x, y, qRgba(230, 40, 40, 255));
    t.v.setMarks(mask);
    ASSERT_TRUE(t.v.hasMarks());
    auto redRuns = [&](int* longest) {
        const QImage shot = t.v.grab().toImage().convertToFormat(QImage::Format_RGB32);
        int runs = 0;
        *longest = 0;
        for (int y = 0; y < shot.height(); y += 3) {
            int run = 0;
            for (int x = 0; x <= shot.width(); ++x) {
                const QColor c = x < shot.width() ? shot.pixelColor(x, y) : QColor(Qt::black);
                const bool red = c.red() > 150 && c.green() < 110 && c.blue() < 110;
                if (red) ++run;
                else if (run) {
                    ++runs;
                    *longest = std::max(*longest, run);
                    run = 0;
                }
            }
        }
        return runs;
    };
    for (double zoom : {0.5, 1.0, 4.0, 12.0}) {
        t.v.setZoom(zoom);
        int longest = 0;
        const int runs = redRuns(&longest);
        EXPECT_GT(runs, 10) << "zoom " << zoom;
        EXPECT_LE(longest, 3) << "zoom " << zoom << ": the stripes stay two screen pixels wide";
    }
    t.v.setMarksVisible(false);
    int longest = 0;
    EXPECT_EQ(redRuns(&longest), 0) << "hidden";
    t.v.setMarksVisible(true);
    EXPECT_GT(redRuns(&longest), 10);
}

// The vertical ruler's labels overlapped its ticks: they now stand in a column of their own.
TEST(CompareView, TheVerticalRulersLabelsStandBesideItsTicks) {
    View t;
    t.v.setPhysicalWidthMm(60);
    const auto [label, ticks] = t.v.verticalRulerColumns();
    EXPECT_GE(label.first, 0) << "inside the strip";
    EXPECT_LT(label.second, ticks.first) << "labels end before the ticks begin";
    EXPECT_GE(ticks.second - ticks.first, 3) << "ticks long enough to see";
}
