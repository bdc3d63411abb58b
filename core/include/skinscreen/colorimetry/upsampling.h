#pragma once
// Spectral upsampling: a smooth reflectance for a colour known only as Lab (a skin picked from a
// photo or a skin-tone scale swatch). Jakob & Hanika (2019) sigmoid-polynomial model
// (method §10): R(λ) = ½ + x / (2 sqrt(1 + x²)), x = c0 t² + c1 t + c2, with t the wavelength
// mapped to [0, 1] over 380–730 nm. Always within (0, 1) and smooth.

#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/common/result.h>

#include <array>

namespace skinscreen {

struct UpsampledSpectrum {
    Spectrum reflectance;
    std::array<double, 3> coefficients{}; ///< c0, c1, c2
    double deltaE00 = 0;                  ///< between the spectrum's colour and the target
};

/// Fits the three coefficients with Ceres so that colorimeter.lab(R) matches `target`.
/// Fails for non-finite targets or L* outside (0, 100]; a target outside what any reflectance
/// can show returns the closest fit with its remaining ΔE00 (check deltaE00).
Result<UpsampledSpectrum> upsampleSigmoidPolynomial(const Lab& target,
                                                    const Colorimeter& colorimeter);

/// The sigmoid-polynomial spectrum for given coefficients.
Spectrum sigmoidPolynomialSpectrum(const std::array<double, 3>& coefficients);

} // namespace skinscreen
