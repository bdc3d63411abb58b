#include <skinscreen/calibration/inklab.h>

#include "ceressupport.h"

#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/common/numbers.h>
#include <skinscreen/common/text.h>
#include <skinscreen/gamut/gamutdescriptor.h>
#include <skinscreen/io/image.h>
#include <skinscreen/km/mixing.h>
#include <skinscreen/separation/separator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>

namespace skinscreen {
namespace {

using namespace calibration_detail;

// Eq. 11's data term for one target: Lab of the mixture of the existing inks (K, S fixed, given
// as differences to the substrate) and the new ink (K_new, S_new: parameters) at the target's
// concentrations c (parameters: one per existing ink, then the new ink), minus the target.
struct TargetResidual {
    const std::array<double, kB>* ks;
    const std::array<double, kB>* ss;
    const std::vector<std::array<double, kB>>* dk; // per existing ink: K_p − K_s
    const std::vector<std::array<double, kB>>* ds;
    const std::array<std::array<double, kB>, 3>* w; // colorimeter weights
    Xyz white;
    Lab target;
    int inks = 0;

    template <typename T> static T labF(const T& t) {
        constexpr double e = 216.0 / 24389.0, k = 24389.0 / 27.0;
        return t > T(e) ? cbrt(t) : (T(k) * t + T(16.0)) / T(116.0);
    }
    template <typename T> bool operator()(T const* const* p, T* r) const {
        const T* K = p[0];
        const T* S = p[1];
        const T* c = p[2];
        T cNew = c[inks];
        T X(0), Y(0), Z(0);
        for (int b = 0; b < kB; ++b) {
            T k = T((*ks)[std::size_t(b)]) + cNew * (K[b] - T((*ks)[std::size_t(b)]));
            T s = T((*ss)[std::size_t(b)]) + cNew * (S[b] - T((*ss)[std::size_t(b)]));
            for (int q = 0; q < inks; ++q) {
                k += c[q] * T((*dk)[std::size_t(q)][std::size_t(b)]);
                s += c[q] * T((*ds)[std::size_t(q)][std::size_t(b)]);
            }
            const T R = kmReflectance(k, s);
            X += T((*w)[0][std::size_t(b)]) * R;
            Y += T((*w)[1][std::size_t(b)]) * R;
            Z += T((*w)[2][std::size_t(b)]) * R;
        }
        const T fx = labF(X / T(white.X)), fy = labF(Y / T(white.Y)), fz = labF(Z / T(white.Z));
        r[0] = T(116.0) * fy - T(16.0) - T(target.L);
        r[1] = T(500.0) * (fx - fy) - T(target.a);
        r[2] = T(200.0) * (fy - fz) - T(target.b);
        return true;
    }
};

// Σ c ≤ 1 (the substrate's share stays ≥ 0), one-sided.
struct SumPenalty {
    int n;
    template <typename T> bool operator()(T const* const* p, T* r) const {
        const T* c = p[0];
        T sum(0);
        for (int p = 0; p < n; ++p) sum += c[p];
        r[0] = sum > T(1.0) ? T(1000.0) * (sum - T(1.0)) : T(0.0);
        return true;
    }
};

// One second difference of a whole spectrum block (the new ink's K or S is one 36-band block,
// where the calibration fits keep one block per band): x_{b-1} − 2 x_b + x_{b+1}.
struct BandSecondDifference {
    int b;
    template <typename T> bool operator()(const T* x, T* r) const {
        r[0] = x[b - 1] - T(2.0) * x[b] + x[b + 1];
        return true;
    }
};

// w Σ_b |x''_b| as a smooth L1 (SoftLOneLoss ≈ ε|d| beyond ε), per band: Eq. 11's regulariser.
void addBandSmoothness(ceres::Problem& problem, double* x, double w) {
    constexpr double eps = 1e-4; // in reflectance-free K/S units per band², far below a real ink's curvature
    for (int b = 1; b + 1 < kB; ++b) {
        auto* cost = new ceres::AutoDiffCostFunction<BandSecondDifference, 1, kB>(new BandSecondDifference{b});
        auto* loss = new ceres::ScaledLoss(new ceres::SoftLOneLoss(eps), w / eps, ceres::TAKE_OWNERSHIP);
        problem.AddResidualBlock(cost, loss, x);
    }
}

GamutFigures figuresOf(const GamutDescriptor& g) {
    return {g.volume(), g.srgbCoverage(), g.lightnessMin(), g.lightnessMax(), g.footprint()};
}

// The liftoff model a new ink is assumed to have until it is measured (Eq. 5): the existing
// inks' mean slope, reaching the new ink's maximum at the minimum liftoff.
LiftoffModel assumedLiftoff(const Device& d, double cMax) {
    double slope = 0;
    for (const Ink& i : d.inks) slope += i.liftoff.slopePerMm / d.inkCount();
    if (!(slope < 0)) slope = -0.25;
    LiftoffModel m;
    m.slopePerMm = slope;
    m.intercept = cMax - slope * d.limits.minMm;
    m.maxConcentration = cMax;
    return m;
}

} // namespace

std::vector<Lab> colorCheckerTargets() {
    // X-Rite ColorChecker Classic (after November 2014), sRGB as published by X-Rite.
    static const int rgb[24][3] = {{115, 82, 68},   {194, 150, 130}, {98, 122, 157},  {87, 108, 67},   {133, 128, 177}, {103, 189, 170},
                                   {214, 126, 44},  {80, 91, 166},   {193, 90, 99},   {94, 60, 108},   {157, 188, 64},  {224, 163, 46},
                                   {56, 61, 150},   {70, 148, 73},   {175, 54, 60},   {231, 199, 31},  {187, 86, 149},  {8, 133, 161},
                                   {243, 243, 242}, {200, 200, 200}, {160, 160, 160}, {122, 122, 121}, {85, 85, 85},    {52, 52, 52}};
    std::vector<Lab> out;
    for (const auto& c : rgb) out.push_back(srgbToLab({c[0] / 255.0, c[1] / 255.0, c[2] / 255.0}));
    return out;
}

std::vector<Lab> missedDesignColours(const Image& design, const Device& device, const Substrate& substrate, double deltaE,
                                     std::size_t maxColours) {
    std::map<int, std::size_t> counts; // 16 levels per channel
    for (std::size_t i = 0; i < design.pixelCount(); ++i) {
        const float* p = design.rgba.data() + 4 * i;
        if (!(p[3] > 0.5f)) continue;
        auto q = [](float v) { return std::clamp(int(std::lround(std::clamp(v, 0.f, 1.f) * 15)), 0, 15); };
        ++counts[q(p[0]) << 8 | q(p[1]) << 4 | q(p[2])];
    }
    std::vector<std::pair<std::size_t, Lab>> missed;
    const Mixer mixer(device, substrate, Colorimeter());
    const Separator sep(mixer, device, SeparationOptions::preview());
    for (auto [key, n] : counts) {
        const Lab lab = srgbToLab({(key >> 8 & 15) / 15.0, (key >> 4 & 15) / 15.0, (key & 15) / 15.0});
        if (sep.separate(lab).deltaE00 > deltaE) missed.emplace_back(n, lab);
    }
    std::stable_sort(missed.begin(), missed.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    std::vector<Lab> out;
    for (std::size_t i = 0; i < missed.size() && i < maxColours; ++i) out.push_back(missed[i].second);
    return out;
}

Result<std::vector<Lab>> parseLabTargets(std::string_view text, std::string_view source) {
    std::vector<Lab> out;
    std::istringstream in{std::string(text)};
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
        if (const auto h = line.find('#'); h != std::string::npos) line.erase(h);
        for (char& c : line)
            if (c == ',' || c == ';' || c == '\t') c = ' ';
        std::istringstream words(line);
        std::vector<std::string> w;
        for (std::string x; words >> x;) w.push_back(x);
        if (w.empty()) continue;
        auto fail = [&](const Message& why) {
            return makeError(ErrorCode::ParseError, SKS_MSG("%1, line %2: %3", std::string(source), n, why));
        };
        if (w.size() != 3) return fail(SKS_MSG("expected three numbers L*, a*, b*"));
        std::array<double, 3> v{};
        for (int k = 0; k < 3; ++k) {
            auto x = parseNumber(w[std::size_t(k)]);
            if (!x || !std::isfinite(*x)) return fail(SKS_MSG("'%1' is not a number", w[std::size_t(k)]));
            v[std::size_t(k)] = *x;
        }
        if (v[0] < 0 || v[0] > 100 || std::abs(v[1]) > 200 || std::abs(v[2]) > 200) return fail(SKS_MSG("L* must be 0-100 and a*, b* within ±200"));
        out.push_back({v[0], v[1], v[2]});
        if (out.size() > 1000) return fail(SKS_MSG("more than 1000 targets"));
    }
    if (out.empty()) return makeError(ErrorCode::ParseError, SKS_MSG("%1: no CIELAB targets", std::string(source)));
    return out;
}

// Eq. 11's starts: a light, scattering ink (what lifts a dark skin), a neutral mid ink, and each
// present ink's own spectra (within the bounds). The best cost wins.
std::vector<std::pair<std::array<double, kB>, std::array<double, kB>>> eq11Starts(const Device& device, double sMax) {
    std::vector<std::pair<std::array<double, kB>, std::array<double, kB>>> starts;
    std::array<double, kB> K{}, S{};
    K.fill(0.01), S.fill(std::min(sMax, 0.1));
    starts.emplace_back(K, S);
    K.fill(0.3);
    starts.emplace_back(K, S);
    for (const Ink& i : device.inks) {
        for (int b = 0; b < kB; ++b)
            K[std::size_t(b)] = std::max(0.0, i.material.K[b]), S[std::size_t(b)] = std::clamp(i.material.S[b], 1e-4, sMax);
        starts.emplace_back(K, S);
    }
    return starts;
}

// One Eq. 11 solve with the options' limits, cancelled through the run's flag.
void solveEq11(ceres::Problem& problem, const InkLabOptions& o, ceres::Solver::Summary& summary) {
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::DENSE_SCHUR;
    so.max_num_iterations = o.maxIterations;
    so.function_tolerance = 1e-9;
    so.parameter_tolerance = 1e-10;
    so.logging_type = ceres::SILENT;
    CancelCallback cb(o.run.cancelFlag());
    so.callbacks.push_back(&cb);
    ceres::Solve(so, &problem, &summary);
}

// The fitted ink (its assumed liftoff model until a ramp is measured) and the device with it.
void addNewInk(InkLabResult& res, const Device& device, const Substrate& substrate, const InkLabOptions& o, std::size_t targets,
               const std::array<double, kB>& K, const std::array<double, kB>& S) {
    for (int b = 0; b < kB; ++b) res.ink.material.K[b] = K[std::size_t(b)], res.ink.material.S[b] = S[std::size_t(b)];
    res.ink.liftoff = assumedLiftoff(device, o.maxConcentration);
    res.device = device;
    res.device.inks.push_back(res.ink);
    res.device.name = device.name + " + " + o.inkName;
    res.device.provenance = device.provenance + "; ink " + o.inkId + " designed by the ink lab (Eq. 11) on " + substrate.id +
                            " for " + std::to_string(targets) + " targets" + (o.boundScatter ? "" : ", scattering unbounded") +
                            "; its liftoff model is assumed until a ramp is measured";
}

// Every target already shows within the bound: the device as it is, each target as it shows.
void markNothingToGain(InkLabResult& res, const Device& device, const std::vector<Lab>& targets, const std::vector<Separation>& before) {
    res.nothingToGain = true;
    res.note = SKS_MSG("every target is already reproduced within %1 ΔE00 on this skin (mean %2): a new ink has nothing to gain",
                       Message::number(res.maxBefore, 3), Message::number(res.meanBefore, 3));
    res.device = device;
    res.after = res.before;
    res.afterGamut = res.beforeGamut; // the gamut as it is
    res.meanAfter = res.meanBefore, res.maxAfter = res.maxBefore;
    for (std::size_t t = 0; t < targets.size(); ++t)
        res.targets.push_back({targets[t], before[t].predicted, before[t].predicted, before[t].deltaE00, before[t].deltaE00, 0});
}

Result<InkLabResult> designInk(const Device& device, const Substrate& substrate, const std::vector<Lab>& targets,
                               const InkLabOptions& o) {
    if (targets.empty()) return makeError(ErrorCode::InvalidArgument, SKS_MSG("the ink lab needs at least one target colour"));
    if (device.inkCount() >= Device::kMaxInks)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the device already has %1 inks, the most the studio handles", device.inkCount()));
    if (!(o.maxConcentration > 0 && o.maxConcentration <= 1) || !(o.scatterMax > 0) || !(o.wReg >= 0))
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the ink lab's bounds must be positive (c ≤ 1)"));
    for (const Lab& t : targets)
        if (!std::isfinite(t.L) || !std::isfinite(t.a) || !std::isfinite(t.b))
            return makeError(ErrorCode::InvalidArgument, SKS_MSG("a target colour is not a number"));
    for (const Ink& i : device.inks)
        if (i.id == o.inkId) return makeError(ErrorCode::InvalidArgument, SKS_MSG("the device already has an ink '%1'", o.inkId));
    auto progress = [&](double f, const Message& what) { o.run.report(f, what); };
    auto cancelled = [&] { return o.run.cancelled(); };
    const Error cancelledError = makeError(ErrorCode::Cancelled, SKS_MSG("the ink lab was cancelled"));

    InkLabResult res;
    const Colorimeter cm;
    const Mixer mixer(device, substrate, cm);
    const Separator sep(mixer, device, SeparationOptions::preview());
    progress(0.02, SKS_MSG("the targets on the skin with the present inks"));
    std::vector<Separation> before;
    GamutSamplingOptions sampling; // the gamuts' sampling polls the cancel too
    sampling.cancel = o.run.cancelFlag();
    for (const Lab& t : targets) {
        if (cancelled()) return cancelledError;
        before.push_back(sep.separateReference(t, 4));
        res.maxBefore = std::max(res.maxBefore, before.back().deltaE00);
        res.meanBefore += before.back().deltaE00 / double(targets.size());
    }
    auto samples0 = sampleGamut(mixer, device, sampling);
    if (cancelled()) return cancelledError;
    auto g0 = std::make_shared<const GamutDescriptor>(GamutDescriptor::fromSamples(samples0.colours, mixer.substrateLab()));
    res.before = figuresOf(*g0);
    res.beforeGamut = g0;
    res.ink.id = o.inkId;
    res.ink.name = o.inkName;
    if (res.maxBefore <= o.nothingToGainDeltaE) {
        markNothingToGain(res, device, targets, before);
        progress(1, SKS_MSG("nothing to gain"));
        return res;
    }
    if (cancelled()) return cancelledError;

    // The fixed parts of the model.
    const int P = device.inkCount(), N = P + 1;
    std::array<double, kB> ks{}, ss{};
    std::vector<std::array<double, kB>> dk(static_cast<std::size_t>(P)), ds(static_cast<std::size_t>(P));
    for (int b = 0; b < kB; ++b) {
        ks[std::size_t(b)] = substrate.material.K[b], ss[std::size_t(b)] = substrate.material.S[b];
        for (int p = 0; p < P; ++p) {
            dk[std::size_t(p)][std::size_t(b)] = device.inks[std::size_t(p)].material.K[b] - substrate.material.K[b];
            ds[std::size_t(p)][std::size_t(b)] = device.inks[std::size_t(p)].material.S[b] - substrate.material.S[b];
        }
    }
    std::vector<double> upper(static_cast<std::size_t>(N));
    for (int p = 0; p < P; ++p) upper[std::size_t(p)] = device.maxConcentration(p);
    upper[std::size_t(P)] = o.maxConcentration;
    const double sMax = o.boundScatter ? o.scatterMax : 10.0;

    const auto starts = eq11Starts(device, sMax); // the best Eq. 11 cost wins
    struct Solution {
        std::array<double, kB> K{}, S{};
        std::vector<std::vector<double>> c;
        double cost = 1e300;
    } best;
    for (std::size_t s = 0; s < starts.size(); ++s) {
        if (cancelled()) return cancelledError;
        progress(0.05 + 0.8 * double(s) / double(starts.size()),
                 "fitting the new ink (Eq. 11), start " + std::to_string(s + 1) + " of " + std::to_string(starts.size()));
        Solution cur;
        cur.K = starts[s].first, cur.S = starts[s].second;
        cur.c.assign(targets.size(), std::vector<double>(std::size_t(N), 0.0));
        ceres::Problem problem;
        problem.AddParameterBlock(cur.K.data(), kB);
        problem.AddParameterBlock(cur.S.data(), kB);
        for (int b = 0; b < kB; ++b) {
            problem.SetParameterLowerBound(cur.K.data(), b, 0.0);
            problem.SetParameterUpperBound(cur.K.data(), b, 50.0);
            problem.SetParameterLowerBound(cur.S.data(), b, 1e-4); // K/S needs some scattering
            problem.SetParameterUpperBound(cur.S.data(), b, sMax);
        }
        for (std::size_t t = 0; t < targets.size(); ++t) {
            std::vector<double>& c = cur.c[t];
            for (int p = 0; p < P; ++p) c[std::size_t(p)] = before[t].concentrations[p];
            c[std::size_t(P)] = 0.1; // a little of the new ink, so that its spectra have a gradient
            double sum = 0;
            for (double v : c) sum += v;
            if (sum > 1)
                for (double& v : c) v /= sum;
            auto* cost = new ceres::DynamicAutoDiffCostFunction<TargetResidual, 8>(
                new TargetResidual{&ks, &ss, &dk, &ds, &cm.weights(), cm.white(), targets[t], P});
            cost->AddParameterBlock(kB);
            cost->AddParameterBlock(kB);
            cost->AddParameterBlock(N);
            cost->SetNumResiduals(3);
            problem.AddResidualBlock(cost, nullptr, cur.K.data(), cur.S.data(), c.data());
            auto* penalty = new ceres::DynamicAutoDiffCostFunction<SumPenalty, 8>(new SumPenalty{N});
            penalty->AddParameterBlock(N);
            penalty->SetNumResiduals(1);
            problem.AddResidualBlock(penalty, nullptr, c.data());
            for (int p = 0; p < N; ++p) {
                problem.SetParameterLowerBound(c.data(), p, 0.0);
                problem.SetParameterUpperBound(c.data(), p, upper[std::size_t(p)]);
            }
        }
        // Eq. 11's smoothness, per band (see the header): w Σ|x_{b-1} − 2x_b + x_{b+1}|. The data
        // term is ½Σ r² in Ceres; the regulariser is scaled to match Eq. 11's Σ r² + w_reg ||x''||_1.
        addBandSmoothness(problem, cur.K.data(), 0.5 * o.wReg);
        addBandSmoothness(problem, cur.S.data(), 0.5 * o.wReg);
        ceres::Solver::Summary summary;
        solveEq11(problem, o, summary);
        if (cancelled()) return cancelledError;
        cur.cost = 2 * summary.final_cost;
        if (cur.cost < best.cost) best = std::move(cur);
    }

    // The device with the new ink; every target separated again with all inks.
    progress(0.88, SKS_MSG("the gamut with the new ink"));
    addNewInk(res, device, substrate, o, targets.size(), best.K, best.S);
    res.cost = best.cost;
    const Mixer mixer5(res.device, substrate, cm);
    const Separator sep5(mixer5, res.device, SeparationOptions::preview());
    for (std::size_t t = 0; t < targets.size(); ++t) {
        Separation a = sep5.separateReference(targets[t], 4);
        // The fitted mixture is a start the reference solve may not find: keep the better.
        Concentrations c(N);
        for (int p = 0; p < N; ++p) c[p] = best.c[t][std::size_t(p)];
        const Lab fitted = mixer5.lab(c);
        if (const double d = deltaE2000(fitted, targets[t]); d < a.deltaE00) a.predicted = fitted, a.deltaE00 = d, a.concentrations = c;
        res.targets.push_back({targets[t], before[t].predicted, a.predicted, before[t].deltaE00, a.deltaE00, a.concentrations[P]});
        res.maxAfter = std::max(res.maxAfter, a.deltaE00);
        res.meanAfter += a.deltaE00 / double(targets.size());
    }
    if (cancelled()) return cancelledError;
    auto samples1 = sampleGamut(mixer5, res.device, sampling);
    if (cancelled()) return cancelledError;
    auto g1 = std::make_shared<const GamutDescriptor>(GamutDescriptor::fromSamples(samples1.colours, mixer5.substrateLab()));
    res.after = figuresOf(*g1);
    res.afterGamut = g1;
    if (o.boundScatter && *std::max_element(best.S.begin(), best.S.end()) > o.scatterMax - 1e-3)
        res.note = SKS_MSG("the scattering bound S ≤ %1 is reached: lifting it may help more", o.scatterMax);
    progress(1, SKS_MSG("done"));
    return res;
}

std::string inkSpectraToCgats(const Ink& ink) {
    std::string s = "CGATS.17\nORIGINATOR\t\"Skin-Screen Studio ink lab\"\nDESCRIPTOR\t\"K and S of the ink " +
                    ink.id + " (" + ink.name + "), Kubelka-Munk, per unit concentration\"\nNUMBER_OF_FIELDS\t" +
                    std::to_string(1 + kB) + "\nBEGIN_DATA_FORMAT\nSAMPLE_ID";
    for (int b = 0; b < kB; ++b) s += "\tSPECTRAL_" + std::to_string(int(SpectralGrid::wavelengthNm(b)));
    s += "\nEND_DATA_FORMAT\nNUMBER_OF_SETS\t2\nBEGIN_DATA\n";
    for (int which = 0; which < 2; ++which) {
        s += which ? "S" : "K";
        for (int b = 0; b < kB; ++b) s += "\t" + formatShortest(which ? ink.material.S[b] : ink.material.K[b]);
        s += "\n";
    }
    return s + "END_DATA\n";
}

} // namespace skinscreen
