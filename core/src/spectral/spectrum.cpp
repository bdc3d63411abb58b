#include <skinscreen/spectral/spectrum.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace skinscreen {

Spectrum Spectrum::constant(double value) {
    Spectrum s;
    s.m_values.fill(value);
    return s;
}

namespace detail {

double spragueAt(std::span<const double> y, double x0, double h, double x) {
    const int n = static_cast<int>(y.size());
    if (n == 0)
        return 0.0;
    if (x <= x0)
        return y.front();
    const double xEnd = x0 + h * (n - 1);
    if (x >= xEnd)
        return y.back();
    const double t = (x - x0) / h;
    int i = std::min(static_cast<int>(std::floor(t)), n - 2);
    const double X = t - i;
    if (n < 6) // too short for Sprague's six-point stencil
        return y[i] + X * (y[i + 1] - y[i]);
    if (X < 1e-12)
        return y[i];
    // Two padding points each side, extrapolated with CIE 167's coefficients.
    auto at = [&](int k) -> double {
        if (k >= 0 && k < n)
            return y[k];
        static constexpr double c[4][6] = {{884, -1960, 3033, -2648, 1080, -180},
                                           {508, -540, 488, -367, 144, -24},
                                           {-24, 144, -367, 488, -540, 508},
                                           {-180, 1080, -2648, 3033, -1960, 884}};
        const double* row = nullptr;
        int base = 0;
        if (k == -2) { row = c[0]; base = 0; }
        else if (k == -1) { row = c[1]; base = 0; }
        else if (k == n) { row = c[2]; base = n - 6; }
        else { row = c[3]; base = n - 6; } // k == n + 1
        double s = 0;
        for (int j = 0; j < 6; ++j)
            s += row[j] * y[base + j];
        return s / 209.0;
    };
    const double p0 = at(i - 2), p1 = at(i - 1), p2 = at(i), p3 = at(i + 1), p4 = at(i + 2),
                 p5 = at(i + 3);
    const double a0 = p2;
    const double a1 = (2 * p0 - 16 * p1 + 16 * p3 - 2 * p4) / 24;
    const double a2 = (-p0 + 16 * p1 - 30 * p2 + 16 * p3 - p4) / 24;
    const double a3 = (-9 * p0 + 39 * p1 - 70 * p2 + 66 * p3 - 33 * p4 + 7 * p5) / 24;
    const double a4 = (13 * p0 - 64 * p1 + 126 * p2 - 124 * p3 + 61 * p4 - 12 * p5) / 24;
    const double a5 = (-5 * p0 + 25 * p1 - 50 * p2 + 50 * p3 - 25 * p4 + 5 * p5) / 24;
    return a0 + X * (a1 + X * (a2 + X * (a3 + X * (a4 + X * a5))));
}

double monotoneCubicAt(std::span<const double> xs, std::span<const double> ys, double x) {
    const std::size_t n = xs.size();
    if (x <= xs.front())
        return ys.front();
    if (x >= xs.back())
        return ys.back();
    if (n == 2)
        return ys[0] + (x - xs[0]) / (xs[1] - xs[0]) * (ys[1] - ys[0]);
    std::size_t k = static_cast<std::size_t>(std::upper_bound(xs.begin(), xs.end(), x) - xs.begin()) - 1;
    auto secant = [&](std::size_t j) { return (ys[j + 1] - ys[j]) / (xs[j + 1] - xs[j]); };
    auto tangent = [&](std::size_t j) {
        if (j == 0)
            return secant(0);
        if (j == n - 1)
            return secant(n - 2);
        const double d0 = secant(j - 1), d1 = secant(j);
        if (d0 * d1 <= 0)
            return 0.0;
        // Fritsch–Carlson harmonic mean keeps the interpolant monotone between samples.
        const double w0 = 2 * (xs[j + 1] - xs[j]) + (xs[j] - xs[j - 1]);
        const double w1 = (xs[j + 1] - xs[j]) + 2 * (xs[j] - xs[j - 1]);
        return (w0 + w1) / (w0 / d0 + w1 / d1);
    };
    const double h = xs[k + 1] - xs[k];
    const double t = (x - xs[k]) / h;
    const double m0 = tangent(k) * h, m1 = tangent(k + 1) * h;
    const double t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * ys[k] + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * ys[k + 1] +
           (t3 - t2) * m1;
}

} // namespace detail

Result<Spectrum> Spectrum::resampled(std::span<const double> wl, std::span<const double> v) {
    if (wl.size() != v.size())
        return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "spectrum has %1 wavelengths but %2 values").with(wl.size(), v.size()));
    if (wl.size() < 2)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "a spectrum needs at least 2 samples, got %1").with(wl.size()));
    for (std::size_t i = 0; i < wl.size(); ++i) {
        if (!std::isfinite(wl[i]) || !std::isfinite(v[i])) {
            return makeError(ErrorCode::InvalidArgument,
                             SKS_MSG_IN("skinscreen", "spectrum sample %1 (%2 nm) is not a finite number").with(i + 1, wl[i]));
        }
        if (i > 0 && !(wl[i] > wl[i - 1])) {
            return makeError(ErrorCode::InvalidArgument,
                             SKS_MSG_IN("skinscreen", "spectrum wavelengths must increase; %1 nm follows %2 nm").with(wl[i], wl[i - 1]));
        }
    }
    Spectrum out;
    const double h = wl[1] - wl[0];
    bool even = true;
    for (std::size_t i = 1; i < wl.size(); ++i)
        even = even && std::abs((wl[i] - wl[i - 1]) - h) < 1e-6 * h;
    for (int b = 0; b < kBands; ++b) {
        const double x = SpectralGrid::wavelengthNm(b);
        out[b] = even ? detail::spragueAt(v, wl[0], h, x) : detail::monotoneCubicAt(wl, v, x);
    }
    return out;
}

Status Spectrum::validate(const std::string& what, SpectrumLimits limits) const {
    for (int b = 0; b < kBands; ++b) {
        const double x = m_values[static_cast<std::size_t>(b)];
        const double nm = SpectralGrid::wavelengthNm(b);
        if (!std::isfinite(x))
            return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "%1: value at %2 nm is not a finite number").with(what, nm));
        if (x < limits.min)
            return makeError(ErrorCode::InvalidArgument,
                             SKS_MSG_IN("skinscreen", "%1: value at %2 nm is %3, below %4").with(what, nm, x, limits.min));
        if (x > limits.max)
            return makeError(ErrorCode::InvalidArgument,
                             SKS_MSG_IN("skinscreen", "%1: value at %2 nm is %3, above %4").with(what, nm, x, limits.max));
    }
    return {};
}

} // namespace skinscreen
