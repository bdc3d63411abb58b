#pragma once
// The tattoo device: an ink set with per-ink liftoff → concentration models and the machine's
// liftoff limits (method §1, §4).

#include <skinscreen/common/result.h>
#include <skinscreen/km/material.h>

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace skinscreen {

/// The machine's usable liftoff range: below 0.5 mm the gun damages the substrate, above
/// 2.4 mm almost no ink is deposited (method §1).
struct LiftoffLimits {
    double minMm = 0.5;
    double maxMm = 2.4;
};

/// c(l) = clamp(intercept + slopePerMm · l, 0, maxConcentration)  (method §4, Eq. 5's model).
/// The slope is negative: a smaller liftoff drives the needle deeper and deposits more ink.
struct LiftoffModel {
    double intercept = 0.0;
    double slopePerMm = 0.0;
    double maxConcentration = 0.52;

    /// The model through (liftoff aMm, concentration cA) and (bMm, cB), saturating at `cap`.
    static LiftoffModel through(double cA, double cB, double aMm, double bMm, double cap);

    double concentration(double liftoffMm) const;
    /// The liftoff that deposits concentration c, within `limits`; nullopt for c ≤ 0 (ink off)
    /// and for c below half of what the largest liftoff deposits (the nearer choice is "off").
    /// Concentrations above what the limits reach give the liftoff of the highest reachable one;
    /// on the saturated plateau the shallowest (largest) liftoff that reaches the maximum is
    /// returned, which is the gentler needle for the same ink.
    std::optional<double> liftoffFor(double c, const LiftoffLimits& limits) const;
};

struct Ink {
    std::string id;   ///< short, e.g. "C"
    std::string name; ///< e.g. "Cyan"
    Material material;
    LiftoffModel liftoff;
    /// How long the ink takes to fade to half in the skin, out of the sun (ageing); 0: not known
    /// (an assumption from its colour is used, core/ageing).
    double halfLifeYears = 0;
};

/// An ink set (any count ≥ 1, up to kMaxInks) on a base sheet, with its machine limits.
struct Device {
    static constexpr int kMaxInks = 8;

    std::string name;
    std::string provenance;
    std::vector<Ink> inks;
    Substrate base; ///< the white sheet the inks were calibrated on
    LiftoffLimits limits;

    int inkCount() const { return static_cast<int>(inks.size()); }
    /// Per-ink upper bound u_p on the concentration (Eq. 8): the liftoff model at the minimum
    /// liftoff, capped by its saturation.
    double maxConcentration(int ink) const;
    /// The smallest non-zero concentration the machine deposits for an ink (at max liftoff).
    double minConcentration(int ink) const;
    /// Liftoff per ink for concentrations (the inverse of §4); nullopt where the ink is off.
    std::vector<std::optional<double>> liftoffsFor(std::span<const double> concentrations) const;

    /// Checks ink count, spectra (finite, ≥ 0, ink S ≤ 0.1 is not enforced here: a calibrated
    /// ink may scatter more), liftoff models and limits. The message names the field.
    Status validate() const;
};

} // namespace skinscreen
