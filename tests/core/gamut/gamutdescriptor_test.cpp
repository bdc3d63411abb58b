#include <skinscreen/gamut/gamutdescriptor.h>
#include <skinscreen/library/library.h>

#include <gtest/gtest.h>

#include <map>
#include <random>

using namespace skinscreen;

namespace {
const GamutDescriptor& gamutOf(const char* id) {
    static std::map<std::string, GamutDescriptor> cache;
    auto it = cache.find(id);
    if (it == cache.end())
        it = cache.emplace(id, GamutDescriptor::fromDevice(referenceDevice(), *findSubstrate(id))).first;
    return it->second;
}
} // namespace

TEST(GamutDescriptor, WhiteSheetSpansTheLightnessTheMethodReports) {
    const GamutDescriptor& g = gamutOf("white-silicone");
    EXPECT_NEAR(g.lightnessMin(), 30.0, 1.5);
    EXPECT_NEAR(g.lightnessMax(), 97.0, 1.0);
    EXPECT_GT(g.volume(), 1e4);
    EXPECT_GT(g.srgbCoverage(), 0.0);
    EXPECT_LT(g.srgbCoverage(), 1.0);
    EXPECT_TRUE(g.contains(g.white(), 0.5)) << "the bare sheet is a reachable colour";
}

TEST(GamutDescriptor, ContainsTheColoursItWasBuiltFromAndRejectsFarOnes) {
    const Device& d = referenceDevice();
    const Mixer mixer(d, *findSubstrate("monk-05"), Colorimeter());
    const GamutSamples s = sampleGamut(mixer, d);
    ASSERT_GT(s.colours.size(), 10000u);
    for (const auto& c : s.concentrations)
        ASSERT_LE(c.sum(), 1.0 + 1e-12);
    const GamutDescriptor& g = gamutOf("monk-05");
    std::size_t inside = 0;
    for (std::size_t i = 0; i < s.colours.size(); i += 7)
        inside += g.contains(s.colours[i], 1.0) ? 1 : 0;
    EXPECT_GT(double(inside) / double((s.colours.size() + 6) / 7), 0.97);
    EXPECT_FALSE(g.contains({50, 90, -90}));
    EXPECT_FALSE(g.contains({99.9, 0, 0}));
    EXPECT_FALSE(g.contains({std::nan(""), 0, 0}));
    // A random mixture between samples (continuous liftoffs) is inside too, nearly always.
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(0, 1);
    int ok = 0;
    for (int i = 0; i < 500; ++i) {
        Concentrations c(4);
        for (int p = 0; p < 4; ++p)
            c(p) = u(rng) * d.maxConcentration(p) * (u(rng) < 0.4 ? 0 : 1);
        if (c.sum() > 1) c /= c.sum();
        ok += g.contains(mixer.lab(c), 1.0) ? 1 : 0;
    }
    EXPECT_GT(ok, 480);
}

// Issue 29: the studio builds a skin's gamut on its pool, the samples in pieces and the mapping
// core a hue sector an item; that gives the one thread's samples in its order and its descriptor.
TEST(GamutDescriptor, BuiltOnAnExecutorItIsTheOneThreadsOwn) {
    const Device& d = referenceDevice();
    const Substrate& skin = *findSubstrate("monk-08");
    const Mixer mixer(d, skin, Colorimeter());
    Executor pool(3);
    const GamutSamples one = sampleGamut(mixer, d), many = sampleGamut(mixer, d, {}, pool);
    ASSERT_EQ(one.colours.size(), many.colours.size());
    ASSERT_EQ(one.concentrations.size(), many.concentrations.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < one.colours.size(); ++i)
        differ += one.colours[i].L != many.colours[i].L || one.colours[i].a != many.colours[i].a || one.colours[i].b != many.colours[i].b ||
                  one.concentrations[i] != many.concentrations[i];
    EXPECT_EQ(differ, 0u);
    const GamutDescriptor& serial = gamutOf("monk-08");
    const GamutDescriptor parallel = GamutDescriptor::fromDevice(d, skin, GamutSamplingOptions{}, pool);
    ASSERT_TRUE(parallel.hasMappingCore());
    EXPECT_EQ(parallel.volume(), serial.volume());
    int ranges = 0;
    for (double L = 1; L < 100; L += 3)
        for (double h = 0; h < 360; h += 5) {
            EXPECT_EQ(parallel.chromaRange(L, h), serial.chromaRange(L, h)) << L << " " << h;
            EXPECT_EQ(parallel.mappingCore().chromaRange(L, h), serial.mappingCore().chromaRange(L, h)) << L << " " << h;
            ranges += serial.mappingCore().chromaRange(L, h) != serial.chromaRange(L, h);
        }
    EXPECT_GT(ranges, 0) << "the core narrows some cells, so comparing cores means something";
    // A sketch's samples are about a tenth of them.
    const GamutSamples sketch = sampleGamut(mixer, d, GamutSamplingOptions::sketch(), pool);
    EXPECT_LT(sketch.colours.size(), one.colours.size() / 8);
    EXPECT_GT(sketch.colours.size(), one.colours.size() / 20);
}

TEST(GamutDescriptor, DarkerSkinsHaveSmallerGamutsWithTheWhiteTowardTheBoundary) {
    // Monk 5 → 6 → 8 darken; TCS15 is darker than TCS13.
    const char* chain[] = {"white-silicone", "monk-05", "monk-06", "monk-08"};
    for (int i = 1; i < 4; ++i) {
        EXPECT_LT(gamutOf(chain[i]).volume(), gamutOf(chain[i - 1]).volume()) << chain[i];
        EXPECT_LT(gamutOf(chain[i]).lightnessMax(), gamutOf(chain[i - 1]).lightnessMax()) << chain[i];
        EXPECT_GT(gamutOf(chain[i]).whiteOffset(), gamutOf(chain[i - 1]).whiteOffset()) << chain[i];
        EXPECT_LT(gamutOf(chain[i]).srgbCoverage(), gamutOf(chain[i - 1]).srgbCoverage()) << chain[i];
    }
    EXPECT_LT(gamutOf("cie-tcs15").volume(), gamutOf("cie-tcs13").volume());
}

TEST(GamutDescriptor, BoundaryAlongALineAndCusps) {
    const GamutDescriptor& g = gamutOf("white-silicone");
    const Lab grey{60, 0, 0};
    ASSERT_TRUE(g.contains(grey));
    const auto b = g.boundaryAlong(grey, {60, 0, -120});
    ASSERT_TRUE(b.has_value());
    EXPECT_TRUE(g.contains(*b, 1e-3));
    EXPECT_FALSE(g.contains({b->L, b->a, b->b - 1.0}));
    EXPECT_FALSE(g.boundaryAlong({50, 120, 0}, grey).has_value()) << "start must be inside";
    for (double h : {0.0, 90.0, 200.0, 300.0}) {
        const auto [L, C] = g.cusp(h);
        EXPECT_GT(C, 10.0) << h;
        EXPECT_GE(L, g.lightnessMin());
        EXPECT_LE(L, g.lightnessMax());
    }
    const Lab far{40, 80, 80};
    const Lab n = g.nearestInHuePlane(far);
    EXPECT_TRUE(g.contains(n, 1e-3));
    EXPECT_NEAR(labToLch(n).h, labToLch(far).h, 0.5) << "HPMINDE keeps the hue";
}
