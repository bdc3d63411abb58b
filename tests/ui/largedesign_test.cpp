// Issue 29: a design at the size artists draw (8000 × 6000, a forearm at 300 dpi) opens and
// previews in the studio under the offscreen platform within 1.5 GB resident: opened from its PNG
// as File ▸ Open does (decoded on the pool), previewed with the full table over the whole design
// (every tile's statistics), its palette fitted and a recolour's edit rendered and previewed.
// The time and the stalls on the way are BM_StudioStallsWhileA48MPDesignPreviews's.
#include "fishdesign.h"
#include "peakmemory.h"

#include <mainwindow.h>
#include <previewcontroller.h>
#include <recolourcontroller.h>
#include <studiodocument.h>

#include <skinscreen/io/image.h>

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

#include <cmath>

using namespace skinscreen;
using namespace skinscreen::ui;
using skinscreen::testing::peakMemoryMb;
using skinscreen::testing::resetPeakMemory;

namespace {

// Waits for `done` up to `ms`, the event loop running; false if it timed out.
template <typename Done>
bool waitFor(Done done, int ms) {
    QElapsedTimer t;
    t.start();
    while (!done()) {
        if (t.elapsed() > ms) return false;
        QTest::qWait(20);
    }
    return true;
}

} // namespace

TEST(LargeDesign, A48MegapixelDesignOpensAndPreviewsInTheStudioWithinItsMemoryBound) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer's shadow memory is not the program's";
#endif
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("fish-48mp.png"));
    std::size_t inked = 0; // the pixels the statistics count (alpha of at least half, in 8 bits)
    {
        const auto fish = skinscreen::testing::fishDesign(8000, 6000, 1);
        for (std::size_t i = 3; i < fish->rgba.size(); i += 4) inked += std::lround(fish->rgba[i] * 255.f) >= 128;
        ASSERT_TRUE(saveImage(path.toStdString(), *fish, 8).ok());
    } // the 768 MB of floats made for the file are freed before the measure starts
    ASSERT_GT(inked, std::size_t(5'000'000));

    MainWindow w;
    w.resize(1280, 760);
    w.show();
    ASSERT_TRUE(waitFor([&] { return !w.isPreviewRunning(); }, 60000)) << "the sample's first preview";
    ASSERT_TRUE(resetPeakMemory()) << "/proc/self/clear_refs cannot be written: the peak would be the file's making";
    const double before = peakMemoryMb();
    ASSERT_GT(before, 0);
    ASSERT_LT(before, 700) << "the peak did not start again from what is resident now";

    bool wholeLook = false;
    QObject::connect(w.preview(), &PreviewController::imagesReady, &w,
                     [&](const ViewImage&, const ViewImage&, const ViewImage&, bool final) { wholeLook = wholeLook || final; });
    ASSERT_TRUE(w.openDesign(path));
    ASSERT_EQ(w.document()->design()->width(), 8000);
    ASSERT_EQ(w.document()->design()->height(), 6000);
    ASSERT_TRUE(waitFor([&] { return wholeLook && !w.isPreviewRunning(); }, 120000)) << "the full table's preview of the whole design";
    EXPECT_EQ(w.preview()->lastStats().pixels, inked) << "the statistics are of every tile of the design";
    EXPECT_GT(w.preview()->lastStats().meanDeltaE00(), 0.0);

    // The palette, then an edit of its first key: the recoloured design rendered at full size
    // (a second design's tiles) and previewed.
    RecolourController* rc = w.recolour();
    ASSERT_TRUE(waitFor([&] { return rc->palette() && !rc->isFitting(); }, 180000)) << "the palette's fit";
    ASSERT_FALSE(rc->palette()->keys().empty());
    std::vector<Rgb> colours = rc->currentColours();
    colours[0] = {0.25, 0.35, 0.6};
    rc->setKeyColour(0, colours[0]);
    ASSERT_TRUE(waitFor([&] { return w.document()->hasRecolouredDesign(); }, 120000)) << "the edit's rendering";
    ASSERT_EQ(w.document()->effectiveDesign()->width(), 8000);
    ASSERT_TRUE(waitFor([&] { return !w.isPreviewRunning(); }, 120000)) << "the recoloured design's preview";

    const double peak = peakMemoryMb();
    std::printf("a 48 MP design opened, previewed, its palette fitted and recoloured: %.0f MB resident at most (%.0f before)\n", peak,
                before);
    EXPECT_LE(peak, 1536.0) << "the studio's bound with a 48 MP design open and previewed is 1.5 GB";
}
