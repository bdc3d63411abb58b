// The studio's canvas from tiles (ui/preview/tilepictures.h): every picture the canvas shows,
// assembled from its tiles, is the whole-image picture within 1 LSB for 8- and 16-bit designs
// with alpha in every view mode and strategy; the statistics are the whole image's; only what the
// view shows is made; and a stopped worker never leaves a half-made tile.
#include "fishdesign.h"

#include <displaycolour.h>
#include <previewtask.h>
#include <tilepictures.h>

#include <skinscreen/library/library.h>

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>

#include <gtest/gtest.h>

#include <random>

using namespace skinscreen;
using namespace skinscreen::ui;
using Kind = TilePictures::Kind;

namespace {

// Values on the depth's own steps, as a file of that depth gives them, with a soft-edged fish.
Image designAt(int w, int h, SampleDepth depth) {
    return skinscreen::testing::fishOnSteps(w, h, depth == SampleDepth::UInt8 ? 255.f : 65535.f, 11);
}

std::shared_ptr<PreviewContext> baked(MappingStrategy s, std::shared_ptr<const Image> focus) {
    auto ctx = PreviewContext::create(referenceDevice(), *findSubstrate("monk-07"), s, 17);
    ctx->focus = std::move(focus);
    EXPECT_TRUE(bakePreviewLut(*ctx, studioExecutor()));
    return ctx;
}

// The largest difference of any channel of any pixel.
int maxDifference(const QImage& a, const QImage& b) {
    if (a.size() != b.size()) return 256;
    const QImage x = a.convertToFormat(QImage::Format_RGBA8888), y = b.convertToFormat(QImage::Format_RGBA8888);
    int worst = 0;
    for (int j = 0; j < x.height(); ++j)
        for (int i = 0; i < x.width() * 4; ++i) worst = std::max(worst, std::abs(int(x.constScanLine(j)[i]) - int(y.constScanLine(j)[i])));
    return worst;
}

// The whole-image pictures the studio showed before it painted from tiles.
QImage wholeOverlay(const QImage& predicted, const PreviewImages& images) {
    QImage out = predicted.convertToFormat(QImage::Format_RGBA8888);
    for (int y = 0; y < out.height(); ++y)
        for (int x = 0; x < out.width(); ++x)
            if (images.outOfGamut[std::size_t(y) * out.width() + x] && ((x + y) / 4) % 2 == 0) {
                uchar* p = out.scanLine(y) + x * 4;
                p[0] = 255, p[1] = 0, p[2] = 255;
            }
    return out;
}

bool waitFor(QSignalSpy& spy, int ms = 20000) {
    QElapsedTimer t;
    t.start();
    while (spy.isEmpty() && t.elapsed() < ms) spy.wait(50);
    return !spy.isEmpty();
}

} // namespace

TEST(TilePictures, EveryPictureFromTilesIsTheWholeImagesInEveryModeAndStrategyAt8And16Bits) {
    for (SampleDepth depth : {SampleDepth::UInt8, SampleDepth::UInt16}) {
        const auto design = std::make_shared<const Image>(designAt(700, 530, depth));
        const auto tiled = std::make_shared<const TiledImage>(TiledImage::fromImage(*design, depth, studioExecutor()));
        for (MappingStrategy s : {MappingStrategy::Direct, MappingStrategy::Adapted, MappingStrategy::Morph, MappingStrategy::Sgck,
                                  MappingStrategy::Hpminde, MappingStrategy::None}) {
            SCOPED_TRACE(::testing::Message() << "depth " << int(depth) << ", strategy " << int(s));
            const auto ctx = baked(s, design);
            PreviewImages whole;
            const PreviewStats stats = applyPreviewLut(*ctx, *design, whole, studioExecutor());
            const QImage predicted = toDisplayImage(whole.predicted);
            auto pics = TilePictures::create(tiled, ctx, true, {Kind::Predicted, 1.0, {}});
            QSignalSpy done(pics.get(), &TilePictures::statisticsReady);
            EXPECT_LE(maxDifference(pics->assemble(Kind::Predicted), predicted), 1);
            EXPECT_LE(maxDifference(pics->assemble(Kind::Overlay), wholeOverlay(predicted, whole)), 1);
            EXPECT_LE(maxDifference(pics->assemble(Kind::Heat), toDisplayImage(heatMapImage(whole, *design))), 1);
            EXPECT_LE(maxDifference(pics->assemble(Kind::Design), toDisplayImage(*design)), 1);
            ASSERT_TRUE(waitFor(done)) << "the statistics of every tile come in the background";
            const PreviewStats tiles = pics->statistics();
            EXPECT_EQ(tiles.pixels, stats.pixels);
            EXPECT_NEAR(tiles.meanDeltaE00(), stats.meanDeltaE00(), 1e-4) << "ΔE00: the same up to float rounding";
            EXPECT_NEAR(tiles.maxDeltaE00, stats.maxDeltaE00, 1e-4);
            std::size_t oog = 0;
            for (std::uint8_t v : whole.outOfGamut) oog += v;
            EXPECT_EQ(pics->outOfGamutPixels(), oog);
        }
    }
}

