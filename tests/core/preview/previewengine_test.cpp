// The preview engine in core (core/preview/previewengine.h): bake and apply on an Executor with a
// RunControl, its results against the table applied whole, and its cancellation.
#include <skinscreen/io/files.h>
#include <skinscreen/library/library.h>
#include <skinscreen/preview/previewengine.h>
#include <skinscreen/preview/tiledpreview.h>

#include "fishdesign.h"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <unistd.h>
#include <chrono>
#include <thread>

using namespace skinscreen;

namespace {

std::shared_ptr<PreviewContext> monk(const char* id, MappingStrategy s = MappingStrategy::Direct, int size = 17) {
    auto sub = findSubstrate(id);
    EXPECT_NE(sub, nullptr);
    return PreviewContext::create(referenceDevice(), *sub, s, size);
}

// How long `work(run)` goes on after `run` is cancelled, cancelled `after` into it.
template <typename Work> double secondsAfterCancel(Work work, std::chrono::milliseconds after) {
    RunControl run;
    std::chrono::steady_clock::time_point cancelledAt{};
    std::thread t([&] { work(run); });
    std::this_thread::sleep_for(after);
    cancelledAt = std::chrono::steady_clock::now();
    run.cancel();
    t.join();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - cancelledAt).count();
}

} // namespace

TEST(PreviewEngine, ComputesThePreviewWithProgressThatRisesToTheEnd) {
    auto ctx = monk("monk-05");
    auto design = skinscreen::testing::fishDesign(160, 100);
    std::vector<double> heard;
    const PreviewResult r = computePreview(*ctx, design, Executor::shared(), RunControl([&](double f, const Message&) { heard.push_back(f); }));
    ASSERT_EQ(r.images.predicted.width, 160);
    ASSERT_EQ(r.images.predicted.height, 100);
    EXPECT_TRUE(ctx->gridBaked);
    EXPECT_GT(r.stats.pixels, 1000u);
    ASSERT_FALSE(heard.empty());
    EXPECT_TRUE(std::is_sorted(heard.begin(), heard.end()));
    EXPECT_DOUBLE_EQ(heard.back(), 1.0);
    // The same table applied by the core's row function alone: the same pixels and statistics.
    PreviewImages whole = PreviewImages::allocate(design->width, design->height);
    PreviewStats s;
    applyLutRows(ctx->lut, ctx->pipeline->substrateLab(), *design, 0, design->height, whole, s);
    EXPECT_EQ(whole.predicted.rgba, r.images.predicted.rgba);
    EXPECT_EQ(whole.outOfGamut, r.images.outOfGamut);
    EXPECT_EQ(s.pixels, r.stats.pixels);
    EXPECT_NEAR(s.meanDeltaE00(), r.stats.meanDeltaE00(), 1e-9);
    // Twice the same: the statistics do not depend on which thread finished first.
    PreviewImages again;
    const PreviewStats s2 = applyPreviewLut(*ctx, *design, again, Executor::shared());
    EXPECT_EQ(s2.meanDeltaE00(), r.stats.meanDeltaE00());
}

