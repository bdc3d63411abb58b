#pragma once
// Ink separation (method §8, Eq. 8): the ink concentrations whose predicted colour is closest
// to a target colour, within the machine's per-ink limits and Σ c ≤ 1.

#include <skinscreen/km/mixing.h>

#include <string>
#include <vector>

namespace skinscreen {

struct SeparationOptions {
    /// Gauss–Newton / Levenberg–Marquardt iterations per solve.
    int maxIterations = 40;
    /// Stop when a step changes the squared Lab error by less than this (ΔE*ab², absolute).
    double costTolerance = 1e-7;
    /// …or by less than this fraction of the remaining error (targets outside the gamut, where
    /// the error cannot reach zero). 1e-4 keeps the fast solve within 0.001 ΔE00 of a tight one.
    double relativeCostTolerance = 0.0;
    /// Weight of a tie-breaking w·‖c‖² term added to Eq. 8 (Lab² per unit concentration²).
    /// Four inks have more freedom than three colour coordinates, so Eq. 8 alone has a ridge of
    /// equally good solutions inside the gamut; this picks the least ink among them, which keeps
    /// separations smooth across an image. At 1e-2 it moves the predicted colour by < 1e-4 ΔE.
    double inkRegularisation = 1e-2;
    /// Coarse grid levels per ink for the warm start (nearest sampled mixture in Lab).
    int warmStartLevels = 5;
    /// How many of the nearest sampled mixtures to refine from, keeping the best. More starts
    /// find the global minimum more consistently, which keeps separations continuous across
    /// neighbouring colours (what a baked LUT needs), at proportional cost.
    int warmStarts = 1;

    /// The preview pipeline's settings, which the gamut's mapping core must share (what the core
    /// calls reachable is what the pipeline reaches). One warm start: since the mapping core
    /// keeps mapped colours reachable, a second start changed 0 and 1 of 4913 separations by
    /// more than 0.05 ΔE00 (Monk 08, SGCK and HPMINDE, a 17³ input grid) and left every LUT
    /// accuracy figure unchanged, at 60 % more time per colour (13.3 against 8.2 µs).
    static SeparationOptions preview() {
        SeparationOptions o;
        o.warmStarts = 1;
        return o;
    }

    bool isValid(std::string* why) const;
};

struct Separation {
    Concentrations concentrations; ///< one per ink; the substrate is 1 − Σ
    Lab predicted;                 ///< Lab(R_mix(c)) under the mixer's colorimeter
    double deltaE00 = 0;           ///< CIEDE2000 between predicted and target
    int iterations = 0;
    bool converged = false; ///< reached the tolerance (false: stopped at maxIterations)
};

/// Solves Eq. 8 for one substrate. Built once (it samples a coarse warm-start table); then
/// separate() is const, allocation-free and thread-safe. Never returns NaN: non-finite targets
/// give the bare substrate; targets outside the gamut land on its boundary.
class Separator {
public:
    Separator(const Mixer& mixer, const Device& device, SeparationOptions options = {});

    const Mixer& mixer() const { return m_mixer; }
    const Concentrations& upperBounds() const { return m_upper; }

    Separation separate(const Lab& target) const;

    /// A slow, tightly converged solve for tests and benchmarks: refines from the `starts`
    /// nearest warm-start samples with a tolerance of 1e-14 and keeps the best.
    Separation separateReference(const Lab& target, int starts = 16) const;

    /// Eq. 10: the concentrations c ≥ `lower` (ink already in the skin cannot be removed), each
    /// within its ink's maximum and Σ c ≤ 1, whose colour is closest to `target`; the least ink
    /// added among equals. Refined from `lower` itself, from `extraStarts` (lifted onto it) and
    /// from the `starts` nearest warm-start samples, keeping the one best in ΔE00. `tight`: a
    /// tightly converged solve (the tests' reference).
    Separation separateAbove(const Lab& target, const Concentrations& lower,
                             const std::vector<Concentrations>& extraStarts = {}, int starts = 4, bool tight = false) const;

private:
    Separation refine(const Lab& target, Concentrations c, int maxIterations, double tolerance,
                      double relativeTolerance, const Concentrations* lower = nullptr) const;
    double cost(const Lab& lab, const Lab& target, const Concentrations& c, const Concentrations* lower = nullptr) const;

    Mixer m_mixer;
    SeparationOptions m_options;
    Concentrations m_upper;
    std::vector<Concentrations> m_samples; // warm-start mixtures
    std::vector<Lab> m_sampleLabs;
};

} // namespace skinscreen
