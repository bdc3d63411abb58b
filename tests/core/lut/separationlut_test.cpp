#include <skinscreen/library/library.h>
#include <skinscreen/lut/separationlut.h>

#include <OpenColorIO/OpenColorIO.h>
#include <gtest/gtest.h>

#include "lutgrid.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <utility>
#include <random>

using namespace skinscreen;
namespace OCIO = OCIO_NAMESPACE;

namespace {

// A "real-looking" design: smooth colour fields, skin-like and saturated regions, soft edges,
// mild noise, and a few flat brand colours — what tattoo flash and photos contain.
Image realLookingImage(int w, int h, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0, 1);
    struct Blob { float x, y, r, c[3]; };
    std::vector<Blob> blobs;
    for (int i = 0; i < 14; ++i)
        blobs.push_back({u(rng) * w, u(rng) * h, (0.1f + 0.3f * u(rng)) * w, {u(rng), u(rng), u(rng)}});
    Image img = Image::filled(w, h, 0, 0, 0, 1);
    std::normal_distribution<float> noise(0, 0.01f);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float acc[3] = {0.5f + 0.3f * std::sin(x * 0.02f), 0.45f + 0.3f * std::cos(y * 0.03f), 0.4f}, wsum = 1;
            for (const Blob& b : blobs) {
                const float d2 = ((x - b.x) * (x - b.x) + (y - b.y) * (y - b.y)) / (b.r * b.r);
                const float wt = 4.f * std::exp(-d2);
                for (int c = 0; c < 3; ++c) acc[c] += wt * b.c[c];
                wsum += wt;
            }
            float* p = img.pixel(x, y);
            for (int c = 0; c < 3; ++c)
                p[c] = std::clamp(acc[c] / wsum + noise(rng), 0.f, 1.f);
            if ((x / 40 + y / 40) % 7 == 0) { p[0] = 0.0f; p[1] = 0.66f; p[2] = 0.88f; } // flat cyan
            if ((x / 50 + y / 30) % 11 == 0) { p[0] = 1.0f; p[1] = 0.84f; p[2] = 0.0f; } // flat yellow
        }
    return img;
}

struct LutAccuracy { double mean, p99, max; };

// The baked LUT against the exact per-pixel pipeline on one real-looking image, in ΔE00 between
// the display colours.
LutAccuracy measureLut(const PreviewPipeline& pipe, const SeparationLut& lut, unsigned seed) {
    const Image img = realLookingImage(96, 64, seed);
    std::vector<double> errors;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const float* p = img.pixel(x, y);
            const Lab exact = pipe.evaluate(srgbToLab({p[0], p[1], p[2]})).predicted;
            const Rgb exactDisplay = clampUnit(labToSrgb(exact));
            const LutSample s = sampleLut(lut, p[0], p[1], p[2]);
            errors.push_back(deltaE2000(srgbToLab(exactDisplay), srgbToLab({s.r, s.g, s.b})));
        }
    std::sort(errors.begin(), errors.end());
    double mean = 0;
    for (double e : errors) mean += e / errors.size();
    return {mean, errors[errors.size() * 99 / 100], errors.back()};
}

// The same table without its refined cells.
using skinscreen::test::gridOnly;

} // namespace

