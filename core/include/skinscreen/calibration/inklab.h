#pragma once
// The ink lab (method §9, Eq. 11): which new ink would help most on a skin. The new ink's K and S
// spectra (36 bands each) and, jointly, every target colour's concentrations of all the inks
// (the existing inks' K and S fixed) are fitted so that the mixtures reproduce the targets:
//
//   min  Σ_t ||LAB(R_mix(c_t)) − lab_t||² + w_reg (||K_new''||_1 + ||S_new''||_1)      (Eq. 11)
//   s.t. c_new ≤ 0.52, existing inks within their maxima, Σ c ≤ 1, S_new ≤ 0.1, K, S ≥ 0
//
// on Ceres, from several starts. Eq. 11 is in CIELAB units: its second differences are taken
// per band (10 nm), so that w_reg = 0.07 weighs smoothness against ΔE*ab² (per nm² they would
// vanish beside it). The result is the device with the new ink added, and what it changes on the
// skin: the gamut's volume, L* range and share of sRGB, and the targets' ΔE00 before and after.

#include <skinscreen/colorimetry/color.h>
#include <skinscreen/common/result.h>
#include <skinscreen/common/runcontrol.h>
#include <skinscreen/km/device.h>

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace skinscreen {

struct Image;
class GamutDescriptor;

struct InkLabOptions {
    double maxConcentration = 0.52; ///< c_new ≤ 0.52, the most a needle deposits (method §4)
    bool boundScatter = true;       ///< S_new ≤ scatterMax (the paper shows both)
    double scatterMax = 0.1;
    double wReg = 0.07;
    int maxIterations = 150;
    std::string inkId = "N", inkName = "Lab ink";
    /// Targets already reproduced this closely (max ΔE00) leave nothing to gain: no fit.
    double nothingToGainDeltaE = 2.0;
    /// Cancels the fit and hears the share done (0–1) with what it is doing (to translate:
    /// ui/common/errortext.h).
    RunControl run;
};

/// A gamut on one skin, as the ink lab reports it.
struct GamutFigures {
    double volume = 0;    ///< ΔE*ab³
    double srgbShare = 0; ///< share of the sRGB cube inside (0–1)
    double lightnessMin = 0, lightnessMax = 0;
    std::vector<std::pair<double, double>> footprint; ///< the a*b* outline (GamutDescriptor::footprint)
};

struct InkLabTarget {
    Lab target, before, after; ///< the target, and the nearest the inks reproduce without and with the new ink
    double deltaEBefore = 0, deltaEAfter = 0;
    double newInk = 0;         ///< the new ink's concentration in the fitted mixture
};

struct InkLabResult {
    bool nothingToGain = false;
    Message note;               ///< why there is nothing to gain, or what limited the fit
    Ink ink;                    ///< the new ink (its liftoff model assumed: measure a ramp, Eq. 5)
    Device device;              ///< the device with the new ink added (inks + 1)
    GamutFigures before, after;
    std::shared_ptr<const GamutDescriptor> beforeGamut, afterGamut; ///< for drawing the outlines
    std::vector<InkLabTarget> targets;
    double meanBefore = 0, maxBefore = 0, meanAfter = 0, maxAfter = 0; ///< ΔE00 over the targets
    double cost = 0;            ///< Eq. 11 at the solution
};

/// The 24 ColorChecker colours (their sRGB values as published by X-Rite, in CIELAB D65).
std::vector<Lab> colorCheckerTargets();
/// The design's colours (opaque pixels, quantised to 16 levels per channel) whose predicted
/// colour on the skin is farther than `deltaE` ΔE00 from the colour as drawn, most used first,
/// at most `maxColours`.
std::vector<Lab> missedDesignColours(const Image& design, const Device& device, const Substrate& substrate,
                                     double deltaE = 5.0, std::size_t maxColours = 32);
/// CIELAB targets from text: one "L,a,b" (or whitespace separated) per line, '#' comments.
Result<std::vector<Lab>> parseLabTargets(std::string_view text, std::string_view source);

Result<InkLabResult> designInk(const Device& device, const Substrate& substrate, const std::vector<Lab>& targets,
                               const InkLabOptions& options = {});

/// The new ink's K and S as CGATS (two samples, "K" and "S", SPECTRAL_380 … SPECTRAL_730).
std::string inkSpectraToCgats(const Ink& ink);

} // namespace skinscreen
