#pragma once
// The virtual lab: tattoos a calibration target with a ground-truth device and measures it, with
// the errors a real studio sees (method §1): spectrometer noise, needle-depth variance between
// patches turned into concentration noise through the liftoff model, and an optional systematic
// depth offset (a cartridge whose needle is longer than the last one's). It writes what a
// spectrometer export looks like, so the whole calibration can be tried and tested without a
// machine.

#include <skinscreen/calibration/target.h>
#include <skinscreen/io/cgats.h>

#include <cstdint>
#include <string>

namespace skinscreen {

struct VirtualLabOptions {
    double reflectanceNoise = 0.002;   ///< σ of additive reflectance noise (i1-class: ~0.002)
    double relativeNoise = 0.003;      ///< σ of multiplicative noise (lamp/white-tile drift)
    double depthSigmaMm = 0.05;        ///< σ of the needle depth per patch: ±100 µm at 2σ
    double depthOffsetMm = 0.0;        ///< systematic: > 0 tattoos deeper (smaller liftoff)
    std::uint64_t seed = 1;

    static VirtualLabOptions noiseFree() { return {0, 0, 0, 0, 1}; }
};

/// The virtual studio's own machine, the ground truth of the lab: the reference inks with their
/// scattering at the method's bound (S = 0.1; Eq. 4 pins the concentration scale of an ink
/// only through that bound, so an ink below it cannot be recovered by any fit) and liftoff
/// models of another cartridge (steeper cyan, shallower magenta, yellow saturating at 1.4 mm).
/// It differs from the reference device on purpose: calibrating from the reference as prior
/// must find this machine.
Device virtualLabDevice();

/// Simulates tattooing `target` with `truth` on `substrate` and measuring every patch.
SpectralMeasurements simulateMeasurements(const CalibrationTarget& target, const Device& truth,
                                          const Substrate& substrate, const VirtualLabOptions& options);

/// The same patches with no noise and nominal liftoffs: what a perfect model would predict.
SpectralMeasurements idealMeasurements(const CalibrationTarget& target, const Device& truth,
                                       const Substrate& substrate);

/// CGATS.17 text as i1Profiler exports it (SAMPLE_ID, SAMPLE_NAME, SPECTRAL_NM380…730 as
/// fractions), in the target's order.
std::string measurementsToCgats(const CalibrationTarget& target, const SpectralMeasurements& m,
                                const std::string& description);

} // namespace skinscreen
