// Reflectance → XYZ → Lab against an independent, direct 5 nm integration of the same CIE tables.
#include <skinscreen/colorimetry/cie.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

using namespace skinscreen;

namespace {

// Independent reference for a 10 nm spectrum: a natural cubic spline (not Sprague, no weighting
// matrix) to the tables' 5 nm grid, end values held, then the plain CIE 015 sum.
std::array<double, CieTable::kSize> splineTo5nm(const Spectrum& s) {
    const int n = Spectrum::kBands;
    std::vector<double> m(n, 0.0), c(n, 0.0), d(n, 0.0);
    // Tridiagonal system for the second derivatives (natural ends), step h = 10.
    for (int i = 1; i < n - 1; ++i)
        d[i] = 6.0 * (s[i + 1] - 2 * s[i] + s[i - 1]) / 100.0;
    std::vector<double> cp(n, 0.0), dp(n, 0.0);
    for (int i = 1; i < n - 1; ++i) {
        const double denom = 4.0 - cp[i - 1];
        cp[i] = 1.0 / denom;
        dp[i] = (d[i] - dp[i - 1]) / denom;
    }
    for (int i = n - 2; i >= 1; --i)
        m[i] = dp[i] - cp[i] * m[i + 1];
    std::array<double, CieTable::kSize> out{};
    for (int j = 0; j < CieTable::kSize; ++j) {
        const double wl = CieTable::wavelengthNm(j);
        if (wl <= 380) { out[j] = s[0]; continue; }
        if (wl >= 730) { out[j] = s[n - 1]; continue; }
        const int i = static_cast<int>((wl - 380) / 10);
        const double t = (wl - 380 - 10.0 * i) / 10.0, h = 10.0;
        const double a = 1 - t, b = t;
        out[j] = a * s[i] + b * s[i + 1] + ((a * a * a - a) * m[i] + (b * b * b - b) * m[i + 1]) * h * h / 6.0;
    }
    return out;
}

Lab referenceLab(const std::array<double, CieTable::kSize>& R, Observer o, Illuminant i) {
    const auto& cmf = colourMatchingFunctions(o);
    const auto& e = illuminantPower(i);
    int first = 0, last = CieTable::kSize - 1;
    while (!std::isfinite(R[first])) ++first;
    while (!std::isfinite(R[last])) --last;
    double X = 0, Y = 0, Z = 0, N = 0;
    for (int j = 0; j < CieTable::kSize; ++j) {
        const double r = std::isfinite(R[j]) ? R[j] : (j < first ? R[first] : R[last]);
        X += e[j] * cmf[0][j] * r;
        Y += e[j] * cmf[1][j] * r;
        Z += e[j] * cmf[2][j] * r;
        N += e[j] * cmf[1][j];
    }
    double Xw = 0, Zw = 0;
    for (int j = 0; j < CieTable::kSize; ++j) {
        Xw += e[j] * cmf[0][j];
        Zw += e[j] * cmf[2][j];
    }
    const double k = 100.0 / N;
    return xyzToLab({k * X, k * Y, k * Z}, {k * Xw, 100.0, k * Zw});
}

} // namespace

TEST(Colorimeter, PerfectWhiteReflectorGivesExactlyTheIlluminantWhite) {
    for (Observer o : {Observer::Cie1931_2, Observer::Cie1964_10})
        for (Illuminant i : {Illuminant::D65, Illuminant::D50, Illuminant::A, Illuminant::F2, Illuminant::F11}) {
            const Colorimeter cm(o, i);
            const Xyz w = cm.xyz(Spectrum::constant(1.0));
            EXPECT_NEAR(w.X, cm.white().X, 1e-10) << toString(i) << "/" << toString(o);
            EXPECT_NEAR(w.Y, 100.0, 1e-10);
            EXPECT_NEAR(w.Z, cm.white().Z, 1e-10);
            const Lab lab = cm.lab(Spectrum::constant(1.0));
            EXPECT_NEAR(lab.L, 100.0, 1e-9);
            EXPECT_NEAR(lab.a, 0.0, 1e-9);
            EXPECT_NEAR(lab.b, 0.0, 1e-9);
        }
}

TEST(Colorimeter, D65WhiteMatchesPublishedValues) {
    const Colorimeter cm;
    // CIE 015 publishes whites from 1 nm tables; 5 nm summation differs in the second decimal.
    EXPECT_NEAR(cm.white().X, 95.047, 0.03); // CIE 015: 95.047, 100, 108.883
    EXPECT_NEAR(cm.white().Z, 108.883, 0.03);
    const Colorimeter cm10(Observer::Cie1964_10, Illuminant::D65);
    EXPECT_NEAR(cm10.white().X, 94.811, 0.03);
    EXPECT_NEAR(cm10.white().Z, 107.304, 0.03);
    const Colorimeter a(Observer::Cie1931_2, Illuminant::A);
    EXPECT_NEAR(a.white().X, 109.850, 0.01);
    EXPECT_NEAR(a.white().Z, 35.585, 0.01);
}

TEST(Colorimeter, TestColourSamplesAgreeWithIndependentIntegration) {
    ASSERT_EQ(cieTestColourSamples().size(), 15u);
    for (Observer o : {Observer::Cie1931_2, Observer::Cie1964_10})
        for (Illuminant i : {Illuminant::D65, Illuminant::A}) {
            const Colorimeter cm(o, i);
            double worst = 0;
            for (const TestColourSample& t : cieTestColourSamples()) {
                const Lab ours = cm.lab(testColourSampleSpectrum(t));
                const Spectrum tenNm = testColourSampleSpectrum(t);
                const Lab ref = referenceLab(splineTo5nm(tenNm), o, i);
                const double de = deltaE2000(ours, ref);
                worst = std::max(worst, de);
                EXPECT_LE(de, 0.05) << t.id << " " << toString(i) << "/" << toString(o);
            }
            RecordProperty("worst_dE00_" + toString(i) + "_" + toString(o), std::to_string(worst));
            std::printf("TCS01-15 vs independent integration, %s/%s: worst %.4f dE00\n",
                        toString(i).c_str(), toString(o).c_str(), worst);
        }
}

TEST(Colorimeter, ParsesIlluminantAndObserverNames) {
    EXPECT_EQ(parseIlluminant("d65"), Illuminant::D65);
    EXPECT_EQ(parseIlluminant("F11"), Illuminant::F11);
    EXPECT_FALSE(parseIlluminant("D99").has_value());
    EXPECT_EQ(parseObserver("10"), Observer::Cie1964_10);
    EXPECT_FALSE(parseObserver("5").has_value());
}
