#include <skinscreen/km/material.h>

#include <algorithm>

namespace skinscreen {

Substrate Substrate::fromReflectance(std::string id, std::string name, std::string provenance,
                                     const Spectrum& reflectance, const Spectrum& baseScattering) {
    Substrate s{std::move(id), std::move(name), std::move(provenance), {}};
    for (int b = 0; b < Spectrum::kBands; ++b) {
        const double R = std::clamp(reflectance[b], 1e-4, 0.9999);
        s.material.S[b] = baseScattering[b];
        s.material.K[b] = baseScattering[b] * (1 - R) * (1 - R) / (2 * R);
    }
    return s;
}

} // namespace skinscreen
