#include <skinscreen/km/mixing.h>
#include <skinscreen/library/library.h>

#include <gtest/gtest.h>

#include <random>

using namespace skinscreen;

TEST(KubelkaMunk, ReflectanceOfOpaqueLayer) {
    EXPECT_NEAR(kubelkaMunkReflectance(0.0), 1.0, 1e-15);
    // α = (1 − R)² / (2R) inverts Eq. 3.
    for (double R : {0.05, 0.3, 0.9}) {
        const double alpha = (1 - R) * (1 - R) / (2 * R);
        EXPECT_NEAR(kubelkaMunkReflectance(alpha), R, 1e-12);
    }
}

TEST(Mixer, BareSubstrateReproducesItsReflectance) {
    const Device& d = referenceDevice();
    const Substrate* s = findSubstrate("cie-tcs13");
    ASSERT_NE(s, nullptr);
    const Mixer mixer(d, *s, Colorimeter());
    const Spectrum R = mixer.reflectance(Concentrations::Zero(4));
    for (int b = 0; b < Spectrum::kBands; ++b)
        EXPECT_NEAR(R[b], kubelkaMunkReflectance(s->material.K[b] / s->material.S[b]), 1e-12);
}

TEST(Mixer, MoreInkIsDarkerAndFullInkIsTheInkAlone) {
    const Device& d = referenceDevice();
    const Mixer mixer(d, d.base, Colorimeter());
    double lastL = 101;
    for (double c : {0.0, 0.1, 0.2, 0.4, 0.52}) {
        Concentrations x = Concentrations::Zero(4);
        x(3) = c;
        const double L = mixer.lab(x).L;
        EXPECT_LT(L, lastL);
        lastL = L;
    }
    Concentrations one = Concentrations::Zero(4);
    one(0) = 1.0;
    const Spectrum R = mixer.reflectance(one);
    const Material& cyan = d.inks[0].material;
    for (int b = 0; b < Spectrum::kBands; ++b)
        EXPECT_NEAR(R[b], kubelkaMunkReflectance(cyan.K[b] / cyan.S[b]), 1e-12);
}

TEST(Mixer, AnalyticJacobianMatchesFiniteDifferences) {
    const Device& d = referenceDevice();
    const Mixer mixer(d, *findSubstrate("monk-06"), Colorimeter());
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.02, 0.24);
    for (int trial = 0; trial < 20; ++trial) {
        Concentrations c(4);
        for (int p = 0; p < 4; ++p)
            c(p) = u(rng);
        LabJacobian J;
        const Lab lab = mixer.labWithJacobian(c, J);
        EXPECT_LT(deltaE76(lab, mixer.lab(c)), 1e-10);
        for (int p = 0; p < 4; ++p) {
            const double h = 1e-6;
            Concentrations a = c, b = c;
            a(p) += h;
            b(p) -= h;
            const Lab la = mixer.lab(a), lb = mixer.lab(b);
            EXPECT_NEAR(J(0, p), (la.L - lb.L) / (2 * h), 1e-4 * (1 + std::abs(J(0, p))));
            EXPECT_NEAR(J(1, p), (la.a - lb.a) / (2 * h), 1e-4 * (1 + std::abs(J(1, p))));
            EXPECT_NEAR(J(2, p), (la.b - lb.b) / (2 * h), 1e-4 * (1 + std::abs(J(2, p))));
        }
    }
}
