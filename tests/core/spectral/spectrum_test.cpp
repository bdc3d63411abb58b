#include <skinscreen/spectral/spectrum.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace skinscreen;

TEST(Spectrum, ResamplesFiveNanometreDataOntoTheStudioGrid) {
    std::vector<double> wl, v;
    for (double x = 400; x <= 700; x += 5) {
        wl.push_back(x);
        v.push_back(0.2 + 0.001 * (x - 400)); // linear: every cubic method reproduces it
    }
    auto s = Spectrum::resampled(wl, v);
    ASSERT_TRUE(s.ok());
    for (int b = 0; b < Spectrum::kBands; ++b) {
        const double x = SpectralGrid::wavelengthNm(b);
        const double expected = 0.2 + 0.001 * (std::clamp(x, 400.0, 700.0) - 400);
        EXPECT_NEAR((*s)[b], expected, 1e-12) << x << " nm";
    }
}

TEST(Spectrum, SpragueReproducesSmoothSpectraAndPassesThroughSamples) {
    std::vector<double> wl, v;
    for (double x = 360; x <= 830; x += 20) {
        wl.push_back(x);
        v.push_back(0.5 + 0.3 * std::sin(x / 40.0));
    }
    auto s = Spectrum::resampled(wl, v);
    ASSERT_TRUE(s.ok());
    for (int b = 0; b < Spectrum::kBands; ++b) {
        const double x = SpectralGrid::wavelengthNm(b);
        EXPECT_NEAR((*s)[b], 0.5 + 0.3 * std::sin(x / 40.0), 2e-3) << x;
    }
    EXPECT_NEAR((*s)[0], 0.5 + 0.3 * std::sin(380 / 40.0), 1e-12); // 380 nm is a sample
}

TEST(Spectrum, UnevenGridUsesMonotoneCubic) {
    const std::vector<double> wl{380, 400, 450, 520, 600, 730}, v{0.1, 0.2, 0.3, 0.3, 0.6, 0.7};
    auto s = Spectrum::resampled(wl, v);
    ASSERT_TRUE(s.ok());
    for (int b = 1; b < Spectrum::kBands; ++b)
        EXPECT_GE((*s)[b], (*s)[b - 1] - 1e-12) << "monotone data must stay monotone";
    EXPECT_NEAR((*s)[Spectrum::kBands - 1], 0.7, 1e-12);
}

TEST(Spectrum, RejectsBadSamplesWithAClearMessage) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    auto a = Spectrum::resampled(std::vector<double>{400, 410}, std::vector<double>{0.1});
    ASSERT_FALSE(a.ok());
    EXPECT_NE(a.error().message.find("2 wavelengths but 1 values"), std::string::npos);
    auto b = Spectrum::resampled(std::vector<double>{400, 390, 410}, std::vector<double>{0.1, 0.2, 0.3});
    ASSERT_FALSE(b.ok());
    EXPECT_NE(b.error().message.find("must increase"), std::string::npos);
    auto c = Spectrum::resampled(std::vector<double>{400, 410}, std::vector<double>{0.1, nan});
    ASSERT_FALSE(c.ok());
    EXPECT_NE(c.error().message.find("not a finite"), std::string::npos);
}

TEST(Spectrum, ValidateNamesTheBand) {
    Spectrum s = Spectrum::constant(0.5);
    EXPECT_TRUE(s.validate("sample").ok());
    s[7] = -0.2;
    Status st = s.validate("sample");
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().message.find("450 nm"), std::string::npos) << st.error().message;
    s[7] = 2.0;
    EXPECT_FALSE(s.validate("sample").ok());
    s[7] = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(s.validate("sample").ok());
}
