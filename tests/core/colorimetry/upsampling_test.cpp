#include <skinscreen/colorimetry/upsampling.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace skinscreen;

TEST(Upsampling, SigmoidPolynomialMatchesSkinColoursAndStaysInUnitRange) {
    const Colorimeter cm;
    for (const Rgb& c : {Rgb{0.96, 0.93, 0.89}, Rgb{0.63, 0.49, 0.34}, Rgb{0.16, 0.14, 0.13},
                         Rgb{0.8, 0.2, 0.1}, Rgb{0.2, 0.5, 0.8}}) {
        const Lab target = srgbToLab(c);
        auto up = upsampleSigmoidPolynomial(target, cm);
        ASSERT_TRUE(up.ok());
        EXPECT_LT(up->deltaE00, 0.01) << c.r << "," << c.g << "," << c.b;
        EXPECT_LT(deltaE2000(cm.lab(up->reflectance), target), 0.01);
        for (int b = 0; b < Spectrum::kBands; ++b) {
            EXPECT_GT(up->reflectance[b], 0.0);
            EXPECT_LT(up->reflectance[b], 1.0);
        }
    }
}

TEST(Upsampling, RejectsNonFiniteAndOutOfRangeTargets) {
    const Colorimeter cm;
    EXPECT_FALSE(upsampleSigmoidPolynomial({std::nan(""), 0, 0}, cm).ok());
    EXPECT_FALSE(upsampleSigmoidPolynomial({0, 0, 0}, cm).ok());
    EXPECT_FALSE(upsampleSigmoidPolynomial({120, 0, 0}, cm).ok());
}