TEST(SeparationLut, MatchesTheExactPipelineOnRealLookingImages) {
    // Issue 3's target is mean ≤ 0.3 and p99 ≤ 1.0 ΔE00, for the table as the preview bakes it:
    // refined where the design's colours are (LutFocus). The comments give the grid alone and,
    // where it misses the target, the table refined over the whole cube (as without a design):
    // SGCK on the darkest skins maps light colours into the narrow, non-convex top of the
    // gamut, where the pipeline bends within a fraction of a cell in more cells than the
    // whole-cube budget reaches.
    struct Case { const char* skin; MappingStrategy strategy; double mean, p99; int size = 33; unsigned seed = 13; };
    const Case cases[] = {
        {"monk-03", MappingStrategy::Direct, 0.3, 1.0},
        {"white-silicone", MappingStrategy::Direct, 0.3, 1.0},
        {"monk-03", MappingStrategy::Morph, 0.3, 1.0},
        {"monk-06", MappingStrategy::Morph, 0.3, 1.0},
        {"monk-03", MappingStrategy::Adapted, 0.3, 1.0},
        {"monk-03", MappingStrategy::Sgck, 0.3, 1.0},
        {"monk-03", MappingStrategy::Hpminde, 0.3, 1.0},
        {"monk-06", MappingStrategy::Direct, 0.3, 1.0, 65}, // the studio's high-accuracy option
        {"monk-06", MappingStrategy::Direct, 0.3, 1.0, 33, 7},
        {"monk-06", MappingStrategy::Adapted, 0.3, 1.0},
        {"monk-10", MappingStrategy::Direct, 0.3, 1.0},
        {"monk-10", MappingStrategy::Adapted, 0.3, 1.0},
        {"monk-06", MappingStrategy::Direct, 0.3, 1.0},         // grid alone 1.19
        {"monk-06", MappingStrategy::Direct, 0.3, 1.0, 33, 21},
        {"monk-08", MappingStrategy::Direct, 0.3, 1.0},         // grid alone 1.73
        {"monk-06", MappingStrategy::Sgck, 0.3, 1.0},           // grid alone 1.26
        {"monk-06", MappingStrategy::Hpminde, 0.3, 1.0},        // 0.95; grid alone 1.94
        {"monk-08", MappingStrategy::Sgck, 0.3, 1.0},           // whole cube 1.24; grid alone 2.18
        {"monk-10", MappingStrategy::Sgck, 0.3, 1.0},           // whole cube 1.34; grid alone 1.54
    };
    for (const Case& k : cases) {
        const PreviewPipeline pipe(referenceDevice(), *findSubstrate(k.skin), k.strategy);
        const LutFocus focus = LutFocus::ofImage(realLookingImage(96, 64, k.seed), k.size);
        auto lut = bakeLut(pipe, k.size, nullptr, &focus);
        ASSERT_TRUE(lut.ok());
        const auto [mean, p99, max] = measureLut(pipe, *lut, k.seed);
        std::printf("LUT %d^3 vs exact, %s/%s, image %u: mean %.3f, p99 %.3f, max %.3f dE00\n", k.size, k.skin,
                    toString(k.strategy).c_str(), k.seed, mean, p99, max);
        EXPECT_LE(mean, k.mean) << k.skin << " " << toString(k.strategy) << " " << k.seed;
        EXPECT_LE(p99, k.p99) << k.skin << " " << toString(k.strategy) << " " << k.seed;
    }
}

