#include <skinscreen/library/library.h>
#include <skinscreen/separation/separator.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace skinscreen;

namespace {

void expectFeasible(const Separation& s, const Separator& sep) {
    ASSERT_TRUE(s.concentrations.allFinite());
    EXPECT_LE(s.concentrations.sum(), 1.0 + 1e-12);
    for (int p = 0; p < s.concentrations.size(); ++p) {
        EXPECT_GE(s.concentrations(p), 0.0);
        EXPECT_LE(s.concentrations(p), sep.upperBounds()(p) + 1e-12);
    }
    EXPECT_TRUE(std::isfinite(s.predicted.L) && std::isfinite(s.predicted.a) && std::isfinite(s.predicted.b));
}

} // namespace

TEST(Separator, ReproducesReachableColours) {
    const Device& d = referenceDevice();
    for (const char* skin : {"white-silicone", "monk-05", "monk-09"}) {
        const Mixer mixer(d, *findSubstrate(skin), Colorimeter());
        const Separator sep(mixer, d);
        std::mt19937 rng(11);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        double worst = 0;
        for (int i = 0; i < 300; ++i) {
            Concentrations c(4);
            for (int p = 0; p < 4; ++p)
                c(p) = u(rng) * sep.upperBounds()(p) * (u(rng) < 0.3 ? 0.0 : 1.0);
            if (c.sum() > 1)
                c /= c.sum();
            const Lab target = mixer.lab(c);
            const Separation s = sep.separate(target);
            expectFeasible(s, sep);
            worst = std::max(worst, s.deltaE00);
        }
        EXPECT_LT(worst, 0.05) << skin << ": in-gamut colours must separate exactly";
    }
}

TEST(Separator, FastSolveIsWithinTheToleranceOfATightReferenceSolve) {
    const Device& d = referenceDevice();
    for (const char* skin : {"white-silicone", "monk-03", "monk-07", "cie-tcs15"}) {
        const Mixer mixer(d, *findSubstrate(skin), Colorimeter());
        const Separator sep(mixer, d);
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> r(0.0, 1.0);
        double worst = 0;
        for (int i = 0; i < 150; ++i) {
            const Lab target = srgbToLab({r(rng), r(rng), r(rng)}); // mostly out of gamut
            const Separation fast = sep.separate(target);
            const Separation ref = sep.separateReference(target);
            expectFeasible(fast, sep);
            // The fast solve may only be worse than the reference by the stated tolerance.
            const double gap = deltaE2000(fast.predicted, ref.predicted);
            if (fast.deltaE00 > ref.deltaE00)
                worst = std::max(worst, gap);
        }
        EXPECT_LE(worst, 0.05) << skin;
    }
}

TEST(Separator, FarOutOfGamutAndBadTargetsLandOnTheBoundaryWithoutNaN) {
    const Device& d = referenceDevice();
    const Mixer mixer(d, *findSubstrate("monk-08"), Colorimeter());
    const Separator sep(mixer, d);
    const double inf = std::numeric_limits<double>::infinity();
    for (const Lab& t : {Lab{100, 0, 0}, Lab{0, 0, 0}, Lab{50, 200, -200}, Lab{-50, 0, 0},
                         Lab{1e6, 1e6, 1e6}, Lab{70, -128, 127}}) {
        const Separation s = sep.separate(t);
        expectFeasible(s, sep);
    }
    const Separation n = sep.separate({std::nan(""), 0, 0});
    expectFeasible(n, sep);
    EXPECT_EQ(n.concentrations.sum(), 0.0);
    expectFeasible(sep.separate({inf, 0, 0}), sep);
    // Black is as dark as the inks allow: black ink at (or near) its bound.
    const Separation black = sep.separate({0, 0, 0});
    EXPECT_GT(black.concentrations(3), 0.9 * sep.upperBounds()(3));
}

TEST(Separator, SupportsOtherInkCounts) {
    Device d = referenceDevice();
    Ink fifth = d.inks[1];
    fifth.id = "W";
    fifth.name = "Extra";
    d.inks.push_back(fifth);
    const Mixer five(d, d.base, Colorimeter());
    const Separator sep5(five, d);
    Concentrations c(5);
    c << 0.1, 0.05, 0.2, 0.0, 0.1;
    EXPECT_LT(sep5.separate(five.lab(c)).deltaE00, 0.05);
    Device one = referenceDevice();
    one.inks.resize(1);
    const Mixer m1(one, one.base, Colorimeter());
    const Separator sep1(m1, one);
    Concentrations c1(1);
    c1 << 0.3;
    const Separation s = sep1.separate(m1.lab(c1));
    EXPECT_NEAR(s.concentrations(0), 0.3, 1e-3);
}

TEST(SeparationOptions, Validates) {
    std::string why;
    EXPECT_TRUE(SeparationOptions{}.isValid(&why));
    SeparationOptions o;
    o.maxIterations = 0;
    EXPECT_FALSE(o.isValid(&why));
    EXPECT_FALSE(why.empty());
}
