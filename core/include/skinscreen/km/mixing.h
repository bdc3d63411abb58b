#pragma once
// Kubelka–Munk prediction with the substrate treated as one more ink (method §2, Eq. 1–3).

#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/km/device.h>

#include <Eigen/Core>

#include <span>

namespace skinscreen {

/// Ink concentrations, one per ink of the device; the substrate takes 1 − Σ c.
using Concentrations = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, Device::kMaxInks, 1>;
/// ∂Lab/∂c, 3 × ink count.
using LabJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, Device::kMaxInks>;

/// Predicts reflectance and colour of ink mixtures on one substrate. Built once for a
/// (device, substrate, colorimeter); immutable and safe to share between threads.
class Mixer {
public:
    Mixer(const Device& device, const Substrate& substrate, const Colorimeter& colorimeter);

    int inkCount() const { return m_inks; }
    const Colorimeter& colorimeter() const { return m_colorimeter; }

    /// R_mix of Eq. 3 with K_mix, S_mix from Eq. 1–2; c_s = 1 − Σ c. Expects 0 ≤ c, Σ c ≤ 1.
    Spectrum reflectance(const Concentrations& c) const;
    Xyz xyz(const Concentrations& c) const { return m_colorimeter.xyz(reflectance(c)); }
    Lab lab(const Concentrations& c) const { return m_colorimeter.lab(reflectance(c)); }
    /// Lab and its analytic Jacobian with respect to the ink concentrations.
    Lab labWithJacobian(const Concentrations& c, LabJacobian& jacobian) const;
    /// The bare substrate (all inks off).
    Lab substrateLab() const;

private:
    int m_inks;
    Colorimeter m_colorimeter;
    // Per band: substrate K, S and each ink's difference to the substrate, so that
    // K_mix = K_s + Σ c_p (K_p − K_s) needs no subtraction at run time.
    Eigen::Matrix<double, Spectrum::kBands, 1> m_ks, m_ss;
    Eigen::Matrix<double, Spectrum::kBands, Eigen::Dynamic, 0, Spectrum::kBands, Device::kMaxInks>
        m_dk, m_ds;
    Eigen::Matrix<double, 3, Spectrum::kBands> m_w; // colorimeter weights
};

} // namespace skinscreen