// The wider sweep behind the accuracy figures in docs/architecture.md: six substrates, the five
// strategies, three images, 33³ (about 70 s). Each case twice: refined for the image, as the
// studio, `skinscreen preview` and job preparation bake it, which must meet the target in
// every case (p99 summed 23.3 now); and refined over the whole cube, as without a design (84 of 90
// within now, every light and medium skin's; p99 summed 42.8), held so that neither can get worse
// unnoticed.
TEST(SeparationLut, AccuracySweepOverSkinsStrategiesAndImages) {
    int within = 0, total = 0;
    double sumP99 = 0, focusedSumP99 = 0;
    auto refine = [](SeparationLut& lut, const PreviewPipeline& pipe, const LutFocus* focus) {
        LutRefiner::Options o;
        o.focus = focus;
        LutRefiner r(lut, o);
        do
            ASSERT_TRUE(r.evaluate(pipe, 0, r.pointCount()));
        while (r.nextStage());
        r.apply();
    };
    const std::pair<const char*, bool> skins[] = {{"white-silicone", false}, {"monk-01", false}, {"monk-03", false},
                                                  {"monk-06", true},         {"monk-08", true},  {"monk-10", true}};
    for (const auto& [skin, dark] : skins) {
        const auto gamut = std::make_shared<const GamutDescriptor>(
            GamutDescriptor::fromDevice(referenceDevice(), *findSubstrate(skin)));
        for (MappingStrategy st : {MappingStrategy::Direct, MappingStrategy::Adapted, MappingStrategy::Morph,
                                   MappingStrategy::Sgck, MappingStrategy::Hpminde}) {
            const PreviewPipeline pipe(referenceDevice(), *findSubstrate(skin), st, {},
                                       st == MappingStrategy::Morph ? nullptr : gamut);
            SeparationLut grid = SeparationLut::allocate(33, pipe.device().inkCount());
            ASSERT_TRUE(bakeLutSlices(grid, pipe, 0, 33));
            SeparationLut whole = grid;
            refine(whole, pipe, nullptr);
            for (unsigned seed : {13u, 7u, 21u}) {
                const LutFocus focus = LutFocus::ofImage(realLookingImage(96, 64, seed), 33);
                SeparationLut focused = grid;
                refine(focused, pipe, &focus);
                const LutAccuracy f = measureLut(pipe, focused, seed);
                EXPECT_LE(f.mean, 0.3) << skin << " " << toString(st) << " " << seed << ", refined for the image";
                EXPECT_LE(f.p99, 1.0) << skin << " " << toString(st) << " " << seed << ", refined for the image";
                focusedSumP99 += f.p99;
                const auto [mean, p99, max] = measureLut(pipe, whole, seed);
                const bool ok = mean <= 0.3 && p99 <= 1.0;
                EXPECT_LE(mean, 0.3) << skin << " " << toString(st) << " " << seed;
                if (!dark)
                    EXPECT_TRUE(ok) << skin << " " << toString(st) << " " << seed << ": light and medium skins meet the target";
                within += ok ? 1 : 0;
                ++total;
                sumP99 += p99;
                std::printf("%-14s %-8s image %2u: for the image mean %.3f p99 %.3f max %.3f; whole cube mean %.3f p99 %.3f max %.3f%s\n",
                            skin, toString(st).c_str(), seed, f.mean, f.p99, f.max, mean, p99, max,
                            ok ? "" : "  (above target)");
            }
        }
    }
    std::printf("refined for the image: p99 summed %.2f; whole cube: %d of %d cases within mean 0.3 / p99 1.0 dE00, p99 summed %.2f\n",
                focusedSumP99, within, total, sumP99);
    EXPECT_EQ(total, 90);
    EXPECT_LE(focusedSumP99, 25.0);
    EXPECT_GE(within, 84);
    EXPECT_LE(sumP99, 44.0);
}

TEST(SeparationLut, AFocusRefinesOnlyTheCellsTheDesignUses) {
    const PreviewPipeline pipe(referenceDevice(), *findSubstrate("monk-08"), MappingStrategy::Sgck);
    // The footprint is the cell each pixel samples: 1.0 falls in the last cell, as in sampleLut;
    // transparent pixels do not count.
    Image tiny = Image::filled(2, 1, 1.f, 0.5f, 0.f, 1.f);
    tiny.pixel(1, 0)[3] = 0.f;
    const LutFocus f = LutFocus::ofImage(tiny, 33);
    EXPECT_EQ(f.cellCount(), 1u);
    EXPECT_TRUE(f.covers((std::size_t(0) * 33 + 16) * 33 + 31));
    EXPECT_EQ(LutFocus::ofImage(Image::filled(4, 4, 0.3f, 0.6f, 0.9f, 0.f), 33).cellCount(), 0u);

    const Image a = realLookingImage(96, 64, 13), b = realLookingImage(96, 64, 21);
    const LutFocus fa = LutFocus::ofImage(a, 33), fb = LutFocus::ofImage(b, 33);
    const SeparationLut la = *bakeLut(pipe, 33, nullptr, &fa), lb = *bakeLut(pipe, 33, nullptr, &fb);
    const SeparationLut whole = *bakeLut(pipe, 33);
    ASSERT_GT(la.refinedCells(), 50u);
    ASSERT_GT(lb.refinedCells(), 50u);
    std::size_t onlyInB = 0;
    for (std::size_t cell = 0; cell < la.nodeCount(); ++cell) {
        if (la.cellBlock[cell] >= 0)
            EXPECT_TRUE(fa.covers(cell)) << cell;
        if (lb.cellBlock[cell] >= 0) {
            EXPECT_TRUE(fb.covers(cell)) << cell;
            onlyInB += la.cellBlock[cell] < 0 ? 1 : 0;
        }
    }
    EXPECT_GT(onlyInB, 10u) << "another design, other cells";
    // The grid is the same; only the refinement moved, and it pays off on its own design.
    EXPECT_EQ(la.display, whole.display);
    const double focusedP99 = measureLut(pipe, la, 13).p99;
    EXPECT_LT(focusedP99, measureLut(pipe, whole, 13).p99 - 0.2);
    EXPECT_LE(focusedP99, 1.0);
}

