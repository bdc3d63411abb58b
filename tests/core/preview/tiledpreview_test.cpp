// The tiled design and its preview per tile (core/preview/tiledimage.h, tiledpreview.h): the same
// pixels as the whole design through the LUT, at every depth, with alpha, in every strategy.
#include <skinscreen/colorimetry/color.h>
#include <skinscreen/io/files.h>
#include <skinscreen/library/library.h>
#include <skinscreen/preview/rowproxy.h>
#include <skinscreen/preview/tiledpreview.h>

#include "fishdesign.h"

#include <gtest/gtest.h>

#include <filesystem>

#include <cmath>
#include <cstring>
#include <random>

using namespace skinscreen;

namespace {

// A design whose values sit on the depth's own steps (as a file of that depth would give them),
// with an anti-aliased fish, flat transparent background, and noise.
Image designAt(int w, int h, SampleDepth depth, unsigned seed) {
    return skinscreen::testing::fishOnSteps(w, h, depth == SampleDepth::UInt8 ? 255.f : 65535.f, seed);
}

std::shared_ptr<PreviewContext> baked(const char* skin, MappingStrategy s, const Image& focus) {
    auto ctx = PreviewContext::create(referenceDevice(), *findSubstrate(skin), s, 17);
    ctx->focus = std::make_shared<const Image>(focus);
    EXPECT_TRUE(bakePreviewLut(*ctx, Executor::shared()));
    return ctx;
}

} // namespace

TEST(TiledImage, KeepsTheDesignAtItsDepthWithAPyramid) {
    for (SampleDepth d : {SampleDepth::UInt8, SampleDepth::UInt16, SampleDepth::Half}) {
        const Image img = designAt(600, 300, d == SampleDepth::Half ? SampleDepth::UInt16 : d, 2);
        const TiledImage t = TiledImage::fromImage(img, d);
        ASSERT_EQ(t.levels(), 3); // 600 × 300, 300 × 150, and one tile
        EXPECT_EQ(t.width(1), 300);
        EXPECT_EQ(t.height(2), 75);
        EXPECT_EQ(t.tilesX(0), 3);
        EXPECT_EQ(t.tileRect(0, 2, 1), (PixelRect{512, 256, 88, 44}));
        const Image back = t.toImage(0);
        double worst = 0;
        for (std::size_t i = 0; i < img.rgba.size(); ++i) worst = std::max(worst, double(std::abs(back.rgba[i] - img.rgba[i])));
        const double allowed = d == SampleDepth::UInt8 ? 1e-6 : d == SampleDepth::UInt16 ? 1e-6 : 1.0 / 2048;
        EXPECT_LE(worst, allowed) << "depth " << int(d);
        EXPECT_EQ(t.bytes() > 0, true);
        // Level 1 is the premultiplied area average, as resampleArea gives it.
        const Image half = resampleArea(img, 300, 150), level1 = t.toImage(1);
        double worstHalf = 0;
        for (std::size_t i = 0; i < half.rgba.size(); ++i)
            if (half.rgba[i - i % 4 + 3] > 0.01f) worstHalf = std::max(worstHalf, double(std::abs(half.rgba[i] - level1.rgba[i])));
        EXPECT_LE(worstHalf, d == SampleDepth::UInt8 ? 0.6 / 255 : 2e-3);
    }
    EXPECT_EQ(TiledImage::fromImage(Image::filled(8000, 6000, 0, 0, 0, 0), SampleDepth::UInt8).levels(), 6);
    const TiledImage t = TiledImage::fromImage(Image::filled(4000, 3000, 1, 1, 1, 1), SampleDepth::UInt8);
    EXPECT_EQ(t.levelForScale(1.0), 0);
    EXPECT_EQ(t.levelForScale(0.5), 1);
    EXPECT_EQ(t.levelForScale(0.3), 1);
    EXPECT_EQ(t.levelForScale(0.01), t.levels() - 1);
    EXPECT_EQ(t.bytes(), std::size_t(4000) * 3000 * 4 + std::size_t(2000) * 1500 * 4 + std::size_t(1000) * 750 * 4 +
                             std::size_t(500) * 375 * 4 + std::size_t(250) * 188 * 4);
    // Non-finite values are stored as transparent black, never as garbage.
    Image bad = Image::filled(3, 3, 0.5f, 0.5f, 0.5f, 1.f);
    bad.pixel(1, 1)[0] = NAN;
    bad.pixel(2, 2)[3] = INFINITY;
    const Image clean = TiledImage::fromImage(bad, SampleDepth::UInt8).toImage();
    EXPECT_EQ(clean.pixel(1, 1)[0], 0.f);
    EXPECT_EQ(clean.pixel(2, 2)[3], 0.f);
}

