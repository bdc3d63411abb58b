#include <skinscreen/gamut/gamutmapper.h>
#include <skinscreen/library/library.h>
#include <skinscreen/separation/separator.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <random>

using namespace skinscreen;

namespace {
std::vector<Lab> randomSrgbColours(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Lab> v;
    for (int i = 0; i < n; ++i)
        v.push_back(srgbToLab({u(rng), u(rng), u(rng)}));
    return v;
}
} // namespace

TEST(GamutMapper, EveryStrategyPutsThousandsOfRandomColoursInsideTheGamut) {
    for (const char* skin : {"white-silicone", "monk-06"}) {
        const Substrate& s = *findSubstrate(skin);
        const GamutDescriptor g = GamutDescriptor::fromDevice(referenceDevice(), s);
        const Mixer mixer(referenceDevice(), s, Colorimeter());
        for (MappingStrategy st : {MappingStrategy::Direct, MappingStrategy::Adapted, MappingStrategy::Sgck,
                                   MappingStrategy::Hpminde}) {
            for (bool knee : {false, true}) {
                const GamutMapper m(st, g, mixer.substrateLab(), {knee});
                int outside = 0;
                for (const Lab& c : randomSrgbColours(2000, 21))
                    outside += g.contains(m.map(c), 1e-3) ? 0 : 1;
                EXPECT_EQ(outside, 0) << skin << " " << toString(st) << (knee ? " knee" : "");
            }
        }
    }
}

TEST(GamutMapper, HpmindeLeavesInGamutColoursAndHueAlone) {
    const Substrate& s = *findSubstrate("monk-03");
    const GamutDescriptor g = GamutDescriptor::fromDevice(referenceDevice(), s);
    const GamutMapper m(MappingStrategy::Hpminde, g, g.white());
    int inside = 0;
    for (const Lab& c : randomSrgbColours(3000, 5)) {
        const Lab out = m.map(c);
        if (g.contains(c)) {
            ++inside;
            EXPECT_LT(deltaE76(out, c), 1e-12);
        } else if (labToLch(c).C >= GamutMapper::kHpmindeNeutralChroma && labToLch(out).C > 1) {
            EXPECT_NEAR(std::remainder(labToLch(out).h - labToLch(c).h, 360.0), 0.0, 0.5);
        }
    }
    EXPECT_GT(inside, 10) << "some random colours are reachable";
}

TEST(GamutMapper, HpmindeDoesNotTurnAGreysNoiseIntoColour) {
    // Dark skins' gamuts leave the neutral axis above mid lightness, and each hue plane ends at
    // a different colour there. A light grey picked its plane by the hue of its noise, so grey
    // shading came out as coloured speckle: mapped greys of chroma ≤ 1.5 spread 11–21 ΔE00 at
    // L* 52–90 on Monk 08 and 10 (measured before the near-neutral blend). Now they spread no
    // more than the greys themselves (4.2 ΔE00: chroma 1.5 at opposite hues).
    for (const char* skin : {"monk-08", "monk-10"}) {
        const GamutDescriptor g = GamutDescriptor::fromDevice(referenceDevice(), *findSubstrate(skin));
        const GamutMapper m(MappingStrategy::Hpminde, g, g.white());
        for (double L : {52.0, 68.0, 90.0}) {
            ASSERT_FALSE(g.contains({L, 0, 0})) << skin << " L* " << L << ": the test needs a grey outside";
            std::mt19937 rng(3);
            std::uniform_real_distribution<double> u(0, 1);
            std::vector<Lab> greys, mapped;
            for (int i = 0; i < 200; ++i) {
                greys.push_back(lchToLab({L, 1.5 * u(rng), 360 * u(rng)}));
                mapped.push_back(m.map(greys.back()));
            }
            double spreadIn = 0, spreadOut = 0;
            for (std::size_t i = 0; i < greys.size(); ++i)
                for (std::size_t j = 0; j < i; ++j) {
                    spreadIn = std::max(spreadIn, deltaE2000(greys[i], greys[j]));
                    spreadOut = std::max(spreadOut, deltaE2000(mapped[i], mapped[j]));
                }
            EXPECT_LE(spreadOut, spreadIn) << skin << " L* " << L;
            // …and they land on the gamut's colour nearest that grey, not on its white.
            const Lab nearest = g.nearestToNeutral(L);
            EXPECT_LT(deltaE2000(m.map({L, 0, 0}), nearest), 1e-6) << skin << " L* " << L;
            EXPECT_TRUE(g.contains(nearest, 1e-3));
            EXPECT_LT(deltaE76(nearest, Lab{L, 0, 0}), deltaE76(g.white(), Lab{L, 0, 0}) + 1e-9);
        }
    }
}