TEST(SeparationLut, AppliesToEightBitAndFloatImagesAlike) {
    const PreviewPipeline pipe(referenceDevice(), *findSubstrate("monk-05"), MappingStrategy::Direct);
    auto lut = bakeLut(pipe, 17);
    ASSERT_TRUE(lut.ok());
    std::vector<std::uint8_t> src, dst(64 * 4);
    for (int i = 0; i < 64; ++i) {
        src.push_back(std::uint8_t(i * 4));
        src.push_back(std::uint8_t(255 - i * 3));
        src.push_back(std::uint8_t((i * 37) % 256));
        src.push_back(200);
    }
    applyLutRgb8(*lut, src.data(), dst.data(), 64, 4, 4);
    for (int i = 0; i < 64; ++i) {
        const LutSample s = sampleLut(*lut, src[i * 4] / 255.f, src[i * 4 + 1] / 255.f, src[i * 4 + 2] / 255.f);
        EXPECT_NEAR(dst[i * 4 + 0], s.r * 255.f, 1.0);
        EXPECT_NEAR(dst[i * 4 + 2], s.b * 255.f, 1.0);
        EXPECT_EQ(dst[i * 4 + 3], 200);
    }
    // The LUT reproduces its own nodes exactly.
    const int N = lut->size;
    const std::size_t node = (std::size_t(5) * N + 9) * N + 2;
    const LutSample n = sampleLut(*lut, 2.f / (N - 1), 9.f / (N - 1), 5.f / (N - 1));
    EXPECT_NEAR(n.r, lut->display[node * 3], 1e-6);
    // Whole image: transparent shows the skin; stats count inked pixels.
    Image design = Image::filled(10, 10, 0.2f, 0.6f, 0.9f, 1.f);
    for (int x = 0; x < 10; ++x) design.pixel(x, 0)[3] = 0.f;
    PreviewImages out = PreviewImages::allocate(10, 10);
    PreviewStats stats;
    applyLutRows(*lut, pipe.substrateLab(), design, 0, 10, out, stats);
    EXPECT_EQ(stats.pixels, 90u);
    const Rgb bare = clampUnit(labToSrgb(pipe.substrateLab()));
    EXPECT_NEAR(out.predicted.pixel(3, 0)[0], bare.r, 1e-6);
    EXPECT_FALSE(bakeLut(pipe, 1).ok());
    std::atomic<bool> cancel{true};
    auto c = bakeLut(pipe, 9, &cancel);
    ASSERT_FALSE(c.ok());
    EXPECT_EQ(c.error().code, ErrorCode::Cancelled);
}

