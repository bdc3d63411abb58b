#pragma once
// Materials of the Kubelka–Munk model (method §2): inks and substrates, each an absorption
// spectrum K(λ) and a scattering spectrum S(λ) on the studio grid.

#include <skinscreen/spectral/spectrum.h>

#include <cmath>
#include <string>

namespace skinscreen {

/// K and S of one material. Both must be finite and ≥ 0; S > 0 somewhere in the mixture.
struct Material {
    Spectrum K;
    Spectrum S;
};

/// What the skin (or skin-like sheet) under the ink is: the mixture's remaining concentration.
/// `id` is a stable, typeable library key such as "monk-05".
struct Substrate {
    std::string id;
    std::string name;
    std::string provenance; ///< where K and S came from (measurement, fit, model)
    Material material;

    /// Completes a substrate known only by its reflectance (method §6): S_s is the white base's
    /// scattering and K_s = S_s (1 − R)² / (2 R). R is clamped to [1e-4, 0.9999].
    static Substrate fromReflectance(std::string id, std::string name, std::string provenance,
                                     const Spectrum& reflectance, const Spectrum& baseScattering);
};

/// Kubelka–Munk reflectance of an opaque layer from α = K/S (Eq. 3): 1 + α − sqrt(α² + 2α).
inline double kubelkaMunkReflectance(double alpha) {
    return 1.0 + alpha - std::sqrt(alpha * alpha + 2.0 * alpha);
}

} // namespace skinscreen
