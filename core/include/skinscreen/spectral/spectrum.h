#pragma once
// Spectrum: a reflectance (or K, S coefficient) sampled on the 380–730 nm, 10 nm grid (36 bands)
// that X-Rite i1-class spectrometers report (method §2).

#include <skinscreen/common/result.h>

#include <array>
#include <cstddef>
#include <span>
#include <string>

namespace skinscreen {

/// The studio's fixed spectral grid.
struct SpectralGrid {
    static constexpr int kBands = 36;
    static constexpr double kStartNm = 380.0;
    static constexpr double kStepNm = 10.0;
    static constexpr double kEndNm = kStartNm + kStepNm * (kBands - 1); // 730 nm
    static constexpr double wavelengthNm(int band) { return kStartNm + kStepNm * band; }
};

/// How a spectrum should be checked.
struct SpectrumLimits {
    double min = 0.0;
    double max = 1.5; ///< reflectances above 1.5 are fluorescent or mis-scaled (percent)
};

class Spectrum {
public:
    static constexpr int kBands = SpectralGrid::kBands;

    Spectrum() { m_values.fill(0.0); }
    explicit Spectrum(const std::array<double, kBands>& values) : m_values(values) {}
    static Spectrum constant(double value);

    /// Resamples samples on any increasing wavelength grid (e.g. 400–700 nm in 5 nm, or
    /// 360–830 nm) onto 380–730 nm / 10 nm. Evenly spaced input uses Sprague interpolation
    /// (CIE 167:2005); uneven input a monotone cubic (Fritsch–Carlson). Outside the measured
    /// range the end values are held (CIE 015). Fails on fewer than 2 samples, mismatched
    /// sizes, unsorted or repeated wavelengths, or non-finite values.
    static Result<Spectrum> resampled(std::span<const double> wavelengthsNm,
                                      std::span<const double> values);

    double operator[](int band) const { return m_values[static_cast<std::size_t>(band)]; }
    double& operator[](int band) { return m_values[static_cast<std::size_t>(band)]; }
    const double* data() const { return m_values.data(); }
    double* data() { return m_values.data(); }
    const std::array<double, kBands>& values() const { return m_values; }

    /// Every value finite and within [limits.min, limits.max]. The error names the first
    /// offending band, e.g. "value at 450 nm is -0.2, below 0"; `what` prefixes the message.
    Status validate(const std::string& what, SpectrumLimits limits = {}) const;

    bool operator==(const Spectrum&) const = default;

private:
    std::array<double, kBands> m_values;
};

namespace detail {
/// Sprague (CIE 167) interpolation of evenly spaced samples y (step h, first at x0) at x,
/// holding the end values outside [x0, x0 + (n-1) h]. Needs n >= 6; falls back to linear below.
double spragueAt(std::span<const double> y, double x0, double h, double x);
/// Fritsch–Carlson monotone cubic interpolation at x; holds end values outside.
double monotoneCubicAt(std::span<const double> xs, std::span<const double> ys, double x);
} // namespace detail

} // namespace skinscreen
