#pragma once
// Gamut mapping onto a substrate (method §7): the paper's three skin-aware strategies and the
// CIE 156 reference algorithms SGCK and HPMINDE.

#include <skinscreen/gamut/gamutdescriptor.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace skinscreen {

enum class MappingStrategy {
    None,    ///< no mapping: Eq. 8 alone lands out-of-gamut colours on the nearest mixture
    Direct,  ///< sigmoid lightness compression, then hue-plane mapping to focal points
    Adapted, ///< Bradford adaptation from D65 to the substrate's white, then Direct
    Morph,   ///< Direct onto the white sheet's gamut; the pipeline re-predicts on the skin
    Sgck,    ///< CIE 156 SGCK: chroma-dependent sigmoid lightness, cusp focal point, 90 % knee
    Hpminde, ///< CIE 156 HPMINDE: in-gamut unchanged, others to the nearest hue-plane point
};

std::optional<MappingStrategy> parseMappingStrategy(std::string_view name); // "direct", …
/// Every strategy, in menu order.
const std::vector<MappingStrategy>& allMappingStrategies();
std::string toString(MappingStrategy strategy);

struct MappingOptions {
    /// Direct/Adapted/Morph: false clips out-of-gamut colours onto the boundary along the
    /// focal line; true compresses the outer 10 % of the line with SGCK's knee (keeps detail).
    bool knee = false;
};

/// Maps colours of an sRGB design (CIELAB, D65) into a target gamut. Immutable; thread-safe.
/// Every output satisfies target().contains() (a final HPMINDE step guarantees it), and so is
/// inside the gamut the mapper was given: target() is that gamut's mapping core for the
/// focal-point strategies (Direct, Adapted, Morph, SGCK) and the gamut itself for HPMINDE.
class GamutMapper {
public:
    /// `target` is the gamut to map into (for Morph: the white sheet's), `substrateWhite` the
    /// white used by Adapted (the bare skin).
    GamutMapper(MappingStrategy strategy, const GamutDescriptor& target, const Lab& substrateWhite,
                MappingOptions options = {});

    Lab map(const Lab& source) const;
    MappingStrategy strategy() const { return m_strategy; }
    const GamutDescriptor& target() const { return m_target; }

    /// The Braun–Fairchild sigmoid lightness table of SGCK (Eq. 7), from source L* in [0, 100]
    /// onto [lMin, lMax].
    static double sigmoidLightness(double L, double lMin, double lMax);

    /// HPMINDE keeps the hue of out-of-gamut colours of at least this chroma (ΔE*ab; below it a
    /// colour reads as a grey). Below it the hue-plane point is blended toward the gamut's
    /// colour nearest the neutral of that lightness (GamutDescriptor::nearestToNeutral), fully
    /// so at the axis; a colour only just outside keeps its plane. Where a skin's gamut leaves
    /// the neutral axis (dark skins: above L* 36 on Monk 10) each hue plane ends somewhere
    /// else, so a light grey's plane, picked by a hue it has only through noise, decided
    /// between colours up to 14 ΔE00 apart: grey shading came out as coloured noise, and no
    /// table could follow it. (10 instead of 5 spreads the blend wider and measured worse.)
    static constexpr double kHpmindeNeutralChroma = 5.0;

private:
    Lab mapDirect(const Lab& lab) const;
    Lab mapSgck(const Lab& lab) const;
    Lab mapHpminde(const Lab& lab) const;
    Lab guard(const Lab& lab) const;

    MappingStrategy m_strategy;
    const GamutDescriptor& m_target;
    Xyz m_substrateWhiteXyz;
    MappingOptions m_options;
    // The lightness range over which the neutral axis is inside the target (focal points are
    // kept within it where it exists, so that mapping stays in the hue plane).
    double m_neutralLow = 0, m_neutralHigh = -1;
    std::vector<Lab> m_nearestToNeutral; // HPMINDE: per source L* 0, 1, …, 100
};

} // namespace skinscreen
