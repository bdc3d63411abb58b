#include <skinscreen/colorimetry/cie.h>

#include <skinscreen/common/embedded.h>
#include <skinscreen/common/text.h>
#include <skinscreen/common/csv.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <limits>

namespace skinscreen {
namespace {

// The tables are compiled in; failing to parse them is a build defect, not a user error.
[[noreturn]] void corrupt(const std::string& what) {
    std::fprintf(stderr, "skinscreen: embedded CIE table is corrupt: %s\n", what.c_str());
    std::abort();
}

CsvTable loadTable(const char* path) {
    auto text = embeddedResource(path);
    if (!text)
        corrupt(std::string(path) + " missing");
    auto table = parseNumericCsv(*text, path);
    if (!table)
        corrupt(table.error().message);
    return std::move(table).value();
}

// Values of column `col` on CieTable's 360–830 / 5 nm grid; `fill` where not tabulated.
std::array<double, CieTable::kSize> onCieGrid(const CsvTable& t, int col, double fill) {
    std::array<double, CieTable::kSize> out;
    out.fill(fill);
    for (const auto& row : t.rows) {
        const double wl = row[0];
        const int i = static_cast<int>(std::lround((wl - CieTable::kStartNm) / CieTable::kStepNm));
        if (i >= 0 && i < CieTable::kSize && std::abs(CieTable::wavelengthNm(i) - wl) < 1e-6)
            out[static_cast<std::size_t>(i)] = row[static_cast<std::size_t>(col)];
    }
    return out;
}

} // namespace

std::optional<Observer> parseObserver(std::string_view text) {
    const std::string t = detail::asciiLower(text);
    if (t == "2" || t == "1931" || t == "cie1931" || t == "2deg")
        return Observer::Cie1931_2;
    if (t == "10" || t == "1964" || t == "cie1964" || t == "10deg")
        return Observer::Cie1964_10;
    return std::nullopt;
}

std::optional<Illuminant> parseIlluminant(std::string_view text) {
    const std::string t = detail::asciiLower(text);
    if (t == "d65") return Illuminant::D65;
    if (t == "d50") return Illuminant::D50;
    if (t == "a") return Illuminant::A;
    if (t == "f2") return Illuminant::F2;
    if (t == "f11") return Illuminant::F11;
    return std::nullopt;
}

std::string toString(Observer o) { return o == Observer::Cie1931_2 ? "2" : "10"; }

std::string toString(Illuminant i) {
    switch (i) {
    case Illuminant::D65: return "D65";
    case Illuminant::D50: return "D50";
    case Illuminant::A: return "A";
    case Illuminant::F2: return "F2";
    case Illuminant::F11: return "F11";
    }
    return "?";
}

const std::array<std::array<double, CieTable::kSize>, 3>& colourMatchingFunctions(Observer o) {
    static const auto load = [](const char* path) {
        const CsvTable t = loadTable(path);
        if (t.header.size() != 4)
            corrupt(std::string(path) + " needs 4 columns");
        std::array<std::array<double, CieTable::kSize>, 3> cmf;
        for (int c = 0; c < 3; ++c)
            cmf[static_cast<std::size_t>(c)] = onCieGrid(t, c + 1, 0.0);
        return cmf;
    };
    static const auto k2 = load("cie/cie1931_2deg.csv");
    static const auto k10 = load("cie/cie1964_10deg.csv");
    return o == Observer::Cie1931_2 ? k2 : k10;
}

const std::array<double, CieTable::kSize>& illuminantPower(Illuminant i) {
    static const auto load = [](const char* path) { return onCieGrid(loadTable(path), 1, 0.0); };
    static const auto d65 = load("cie/illuminant_d65.csv");
    static const auto d50 = load("cie/illuminant_d50.csv");
    static const auto a = load("cie/illuminant_a.csv");
    static const auto f2 = load("cie/illuminant_f2.csv");
    static const auto f11 = load("cie/illuminant_f11.csv");
    switch (i) {
    case Illuminant::D65: return d65;
    case Illuminant::D50: return d50;
    case Illuminant::A: return a;
    case Illuminant::F2: return f2;
    case Illuminant::F11: return f11;
    }
    return d65;
}

Colorimeter::Colorimeter(Observer observer, Illuminant illuminant)
    : m_observer(observer), m_illuminant(illuminant) {
    const auto& cmf = colourMatchingFunctions(observer);
    const auto& e = illuminantPower(illuminant);
    double norm = 0;
    for (int j = 0; j < CieTable::kSize; ++j)
        norm += e[j] * cmf[1][j];
    const double k = 100.0 / norm;
    double white[3] = {0, 0, 0};
    for (int r = 0; r < 3; ++r)
        for (int j = 0; j < CieTable::kSize; ++j)
            white[r] += k * e[j] * cmf[r][j];
    m_white = {white[0], white[1], white[2]};

    // Column b of the 95 × 36 interpolation matrix is the Sprague interpolant of unit vector b.
    std::array<double, Spectrum::kBands> unit{};
    for (int b = 0; b < Spectrum::kBands; ++b) {
        unit.fill(0.0);
        unit[static_cast<std::size_t>(b)] = 1.0;
        for (int j = 0; j < CieTable::kSize; ++j) {
            const double m = detail::spragueAt(unit, SpectralGrid::kStartNm, SpectralGrid::kStepNm,
                                               CieTable::wavelengthNm(j));
            for (int r = 0; r < 3; ++r)
                m_weights[r][b] += k * e[j] * cmf[r][j] * m;
        }
    }
}

Xyz Colorimeter::xyz(const Spectrum& R) const {
    double v[3] = {0, 0, 0};
    for (int r = 0; r < 3; ++r) {
        const auto& w = m_weights[static_cast<std::size_t>(r)];
        double s = 0;
        for (int b = 0; b < Spectrum::kBands; ++b)
            s += w[static_cast<std::size_t>(b)] * R[b];
        v[r] = s;
    }
    return {v[0], v[1], v[2]};
}

const std::vector<TestColourSample>& cieTestColourSamples() {
    static const std::vector<TestColourSample> samples = [] {
        const CsvTable t = loadTable("cie/cie_tcs.csv");
        std::vector<TestColourSample> out;
        for (std::size_t c = 1; c < t.header.size(); ++c)
            out.push_back({t.header[c], onCieGrid(t, static_cast<int>(c),
                                                  std::numeric_limits<double>::quiet_NaN())});
        return out;
    }();
    return samples;
}

Spectrum testColourSampleSpectrum(const TestColourSample& s) {
    std::vector<double> wl, v;
    for (int j = 0; j < CieTable::kSize; ++j)
        if (std::isfinite(s.reflectance[static_cast<std::size_t>(j)])) {
            wl.push_back(CieTable::wavelengthNm(j));
            v.push_back(s.reflectance[static_cast<std::size_t>(j)]);
        }
    auto r = Spectrum::resampled(wl, v);
    return r ? *r : Spectrum();
}

} // namespace skinscreen
