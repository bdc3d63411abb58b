#pragma once
// Calibration fits (method §3, §4, §6), solved with Ceres.
//
//   fitPrimaries   Eq. 4: K and S of every ink and the substrate, and the concentration each
//                  ink reaches at each coverage level, from the primaries target;
//   fitRamps       Eq. 5 and the liftoff model: the concentration of every ramp patch, then per
//                  ink c(l) = clamp(a + b l, 0, c_max);
//   fitSkin        Eq. 6: a new skin substrate from its five patches, the inks held fixed;
//   crossValidate  k-fold cross-validation of Eq. 4 with per-patch ΔE00 (D65, 2°).
//
// Units: wavelength in nm, so the integrals of Eq. 4 and 6 are sums × 10 nm and K'' is the
// second difference over 10 nm squared. KM reflectance depends on K/S only, band by band, so the
// scale of K and S is fixed by holding the base sheet's S at `substrateScatter` in every band
// (0.2, as the library's sheets). Each ink's concentration scale is not visible on one substrate
// either (see canonicaliseInkScale in fit.cpp); it is fixed by bringing the ink's mean S to the
// method's bound of 0.1.

#include <skinscreen/calibration/target.h>
#include <skinscreen/colorimetry/color.h>
#include <skinscreen/common/runcontrol.h>
#include <skinscreen/io/cgats.h>
#include <skinscreen/km/device.h>

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace skinscreen {

struct CalibrationOptions {
    double wReg = 0.07;            ///< w_reg of Eq. 4 and 6
    double inkScatterMax = 0.1;    ///< S ≤ 0.1 for the inks (method §3)
    double substrateScatter = 0.2; ///< the gauge: the base sheet's S in every band
    /// Eq. 6 bounds the skin's S; the method's 0.1 is on a scale where the sheets scatter like
    /// the inks, so the bound here is this factor times the device's base-sheet S.
    double skinScatterFactor = 2.0;
    int starts = 4;                ///< multi-start: different initial ink strengths and scatter
    int maxIterations = 200;
    int threads = 1;
    /// Cancels the fit and hears the share done (0–1) with what it is doing (to translate:
    /// ui/common/errortext.h).
    RunControl run;
};

/// One patch: what was measured against what the fitted model predicts.
struct PatchError {
    std::string id;
    std::string label;
    Lab measured;
    Lab predicted;
    double deltaE00 = 0;
};

struct ErrorStats {
    double mean = 0, std = 0, max = 0;
    std::size_t count = 0;
    static ErrorStats of(const std::vector<PatchError>& errors);
};

/// Measured spectra matched to a target's patches by SAMPLE_ID. Fails, naming the file, when a
/// patch is missing or the file holds an id the target does not have.
struct MatchedMeasurements {
    const CalibrationTarget* target = nullptr;
    std::vector<Spectrum> reflectance; ///< one per target patch, in the target's order
};
Result<MatchedMeasurements> matchMeasurements(const CalibrationTarget& target,
                                              const SpectralMeasurements& measurements,
                                              const std::string& source);

struct PrimariesFit {
    Device device; ///< prior's liftoff models, fitted K and S of inks and base
    /// Per ink, the concentration at coverage levels 1..4 (monotone, Eq. 4's c_{p,l}).
    std::vector<std::vector<double>> levelConcentrations;
    std::vector<PatchError> training; ///< the fitted patches
    double cost = 0;
    int iterations = 0;
    int bestStart = 0;
};

/// Eq. 4 on the patches whose index is in `use` (all when empty).
Result<PrimariesFit> fitPrimaries(const MatchedMeasurements& primaries, const Device& prior,
                                  const CalibrationOptions& options = {},
                                  const std::vector<std::size_t>& use = {});

/// The patches' colours predicted by a fit (with its level concentrations).
std::vector<PatchError> evaluatePrimaries(const PrimariesFit& fit, const MatchedMeasurements& primaries,
                                          const std::vector<std::size_t>& patches);

struct CrossValidation {
    int folds = 0;
    std::vector<PatchError> heldOut; ///< every patch, predicted by the fold that left it out
    ErrorStats stats;
};

/// k-fold cross-validation of Eq. 4. The bare substrate and every ink's strongest lone patch
/// stay in every fold's training set (method §3); the rest are dealt to folds in a fixed
/// pseudo-random order.
Result<CrossValidation> crossValidatePrimaries(const MatchedMeasurements& primaries, const Device& prior,
                                               int folds = 5, const CalibrationOptions& options = {});

struct InkRamp {
    std::string ink;
    std::vector<double> liftoffMm;
    std::vector<double> concentration; ///< Eq. 5, per patch
    LiftoffModel model;
    int saturatedPoints = 0;           ///< patches on the plateau
};

struct RampsFit {
    std::vector<InkRamp> inks;
    std::vector<PatchError> errors; ///< every ramp patch against the fitted liftoff model
};

/// Eq. 5: per ramp patch its concentration with `device`'s K and S, then per ink the clamped
/// linear liftoff model.
Result<RampsFit> fitRamps(const MatchedMeasurements& ramps, const Device& device,
                          const CalibrationOptions& options = {});

/// Least squares fit of c(l) = clamp(a + b l, 0, c_max) to points, choosing how many of the
/// smallest liftoffs sit on a saturated plateau. `minLiftoffMm` sets c_max when none does.
std::optional<LiftoffModel> fitLiftoffModel(const std::vector<double>& liftoffMm,
                                            const std::vector<double>& concentration,
                                            double minLiftoffMm, int* saturatedPoints = nullptr);

struct SkinFit {
    Substrate substrate;
    std::vector<double> concentrations; ///< per ink, on this skin
    std::vector<PatchError> errors;
    ErrorStats stats;
};

/// Eq. 6: a skin substrate from the skin target's patches (bare sheet plus each ink at its
/// strongest), with the device's inks fixed.
Result<SkinFit> fitSkin(const MatchedMeasurements& skin, const Device& device, const std::string& id,
                        const std::string& name, const CalibrationOptions& options = {});

/// The whole device calibration: Eq. 4 on all primaries, cross-validation, and Eq. 5 on the
/// ramps (or, without ramps, the liftoff model through the four level concentrations).
struct DeviceCalibration {
    Device device;
    PrimariesFit primaries;
    std::optional<CrossValidation> crossValidation;
    std::optional<RampsFit> ramps;
};
Result<DeviceCalibration> calibrateDevice(const MatchedMeasurements& primaries,
                                          const MatchedMeasurements* ramps, const Device& prior,
                                          int folds, const CalibrationOptions& options = {});

/// A measurement file's contents and its name for messages.
struct NamedMeasurements {
    const SpectralMeasurements* measurements = nullptr;
    std::string source;
};
/// The one way from measurement files to a device calibration, for the studio's wizard and
/// `skinscreen calibrate` alike: the primaries (required) and the ramps (optional) are matched to
/// the targets `prior` makes, and a file that does not match its target is an error naming it,
/// never dropped; then calibrateDevice.
Result<DeviceCalibration> calibrateDeviceFromMeasurements(const NamedMeasurements& primaries,
                                                          const NamedMeasurements* ramps, const Device& prior,
                                                          int folds, const CalibrationOptions& options = {});

} // namespace skinscreen
