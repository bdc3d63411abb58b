#pragma once
// What the calibration fits (Eq. 4-6) and the ink lab (Eq. 11) share on Ceres: the templated
// Kubelka-Munk reflectance, the smooth-L1 second-difference regulariser, and a cancel callback.
// Internal to core/src/calibration.

#include <skinscreen/spectral/spectrum.h>

#include <ceres/ceres.h>

#include <atomic>

namespace skinscreen::calibration_detail {

inline constexpr int kB = Spectrum::kBands;
inline constexpr double kDl = SpectralGrid::kStepNm; // dλ of the integrals, nm
inline constexpr double kL1Epsilon = 1e-6;       // smooth-L1 corner, in nm⁻² (K'' of smooth inks ~1e-4)

// Eq. 3, with α nudged off 0 where √ has no derivative.
template <typename T> T kmReflectance(const T& K, const T& S) {
    const T a = K / S + T(1e-9);
    return T(1.0) + a - sqrt(a * a + T(2.0) * a);
}

// A second difference over wavelength (per nm²): Eq. 4's K'' and S''.
struct SecondDifference {
    template <typename T> bool operator()(const T* a, const T* b, const T* c, T* r) const {
        r[0] = (a[0] - T(2.0) * b[0] + c[0]) / T(kDl * kDl);
        return true;
    }
};

class CancelCallback : public ceres::IterationCallback {
public:
    explicit CancelCallback(const std::atomic<bool>* cancel) : m_cancel(cancel) {}
    ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
        return m_cancel && m_cancel->load() ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
    }

private:
    const std::atomic<bool>* m_cancel;
};

// Adds the L1 smoothness of Eq. 4 and 11 (a smooth L1: Ceres' SoftLOneLoss is ≈ ε|d| beyond ε)
// of the spectrum x, weighted w: the term is w ∫|x''| dλ = w Σ |d| dλ with x'' per nm².
inline void addSmoothness(ceres::Problem& problem, double* x, double w) {
    for (int b = 1; b + 1 < kB; ++b) {
        auto* cost = new ceres::AutoDiffCostFunction<SecondDifference, 1, 1, 1, 1>(new SecondDifference);
        // ½ρ(d²) ≈ ε|d|; scaled so the term is w ∫|x''| dλ = w Σ |d| dλ.
        auto* loss = new ceres::ScaledLoss(new ceres::SoftLOneLoss(kL1Epsilon), w * kDl / kL1Epsilon,
                                           ceres::TAKE_OWNERSHIP);
        problem.AddResidualBlock(cost, loss, x + b - 1, x + b, x + b + 1);
    }
}

} // namespace skinscreen::calibration_detail
