#include <skinscreen/recolour/harmony.h>

#include <cmath>
#include <numbers>

namespace skinscreen {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// HSY = EC (HS + EY) for one colour (method §10, Ou & Luo 2006, Eq. for the hue effect).
double hueEffect(const LCh& c) {
    const double ec = 0.5 + 0.5 * std::tanh(-2.0 + 0.5 * c.C);
    const double hs = -0.08 - 0.14 * std::sin((c.h + 50.0) * kDeg) - 0.07 * std::sin((2.0 * c.h + 90.0) * kDeg);
    const double x = (90.0 - c.h) / 10.0;
    const double ey = ((0.22 * c.L - 12.8) / 10.0) * std::exp(x - std::exp(x));
    return ec * (hs + ey);
}

} // namespace

double ouLuoHarmony(const Lab& a, const Lab& b) {
    const LCh p = labToLch(a), q = labToLch(b);
    // ΔH*ab from the chromas and the hue angle difference (CIE definition), ΔC*ab the chroma difference.
    double dh = std::abs(p.h - q.h);
    if (dh > 180.0) dh = 360.0 - dh;
    const double dH = 2.0 * std::sqrt(p.C * q.C) * std::sin(dh * kDeg / 2.0);
    const double dCab = p.C - q.C;
    const double dC = std::sqrt(dH * dH + (dCab / 1.46) * (dCab / 1.46));
    const double hc = 0.04 + 0.53 * std::tanh(0.8 - 0.045 * dC);
    const double hlSum = 0.28 + 0.54 * std::tanh(-3.88 + 0.029 * (p.L + q.L));
    const double hdL = 0.14 + 0.15 * std::tanh(-2.0 + 0.2 * std::abs(p.L - q.L));
    const double hh = hueEffect(p) + hueEffect(q);
    return hc + hlSum + hdL + hh;
}

} // namespace skinscreen
