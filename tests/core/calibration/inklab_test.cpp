// The ink lab (Eq. 11): a fifth ink designed for a dark skin.
#include <skinscreen/calibration/inklab.h>
#include <skinscreen/io/materialio.h>
#include <skinscreen/km/mixing.h>
#include <skinscreen/library/library.h>
#include <skinscreen/lut/previewpipeline.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

using namespace skinscreen;

TEST(InkLab, OnADarkSkinTheNewInkGrowsTheGamutAndBringsTheTargetsCloser) {
    const Substrate& skin = *findSubstrate("monk-08");
    const std::vector<Lab> targets = colorCheckerTargets();
    ASSERT_EQ(targets.size(), 24u);
    InkLabOptions o;
    int calls = 0;
    o.run = RunControl([&](double, const Message&) { ++calls; });
    const auto t0 = std::chrono::steady_clock::now();
    auto r = designInk(referenceDevice(), skin, targets, o);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_TRUE(r.ok()) << r.error().message;
    std::printf("monk-08, ColorChecker: mean %.2f -> %.2f, max %.2f -> %.2f dE00; volume %.0f -> %.0f; sRGB %.2f %% -> %.2f %%; "
                "L* %.1f-%.1f -> %.1f-%.1f; %.1f s\n",
                r->meanBefore, r->meanAfter, r->maxBefore, r->maxAfter, r->before.volume, r->after.volume, 100 * r->before.srgbShare,
                100 * r->after.srgbShare, r->before.lightnessMin, r->before.lightnessMax, r->after.lightnessMin, r->after.lightnessMax, secs);
    EXPECT_FALSE(r->nothingToGain);
    EXPECT_GT(calls, 2);
    EXPECT_GT(r->after.volume, r->before.volume);
    EXPECT_LT(r->meanAfter, r->meanBefore);
    ASSERT_EQ(r->device.inkCount(), referenceDevice().inkCount() + 1);
    for (int b = 0; b < Spectrum::kBands; ++b) {
        EXPECT_GE(r->ink.material.K[b], 0.0) << b;
        EXPECT_GE(r->ink.material.S[b], 0.0) << b;
        EXPECT_LE(r->ink.material.S[b], 0.1 + 1e-9) << b;
    }
    for (const InkLabTarget& t : r->targets) {
        EXPECT_LE(t.newInk, 0.52 + 1e-9);
        EXPECT_GE(t.newInk, -1e-12);
    }
    EXPECT_NEAR(r->device.maxConcentration(r->device.inkCount() - 1), 0.52, 1e-9);
    // The five-ink device saves, loads and previews.
    const std::string path = (std::filesystem::temp_directory_path() / "inklab5.json").string();
    ASSERT_TRUE(saveDeviceFile(path, r->device).ok());
    auto back = loadDeviceFile(path);
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->inkCount(), 5);
    const PreviewPipeline pipe(*back, skin, MappingStrategy::Direct);
    EXPECT_EQ(pipe.device().inkCount(), 5);
    // A target the new ink serves best previews through it.
    const auto most = std::max_element(r->targets.begin(), r->targets.end(),
                                       [](const InkLabTarget& a, const InkLabTarget& b) { return a.deltaEBefore - a.deltaEAfter < b.deltaEBefore - b.deltaEAfter; });
    const PipelineColour c5 = pipe.evaluate(most->target);
    const PipelineColour c4 = PreviewPipeline(referenceDevice(), skin, MappingStrategy::Direct).evaluate(most->target);
    ASSERT_EQ(c5.liftoffsMm.size(), 5u);
    EXPECT_TRUE(c5.liftoffsMm[4].has_value()) << "the preview does not use the new ink";
    EXPECT_LT(deltaE2000(c5.predicted, most->target), deltaE2000(c4.predicted, most->target) - 5.0);
}

TEST(InkLab, TargetsTheInksAlreadyReachLeaveNothingToGain) {
    const Substrate& skin = *findSubstrate("monk-08");
    // Colours the four inks make on this skin.
    const Mixer mixer(referenceDevice(), skin, Colorimeter());
    std::vector<Lab> reachable;
    for (double c : {0.0, 0.1, 0.25}) {
        Concentrations k(4);
        k << c, 0.05, 0.1 - c / 4, 0.02;
        reachable.push_back(mixer.lab(k));
    }
    auto r = designInk(referenceDevice(), skin, reachable);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_TRUE(r->nothingToGain);
    EXPECT_NE(r->note.english().find("nothing to gain"), std::string::npos) << r->note.english();
    EXPECT_EQ(r->device.inkCount(), 4);
    EXPECT_LT(r->maxBefore, 2.0);
    // Bad input: clear errors.
    EXPECT_FALSE(designInk(referenceDevice(), skin, {}).ok());
    EXPECT_FALSE(designInk(referenceDevice(), skin, {{NAN, 0, 0}}).ok());
    auto parsed = parseLabTargets("# L a b\n50, 10, -20\n70 0 0\n", "t.txt");
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(parsed->size(), 2u);
    auto bad = parseLabTargets("50, x, 0\n", "t.txt");
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("t.txt, line 1"), std::string::npos);
}

TEST(InkLab, LiftingTheScatteringBoundLightensFurther) {
    const Substrate& skin = *findSubstrate("monk-08");
    InkLabOptions o;
    o.boundScatter = false;
    auto r = designInk(referenceDevice(), skin, colorCheckerTargets(), o);
    auto bounded = designInk(referenceDevice(), skin, colorCheckerTargets());
    ASSERT_TRUE(r.ok() && bounded.ok());
    std::printf("unbounded S: mean %.2f dE00, L*max %.1f, volume %.0f (bounded %.2f, %.1f, %.0f)\n", r->meanAfter, r->after.lightnessMax,
                r->after.volume, bounded->meanAfter, bounded->after.lightnessMax, bounded->after.volume);
    EXPECT_LE(r->meanAfter, bounded->meanAfter + 0.5);
    EXPECT_GT(r->after.lightnessMax, bounded->after.lightnessMax);
    // The CGATS spectra: K and S of 36 bands.
    const std::string cg = inkSpectraToCgats(r->ink);
    EXPECT_NE(cg.find("SPECTRAL_730"), std::string::npos);
    EXPECT_NE(cg.find("\nS\t"), std::string::npos);
}