// Tiled and whole-image results identical (≤ 1 LSB) for 8- and 16-bit designs with alpha, in
// every plane (the view modes: prediction, heat map, problem marks) and every strategy.
// The studio's document keeps its design this way (issue 29): made a band at a time (a recolour
// rendered into tiles, never whole as floats) it is the same tiles, byte for byte, as made from
// the whole; Float32 keeps any image exactly; and what reads it back (rows, pixels, a walk of
// rows, a view-sized copy, a file) gives the whole's values.
TEST(TiledImage, MadeABandAtATimeItIsTheSameTilesAndReadsBackAsTheWhole) {
    Image img = designAt(1037, 611, SampleDepth::UInt16, 4); // 5 × 3 tiles, cut ones at the edges
    for (SampleDepth d : {SampleDepth::UInt8, SampleDepth::UInt16, SampleDepth::Half, SampleDepth::Float32}) {
        SCOPED_TRACE(int(d));
        const TiledImage whole = TiledImage::fromImage(img, d);
        int bands = 0;
        const TiledImage banded = TiledImage::fromBands(img.width, img.height, d, [&](int y0, int rows, Image& band) {
            EXPECT_EQ(y0, bands * TiledImage::kTileSize) << "top to bottom, a tile row a band";
            EXPECT_EQ(band.width, img.width);
            EXPECT_EQ(rows, std::min(TiledImage::kTileSize, img.height - y0));
            ++bands;
            std::copy(img.pixel(0, y0), img.pixel(0, y0) + std::size_t(img.width) * std::size_t(rows) * 4, band.rgba.begin());
            return true;
        });
        EXPECT_EQ(bands, 3);
        ASSERT_EQ(banded.levels(), whole.levels());
        EXPECT_EQ(banded.depth(), d);
        for (int l = 0; l < whole.levels(); ++l)
            for (int ty = 0; ty < whole.tilesY(l); ++ty)
                for (int tx = 0; tx < whole.tilesX(l); ++tx) {
                    const PixelRect r = whole.tileRect(l, tx, ty);
                    const std::size_t n = std::size_t(r.width) * std::size_t(r.height) * 4 * (d == SampleDepth::UInt8 ? 1 : d == SampleDepth::Float32 ? 4 : 2);
                    ASSERT_EQ(std::memcmp(whole.tileData(l, tx, ty), banded.tileData(l, tx, ty), n), 0) << "level " << l << " tile " << tx << "," << ty;
                }
        // Rows, single pixels and a walk of rows with a reach either way: the whole's values.
        const Image all = whole.toImage();
        Image rows;
        whole.readRows(250, 20, rows); // across a tile row's edge
        ASSERT_EQ(rows.height, 20);
        EXPECT_EQ(std::memcmp(rows.rgba.data(), all.pixel(0, 250), rows.rgba.size() * sizeof(float)), 0);
        // A region over the bottom-right corner: the image's pixels inside, transparent black beyond.
        const Image corner = whole.region(0, {1000, 600, 64, 32});
        ASSERT_EQ(corner.width, 64);
        ASSERT_EQ(corner.height, 32);
        for (int y = 0; y < corner.height; ++y)
            for (int x = 0; x < corner.width; ++x) {
                const bool inside = 1000 + x < img.width && 600 + y < img.height;
                const float zero[4] = {0, 0, 0, 0};
                ASSERT_EQ(std::memcmp(corner.pixel(x, y), inside ? all.pixel(1000 + x, 600 + y) : zero, 4 * sizeof(float)), 0) << x << "," << y;
            }
        float px[4];
        whole.readPixel(0, 1036, 610, px);
        EXPECT_EQ(std::memcmp(px, all.pixel(1036, 610), sizeof px), 0);
        TiledRows walk(whole);
        for (int y = 0; y < img.height; y += 7)
            for (int dy : {0, -32, 32, -1, 1}) {
                const int yy = std::clamp(y + dy, 0, img.height - 1);
                ASSERT_EQ(std::memcmp(walk.row(yy), all.pixel(0, yy), std::size_t(img.width) * 4 * sizeof(float)), 0) << yy;
            }
        // Kept as floats, an image in [0, 1] comes back bit for bit.
        if (d == SampleDepth::Float32) EXPECT_EQ(std::memcmp(all.rgba.data(), img.rgba.data(), img.rgba.size() * sizeof(float)), 0);
    }
    // A view-sized copy from the pyramid: downscaleToFit's size, and its look (the 8-bit steps
    // of two halvings and the area average apart).
    const TiledImage t = TiledImage::fromImage(img, SampleDepth::UInt16);
    const Image fitted = t.fitted(300), direct = downscaleToFit(img, 300);
    ASSERT_EQ(fitted.width, direct.width);
    ASSERT_EQ(fitted.height, direct.height);
    double sum = 0, n = 0;
    for (std::size_t i = 0; i < direct.rgba.size(); i += 4)
        if (direct.rgba[i + 3] > 0.99f && fitted.rgba[i + 3] > 0.99f) {
            sum += deltaE2000(srgbToLab({direct.rgba[i], direct.rgba[i + 1], direct.rgba[i + 2]}),
                              srgbToLab({fitted.rgba[i], fitted.rgba[i + 1], fitted.rgba[i + 2]}));
            ++n;
        }
    ASSERT_GT(n, 1000);
    EXPECT_LT(sum / n, 1.5) << "mean ΔE00 of the pyramid's copy to the whole's";
    EXPECT_EQ(t.fitted(2000).width, img.width) << "a design that fits is itself";
    // A cancelled or failing source leaves no image.
    RunControl cancelled;
    cancelled.cancel();
    EXPECT_TRUE(TiledImage::fromBands(600, 600, SampleDepth::UInt8, [](int, int, Image&) { return true; }, Executor::shared(), cancelled).empty());
    int calls = 0;
    EXPECT_TRUE(TiledImage::fromBands(600, 600, SampleDepth::UInt8, [&](int, int, Image&) { return ++calls < 2; }).empty());
    EXPECT_EQ(calls, 2) << "stopped at the band that failed";
    // Written a band at a time: the bytes saveImage writes of the whole.
    const std::string a = ::testing::TempDir() + "/tiled-a.png", b = ::testing::TempDir() + "/tiled-b.png";
    const TiledImage eight = TiledImage::fromImage(img, SampleDepth::UInt8);
    ASSERT_TRUE(saveTiledImage(a, eight, 8));
    ASSERT_TRUE(saveImage(b, eight.toImage(), 8));
    EXPECT_EQ(readTextFile(a).value(), readTextFile(b).value());
    EXPECT_FALSE(saveTiledImage(a, TiledImage{}, 8)) << "nothing to write";
    // Cancelled after its first band: an error that says so, no file, nothing left beside it.
    {
        const std::string c = ::testing::TempDir() + "/tiled-cancelled.png";
        std::filesystem::remove(c);
        const auto before = std::distance(std::filesystem::directory_iterator(::testing::TempDir()), {});
        const RunControl run([&run](double fraction, const Message&) { // it hears its own reports
            if (fraction > 0) run.cancel();
        });
        const Status s = saveTiledImage(c, eight, 8, run);
        ASSERT_FALSE(s);
        EXPECT_EQ(s.error().code, ErrorCode::Cancelled);
        EXPECT_FALSE(std::filesystem::exists(c));
        EXPECT_EQ(std::distance(std::filesystem::directory_iterator(::testing::TempDir()), {}), before) << "a temporary file was left";
    }
    // The depth the document keeps a file's design at.
    ImageInfo info;
    EXPECT_EQ(sampleDepthFor(info), SampleDepth::Float32) << "made in memory: as it is";
    info.sourceBitsPerChannel = 8;
    EXPECT_EQ(sampleDepthFor(info), SampleDepth::UInt8);
    info.colourSource = ImageInfo::ColourSource::Embedded;
    EXPECT_EQ(sampleDepthFor(info), SampleDepth::UInt16) << "converted colours lie between the 8-bit steps";
    info.sourceBitsPerChannel = 32;
    info.colourSource = ImageInfo::ColourSource::Linear;
    EXPECT_EQ(sampleDepthFor(info), SampleDepth::Half);
}