// Issue 29: the studio's first look at a skin it has not seen is a sketch (a tenth of the
// gamut's mixtures, a coarser mapping core, the grid unrefined), close to the full table: what
// the artist sees for the half second until the full table replaces it.
TEST(PreviewEngine, ASketchOfASkinIsCloseToItsFullTable) {
    for (const char* id : {"monk-02", "monk-08"})
        for (MappingStrategy s : {MappingStrategy::Direct, MappingStrategy::Sgck}) {
            SCOPED_TRACE(std::string(id) + " " + toString(s));
            // The studio's sketch: its own coarse gamut on a 13³ grid, against the 17³ quick table.
            auto full = monk(id, s), sketch = monk(id, s, kSketchLutSize);
            ASSERT_TRUE(bakePreviewLut(*full, Executor::shared()));
            sketch->sketch = true;
            sketch->whiteGamut = full->whiteGamut; // kept by the studio from the first bake
            ASSERT_TRUE(bakePreviewLut(*sketch, Executor::shared()));
            EXPECT_TRUE(sketch->lut.blocks.empty()) << "a sketch is not refined";
            EXPECT_FALSE(full->lut.blocks.empty());
            EXPECT_EQ(sketch->lut.size, kSketchLutSize);
            EXPECT_NE(sketch->skinGamut->volume(), full->skinGamut->volume()) << "its own, coarser gamut";
            // Compared where the full table has its nodes: the sketch interpolates between its own.
            double sum = 0, worst = 0;
            const std::size_t n = full->lut.nodeCount();
            const int N = full->lut.size;
            for (std::size_t i = 0; i < n; ++i) {
                const float r = float(i % N) / (N - 1), g = float((i / N) % N) / (N - 1), b = float(i / (std::size_t(N) * N)) / (N - 1);
                const LutSample x = sampleLut(full->lut, r, g, b), y = sampleLut(sketch->lut, r, g, b);
                const double d = deltaE2000(srgbToLab(Rgb{x.r, x.g, x.b}), srgbToLab(Rgb{y.r, y.g, y.b}));
                sum += d;
                worst = std::max(worst, d);
            }
            std::printf("%s %s: 13^3 sketch vs full 17^3 table: mean %.2f, max %.2f dE00\n", id, toString(s).c_str(), sum / n, worst);
            // Measured: Monk 02 0.28 / 0.33 mean, Monk 08 1.17 / 1.16 (the dark skin's gamut is
            // the one a coarse sampling misses most), at most 7 (0.14-1.1 on a 17^3 sketch grid).
            EXPECT_LT(sum / n, std::string(id) == "monk-02" ? 0.6 : 1.6);
            EXPECT_LT(worst, 12.0);
        }
}