TEST(SeparationLut, CarriesInksLiftoffsAndTheOutOfGamutFlag) {
    const Device& d = referenceDevice();
    const PreviewPipeline pipe(d, *findSubstrate("monk-08"), MappingStrategy::Direct);
    auto lut = bakeLut(pipe, 9);
    ASSERT_TRUE(lut.ok());
    int outside = 0;
    for (std::size_t i = 0; i < lut->nodeCount(); ++i) {
        outside += lut->inGamut[i] < 0.5f ? 1 : 0;
        for (int p = 0; p < lut->inks; ++p) {
            const float c = lut->concentrations[i * lut->inks + p];
            const float l = lut->liftoffsMm[i * lut->inks + p];
            EXPECT_GE(c, 0.f);
            EXPECT_LE(c, d.maxConcentration(p) + 1e-6);
            EXPECT_TRUE(l == 0.f || (l >= d.limits.minMm - 1e-5 && l <= d.limits.maxMm + 1e-5)) << "liftoff " << l;
        }
    }
    EXPECT_GT(outside, int(lut->nodeCount() / 2)) << "most of sRGB cannot show on a dark skin";
    EXPECT_EQ(lut->inGamut[0], 0.f) << "sRGB black is darker than this skin allows";
}

TEST(SeparationLut, CubeFileReadsBackThroughOpenColorIO) {
    // A .cube holds one regular grid: the file carries the grid, not the refined cells.
    const PreviewPipeline pipe(referenceDevice(), *findSubstrate("monk-06"), MappingStrategy::Adapted);
    auto lut = bakeLut(pipe, 17);
    ASSERT_TRUE(lut.ok());
    const auto path = (std::filesystem::temp_directory_path() / "skinscreen_test.cube").string();
    ASSERT_TRUE(writeCubeFile(path, *lut, "test \"quoted\"").ok());
    auto config = OCIO::Config::CreateRaw();
    auto ft = OCIO::FileTransform::Create();
    ft->setSrc(path.c_str());
    ft->setInterpolation(OCIO::INTERP_TETRAHEDRAL);
    auto cpu = config->getProcessor(ft)->getDefaultCPUProcessor();
    std::mt19937 rng(2);
    std::uniform_real_distribution<float> u(0, 1);
    for (int i = 0; i < 200; ++i) {
        float rgb[3] = {u(rng), u(rng), u(rng)};
        const LutSample s = sampleLut(gridOnly(*lut), rgb[0], rgb[1], rgb[2]);
        cpu->applyRGB(rgb);
        EXPECT_NEAR(rgb[0], s.r, 2e-4);
        EXPECT_NEAR(rgb[1], s.g, 2e-4);
        EXPECT_NEAR(rgb[2], s.b, 2e-4);
    }
}