TEST(TiledPreview, TilesGiveTheWholeImagesPixelsInEveryPlaneAndStrategy) {
    int k = 0;
    for (MappingStrategy s : allMappingStrategies()) {
        for (SampleDepth d : {SampleDepth::UInt8, SampleDepth::UInt16}) {
            SCOPED_TRACE(toString(s) + (d == SampleDepth::UInt8 ? " 8-bit" : " 16-bit"));
            const Image img = designAt(530, 290, d, unsigned(++k));
            auto ctx = baked(k % 2 ? "monk-08" : "monk-03", s, img);
            PreviewImages whole = PreviewImages::allocate(img.width, img.height);
            PreviewStats wholeStats;
            // What the tiles decode to is what the whole image is made of (the depth's steps).
            const auto tiled = std::make_shared<const TiledImage>(TiledImage::fromImage(img, d));
            const Image source = tiled->toImage();
            applyLutRows(ctx->lut, ctx->pipeline->substrateLab(), source, 0, source.height, whole, wholeStats);
            TiledPreview preview(ctx, tiled);
            ASSERT_TRUE(preview.renderAll(TilePlanes::All));
            ASSERT_TRUE(preview.statisticsComplete());
            const PreviewImages t = preview.region(0, {0, 0, img.width, img.height});
            int worst = 0;
            for (std::size_t i = 0; i < whole.predicted.rgba.size(); ++i)
                worst = std::max(worst, std::abs(int(std::lround(whole.predicted.rgba[i] * 255.f)) - int(std::lround(t.predicted.rgba[i] * 255.f))));
            EXPECT_LE(worst, 1);
            EXPECT_EQ(t.deltaE00, whole.deltaE00);
            EXPECT_EQ(t.outOfGamut, whole.outOfGamut);
            const PreviewStats st = preview.statistics();
            EXPECT_EQ(st.pixels, wholeStats.pixels);
            EXPECT_NEAR(st.meanDeltaE00(), wholeStats.meanDeltaE00(), 1e-9);
            EXPECT_EQ(st.maxDeltaE00, wholeStats.maxDeltaE00);
            // A coarser level is the preview of the pyramid's level, tile by tile.
            const Image level1 = tiled->toImage(1);
            PreviewImages coarse = PreviewImages::allocate(level1.width, level1.height);
            PreviewStats unused;
            applyLutRows(ctx->lut, ctx->pipeline->substrateLab(), level1, 0, level1.height, coarse, unused);
            const PreviewImages c = preview.region(1, {0, 0, level1.width, level1.height}, TilePlanes::Predicted);
            int worstCoarse = 0;
            for (std::size_t i = 0; i < coarse.predicted.rgba.size(); ++i)
                worstCoarse = std::max(worstCoarse, std::abs(int(std::lround(coarse.predicted.rgba[i] * 255.f)) - int(std::lround(c.predicted.rgba[i] * 255.f))));
            EXPECT_LE(worstCoarse, 1);
        }
    }
}