// Issue 29: the CLI writes the prediction a band of rows at a time (a 48 MP design's prediction is
// never held whole). The bands are applyPreviewLut's pixels, statistics and out-of-gamut count
// exactly, the heat map heatMapImage's; and ImageWriter's bytes are saveImage's.
TEST(PreviewEngine, TheStreamedPreviewIsTheWholeOneBandByBand) {
    auto ctx = monk("monk-08");
    // 530 rows: two full bands of 256 and a short one; alpha edges and transparent pixels.
    auto design = skinscreen::testing::fishDesign(300, 530);
    ctx->focus = design;
    ASSERT_TRUE(bakePreviewLut(*ctx, Executor::shared()));
    PreviewImages whole;
    const PreviewStats stats = applyPreviewLut(*ctx, *design, whole, Executor::shared());
    const Image heat = heatMapImage(whole, *design);
    PixelBuffer predicted, heatRows;
    std::vector<int> starts;
    auto streamed = streamPreviewLut(*ctx, *design, true, [&](const PreviewBand& b) -> Status {
        starts.push_back(b.y0);
        EXPECT_EQ(b.y0, int(predicted.size() / (4 * 300)));
        predicted.insert(predicted.end(), b.predicted.rgba.begin(), b.predicted.rgba.end());
        EXPECT_NE(b.heatMap, nullptr);
        heatRows.insert(heatRows.end(), b.heatMap->rgba.begin(), b.heatMap->rgba.end());
        return {};
    });
    ASSERT_TRUE(streamed.ok()) << streamed.error().message;
    EXPECT_EQ(starts, (std::vector<int>{0, 256, 512}));
    EXPECT_EQ(predicted, whole.predicted.rgba) << "bit-identical pixels";
    EXPECT_EQ(heatRows, heat.rgba);
    EXPECT_EQ(streamed->stats.pixels, stats.pixels);
    EXPECT_EQ(streamed->stats.sumDeltaE00, stats.sumDeltaE00) << "the same sums in the same order";
    EXPECT_EQ(streamed->stats.maxDeltaE00, stats.maxDeltaE00);
    std::size_t oog = 0;
    for (std::uint8_t v : whole.outOfGamut) oog += v;
    EXPECT_GT(oog, 0u) << "Monk 08 cannot show all of the fish";
    EXPECT_EQ(streamed->outOfGamutPixels, oog);
    // A sink's error stops it and comes back; a cancel too.
    int bands = 0;
    auto stopped = streamPreviewLut(*ctx, *design, false, [&](const PreviewBand&) -> Status {
        ++bands;
        return makeError(ErrorCode::IoError, SKS_MSG("disk full"));
    });
    ASSERT_FALSE(stopped.ok());
    EXPECT_EQ(bands, 1);
    EXPECT_NE(stopped.error().message.find("disk full"), std::string::npos);
    RunControl run;
    run.cancel();
    auto cancelled = streamPreviewLut(*ctx, *design, false, [](const PreviewBand&) { return Status{}; }, Executor::shared(), run);
    ASSERT_FALSE(cancelled.ok());
    EXPECT_EQ(cancelled.error().code, ErrorCode::Cancelled);

    // ImageWriter band by band gives saveImage's bytes; unfinished, it leaves no file.
    const auto dir = std::filesystem::temp_directory_path() / ("skinscreen-writer-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string whole8 = (dir / "whole.png").string(), banded = (dir / "banded.png").string();
    ASSERT_TRUE(saveImage(whole8, whole.predicted, 8).ok());
    {
        auto w = ImageWriter::open(banded, 300, 530, 8);
        ASSERT_TRUE(w.ok()) << w.error().message;
        ASSERT_TRUE(streamPreviewLut(*ctx, *design, false, [&](const PreviewBand& b) { return (*w)->writeRows(b.predicted); }).ok());
        EXPECT_FALSE((*w)->writeRows(Image::filled(300, 1, 0, 0, 0, 1)).ok()) << "no row beyond the last";
        ASSERT_TRUE((*w)->commit().ok());
    }
    auto bytes = [](const std::string& p) { return readTextFile(p, 64u << 20); };
    ASSERT_TRUE(bytes(banded).ok());
    EXPECT_TRUE(*bytes(banded) == *bytes(whole8)) << "the same PNG bytes";
    const std::string unfinished = (dir / "unfinished.png").string();
    {
        auto w = ImageWriter::open(unfinished, 300, 530, 8);
        ASSERT_TRUE(w.ok());
        ASSERT_TRUE((*w)->writeRows(Image::filled(300, 10, 0, 0, 0, 1)).ok());
        EXPECT_FALSE((*w)->commit().ok()) << "not every row was written";
    }
    EXPECT_FALSE(std::filesystem::exists(unfinished));
    EXPECT_FALSE(std::filesystem::exists(dir / "unfinished.part.png")) << "no half-written file";
    std::filesystem::remove_all(dir);
}

TEST(PreviewEngine, EveryStepStopsSoonAfterACancel) {
    // The bake (gamut sampling, mapping core, grid, refinement), the apply of a 12 MP design
    // whole and in tiles, the ICC profile's inverse tables: each stops soon after the cancel
    // and says it did. (How soon is a benchmark's figure, BM_CancelLatency, target 0.2 s; the
    // bound here only catches a step that does not stop, on a loaded machine too.)
    const double bake = secondsAfterCancel([](const RunControl& run) {
        auto ctx = monk("monk-07", MappingStrategy::Direct, 33);
        EXPECT_FALSE(bakePreviewLut(*ctx, Executor::shared(), run));
    }, std::chrono::milliseconds(300));
    EXPECT_LT(bake, 1.0);

    auto ctx = monk("monk-07");
    ASSERT_TRUE(bakePreviewLut(*ctx, Executor::shared()));
    const Image big = Image::filled(4000, 3000, 0.8f, 0.3f, 0.2f, 1.f);
    // The whole-image apply, cancelled once it is applying (its 250 MB of output are allocated
    // first, in one piece: 0.3 s of page faults that no cancel shortens; the tiled preview,
    // tiledpreview.h, allocates per tile).
    double apply = 0;
    {
        PreviewImages out;
        std::atomic<bool> applying{false};
        RunControl run([&](double, const Message&) { applying = true; });
        std::chrono::steady_clock::time_point at{};
        std::thread t([&] { applyPreviewLut(*ctx, big, out, Executor::shared(), run); });
        while (!applying) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        at = std::chrono::steady_clock::now();
        run.cancel();
        t.join();
        apply = std::chrono::duration<double>(std::chrono::steady_clock::now() - at).count();
    }
    EXPECT_LT(apply, 1.0);
    const auto tiled = std::make_shared<const TiledImage>(TiledImage::fromImage(big, SampleDepth::UInt8));
    TiledPreview preview(ctx, tiled);
    const double tiles = secondsAfterCancel([&](const RunControl& run) {
        EXPECT_FALSE(preview.renderAll(TilePlanes::All, Executor::shared(), run));
    }, std::chrono::milliseconds(100));
    EXPECT_LT(tiles, 1.0);

    const double icc = secondsAfterCancel([&](const RunControl& run) {
        auto baked = bakeIccProfile(*ctx->pipeline, IccProfileOptions{}, Executor::shared(), run);
        ASSERT_FALSE(baked.ok());
        EXPECT_EQ(baked.error().code, ErrorCode::Cancelled);
    }, std::chrono::milliseconds(200));
    EXPECT_LT(icc, 1.0);
    std::printf("after the cancel: bake %.3f s, apply %.3f s, tiled preview %.3f s, ICC %.3f s\n", bake, apply, tiles, icc);
}

// The studio refines its table for the design it keeps in tiles (focusTiles): the footprint read
// tile by tile is the whole image's, so the table is the one refined for the whole.
TEST(PreviewEngine, ATableRefinedForTheTiledDesignIsTheOneRefinedForTheWhole) {
    const auto tiles = std::make_shared<const TiledImage>(TiledImage::fromImage(*skinscreen::testing::fishDesign(600, 400), SampleDepth::UInt8));
    const auto whole = std::make_shared<const Image>(tiles->toImage());
    const LutFocus a = LutFocus::ofImage(*whole, 33), b = focusOfTiles(*tiles, 33);
    EXPECT_EQ(a.used, b.used);
    EXPECT_GT(a.cellCount(), 20u);
    // A coarse level's footprint (a large design's quick table) is that level's whole image's.
    EXPECT_EQ(focusOfTiles(*tiles, 17, Executor::shared(), {}, 1).used, LutFocus::ofImage(tiles->toImage(1), 17).used);
    auto byImage = monk("monk-04", MappingStrategy::Direct, 17), byTiles = monk("monk-04", MappingStrategy::Direct, 17);
    byImage->focus = whole;
    byTiles->focusTiles = tiles;
    ASSERT_TRUE(bakePreviewLut(*byImage, Executor::shared()));
    ASSERT_TRUE(bakePreviewLut(*byTiles, Executor::shared()));
    EXPECT_GT(byImage->lut.refinedCells(), 0u);
    EXPECT_EQ(byTiles->lut.refinedCells(), byImage->lut.refinedCells());
    EXPECT_EQ(byTiles->lut.display, byImage->lut.display);
    EXPECT_EQ(byTiles->lut.cellBlock, byImage->lut.cellBlock);
    auto again = refocusedContext(*byTiles, tiles);
    EXPECT_EQ(again->focusTiles, tiles);
    EXPECT_EQ(again->focus, nullptr) << "the tiles are its focus now";
    EXPECT_EQ(again->focusLevel, 0);
}