TEST(GamutMapper, DirectAndSgckKeepHueAndCompressLightness) {
    const Substrate& s = *findSubstrate("white-silicone");
    const GamutDescriptor g = GamutDescriptor::fromDevice(referenceDevice(), s);
    for (MappingStrategy st : {MappingStrategy::Direct, MappingStrategy::Sgck}) {
        const GamutMapper m(st, g, g.white());
        int kept = 0, total = 0;
        for (const Lab& c : randomSrgbColours(1000, 9)) {
            const Lab out = m.map(c);
            if (labToLch(c).C < 10 || labToLch(out).C < 2)
                continue;
            ++total;
            kept += std::abs(std::remainder(labToLch(out).h - labToLch(c).h, 360.0)) < 1.0 ? 1 : 0;
        }
        EXPECT_GT(double(kept) / total, 0.97) << toString(st) << ": hue-plane mapping";
        // Black lands on the gamut's black; white near its top (the bare sheet itself is the
        // only colour above the lightest ink the machine deposits at its largest liftoff).
        EXPECT_NEAR(m.map({0, 0, 0}).L, g.lightnessMin(), 3.0) << toString(st);
        EXPECT_GT(m.map({100, 0, 0}).L, g.lightnessMax() - 12.0) << toString(st);
    }
    // The sigmoid maps the middle of the source range to the middle of the target range.
    const double mid = GamutMapper::sigmoidLightness(50, 30, 97);
    EXPECT_NEAR(mid, 63.5, 6.0);
    EXPECT_NEAR(GamutMapper::sigmoidLightness(0, 30, 97), 30, 1e-9);
    EXPECT_NEAR(GamutMapper::sigmoidLightness(100, 30, 97), 97, 1e-9);
    for (double L = 1; L <= 100; L += 1)
        EXPECT_GT(GamutMapper::sigmoidLightness(L, 20, 90), GamutMapper::sigmoidLightness(L - 1, 20, 90));
}

TEST(GamutMapper, AdaptedMovesWhiteToTheSkinWhite) {
    const Substrate& s = *findSubstrate("monk-06");
    const GamutDescriptor g = GamutDescriptor::fromDevice(referenceDevice(), s);
    const Mixer mixer(referenceDevice(), s, Colorimeter());
    const GamutMapper adapted(MappingStrategy::Adapted, g, mixer.substrateLab());
    const GamutMapper direct(MappingStrategy::Direct, g, mixer.substrateLab());
    const Lab white = adapted.map({100, 0, 0});
    EXPECT_LT(deltaE2000(white, mixer.substrateLab()), deltaE2000(direct.map({100, 0, 0}), mixer.substrateLab()) + 1e-9);
    EXPECT_TRUE(parseMappingStrategy("SGCK") == MappingStrategy::Sgck);
    EXPECT_FALSE(parseMappingStrategy("clip").has_value());
}

TEST(GamutMapper, FocalStrategiesMapOntoColoursTheSeparationReproduces) {
    // The mapping core (GamutDescriptor::mappingCore): Direct, Adapted and SGCK clip onto the
    // part of the gamut the pipeline's separation reaches, so that what the preview shows is
    // what the inks make. The whole gamut errs outward (it must contain every sampled mixture);
    // HPMINDE, which maps onto it, shows the size of that excess. Measured on 1000 random sRGB
    // colours, mean miss in ΔE*ab for monk-03 / -06 / -10: Direct 0.21 / 0.97 / 0.51, SGCK
    // 0.04 / 0.62 / 0.38, HPMINDE 2.40 / 2.40 / 1.24; Direct without the core 2.3 / 2.1 / —.
    for (const char* skin : {"monk-03", "monk-06", "monk-10"}) {
        const Substrate& s = *findSubstrate(skin);
        const GamutDescriptor g = GamutDescriptor::fromDevice(referenceDevice(), s);
        ASSERT_TRUE(g.hasMappingCore());
        const Mixer mixer(referenceDevice(), s, Colorimeter());
        const Separator sep(mixer, referenceDevice(), SeparationOptions::preview());
        auto meanMiss = [&](MappingStrategy st) {
            const GamutMapper m(st, g, mixer.substrateLab());
            double sum = 0;
            const auto colours = randomSrgbColours(1000, 5);
            for (const Lab& c : colours) {
                const Lab mapped = m.map(c);
                sum += deltaE76(mapped, sep.separate(mapped).predicted);
            }
            return sum / colours.size();
        };
        const double direct = meanMiss(MappingStrategy::Direct), sgck = meanMiss(MappingStrategy::Sgck);
        const double hpminde = meanMiss(MappingStrategy::Hpminde);
        std::printf("%s: mean separation miss of mapped colours: direct %.3f, sgck %.3f, hpminde %.3f dE*ab\n",
                    skin, direct, sgck, hpminde);
        EXPECT_LT(direct, 1.2) << skin;
        EXPECT_LT(sgck, 0.8) << skin;
        EXPECT_LT(direct, 0.5 * hpminde) << skin << ": the whole gamut's outward margin";
        EXPECT_LT(sgck, 0.5 * hpminde) << skin;
        // The core is a subset: whatever it contains, the gamut contains.
        const GamutDescriptor& core = g.mappingCore();
        int inCore = 0;
        for (const Lab& c : randomSrgbColours(3000, 8)) {
            const Lab q{c.L, c.a * 0.4, c.b * 0.4}; // nearer the axis: more of them inside
            if (core.contains(q)) {
                ++inCore;
                EXPECT_TRUE(g.contains(q, 1e-6)) << skin << " " << q.L << " " << q.a << " " << q.b;
            }
        }
        EXPECT_GT(inCore, 30) << skin;
    }
}

