#include <skinscreen/colorimetry/upsampling.h>

#include <ceres/ceres.h>

#include <cmath>

namespace skinscreen {
namespace {

struct LabResidual {
    const Colorimeter& colorimeter;
    Lab target;
    bool operator()(const double* const c, double* residual) const {
        const Lab lab = colorimeter.lab(sigmoidPolynomialSpectrum({c[0], c[1], c[2]}));
        residual[0] = lab.L - target.L;
        residual[1] = lab.a - target.a;
        residual[2] = lab.b - target.b;
        return true;
    }
};

} // namespace

Spectrum sigmoidPolynomialSpectrum(const std::array<double, 3>& c) {
    Spectrum R;
    for (int b = 0; b < Spectrum::kBands; ++b) {
        const double t = static_cast<double>(b) / (Spectrum::kBands - 1);
        const double x = (c[0] * t + c[1]) * t + c[2];
        R[b] = 0.5 + x / (2.0 * std::sqrt(1.0 + x * x));
    }
    return R;
}

Result<UpsampledSpectrum> upsampleSigmoidPolynomial(const Lab& target, const Colorimeter& cm) {
    if (!std::isfinite(target.L) || !std::isfinite(target.a) || !std::isfinite(target.b))
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("colour to upsample is not finite"));
    if (!(target.L > 0 && target.L <= 100))
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("colour to upsample needs 0 < L* ≤ 100, has L* = %1", target.L));
    // Start from the flat spectrum with the target's luminance factor: x = 2s / sqrt(1 − 4s²).
    const double Y = std::clamp(labToXyz(target, cm.white()).Y / cm.white().Y, 1e-3, 1 - 1e-3);
    const double s = Y - 0.5;
    std::array<double, 3> c{0.0, 0.0, 2 * s / std::sqrt(1 - 4 * s * s)};

    ceres::Problem problem;
    problem.AddResidualBlock(
        new ceres::NumericDiffCostFunction<LabResidual, ceres::CENTRAL, 3, 3>(
            new LabResidual{cm, target}),
        nullptr, c.data());
    ceres::Solver::Options options;
    options.max_num_iterations = 200;
    options.function_tolerance = 1e-14;
    options.parameter_tolerance = 1e-14;
    options.gradient_tolerance = 1e-16;
    options.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);

    UpsampledSpectrum out;
    out.coefficients = c;
    out.reflectance = sigmoidPolynomialSpectrum(c);
    out.deltaE00 = deltaE2000(cm.lab(out.reflectance), target);
    return out;
}

} // namespace skinscreen