TEST(TilePictures, OnlyWhatTheViewShowsIsMadeAtItsLevelWithTheCoarsestLevelForTheRest) {
    const auto design = std::make_shared<const Image>(designAt(2100, 1500, SampleDepth::UInt8));
    const auto tiled = std::make_shared<const TiledImage>(TiledImage::fromImage(*design, SampleDepth::UInt8, studioExecutor()));
    const auto ctx = baked(MappingStrategy::Direct, design);
    // Zoomed to 1:1 on a 600 × 400 view in the middle: level 0, tiles 3–5 × 2–4.
    auto pics = TilePictures::create(tiled, ctx, false, {Kind::Predicted, 1.0, QRectF(800, 550, 600, 400)});
    QSignalSpy first(pics.get(), &TilePictures::firstViewReady);
    ASSERT_TRUE(waitFor(first));
    const ViewImage shown = pics->picture(Kind::Predicted);
    ASSERT_TRUE(shown.tiles);
    int made = 0;
    for (int ty = 0; ty < tiled->tilesY(); ++ty)
        for (int tx = 0; tx < tiled->tilesX(); ++tx) {
            const bool inView = tx >= 3 && tx <= 5 && ty >= 2 && ty <= 3;
            EXPECT_EQ(!shown.tiles->tile(0, tx, ty).isNull(), inView) << "tile " << tx << ", " << ty;
            made += inView;
        }
    EXPECT_EQ(made, 6);
    const int top = tiled->levels() - 1;
    EXPECT_FALSE(shown.tiles->tile(top, 0, 0).isNull()) << "the coarsest level is drawn where a tile is missing";
    EXPECT_TRUE(shown.tiles->tile(1, 0, 0).isNull());
    EXPECT_TRUE(shown.tiles->tile(0, 0, 0).isNull());
    // Panned to the top left: its tiles are made when the view asks for them.
    QSignalSpy more(pics.get(), &TilePictures::tilesReady);
    shown.tiles->want(1.0, QRectF(0, 0, 300, 200));
    ASSERT_TRUE(waitFor(more));
    EXPECT_FALSE(shown.tiles->tile(0, 0, 0).isNull());
    EXPECT_TRUE(shown.tiles->tile(0, 8, 5).isNull());
    // A zoomed-out view: level 2 (a quarter of the pixels along each side).
    EXPECT_EQ(tiled->levelForScale(0.3), 1);
    EXPECT_EQ(tiled->levelForScale(0.25), 2);
}

TEST(TilePictures, AStoppedWorkerNeverLeavesAHalfMadeTileAndStopsWithinATenthOfASecond) {
    const auto design = std::make_shared<const Image>(designAt(3000, 2400, SampleDepth::UInt8));
    const auto tiled = std::make_shared<const TiledImage>(TiledImage::fromImage(*design, SampleDepth::UInt8, studioExecutor()));
    const auto ctx = baked(MappingStrategy::Direct, design);
    auto complete = TilePictures::create(tiled, ctx, false, {Kind::Overlay, 1.0, {}});
    QSignalSpy whole(complete.get(), &TilePictures::firstViewReady);
    ASSERT_TRUE(waitFor(whole));
    const ViewImage reference = complete->picture(Kind::Overlay);
    int stoppedWithSome = 0;
    for (int delayMs : {2, 40, 120}) {
        auto pics = TilePictures::create(tiled, ctx, true, {Kind::Overlay, 1.0, {}});
        QTest::qWait(delayMs);
        QElapsedTimer t;
        t.start();
        pics->stop();
        EXPECT_LT(t.elapsed(), 100) << "stopped " << delayMs << " ms in";
        const ViewImage shown = pics->picture(Kind::Overlay);
        int made = 0, missing = 0;
        for (int ty = 0; ty < tiled->tilesY(); ++ty)
            for (int tx = 0; tx < tiled->tilesX(); ++tx) {
                const QImage tile = shown.tiles->tile(0, tx, ty);
                if (tile.isNull()) {
                    ++missing;
                    continue;
                }
                ++made;
                EXPECT_EQ(tile.convertToFormat(QImage::Format_RGBA8888), reference.tiles->tile(0, tx, ty).convertToFormat(QImage::Format_RGBA8888))
                    << "tile " << tx << ", " << ty << " is whole";
            }
        stoppedWithSome += made > 0;
        std::printf("stopped %d ms in: %d tiles made, %d not\n", delayMs, made, missing);
    }
    EXPECT_GE(stoppedWithSome, 1) << "some stop came after tiles were made";
}
