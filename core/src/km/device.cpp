#include <skinscreen/km/device.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace skinscreen {

LiftoffModel LiftoffModel::through(double cA, double cB, double aMm, double bMm, double cap) {
    const double slope = (cB - cA) / (bMm - aMm);
    return {cA - slope * aMm, slope, cap};
}

double LiftoffModel::concentration(double liftoffMm) const {
    return std::clamp(intercept + slopePerMm * liftoffMm, 0.0, maxConcentration);
}

std::optional<double> LiftoffModel::liftoffFor(double c, const LiftoffLimits& limits) const {
    if (!(c > 0) || slopePerMm >= 0)
        return std::nullopt;
    // Below the smallest concentration the machine deposits (at the largest liftoff), round to
    // the nearer of "ink off" and "largest liftoff".
    if (c < 0.5 * concentration(limits.maxMm))
        return std::nullopt;
    const double target = std::min(c, maxConcentration);
    const double l = (target - intercept) / slopePerMm; // inverse of the linear part
    return std::clamp(l, limits.minMm, limits.maxMm);
}

double Device::maxConcentration(int ink) const {
    return inks[static_cast<std::size_t>(ink)].liftoff.concentration(limits.minMm);
}

double Device::minConcentration(int ink) const {
    return inks[static_cast<std::size_t>(ink)].liftoff.concentration(limits.maxMm);
}

std::vector<std::optional<double>> Device::liftoffsFor(std::span<const double> c) const {
    std::vector<std::optional<double>> out(inks.size());
    for (std::size_t p = 0; p < inks.size() && p < c.size(); ++p)
        out[p] = inks[p].liftoff.liftoffFor(c[p], limits);
    return out;
}

Status Device::validate() const {
    auto fail = [](const Message& m) { return Status(makeError(ErrorCode::InvalidArgument, m)); };
    if (inks.empty())
        return fail(SKS_MSG_IN("skinscreen", "device '%1' has no inks; it needs at least one").with(name));
    if (inkCount() > kMaxInks)
        return fail(SKS_MSG_IN("skinscreen", "device '%1' has %2 inks; at most %3 are supported").with(name, inkCount(), kMaxInks));
    if (!(limits.minMm > 0) || !(limits.maxMm > limits.minMm) || !std::isfinite(limits.maxMm))
        return fail(SKS_MSG_IN("skinscreen", "liftoff limits must satisfy 0 < liftoff_min_mm < liftoff_max_mm"));
    const SpectrumLimits nonNegative{0.0, 1e6};
    for (const Ink& ink : inks) {
        const std::string where = "ink '" + ink.id + "'";
        if (Status s = ink.material.K.validate(where + " K", nonNegative); !s)
            return s;
        if (Status s = ink.material.S.validate(where + " S", nonNegative); !s)
            return s;
        const LiftoffModel& m = ink.liftoff;
        if (!std::isfinite(m.intercept) || !std::isfinite(m.slopePerMm) || !(m.slopePerMm < 0))
            return fail(SKS_MSG_IN("skinscreen", "ink '%1' liftoff model: slope_per_mm must be a negative number (deeper needle, more ink)").with(ink.id));
        if (!(m.maxConcentration > 0 && m.maxConcentration <= 1))
            return fail(SKS_MSG_IN("skinscreen", "ink '%1' liftoff model: max_concentration must be in (0, 1]").with(ink.id));
    }
    if (Status s = base.material.K.validate("base substrate K", nonNegative); !s)
        return s;
    if (Status s = base.material.S.validate("base substrate S", nonNegative); !s)
        return s;
    for (int b = 0; b < Spectrum::kBands; ++b)
        if (!(base.material.S[b] > 0)) {
            return fail(SKS_MSG_IN("skinscreen", "base substrate S must be positive; it is %1 at %2 nm")
                            .with(base.material.S[b], SpectralGrid::wavelengthNm(b)));
        }
    return {};
}

} // namespace skinscreen
