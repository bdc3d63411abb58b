#include <skinscreen/colorimetry/color.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cmath>
#include <numbers>

namespace skinscreen {
namespace {

constexpr double kEpsilon = 216.0 / 24389.0; // (6/29)^3
constexpr double kKappa = 24389.0 / 27.0;
constexpr double kDeg = std::numbers::pi / 180.0;

double labF(double t) { return t > kEpsilon ? std::cbrt(t) : (kKappa * t + 16.0) / 116.0; }
double labFInv(double f) {
    const double f3 = f * f * f;
    return f3 > kEpsilon ? f3 : (116.0 * f - 16.0) / kKappa;
}

using Mat3 = std::array<std::array<double, 3>, 3>;
Xyz mul(const Mat3& m, const Xyz& v) {
    return {m[0][0] * v.X + m[0][1] * v.Y + m[0][2] * v.Z,
            m[1][0] * v.X + m[1][1] * v.Y + m[1][2] * v.Z,
            m[2][0] * v.X + m[2][1] * v.Y + m[2][2] * v.Z};
}

Mat3 inverse(const Mat3& m) {
    const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                       m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    Mat3 r;
    r[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) / det;
    r[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / det;
    r[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det;
    r[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) / det;
    r[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / det;
    r[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det;
    r[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) / det;
    r[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / det;
    r[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det;
    return r;
}

// Linear sRGB → XYZ from the IEC 61966-2-1 primaries and D65 white at full precision (the
// standard's 4-digit matrices are rounded from these), so that RGB (1,1,1) is exactly the white.
Mat3 srgbToXyzMatrix() {
    const double xy[3][2] = {{0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06}};
    Mat3 p;
    for (int c = 0; c < 3; ++c) {
        p[0][c] = xy[c][0] / xy[c][1];
        p[1][c] = 1.0;
        p[2][c] = (1 - xy[c][0] - xy[c][1]) / xy[c][1];
    }
    const Xyz w{kD65WhiteSrgb.X / 100, kD65WhiteSrgb.Y / 100, kD65WhiteSrgb.Z / 100};
    const Xyz s = mul(inverse(p), w);
    const double sc[3] = {s.X, s.Y, s.Z};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            p[r][c] *= sc[c];
    return p;
}

const Mat3 kSrgbToXyz = srgbToXyzMatrix();
const Mat3 kXyzToSrgb = inverse(kSrgbToXyz);
// Bradford cone response (method §10) and its inverse.
constexpr Mat3 kBradford{{{0.8951, 0.2664, -0.1614},
                          {-0.7502, 1.7135, 0.0367},
                          {0.0389, -0.0685, 1.0296}}};
const Mat3 kBradfordInv = inverse(kBradford);

} // namespace

Lab xyzToLab(const Xyz& xyz, const Xyz& white) {
    const double fx = labF(xyz.X / white.X), fy = labF(xyz.Y / white.Y), fz = labF(xyz.Z / white.Z);
    return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

Xyz labToXyz(const Lab& lab, const Xyz& white) {
    const double fy = (lab.L + 16.0) / 116.0;
    const double fx = fy + lab.a / 500.0, fz = fy - lab.b / 200.0;
    const double yr = lab.L > kKappa * kEpsilon ? fy * fy * fy : lab.L / kKappa;
    return {labFInv(fx) * white.X, yr * white.Y, labFInv(fz) * white.Z};
}

LCh labToLch(const Lab& lab) {
    double h = std::atan2(lab.b, lab.a) / kDeg;
    if (h < 0)
        h += 360.0;
    return {lab.L, std::hypot(lab.a, lab.b), h};
}

Lab lchToLab(const LCh& lch) {
    return {lch.L, lch.C * std::cos(lch.h * kDeg), lch.C * std::sin(lch.h * kDeg)};
}

Rgb xyzToLinearSrgb(const Xyz& xyz) {
    const Xyz v = mul(kXyzToSrgb, {xyz.X / 100.0, xyz.Y / 100.0, xyz.Z / 100.0});
    return {v.X, v.Y, v.Z};
}

Xyz linearSrgbToXyz(const Rgb& rgb) {
    const Xyz v = mul(kSrgbToXyz, {rgb.r, rgb.g, rgb.b});
    return {v.X * 100.0, v.Y * 100.0, v.Z * 100.0};
}

double srgbEncode(double x) {
    if (x <= 0.0031308)
        return 12.92 * x;
    return 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
}

double srgbDecode(double v) {
    if (v <= 0.04045)
        return v / 12.92;
    return std::pow((v + 0.055) / 1.055, 2.4);
}

Rgb srgbEncode(const Rgb& c) { return {srgbEncode(c.r), srgbEncode(c.g), srgbEncode(c.b)}; }
Rgb srgbDecode(const Rgb& c) { return {srgbDecode(c.r), srgbDecode(c.g), srgbDecode(c.b)}; }

Lab srgbToLab(const Rgb& encoded) {
    return xyzToLab(linearSrgbToXyz(srgbDecode(encoded)), kD65WhiteSrgb);
}

Rgb labToSrgb(const Lab& lab) { return srgbEncode(xyzToLinearSrgb(labToXyz(lab, kD65WhiteSrgb))); }

bool inUnitCube(const Rgb& c, double tol) {
    return c.r >= -tol && c.g >= -tol && c.b >= -tol && c.r <= 1 + tol && c.g <= 1 + tol &&
           c.b <= 1 + tol;
}

Rgb clampUnit(const Rgb& c) {
    auto cl = [](double v) { return std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.0; };
    return {cl(c.r), cl(c.g), cl(c.b)};
}

double deltaE76(const Lab& x, const Lab& y) {
    return std::sqrt((x.L - y.L) * (x.L - y.L) + (x.a - y.a) * (x.a - y.a) +
                     (x.b - y.b) * (x.b - y.b));
}

// Sharma, Wu & Dalal (2005), "The CIEDE2000 color-difference formula: implementation notes".
double deltaE2000(const Lab& lab1, const Lab& lab2, double kL, double kC, double kH) {
    const double C1 = std::hypot(lab1.a, lab1.b), C2 = std::hypot(lab2.a, lab2.b);
    const double Cbar = 0.5 * (C1 + C2);
    const double Cbar7 = std::pow(Cbar, 7);
    const double G = 0.5 * (1 - std::sqrt(Cbar7 / (Cbar7 + 6103515625.0))); // 25^7
    const double a1p = (1 + G) * lab1.a, a2p = (1 + G) * lab2.a;
    const double C1p = std::hypot(a1p, lab1.b), C2p = std::hypot(a2p, lab2.b);
    auto hue = [](double b, double a) {
        if (a == 0 && b == 0)
            return 0.0;
        double h = std::atan2(b, a) / kDeg;
        return h < 0 ? h + 360.0 : h;
    };
    const double h1p = hue(lab1.b, a1p), h2p = hue(lab2.b, a2p);

    const double dLp = lab2.L - lab1.L;
    const double dCp = C2p - C1p;
    double dhp = 0;
    if (C1p * C2p != 0) {
        dhp = h2p - h1p;
        if (dhp > 180)
            dhp -= 360;
        else if (dhp < -180)
            dhp += 360;
    }
    const double dHp = 2 * std::sqrt(C1p * C2p) * std::sin(dhp * kDeg / 2);

    const double Lbarp = 0.5 * (lab1.L + lab2.L);
    const double Cbarp = 0.5 * (C1p + C2p);
    double hbarp = h1p + h2p;
    if (C1p * C2p != 0) {
        if (std::abs(h1p - h2p) <= 180)
            hbarp = 0.5 * (h1p + h2p);
        else if (h1p + h2p < 360)
            hbarp = 0.5 * (h1p + h2p + 360);
        else
            hbarp = 0.5 * (h1p + h2p - 360);
    }
    const double T = 1 - 0.17 * std::cos((hbarp - 30) * kDeg) + 0.24 * std::cos(2 * hbarp * kDeg) +
                     0.32 * std::cos((3 * hbarp + 6) * kDeg) -
                     0.20 * std::cos((4 * hbarp - 63) * kDeg);
    const double dTheta = 30 * std::exp(-((hbarp - 275) / 25) * ((hbarp - 275) / 25));
    const double Cbarp7 = std::pow(Cbarp, 7);
    const double RC = 2 * std::sqrt(Cbarp7 / (Cbarp7 + 6103515625.0));
    const double Lm50 = (Lbarp - 50) * (Lbarp - 50);
    const double SL = 1 + 0.015 * Lm50 / std::sqrt(20 + Lm50);
    const double SC = 1 + 0.045 * Cbarp;
    const double SH = 1 + 0.015 * Cbarp * T;
    const double RT = -std::sin(2 * dTheta * kDeg) * RC;
    const double tL = dLp / (kL * SL), tC = dCp / (kC * SC), tH = dHp / (kH * SH);
    return std::sqrt(tL * tL + tC * tC + tH * tH + RT * tC * tH);
}

Xyz bradfordAdapt(const Xyz& xyz, const Xyz& src, const Xyz& dst) {
    const Xyz s = mul(kBradford, src), d = mul(kBradford, dst), v = mul(kBradford, xyz);
    const Xyz adapted{v.X * d.X / s.X, v.Y * d.Y / s.Y, v.Z * d.Z / s.Z};
    return mul(kBradfordInv, adapted);
}

std::optional<Rgb> parseHexColour(std::string_view hex) {
    if (hex.size() != 7 || hex[0] != '#') return std::nullopt;
    int v[3];
    for (int c = 0; c < 3; ++c) {
        const auto [p, ec] = std::from_chars(hex.data() + 1 + 2 * c, hex.data() + 3 + 2 * c, v[c], 16);
        if (ec != std::errc() || p != hex.data() + 3 + 2 * c) return std::nullopt;
    }
    return Rgb{v[0] / 255.0, v[1] / 255.0, v[2] / 255.0};
}

Rgb round8(const Rgb& c) {
    auto q = [](double v) { return std::round(std::clamp(v, 0.0, 1.0) * 255.0) / 255.0; };
    return {q(c.r), q(c.g), q(c.b)};
}

std::string hexColour(const Rgb& c) {
    const Rgb r = round8(c);
    char buf[8];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", int(std::lround(r.r * 255)), int(std::lround(r.g * 255)), int(std::lround(r.b * 255)));
    return buf;
}

} // namespace skinscreen
