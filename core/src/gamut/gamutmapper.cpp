#include <skinscreen/gamut/gamutmapper.h>

#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/common/text.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>

namespace skinscreen {
namespace {

bool inSrgb(const Lab& lab) {
    return inUnitCube(xyzToLinearSrgb(labToXyz(lab, kD65WhiteSrgb)), 1e-6);
}

Lab lerp(const Lab& a, const Lab& b, double t) {
    return {a.L + t * (b.L - a.L), a.a + t * (b.a - a.a), a.b + t * (b.b - a.b)};
}

// Distance from `from` along the unit direction toward `through` to where `inside` stops
// holding (searched up to 300 ΔE*ab), by stepping then bisecting.
template <typename Pred> double reach(const Lab& from, const Lab& through, Pred inside) {
    const double len = deltaE76(from, through);
    if (len < 1e-12)
        return 0.0;
    const Lab far = lerp(from, through, 300.0 / len);
    double tIn = 0, tOut = 1;
    bool found = false;
    for (int i = 1; i <= 300; ++i) { // 1 ΔE*ab steps
        const double t = i / 300.0;
        if (!inside(lerp(from, far, t))) {
            tOut = t;
            found = true;
            break;
        }
        tIn = t;
    }
    if (!found)
        return 300.0;
    for (int i = 0; i < 20; ++i) { // 1 ΔE / 2^20: far below what matters
        const double t = 0.5 * (tIn + tOut);
        (inside(lerp(from, far, t)) ? tIn : tOut) = t;
    }
    return tIn * 300.0;
}

} // namespace

std::optional<MappingStrategy> parseMappingStrategy(std::string_view name) {
    const std::string n = detail::asciiLower(name);
    if (n == "none") return MappingStrategy::None;
    if (n == "direct") return MappingStrategy::Direct;
    if (n == "adapted") return MappingStrategy::Adapted;
    if (n == "morph") return MappingStrategy::Morph;
    if (n == "sgck") return MappingStrategy::Sgck;
    if (n == "hpminde") return MappingStrategy::Hpminde;
    return std::nullopt;
}

const std::vector<MappingStrategy>& allMappingStrategies() {
    static const std::vector<MappingStrategy> all = {MappingStrategy::Direct, MappingStrategy::Adapted,
                                                     MappingStrategy::Morph, MappingStrategy::Sgck,
                                                     MappingStrategy::Hpminde, MappingStrategy::None};
    return all;
}

std::string toString(MappingStrategy s) {
    switch (s) {
    case MappingStrategy::None: return "none";
    case MappingStrategy::Direct: return "direct";
    case MappingStrategy::Adapted: return "adapted";
    case MappingStrategy::Morph: return "morph";
    case MappingStrategy::Sgck: return "sgck";
    case MappingStrategy::Hpminde: return "hpminde";
    }
    return "?";
}

GamutMapper::GamutMapper(MappingStrategy strategy, const GamutDescriptor& target,
                         const Lab& substrateWhite, MappingOptions options)
    // Focal-point mapping clips onto the gamut's mapping core (GamutDescriptor::mappingCore);
    // HPMINDE must leave every in-gamut colour alone, so it maps onto the whole gamut.
    : m_strategy(strategy),
      m_target(strategy == MappingStrategy::Hpminde || strategy == MappingStrategy::None ? target
                                                                                         : target.mappingCore()),
      m_substrateWhiteXyz(labToXyz(substrateWhite, kD65WhiteSrgb)), m_options(options) {
    for (double L = m_target.lightnessMin(); L <= m_target.lightnessMax(); L += 0.5) {
        const Lab f = m_target.focalPoint(L);
        if (f.a == 0 && f.b == 0) {
            if (m_neutralHigh < m_neutralLow)
                m_neutralLow = L;
            m_neutralHigh = L;
        }
    }
    if (m_strategy == MappingStrategy::Hpminde)
        for (int L = 0; L <= 100; ++L)
            m_nearestToNeutral.push_back(m_target.nearestToNeutral(L));
}

double GamutMapper::sigmoidLightness(double L, double lMin, double lMax) {
    // Braun & Fairchild's (x0, Σ) for reproduction minima 5, 10, 15, 20 (CIE 156), interpolated,
    // held beyond the table.
    static constexpr std::array<std::array<double, 3>, 4> table{
        {{5, 53.7, 43.0}, {10, 56.8, 40.0}, {15, 58.2, 35.0}, {20, 60.6, 34.5}}};
    double x0 = table[3][1], sigma = table[3][2];
    if (lMin <= table[0][0]) {
        x0 = table[0][1];
        sigma = table[0][2];
    } else {
        for (std::size_t i = 0; i + 1 < table.size(); ++i)
            if (lMin <= table[i + 1][0]) {
                const double t = (lMin - table[i][0]) / (table[i + 1][0] - table[i][0]);
                x0 = table[i][1] + t * (table[i + 1][1] - table[i][1]);
                sigma = table[i][2] + t * (table[i + 1][2] - table[i][2]);
                break;
            }
    }
    // S_i = Σ_{n ≤ i} N(100 n / m; x0, Σ), normalised to [0, 1] (Eq. 7), m = 100.
    constexpr int m = 100;
    std::array<double, m + 1> S{};
    double acc = 0;
    for (int i = 0; i <= m; ++i) {
        const double x = 100.0 * i / m;
        acc += std::exp(-0.5 * (x - x0) * (x - x0) / (sigma * sigma));
        S[static_cast<std::size_t>(i)] = acc;
    }
    const double s = std::clamp(L, 0.0, 100.0) / 100.0 * m;
    const int i = std::min(static_cast<int>(s), m - 1);
    const double v = S[static_cast<std::size_t>(i)] + (s - i) * (S[static_cast<std::size_t>(i + 1)] - S[static_cast<std::size_t>(i)]);
    const double t = (v - S[0]) / (S[m] - S[0]);
    return lMin + t * (lMax - lMin);
}

Lab GamutMapper::map(const Lab& source) const {
    if (!std::isfinite(source.L) || !std::isfinite(source.a) || !std::isfinite(source.b))
        return m_target.white();
    switch (m_strategy) {
    case MappingStrategy::None:
        return source;
    case MappingStrategy::Direct:
    case MappingStrategy::Morph:
        return guard(mapDirect(source));
    case MappingStrategy::Adapted: {
        // Adapt from the image white (D65) to the skin's white, then normalise lightness to the
        // adapted white so the sigmoid again sees a 0–100 source range (as SGCK does).
        const Xyz adapted = bradfordAdapt(labToXyz(source, kD65WhiteSrgb), kD65WhiteSrgb, m_substrateWhiteXyz);
        Lab a = xyzToLab(adapted, kD65WhiteSrgb);
        const double whiteL = xyzToLab(m_substrateWhiteXyz, kD65WhiteSrgb).L;
        if (whiteL > 1)
            a.L = std::min(100.0, a.L * 100.0 / whiteL);
        return guard(mapDirect(a));
    }
    case MappingStrategy::Sgck:
        return guard(mapSgck(source));
    case MappingStrategy::Hpminde:
        return guard(mapHpminde(source));
    }
    return guard(source);
}

Lab GamutMapper::mapDirect(const Lab& lab) const {
    const double lMin = m_target.lightnessMin(), lMax = m_target.lightnessMax();
    const LCh src = labToLch(lab);
    const LCh p{sigmoidLightness(src.L, lMin, lMax), src.C, src.h};
    // The focal points at 25 % and 75 % of the lightness range of this hue plane. Where a hue
    // plane ends below the gamut's top (light pinks on the white sheet end at L* 76, every hue
    // but the skin's own on a dark skin), a colour above its end then maps down toward the upper
    // focal point, onto the plane's top, instead of along chroma onto the near-neutral stem
    // above it (which made chroma fall from 15 to 4 across L* 76).
    auto [lo, hi] = m_target.lightnessRange(src.h);
    if (!(hi > lo)) { // an empty hue plane: the whole gamut's range
        lo = lMin;
        hi = lMax;
    }
    const double fLo = lo + 0.25 * (hi - lo), fHi = lo + 0.75 * (hi - lo);
    double fL = p.L > fHi ? fHi : (p.L < fLo ? fLo : p.L);
    if (m_neutralHigh >= m_neutralLow)
        fL = std::clamp(fL, m_neutralLow, m_neutralHigh);
    // The focal point sits on the neutral axis; where a skin's gamut does not reach the axis,
    // at the gamut's own centre at that lightness (GamutDescriptor::focalPoint).
    const Lab pLab = lchToLab(p), fLab = m_target.focalPoint(fL);
    if (!m_target.contains(fLab, 1e-3))
        return m_target.nearestInHuePlane(pLab);
    if (!m_options.knee)
        return m_target.contains(pLab) ? pLab : *m_target.boundaryAlong(fLab, pLab);
    const double d = deltaE76(fLab, pLab);
    if (d < 1e-9)
        return pLab;
    const double dr = reach(fLab, pLab, [&](const Lab& x) { return m_target.contains(x); });
    const double dOut = std::max(d, reach(fLab, pLab, inSrgb));
    if (d <= 0.9 * dr || dr >= dOut)
        return m_target.contains(pLab) ? pLab : *m_target.boundaryAlong(fLab, pLab);
    const double dNew = 0.9 * dr + 0.1 * dr * (d - 0.9 * dr) / (dOut - 0.9 * dr);
    return lerp(fLab, pLab, dNew / d);
}

Lab GamutMapper::mapSgck(const Lab& lab) const {
    const double lMin = m_target.lightnessMin(), lMax = m_target.lightnessMax();
    const LCh src = labToLch(lab);
    const double C3 = src.C * src.C * src.C;
    const double p = 1.0 - std::sqrt(C3 / (C3 + 5e5));
    const double L = (1 - p) * src.L + p * sigmoidLightness(src.L, lMin, lMax);
    const Lab q = lchToLab({L, src.C, src.h});
    double fL = m_target.cusp(src.h).first;
    if (m_neutralHigh >= m_neutralLow)
        fL = std::clamp(fL, m_neutralLow, m_neutralHigh);
    const Lab f = m_target.focalPoint(fL);
    if (!m_target.contains(f, 1e-3))
        return m_target.nearestInHuePlane(q);
    const double d = deltaE76(f, q);
    if (d < 1e-9)
        return q;
    const double dr = reach(f, q, [&](const Lab& x) { return m_target.contains(x); });
    const double dOut = std::max(d, reach(f, q, inSrgb));
    if (dr >= dOut || d <= 0.9 * dr) // no compression needed along this line
        return m_target.contains(q) ? q : *m_target.boundaryAlong(f, q);
    const double dNew = 0.9 * dr + 0.1 * dr * (d - 0.9 * dr) / (dOut - 0.9 * dr);
    return lerp(f, q, dNew / d);
}

Lab GamutMapper::mapHpminde(const Lab& lab) const {
    if (m_target.contains(lab))
        return lab;
    const Lab inPlane = m_target.nearestInHuePlane(lab);
    // Below kHpmindeNeutralChroma, and below the distance the colour moves (so that one just
    // outside the gamut stays continuous with the untouched ones inside), blend toward the
    // nearest colour to this lightness's neutral with a smoothstep of the chroma: the result no
    // longer depends on a near-neutral colour's hue, and stays continuous.
    const double C = std::hypot(lab.a, lab.b);
    const double reach = std::min(kHpmindeNeutralChroma, deltaE76(lab, inPlane));
    if (!(C < reach))
        return inPlane;
    const double s = std::clamp(lab.L, 0.0, 100.0);
    const int i = std::min(static_cast<int>(s), 99);
    const Lab neutral = lerp(m_nearestToNeutral[static_cast<std::size_t>(i)],
                             m_nearestToNeutral[static_cast<std::size_t>(i + 1)], s - i);
    const double t = C / reach;
    return lerp(neutral, inPlane, t * t * (3 - 2 * t));
}

Lab GamutMapper::guard(const Lab& lab) const {
    if (m_target.contains(lab, 1e-3))
        return lab;
    const Lab n = m_target.nearestInHuePlane(lab);
    return m_target.contains(n, 1e-3) ? n : m_target.white();
}

} // namespace skinscreen