TEST(SeparationLut, RefinedCellsFollowThePipelineWhereTheGridCannot) {
    const PreviewPipeline pipe(referenceDevice(), *findSubstrate("monk-08"), MappingStrategy::Direct);
    constexpr int N = 33;
    SeparationLut lut = SeparationLut::allocate(N, pipe.device().inkCount());
    ASSERT_TRUE(bakeLutSlices(lut, pipe, 0, N));
    const SeparationLut grid = lut;
    LutRefiner refiner(lut);
    ASSERT_GT(refiner.candidateCount(), 0u);
    std::atomic<bool> cancel{true};
    EXPECT_FALSE(refiner.evaluate(pipe, 0, refiner.pointCount(), &cancel));
    do
        ASSERT_TRUE(refiner.evaluate(pipe, 0, refiner.pointCount()));
    while (refiner.nextStage());
    refiner.apply();
    // The budget bounds the work (it is checked before each cell, so one cell may overrun it).
    EXPECT_LE(refiner.evaluatedCount(), std::size_t(LutRefiner::Options{}.pointBudget * lut.nodeCount()) + 124);
    int split2 = 0, split4 = 0;
    for (const auto& b : lut.blockInfo)
        (b.split == 4 ? split4 : split2) += 1;
    std::printf("monk-08 direct: %zu candidates, %d cells halved, %d quartered, %zu evaluations\n",
                refiner.candidateCount(), split2, split4, refiner.evaluatedCount());
    EXPECT_GT(split2, 0);
    EXPECT_GT(split4, 0);

    // At a refined cell's sub-nodes the table is the exact pipeline, in every channel.
    const int inks = lut.inks;
    int checked = 0;
    for (std::size_t cell = 0; cell < lut.nodeCount() && checked < 40; ++cell) {
        if (lut.cellBlock[cell] < 0)
            continue;
        const int split = lut.blockInfo[std::size_t(lut.cellBlock[cell])].split;
        const int r = int(cell % N), g = int(cell / N % N), b = int(cell / (N * N));
        const float rgb[3] = {(r + 1.f / split) / (N - 1), (g + 1.f / split) / (N - 1), (b + 1.f / split) / (N - 1)};
        const PipelineColour exact = pipe.evaluate(srgbToLab({rgb[0], rgb[1], rgb[2]}));
        const Rgb d = clampUnit(labToSrgb(exact.predicted));
        const LutSample s = sampleLut(lut, rgb[0], rgb[1], rgb[2]);
        EXPECT_NEAR(s.r, d.r, 1e-4);
        EXPECT_NEAR(s.g, d.g, 1e-4);
        EXPECT_NEAR(s.b, d.b, 1e-4);
        EXPECT_NEAR(s.deltaE00, exact.deltaE00, 1e-3);
        std::vector<float> c(static_cast<std::size_t>(inks));
        sampleLutConcentrations(lut, rgb[0], rgb[1], rgb[2], c.data());
        for (int p = 0; p < inks; ++p)
            EXPECT_NEAR(c[std::size_t(p)], exact.concentrations(p), 1e-4);
        ++checked;
    }
    EXPECT_EQ(checked, 40);

    // The 8-bit fast path agrees with sampleLut inside refined cells of both splits.
    std::vector<std::uint8_t> src, dst;
    for (std::size_t cell = 0; cell < lut.nodeCount(); ++cell) {
        if (lut.cellBlock.empty() || lut.cellBlock[cell] < 0)
            continue;
        const int r = int(cell % N), g = int(cell / N % N), b = int(cell / (N * N));
        for (int k = 1; k < 8; k += 3) // three 8-bit values inside the cell along each axis
            for (int v : {r, g, b})
                src.push_back(std::uint8_t(std::lround((v + k / 8.0) * 255.0 / (N - 1))));
    }
    dst.resize(src.size());
    applyLutRgb8(lut, src.data(), dst.data(), src.size() / 3, 3, 3);
    for (std::size_t i = 0; i < src.size(); i += 3) {
        const LutSample s = sampleLut(lut, src[i] / 255.f, src[i + 1] / 255.f, src[i + 2] / 255.f);
        ASSERT_NEAR(dst[i], s.r * 255.f, 1.0) << i;
        ASSERT_NEAR(dst[i + 1], s.g * 255.f, 1.0) << i;
        ASSERT_NEAR(dst[i + 2], s.b * 255.f, 1.0) << i;
    }

    // And it is what brings this case within the target.
    const auto [gMean, gP99, gMax] = measureLut(pipe, grid, 13);
    const auto [rMean, rP99, rMax] = measureLut(pipe, lut, 13);
    std::printf("monk-08 direct, image 13: grid p99 %.3f, refined p99 %.3f dE00\n", gP99, rP99);
    EXPECT_GT(gP99, 1.0);
    EXPECT_LE(rP99, 1.0);
    EXPECT_LE(rMean, gMean);
}

TEST(SeparationLut, HeatColoursRiseWithTheError) {
    EXPECT_LT(heatColour(0).r, 0.2);
    EXPECT_GT(heatColour(5).g, 0.8);
    EXPECT_GT(heatColour(20).r, 0.8);
    EXPECT_LT(heatColour(20).g, 0.2);
}
