#include <skinscreen/calibration/virtuallab.h>

#include <skinscreen/common/numbers.h>
#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/km/mixing.h>
#include <skinscreen/library/library.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <sstream>

namespace skinscreen {
namespace {

// Normal deviates from the standard mt19937_64 engine by Box–Muller, written out because
// std::normal_distribution's algorithm is left to the library and the shipped lab files must be
// the same on every platform.
class Gaussian {
public:
    explicit Gaussian(std::uint64_t seed) : m_rng(seed) {}
    double operator()() {
        const double u1 = (static_cast<double>(m_rng() >> 11) + 0.5) * 0x1.0p-53;
        const double u2 = static_cast<double>(m_rng() >> 11) * 0x1.0p-53;
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
    }

private:
    std::mt19937_64 m_rng;
};

SpectralMeasurements simulate(const CalibrationTarget& t, const Device& truth, const Substrate& substrate,
                              const VirtualLabOptions& o, bool noisy) {
    const Mixer mixer(truth, substrate, Colorimeter());
    Gaussian g(o.seed);
    SpectralMeasurements out;
    for (int b = 0; b < Spectrum::kBands; ++b)
        out.sourceWavelengthsNm.push_back(SpectralGrid::wavelengthNm(b));
    int line = 1;
    for (const TargetPatch& p : t.patches) {
        Concentrations c = Concentrations::Zero(truth.inkCount());
        for (int k = 0; k < truth.inkCount() && k < static_cast<int>(p.liftoffsMm.size()); ++k) {
            const auto& l = p.liftoffsMm[static_cast<std::size_t>(k)];
            if (!l)
                continue;
            double mm = *l;
            if (noisy)
                mm += -o.depthOffsetMm + o.depthSigmaMm * g();
            mm = std::clamp(mm, 0.0, truth.limits.maxMm + 1.0);
            c(k) = truth.inks[static_cast<std::size_t>(k)].liftoff.concentration(mm);
        }
        if (c.sum() > 1)
            c /= c.sum();
        Spectrum R = mixer.reflectance(c);
        if (noisy) {
            const double drift = 1.0 + o.relativeNoise * g(); // per patch: lamp and tile
            for (int b = 0; b < Spectrum::kBands; ++b)
                R[b] = std::max(0.0, R[b] * drift + o.reflectanceNoise * g());
        }
        // As exported: five decimals.
        for (int b = 0; b < Spectrum::kBands; ++b)
            R[b] = std::round(R[b] * 1e5) / 1e5;
        out.samples.push_back({p.id, R, ++line});
    }
    return out;
}

} // namespace

Device virtualLabDevice() {
    Device d = referenceDevice();
    d.name = "Virtual lab machine";
    d.provenance = "Ground truth of the Skin-Screen virtual lab: the reference inks with S = 0.1 and "
                   "the liftoff models of another cartridge. Not a measurement.";
    for (Ink& ink : d.inks)
        ink.material.S = Spectrum::constant(0.1);
    const auto linear = &LiftoffModel::through;
    d.inks[0].liftoff = linear(0.55, 0.02, 0.5, 2.4, 0.55); // cyan: deeper-reaching needle
    d.inks[1].liftoff = linear(0.48, 0.03, 0.5, 2.4, 0.48); // magenta
    d.inks[2].liftoff = linear(0.42, 0.02, 1.4, 2.4, 0.42); // yellow: saturates below 1.4 mm
    d.inks[3].liftoff = linear(0.52, 0.02, 0.5, 2.4, 0.52); // black
    return d;
}

SpectralMeasurements simulateMeasurements(const CalibrationTarget& t, const Device& truth,
                                          const Substrate& substrate, const VirtualLabOptions& o) {
    return simulate(t, truth, substrate, o, true);
}

SpectralMeasurements idealMeasurements(const CalibrationTarget& t, const Device& truth, const Substrate& substrate) {
    return simulate(t, truth, substrate, VirtualLabOptions::noiseFree(), false);
}

std::string measurementsToCgats(const CalibrationTarget& t, const SpectralMeasurements& m,
                                const std::string& description) {
    std::ostringstream os;
    os << "CGATS.17\n"
       << "ORIGINATOR \"Skin-Screen Studio virtual lab\"\n"
       << "DESCRIPTOR \"" << description << "\"\n"
       << "INSTRUMENTATION \"virtual i1Pro (simulated)\"\n"
       << "MEASUREMENT_SOURCE \"Illumination=D65 ObserverAngle=2\"\n"
       << "KEYWORD \"SKINSCREEN_TARGET\"\nSKINSCREEN_TARGET \"" << toString(t.kind) << "\"\n"
       << "NUMBER_OF_FIELDS " << 2 + Spectrum::kBands << "\nBEGIN_DATA_FORMAT\nSAMPLE_ID SAMPLE_NAME";
    for (int b = 0; b < Spectrum::kBands; ++b)
        os << " SPECTRAL_NM" << static_cast<int>(SpectralGrid::wavelengthNm(b));
    os << "\nEND_DATA_FORMAT\nNUMBER_OF_SETS " << m.samples.size() << "\nBEGIN_DATA\n";
    for (const SpectralSample& s : m.samples) {
        const TargetPatch* p = t.find(s.id);
        os << s.id << " \"" << (p ? p->label : s.id) << "\"";
        for (int b = 0; b < Spectrum::kBands; ++b)
            os << ' ' << formatFixed(s.reflectance[b], 5);
        os << '\n';
    }
    os << "END_DATA\n";
    return os.str();
}

} // namespace skinscreen