TEST(TiledPreview, RendersWhatIsAskedForAndACancelLeavesNoHalfTile) {
    const Image img = designAt(1400, 900, SampleDepth::UInt8, 9);
    auto ctx = baked("monk-05", MappingStrategy::Direct, img);
    auto tiled = std::make_shared<const TiledImage>(TiledImage::fromImage(img, SampleDepth::UInt8));
    TiledPreview preview(ctx, tiled);
    // A view of the middle at level 0: only its tiles, and only the prediction.
    ASSERT_TRUE(preview.render(0, {600, 300, 200, 200}, TilePlanes::Predicted));
    EXPECT_TRUE(preview.complete(0, {600, 300, 200, 200}, TilePlanes::Predicted));
    EXPECT_FALSE(preview.complete(0, {0, 0, 1400, 900}, TilePlanes::Predicted));
    EXPECT_TRUE(preview.tile(0, 2, 1));
    EXPECT_FALSE(preview.tile(0, 2, 1, TilePlanes::DeltaE)) << "the heat map's plane was not asked for";
    EXPECT_FALSE(preview.tile(0, 0, 0));
    EXPECT_EQ(preview.tile(0, 2, 1)->deltaE00.size(), 0u);
    // Asked again with the heat map: the tile now holds both.
    ASSERT_TRUE(preview.render(0, {600, 300, 10, 10}, TilePlanes::DeltaE));
    const auto both = preview.tile(0, 2, 1, TilePlanes::Predicted | TilePlanes::DeltaE);
    ASSERT_TRUE(both);
    EXPECT_EQ(both->deltaE00.size(), std::size_t(256 * 256));
    // Cancelled while rendering everything (from its own listener, after a few tiles): each
    // tile there is whole, or not there at all.
    Executor ex(2);
    TiledPreview fresh(ctx, tiled);
    std::atomic<int> reports{0};
    struct Holder {
        RunControl r;
    } h;
    h.r = RunControl([&](double, const Message&) {
        if (++reports == 4) h.r.cancel();
    });
    EXPECT_FALSE(fresh.render(0, {0, 0, 1400, 900}, TilePlanes::All, ex, h.r));
    int whole = 0, missing = 0;
    for (int ty = 0; ty < tiled->tilesY(); ++ty)
        for (int tx = 0; tx < tiled->tilesX(); ++tx) {
            const auto t = fresh.tile(0, tx, ty, 0);
            if (!t) {
                ++missing;
                continue;
            }
            ++whole;
            const std::size_t n = std::size_t(t->rect.width) * std::size_t(t->rect.height);
            EXPECT_EQ(t->predicted.size(), n * 4);
            EXPECT_EQ(t->deltaE00.size(), n);
            EXPECT_EQ(t->outOfGamut.size(), n);
        }
    EXPECT_GE(whole, 4);
    EXPECT_GT(missing, 0) << "the cancel stopped it early";
    EXPECT_FALSE(fresh.statisticsComplete());
}

