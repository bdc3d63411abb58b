#pragma once
// CIE colour-matching functions and illuminants (5 nm tables compiled in from resources/cie,
// see resources/cie/PROVENANCE.md), and the Colorimeter that turns spectra into colour.

#include <skinscreen/colorimetry/color.h>
#include <skinscreen/common/result.h>
#include <skinscreen/spectral/spectrum.h>

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace skinscreen {

enum class Observer { Cie1931_2, Cie1964_10 };
enum class Illuminant { D65, D50, A, F2, F11 };

/// "2" / "1931" / "10" / "1964" → Observer; "D65", "d50", "A", "F2", "F11" → Illuminant.
std::optional<Observer> parseObserver(std::string_view text);
std::optional<Illuminant> parseIlluminant(std::string_view text);
std::string toString(Observer observer);
std::string toString(Illuminant illuminant);

/// A 5 nm table from 360 to 830 nm (95 values) as CIE 015 integrates over.
struct CieTable {
    static constexpr int kSize = 95;
    static constexpr double kStartNm = 360.0;
    static constexpr double kStepNm = 5.0;
    static constexpr double wavelengthNm(int i) { return kStartNm + kStepNm * i; }
};

/// x̄, ȳ, z̄ of an observer on CieTable's grid.
const std::array<std::array<double, CieTable::kSize>, 3>& colourMatchingFunctions(Observer observer);
/// Relative spectral power of an illuminant on CieTable's grid; zero where CIE does not
/// tabulate it (F2, F11 and D50 are given on 380–780 nm).
const std::array<double, CieTable::kSize>& illuminantPower(Illuminant illuminant);

/// Turns reflectance spectra into XYZ and CIELAB for one observer and illuminant.
///
/// The 10 nm spectrum is interpolated onto the CIE tables' 5 nm grid with Sprague's method and
/// extended beyond 380–730 nm by holding the end values (method §2, CIE 015/167). Because that
/// is linear in the reflectance, the whole path collapses into a 3 × 36 weighting matrix, built
/// once; xyz() is then 108 multiply-adds. Immutable and thread-safe after construction.
class Colorimeter {
public:
    explicit Colorimeter(Observer observer = Observer::Cie1931_2,
                         Illuminant illuminant = Illuminant::D65);

    Observer observer() const { return m_observer; }
    Illuminant illuminant() const { return m_illuminant; }

    /// XYZ of a reflectance, scaled so that the perfect white reflector has Y = 100.
    Xyz xyz(const Spectrum& reflectance) const;
    Lab lab(const Spectrum& reflectance) const { return xyzToLab(xyz(reflectance), m_white); }
    /// The illuminant's white (perfect reflector), computed directly from the 5 nm tables.
    const Xyz& white() const { return m_white; }

    /// Row r (X, Y, Z) of the 3 × 36 weighting matrix: xyz_r = Σ_band weights[r][band] R(band).
    const std::array<std::array<double, Spectrum::kBands>, 3>& weights() const { return m_weights; }

private:
    Observer m_observer;
    Illuminant m_illuminant;
    Xyz m_white;
    std::array<std::array<double, Spectrum::kBands>, 3> m_weights{};
};

/// The 15 CIE 13.3 test-colour samples TCS01…TCS15 on their native 5 nm, 360–830 nm grid
/// (NaN where a sample is not tabulated: TCS15 outside 380–780 nm).
struct TestColourSample {
    std::string id;
    std::array<double, CieTable::kSize> reflectance;
};
const std::vector<TestColourSample>& cieTestColourSamples();

/// A CIE TCS resampled onto the studio grid, holding end values where it is not tabulated.
Spectrum testColourSampleSpectrum(const TestColourSample& sample);

} // namespace skinscreen
