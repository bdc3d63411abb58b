#include <skinscreen/km/mixing.h>

#include <algorithm>
#include <cmath>

namespace skinscreen {
namespace {

constexpr double kEpsilon = 216.0 / 24389.0;
constexpr double kKappa = 24389.0 / 27.0;
constexpr double kMinAlpha = 1e-12;

void labF(double t, double& f, double& df) {
    if (t > kEpsilon) {
        f = std::cbrt(t);
        df = 1.0 / (3.0 * f * f);
    } else {
        f = (kKappa * t + 16.0) / 116.0;
        df = kKappa / 116.0;
    }
}

} // namespace

Mixer::Mixer(const Device& device, const Substrate& substrate, const Colorimeter& colorimeter)
    : m_inks(device.inkCount()), m_colorimeter(colorimeter), m_dk(Spectrum::kBands, m_inks),
      m_ds(Spectrum::kBands, m_inks) {
    for (int b = 0; b < Spectrum::kBands; ++b) {
        m_ks(b) = substrate.material.K[b];
        m_ss(b) = substrate.material.S[b];
        for (int p = 0; p < m_inks; ++p) {
            const Material& m = device.inks[static_cast<std::size_t>(p)].material;
            m_dk(b, p) = m.K[b] - m_ks(b);
            m_ds(b, p) = m.S[b] - m_ss(b);
        }
    }
    for (int r = 0; r < 3; ++r)
        for (int b = 0; b < Spectrum::kBands; ++b)
            m_w(r, b) = colorimeter.weights()[static_cast<std::size_t>(r)][static_cast<std::size_t>(b)];
}

Spectrum Mixer::reflectance(const Concentrations& c) const {
    const Eigen::Matrix<double, Spectrum::kBands, 1> k = m_ks + m_dk * c; // Eq. 1
    const Eigen::Matrix<double, Spectrum::kBands, 1> s = m_ss + m_ds * c; // Eq. 2
    Spectrum R;
    for (int b = 0; b < Spectrum::kBands; ++b)
        R[b] = kubelkaMunkReflectance(std::max(k(b) / s(b), kMinAlpha)); // Eq. 3
    return R;
}

Lab Mixer::labWithJacobian(const Concentrations& c, LabJacobian& J) const {
    const Eigen::Matrix<double, Spectrum::kBands, 1> k = m_ks + m_dk * c;
    const Eigen::Matrix<double, Spectrum::kBands, 1> s = m_ss + m_ds * c;
    Eigen::Matrix<double, Spectrum::kBands, 1> R;
    Eigen::Matrix<double, Spectrum::kBands, Eigen::Dynamic, 0, Spectrum::kBands, Device::kMaxInks>
        dR(Spectrum::kBands, m_inks);
    for (int b = 0; b < Spectrum::kBands; ++b) {
        const double alpha = std::max(k(b) / s(b), kMinAlpha);
        const double root = std::sqrt(alpha * alpha + 2.0 * alpha);
        R(b) = 1.0 + alpha - root;
        const double dRdAlpha = 1.0 - (alpha + 1.0) / root;
        const double inv = 1.0 / s(b);
        for (int p = 0; p < m_inks; ++p)
            dR(b, p) = dRdAlpha * (m_dk(b, p) - alpha * m_ds(b, p)) * inv;
    }
    const Eigen::Vector3d xyz = m_w * R;
    const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, Device::kMaxInks> dXyz = m_w * dR;
    const Xyz& w = m_colorimeter.white();
    double fx, fy, fz, dfx, dfy, dfz;
    labF(xyz(0) / w.X, fx, dfx);
    labF(xyz(1) / w.Y, fy, dfy);
    labF(xyz(2) / w.Z, fz, dfz);
    dfx /= w.X;
    dfy /= w.Y;
    dfz /= w.Z;
    J.resize(3, m_inks);
    for (int p = 0; p < m_inks; ++p) {
        const double gx = dfx * dXyz(0, p), gy = dfy * dXyz(1, p), gz = dfz * dXyz(2, p);
        J(0, p) = 116.0 * gy;
        J(1, p) = 500.0 * (gx - gy);
        J(2, p) = 200.0 * (gy - gz);
    }
    return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

Lab Mixer::substrateLab() const { return lab(Concentrations::Zero(m_inks)); }

} // namespace skinscreen