TEST(GamutMapper, TheMappingCoreKeepsTheReachableColours) {
    // Narrowing the gamut to what the separation reproduces must not throw reachable colours
    // away: nearly every sampled mixture stays in the core (measured 0.958 / 0.950 / 0.966 /
    // 0.987), and a bright yellow on a medium skin keeps its chroma (measured C* 54; a core
    // that dropped every cell it could not verify gave 16).
    const Device& d = referenceDevice();
    for (const char* skin : {"white-silicone", "monk-03", "monk-05", "monk-06"}) {
        const Substrate& s = *findSubstrate(skin);
        const Mixer mixer(d, s, Colorimeter());
        const GamutSamples samples = sampleGamut(mixer, d);
        const GamutDescriptor g = GamutDescriptor::fromDevice(d, s);
        std::size_t inside = 0, total = 0;
        for (std::size_t i = 0; i < samples.colours.size(); i += 11, ++total)
            inside += g.mappingCore().contains(samples.colours[i], 1.0) ? 1 : 0;
        EXPECT_GT(double(inside) / double(total), 0.93) << skin;
        EXPECT_LT(g.mappingCore().volume(), g.volume()) << skin;
        if (std::string(skin) == "monk-05") {
            const GamutMapper m(MappingStrategy::Direct, g, mixer.substrateLab());
            EXPECT_GT(labToLch(m.map(srgbToLab({1.0, 0.84, 0.0}))).C, 40.0);
        }
    }
}

TEST(GamutMapper, DirectMapsColoursAboveTheirHuePlaneOntoItsTopContinuously) {
    // On the white sheet the pink hue plane ends at L* 76 (the lightest pink a full needle
    // deposit makes), below the sheet's white. With the focal points at 25 / 75 % of the gamut's
    // overall lightness range, pinks compressed above L* 76 were mapped along chroma onto the
    // near-neutral stem above it: chroma fell from 15 to 4 between neighbouring input colours
    // (about 10 ΔE00). With the focal points taken from the hue plane's own range they map down
    // onto its top, and the mapping is continuous along the line.
    const Substrate& s = *findSubstrate("white-silicone");
    const GamutDescriptor g = GamutDescriptor::fromDevice(referenceDevice(), s);
    const Mixer mixer(referenceDevice(), s, Colorimeter());
    const GamutMapper m(MappingStrategy::Direct, g.mappingCore(), mixer.substrateLab());
    const Rgb from{0.72, 0.63, 0.70}, to{0.78, 0.645, 0.72};
    double worst = 0, minChroma = 1e9;
    Lab previous = m.map(srgbToLab(from));
    for (int i = 1; i <= 200; ++i) {
        const double t = i / 200.0;
        const Lab mapped = m.map(srgbToLab({from.r + t * (to.r - from.r), from.g + t * (to.g - from.g),
                                             from.b + t * (to.b - from.b)}));
        worst = std::max(worst, deltaE2000(previous, mapped));
        minChroma = std::min(minChroma, labToLch(mapped).C);
        previous = mapped;
    }
    std::printf("white sheet pinks across L* 76: largest step %.3f dE00, least chroma %.1f\n", worst, minChroma);
    EXPECT_LT(worst, 0.5) << "input steps are about 0.05 dE00";
    EXPECT_GT(minChroma, 12.0) << "the pinks keep their chroma";
}