// A design shown while it decodes (core/preview/rowproxy.h): each proxy pixel the premultiplied
// block average of the rows so far, the rows not yet covered transparent, and the whole proxy the
// same however the rows were handed over.
TEST(RowProxy, EachPixelIsItsBlocksAverageAndRowsNotYetReadStayTransparent) {
    const Image design = designAt(1037, 611, SampleDepth::UInt8, 5); // not a multiple of the factor
    RowProxy proxy(design.width, design.height, 256);
    ASSERT_EQ(proxy.factor(), 5);
    ASSERT_EQ(proxy.width(), 208);
    ASSERT_EQ(proxy.height(), 123);
    proxy.addRows(design, 0, 333); // mid-block: proxy rows 0..65 complete
    const Image partial = proxy.snapshot();
    EXPECT_EQ(proxy.rowsDone(), 333);
    for (int y = 66; y < proxy.height(); ++y)
        for (int x = 0; x < proxy.width(); ++x) ASSERT_EQ(partial.pixel(x, y)[3], 0.f) << "row " << y << " is not read yet";
    for (int y0 = 333; y0 < design.height; y0 += 97) proxy.addRows(design, y0, std::min(design.height, y0 + 97));
    const Image whole = proxy.snapshot();
    RowProxy atOnce(design.width, design.height, 256);
    atOnce.addRows(design, 0, design.height);
    EXPECT_EQ(whole.rgba, atOnce.snapshot().rgba) << "the same however the rows came";
    double worst = 0;
    for (int y = 0; y < proxy.height(); ++y)
        for (int x = 0; x < proxy.width(); ++x) {
            double acc[4] = {0, 0, 0, 0};
            int n = 0;
            for (int j = y * 5; j < std::min(design.height, y * 5 + 5); ++j)
                for (int i = x * 5; i < std::min(design.width, x * 5 + 5); ++i, ++n) {
                    const float* p = design.pixel(i, j);
                    for (int c = 0; c < 3; ++c) acc[c] += p[3] * p[c];
                    acc[3] += p[3];
                }
            const float* o = whole.pixel(x, y);
            worst = std::max(worst, std::abs(o[3] - acc[3] / n));
            if (acc[3] > 0)
                for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(o[c] - acc[c] / acc[3]));
            if (y < 66) ASSERT_EQ(partial.pixel(x, y)[0], o[0]) << "a complete row does not change";
        }
    EXPECT_LT(worst, 1e-5);
}
