#include <skinscreen/calibration/fit.h>

#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/km/mixing.h>

#include "ceressupport.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <sstream>

namespace skinscreen {
namespace {

using namespace calibration_detail;


// Eq. 4's data term for one patch and one band. Parameter blocks: K_s, S_s (1 each), then per
// ink printed in the patch K_p, S_p (1 each) and the ink's level increments δ_p (levels), where
// c_{p,l} = Σ_{j<l} δ_{p,j} ≥ 0 keeps the concentrations monotone in the level (Eq. 4's
// c_{p,l'} ≤ c_{p,l} for l' > l, liftoff falling as the level rises).
struct PatchBand {
    std::vector<int> levels; // per printed ink
    double measured, weight;
    template <typename T> bool operator()(T const* const* p, T* r) const {
        T K(0), S(0), sum(0);
        for (std::size_t i = 0; i < levels.size(); ++i) {
            T c(0);
            for (int j = 0; j < levels[i]; ++j)
                c += p[4 + 3 * i][j];
            K += c * p[2 + 3 * i][0];
            S += c * p[3 + 3 * i][0];
            sum += c;
        }
        const T cs = T(1.0) - sum;
        K += cs * p[0][0];
        S += cs * p[1][0];
        r[0] = (kmReflectance(K, S) - T(measured)) * T(weight);
        return true;
    }
};

// Σ c ≤ 1 for a patch (the substrate's share stays ≥ 0), as a one-sided penalty.
struct SumPenalty {
    std::vector<int> levels;
    template <typename T> bool operator()(T const* const* p, T* r) const {
        T sum(0);
        for (std::size_t i = 0; i < levels.size(); ++i)
            for (int j = 0; j < levels[i]; ++j)
                sum += p[i][j];
        r[0] = sum > T(1.0) ? T(100.0) * (sum - T(1.0)) : T(0.0);
        return true;
    }
};

bool cancelled(const CalibrationOptions& o) { return o.run.cancelled(); }

Error cancelledError() { return makeError(ErrorCode::Cancelled, SKS_MSG("calibration cancelled; nothing was changed")); }

ceres::Solver::Options solverOptions(const CalibrationOptions& o) {
    ceres::Solver::Options s;
    s.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    s.max_num_iterations = o.maxIterations;
    s.num_threads = std::max(1, o.threads);
    s.function_tolerance = 1e-10;
    s.gradient_tolerance = 1e-14;
    s.parameter_tolerance = 1e-10;
    s.logging_type = ceres::SILENT;
    s.minimizer_progress_to_stdout = false;
    return s;
}

// Solves with the options' limits and its cancel flag polled every iteration; false if cancelled.
bool solveCancellable(ceres::Problem& problem, const CalibrationOptions& o, ceres::Solver::Summary& summary) {
    ceres::Solver::Options so = solverOptions(o);
    CancelCallback cb(o.run.cancelFlag());
    so.callbacks.push_back(&cb);
    ceres::Solve(so, &problem, &summary);
    return !cancelled(o);
}

Lab labOf(const Spectrum& R) {
    static const Colorimeter cm;
    return cm.lab(R);
}

// The strongest lone patch of an ink (and -1 if none).
int strongestLone(const CalibrationTarget& t, int ink) {
    int best = -1, bestLevel = 0;
    for (std::size_t i = 0; i < t.patches.size(); ++i) {
        const auto& lv = t.patches[i].levels;
        int others = 0;
        for (int p = 0; p < t.inkCount(); ++p)
            if (p != ink && lv[static_cast<std::size_t>(p)]) ++others;
        if (!others && lv[static_cast<std::size_t>(ink)] > bestLevel) {
            best = static_cast<int>(i);
            bestLevel = lv[static_cast<std::size_t>(ink)];
        }
    }
    return best;
}

int barePatch(const CalibrationTarget& t) {
    for (std::size_t i = 0; i < t.patches.size(); ++i) {
        const auto& lv = t.patches[i].levels;
        if (std::all_of(lv.begin(), lv.end(), [](int l) { return l == 0; }))
            return static_cast<int>(i);
    }
    return -1;
}

// Eq. 4 cannot see the concentration scale of an ink: on the one substrate it is fitted on,
// c' = a c with K' = K_s + (K − K_s)/a and S' = S_s + (S − S_s)/a predicts every patch exactly
// as before (K_mix = K_s + Σ c_p (K_p − K_s) is linear in c_p (K_p − K_s)). Only the bounds
// limit a, and on other substrates (skins) the choice matters. We fix it the way the method's
// scattering bound suggests: the largest a that keeps every constraint, which brings the ink's
// S up to the bound (inkjet inks scatter as much as the bound allows, and no more).
void canonicaliseInkScale(PrimariesFit& fit, const CalibrationTarget& t, const CalibrationOptions& o) {
    const Material& sub = fit.device.base.material;
    for (int p = 0; p < fit.device.inkCount(); ++p) {
        Material& m = fit.device.inks[static_cast<std::size_t>(p)].material;
        auto& levels = fit.levelConcentrations[static_cast<std::size_t>(p)];
        auto feasible = [&](double a) {
            double mean = 0;
            for (int b = 0; b < kB; ++b) {
                const double K = sub.K[b] + (m.K[b] - sub.K[b]) / a, S = sub.S[b] + (m.S[b] - sub.S[b]) / a;
                if (K < 0 || S < 1e-4)
                    return false;
                mean += S / kB;
            }
            if (mean > o.inkScatterMax + 1e-9)
                return false;
            for (const TargetPatch& patch : t.patches) {
                double sum = 0;
                for (int k = 0; k < t.inkCount(); ++k) {
                    const int l = patch.levels[static_cast<std::size_t>(k)];
                    if (l)
                        sum += fit.levelConcentrations[static_cast<std::size_t>(k)][static_cast<std::size_t>(l - 1)] *
                               (k == p ? a : 1.0);
                }
                if (sum > 1.0 + 1e-9)
                    return false;
            }
            return true;
        };
        if (!feasible(1.0))
            continue;
        double lo = 1.0, hi = 1.0;
        while (hi < 8 && feasible(hi * 1.05)) hi *= 1.05; // grow while feasible
        hi *= 1.05;
        lo = hi / 1.05;
        if (hi >= 8 * 1.05) continue; // unbounded: leave as fitted
        for (int i = 0; i < 40; ++i) {
            const double mid = 0.5 * (lo + hi);
            (feasible(mid) ? lo : hi) = mid;
        }
        const double a = lo;
        for (int b = 0; b < kB; ++b) {
            m.K[b] = sub.K[b] + (m.K[b] - sub.K[b]) / a;
            m.S[b] = std::min(o.inkScatterMax, sub.S[b] + (m.S[b] - sub.S[b]) / a);
        }
        for (double& c : levels)
            c *= a;
    }
}

} // namespace

ErrorStats ErrorStats::of(const std::vector<PatchError>& errors) {
    ErrorStats s;
    s.count = errors.size();
    if (errors.empty())
        return s;
    for (const PatchError& e : errors) {
        s.mean += e.deltaE00 / static_cast<double>(errors.size());
        s.max = std::max(s.max, e.deltaE00);
    }
    for (const PatchError& e : errors)
        s.std += (e.deltaE00 - s.mean) * (e.deltaE00 - s.mean);
    s.std = errors.size() > 1 ? std::sqrt(s.std / static_cast<double>(errors.size() - 1)) : 0.0;
    return s;
}

Result<MatchedMeasurements> matchMeasurements(const CalibrationTarget& target,
                                              const SpectralMeasurements& m, const std::string& source) {
    MatchedMeasurements out;
    out.target = &target;
    std::map<std::string, const SpectralSample*> byId;
    for (const SpectralSample& s : m.samples) {
        if (!target.find(s.id))
            return makeError(ErrorCode::ParseError, SKS_MSG("%1:%2: SAMPLE_ID '%3' is not a patch of the %4 target; is this the measurement of another target?", source, s.line, s.id, toString(target.kind)));
        byId[s.id] = &s;
    }
    std::vector<std::string> missing;
    for (const TargetPatch& p : target.patches) {
        auto it = byId.find(p.id);
        if (it == byId.end()) {
            missing.push_back(p.id);
            continue;
        }
        out.reflectance.push_back(it->second->reflectance);
    }
    if (!missing.empty()) {
        std::string list;
        for (std::size_t i = 0; i < missing.size() && i < 8; ++i)
            list += (i ? ", " : "") + missing[i];
        if (missing.size() > 8)
            list += ", …";
        return makeError(ErrorCode::ParseError, SKS_MSG("%1: %2 patch(es) of the %3 target are not measured (%4); measure every patch, then import again", source, missing.size(), toString(target.kind), list));
    }
    return out;
}

std::vector<PatchError> evaluatePrimaries(const PrimariesFit& fit, const MatchedMeasurements& mm,
                                          const std::vector<std::size_t>& patches) {
    const Mixer mixer(fit.device, fit.device.base, Colorimeter());
    const CalibrationTarget& t = *mm.target;
    std::vector<PatchError> out;
    for (std::size_t i : patches) {
        const TargetPatch& p = t.patches[i];
        Concentrations c = Concentrations::Zero(t.inkCount());
        for (int k = 0; k < t.inkCount(); ++k) {
            const int l = p.levels[static_cast<std::size_t>(k)];
            if (l)
                c(k) = fit.levelConcentrations[static_cast<std::size_t>(k)][static_cast<std::size_t>(l - 1)];
        }
        if (c.sum() > 1)
            c /= c.sum();
        PatchError e{p.id, p.label, labOf(mm.reflectance[i]), mixer.lab(c), 0};
        e.deltaE00 = deltaE2000(e.measured, e.predicted);
        out.push_back(e);
    }
    return out;
}

// Eq. 4's problem over the used patches: each patch's reflectance per band (KM of its inks'
// level concentrations, the substrate the rest), a penalty on levels summing above 1, the
// smoothness regulariser over wavelength (w_reg / |P|) and the bounds (K ≥ 0, ink S within the
// method's limit, the substrate's S the fixed KM gauge, level increments within 0–1).
void addPrimariesResiduals(ceres::Problem& problem, const CalibrationTarget& t, const MatchedMeasurements& mm,
                           const std::vector<std::size_t>& use, const CalibrationOptions& o, std::vector<double>& K,
                           std::vector<double>& S, std::vector<double>& delta) {
    const int n = t.inkCount(), levels = static_cast<int>(t.coverage.size());
    const double weight = std::sqrt(2.0 * kDl / static_cast<double>(use.size()));
    for (std::size_t i : use) {
        const TargetPatch& patch = t.patches[i];
        std::vector<int> printed;
        for (int p = 0; p < n; ++p)
            if (patch.levels[static_cast<std::size_t>(p)]) printed.push_back(p);
        for (int b = 0; b < kB; ++b) {
            auto* f = new PatchBand;
            f->measured = mm.reflectance[i][b];
            f->weight = weight;
            auto* cost = new ceres::DynamicAutoDiffCostFunction<PatchBand, 8>(f);
            std::vector<double*> blocks{&K[static_cast<std::size_t>(b)], &S[static_cast<std::size_t>(b)]};
            cost->AddParameterBlock(1);
            cost->AddParameterBlock(1);
            for (int p : printed) {
                f->levels.push_back(patch.levels[static_cast<std::size_t>(p)]);
                blocks.push_back(&K[static_cast<std::size_t>((p + 1) * kB + b)]);
                blocks.push_back(&S[static_cast<std::size_t>((p + 1) * kB + b)]);
                blocks.push_back(&delta[static_cast<std::size_t>(p * levels)]);
                cost->AddParameterBlock(1);
                cost->AddParameterBlock(1);
                cost->AddParameterBlock(levels);
            }
            cost->SetNumResiduals(1);
            problem.AddResidualBlock(cost, nullptr, blocks);
        }
        if (printed.size() > 1) {
            auto* f = new SumPenalty;
            auto* cost = new ceres::DynamicAutoDiffCostFunction<SumPenalty, 8>(f);
            std::vector<double*> blocks;
            for (int p : printed) {
                f->levels.push_back(patch.levels[static_cast<std::size_t>(p)]);
                blocks.push_back(&delta[static_cast<std::size_t>(p * levels)]);
                cost->AddParameterBlock(levels);
            }
            cost->SetNumResiduals(1);
            problem.AddResidualBlock(cost, nullptr, blocks);
        }
    }
    const double w = o.wReg / (n + 1); // w_reg / |P|
    for (int m = 0; m <= n; ++m) {
        addSmoothness(problem, &K[static_cast<std::size_t>(m * kB)], w);
        addSmoothness(problem, &S[static_cast<std::size_t>(m * kB)], w);
    }
    for (int m = 0; m <= n; ++m)
        for (int b = 0; b < kB; ++b) {
            double* k = &K[static_cast<std::size_t>(m * kB + b)];
            double* sc = &S[static_cast<std::size_t>(m * kB + b)];
            if (!problem.HasParameterBlock(k))
                continue; // an ink no used patch prints (cannot happen: strongest are kept)
            problem.SetParameterLowerBound(k, 0, 0.0);
            problem.SetParameterLowerBound(sc, 0, 1e-4);
            if (m > 0)
                problem.SetParameterUpperBound(sc, 0, o.inkScatterMax);
            else
                problem.SetParameterBlockConstant(sc); // the KM scale, per band
        }
    for (int p = 0; p < n; ++p)
        for (int l = 0; l < levels; ++l) {
            double* d = &delta[static_cast<std::size_t>(p * levels)];
            if (!problem.HasParameterBlock(d))
                break;
            problem.SetParameterLowerBound(d, l, 0.0);
            problem.SetParameterUpperBound(d, l, 1.0);
        }
}

Result<PrimariesFit> fitPrimaries(const MatchedMeasurements& mm, const Device& prior,
                                  const CalibrationOptions& o, const std::vector<std::size_t>& useIn) {
    if (!mm.target || mm.target->kind != TargetKind::Primaries)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("Eq. 4 needs measurements of the primaries target"));
    const CalibrationTarget& t = *mm.target;
    const int n = t.inkCount();
    if (n != prior.inkCount())
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the target has %1 inks but the prior device %2", n, prior.inkCount()));
    std::vector<std::size_t> use = useIn;
    if (use.empty()) {
        use.resize(t.patches.size());
        std::iota(use.begin(), use.end(), 0);
    }
    const int levels = static_cast<int>(t.coverage.size());
    const int bare = barePatch(t);
    if (bare < 0 || std::find(use.begin(), use.end(), static_cast<std::size_t>(bare)) == use.end())
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("Eq. 4 needs the bare substrate patch"));
    std::vector<int> strongest(static_cast<std::size_t>(n));
    for (int p = 0; p < n; ++p) {
        strongest[static_cast<std::size_t>(p)] = strongestLone(t, p);
        if (strongest[static_cast<std::size_t>(p)] < 0)
            return makeError(ErrorCode::InvalidArgument, SKS_MSG("Eq. 4 needs every ink alone at its strongest level"));
    }
    // 10 unknowns per wavelength plus one per ink level (method §3): fewer patches cannot fit.
    if (use.size() < static_cast<std::size_t>(2 * (n + 1) + 1))
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("too few patches for Eq. 4: %1", use.size()));

    const Spectrum& Rbare = mm.reflectance[static_cast<std::size_t>(bare)];
    const double cStarts[] = {0.5, 0.35, 0.7, 0.25, 0.6, 0.45};
    const double sStarts[] = {0.05, 0.08, 0.03, 0.06, 0.02, 0.09};
    const int starts = std::clamp(o.starts, 1, 6);

    PrimariesFit best;
    bool have = false;
    ceres::Solver::Summary bestSummary;
    for (int s = 0; s < starts; ++s) {
        if (cancelled(o))
            return cancelledError();
        o.run.report(double(s) / starts, SKS_MSG("Eq. 4 fit, start %1 of %2", s + 1, starts));
        // Initial guess: the substrate from the bare patch (S at the gauge, K from Eq. 3
        // inverted), each ink from its strongest lone patch at an assumed concentration.
        std::vector<double> K(static_cast<std::size_t>((n + 1) * kB)), S(K.size()), delta(static_cast<std::size_t>(n * levels));
        const double cs = cStarts[s], si = std::min(sStarts[s], o.inkScatterMax);
        for (int b = 0; b < kB; ++b) {
            const double R = std::clamp(Rbare[b], 1e-4, 0.9999);
            S[static_cast<std::size_t>(b)] = o.substrateScatter;
            K[static_cast<std::size_t>(b)] = o.substrateScatter * (1 - R) * (1 - R) / (2 * R);
        }
        for (int p = 0; p < n; ++p) {
            const Spectrum& R = mm.reflectance[static_cast<std::size_t>(strongest[static_cast<std::size_t>(p)])];
            for (int b = 0; b < kB; ++b) {
                const double r = std::clamp(R[b], 1e-4, 0.9999);
                const double alpha = (1 - r) * (1 - r) / (2 * r);
                const double sMix = cs * si + (1 - cs) * S[static_cast<std::size_t>(b)];
                const std::size_t k = static_cast<std::size_t>((p + 1) * kB + b);
                S[k] = si;
                K[k] = std::max(1e-3, (alpha * sMix - (1 - cs) * K[static_cast<std::size_t>(b)]) / cs);
            }
            for (int l = 0; l < levels; ++l)
                delta[static_cast<std::size_t>(p * levels + l)] = cs * t.coverage[static_cast<std::size_t>(l)] -
                                                                 (l ? cs * t.coverage[static_cast<std::size_t>(l - 1)] : 0.0);
        }

        ceres::Problem problem;
        addPrimariesResiduals(problem, t, mm, use, o, K, S, delta);
        ceres::Solver::Summary summary;
        if (!solveCancellable(problem, o, summary))
            return cancelledError();
        if (have && summary.final_cost >= best.cost)
            continue;
        have = true;
        bestSummary = summary;
        best.cost = summary.final_cost;
        best.iterations = static_cast<int>(summary.iterations.size());
        best.bestStart = s;
        best.device = prior;
        best.device.base.material.K = Spectrum(std::array<double, kB>{});
        for (int b = 0; b < kB; ++b) {
            best.device.base.material.K[b] = K[static_cast<std::size_t>(b)];
            best.device.base.material.S[b] = S[static_cast<std::size_t>(b)];
        }
        for (int p = 0; p < n; ++p) {
            Ink& ink = best.device.inks[static_cast<std::size_t>(p)];
            for (int b = 0; b < kB; ++b) {
                ink.material.K[b] = K[static_cast<std::size_t>((p + 1) * kB + b)];
                ink.material.S[b] = S[static_cast<std::size_t>((p + 1) * kB + b)];
            }
        }
        best.levelConcentrations.assign(static_cast<std::size_t>(n), {});
        for (int p = 0; p < n; ++p) {
            double c = 0;
            for (int l = 0; l < levels; ++l) {
                c += delta[static_cast<std::size_t>(p * levels + l)];
                best.levelConcentrations[static_cast<std::size_t>(p)].push_back(c);
            }
        }
    }
    if (bestSummary.termination_type != ceres::CONVERGENCE) {
        return makeError(ErrorCode::NotConverged,
                         SKS_MSG("the ink fit (Eq. 4) did not converge within %1 iterations from any of %2 starts (%3); the current "
                                 "device is unchanged. Check that the measurements belong to this target and its liftoffs, or allow "
                                 "more iterations",
                                 o.maxIterations, starts, bestSummary.message));
    }
    canonicaliseInkScale(best, t, o);
    best.training = evaluatePrimaries(best, mm, use);
    o.run.report(1.0, SKS_MSG("Eq. 4 fit done"));
    return best;
}

Result<CrossValidation> crossValidatePrimaries(const MatchedMeasurements& mm, const Device& prior, int folds,
                                               const CalibrationOptions& o) {
    if (!mm.target)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("no target"));
    const CalibrationTarget& t = *mm.target;
    if (folds < 2)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("cross-validation needs at least 2 folds"));
    std::set<std::size_t> kept;
    if (const int b = barePatch(t); b >= 0)
        kept.insert(static_cast<std::size_t>(b));
    for (int p = 0; p < t.inkCount(); ++p)
        if (const int s = strongestLone(t, p); s >= 0)
            kept.insert(static_cast<std::size_t>(s));
    std::vector<std::size_t> rest;
    for (std::size_t i = 0; i < t.patches.size(); ++i)
        if (!kept.count(i)) rest.push_back(i);
    if (rest.size() < static_cast<std::size_t>(folds))
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("fewer patches than folds"));
    std::mt19937 rng(20230801u); // fixed: the same folds every run
    std::shuffle(rest.begin(), rest.end(), rng);
    CrossValidation cv;
    cv.folds = folds;
    for (int f = 0; f < folds; ++f) {
        std::vector<std::size_t> train(kept.begin(), kept.end()), test;
        for (std::size_t k = 0; k < rest.size(); ++k)
            (static_cast<int>(k % folds) == f ? test : train).push_back(rest[k]);
        std::sort(train.begin(), train.end());
        std::sort(test.begin(), test.end());
        CalibrationOptions fo = o;
        fo.run = o.run.part(double(f) / folds, double(f + 1) / folds, [f, folds](const Message& what) {
            return SKS_MSG("cross-validation fold %1 of %2: %3", f + 1, folds, what);
        });
        auto fit = fitPrimaries(mm, prior, fo, train);
        if (!fit)
            return fit.error();
        auto e = evaluatePrimaries(*fit, mm, test);
        cv.heldOut.insert(cv.heldOut.end(), e.begin(), e.end());
    }
    cv.stats = ErrorStats::of(cv.heldOut);
    return cv;
}

std::optional<LiftoffModel> fitLiftoffModel(const std::vector<double>& lIn, const std::vector<double>& cIn,
                                            double minLiftoffMm, int* saturatedPoints) {
    const std::size_t n = std::min(lIn.size(), cIn.size());
    if (n < 3)
        return std::nullopt;
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return lIn[a] < lIn[b]; });
    std::vector<double> l, c;
    for (std::size_t i : order) {
        l.push_back(lIn[i]);
        c.push_back(cIn[i]);
    }
    std::optional<LiftoffModel> best;
    double bestScore = 1e300;
    for (std::size_t k = 0; k + 2 <= n; ++k) { // k points on the plateau
        double sl = 0, sc = 0, sll = 0, slc = 0;
        const double m = static_cast<double>(n - k);
        for (std::size_t i = k; i < n; ++i) {
            sl += l[i]; sc += c[i]; sll += l[i] * l[i]; slc += l[i] * c[i];
        }
        const double den = m * sll - sl * sl;
        if (std::abs(den) < 1e-12)
            continue;
        const double b = (m * slc - sl * sc) / den, a = (sc - b * sl) / m;
        if (!(b < 0))
            continue;
        double cmax = a + b * minLiftoffMm;
        if (k > 0) {
            cmax = 0;
            for (std::size_t i = 0; i < k; ++i) cmax += c[i] / static_cast<double>(k);
        }
        cmax = std::min(cmax, 1.0);
        if (!(cmax > 0))
            continue;
        const LiftoffModel model{a, b, cmax};
        double sse = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const double d = model.concentration(l[i]) - c[i];
            sse += d * d;
        }
        // Akaike's criterion: a plateau is one more parameter and must earn its place.
        const double score = static_cast<double>(n) * std::log(sse / static_cast<double>(n) + 1e-14) + 2.0 * (k ? 3 : 2);
        if (score < bestScore) {
            bestScore = score;
            best = model;
            if (saturatedPoints)
                *saturatedPoints = static_cast<int>(k);
        }
    }
    return best;
}

namespace {

// Eq. 5's residual: one band of a single-ink patch, K and S known.
struct RampBand {
    double Ki, Si, Ks, Ss, measured;
    template <typename T> bool operator()(const T* c, T* r) const {
        const T K = c[0] * T(Ki) + (T(1.0) - c[0]) * T(Ks);
        const T S = c[0] * T(Si) + (T(1.0) - c[0]) * T(Ss);
        r[0] = kmReflectance(K, S) - T(measured);
        return true;
    }
};

} // namespace

Result<RampsFit> fitRamps(const MatchedMeasurements& mm, const Device& device, const CalibrationOptions& o) {
    if (!mm.target || mm.target->kind != TargetKind::Ramps)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("Eq. 5 needs measurements of the ramps target"));
    const CalibrationTarget& t = *mm.target;
    if (t.inkCount() != device.inkCount())
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the ramps target and the device have different inks"));
    RampsFit out;
    out.inks.resize(static_cast<std::size_t>(t.inkCount()));
    const Material& sub = device.base.material;
    std::vector<int> inkOf(t.patches.size(), -1);
    for (std::size_t i = 0; i < t.patches.size(); ++i) {
        if (cancelled(o))
            return cancelledError();
        const TargetPatch& p = t.patches[i];
        int ink = -1;
        for (int k = 0; k < t.inkCount(); ++k)
            if (p.liftoffsMm[static_cast<std::size_t>(k)]) ink = k;
        if (ink < 0)
            continue;
        inkOf[i] = ink;
        const Material& m = device.inks[static_cast<std::size_t>(ink)].material;
        const Spectrum& R = mm.reflectance[i];
        // A coarse scan first (Eq. 5 is one-dimensional but need not be convex), then Ceres.
        double c = 0, bestSse = 1e300;
        for (int g = 0; g <= 100; ++g) {
            const double x = g / 100.0;
            double sse = 0;
            for (int b = 0; b < kB; ++b) {
                const double d = kmReflectance(x * m.K[b] + (1 - x) * sub.K[b], x * m.S[b] + (1 - x) * sub.S[b]) - R[b];
                sse += d * d;
            }
            if (sse < bestSse) { bestSse = sse; c = x; }
        }
        ceres::Problem problem;
        for (int b = 0; b < kB; ++b)
            problem.AddResidualBlock(new ceres::AutoDiffCostFunction<RampBand, 1, 1>(
                                         new RampBand{m.K[b], m.S[b], sub.K[b], sub.S[b], R[b]}),
                                     nullptr, &c);
        problem.SetParameterLowerBound(&c, 0, 0.0);
        problem.SetParameterUpperBound(&c, 0, 1.0);
        ceres::Solver::Options so = solverOptions(o);
        so.linear_solver_type = ceres::DENSE_QR;
        ceres::Solver::Summary summary;
        ceres::Solve(so, &problem, &summary);
        InkRamp& r = out.inks[static_cast<std::size_t>(ink)];
        r.ink = t.inkIds[static_cast<std::size_t>(ink)];
        r.liftoffMm.push_back(*p.liftoffsMm[static_cast<std::size_t>(ink)]);
        r.concentration.push_back(c);
        o.run.report(double(i + 1) / t.patches.size(), SKS_MSG("Eq. 5: concentration per ramp patch"));
    }
    Device fitted = device;
    for (std::size_t k = 0; k < out.inks.size(); ++k) {
        InkRamp& r = out.inks[k];
        auto model = fitLiftoffModel(r.liftoffMm, r.concentration, device.limits.minMm, &r.saturatedPoints);
        if (!model)
            return makeError(ErrorCode::NotConverged, SKS_MSG("the liftoff model of ink %1 could not be fitted: its ramp must show less ink at larger liftoffs over at least three patches; the device is unchanged", t.inkIds[k]));
        r.model = *model;
        fitted.inks[k].liftoff = *model;
    }
    const Mixer mixer(fitted, fitted.base, Colorimeter());
    for (std::size_t i = 0; i < t.patches.size(); ++i) {
        if (inkOf[i] < 0)
            continue;
        Concentrations c = Concentrations::Zero(t.inkCount());
        c(inkOf[i]) = fitted.inks[static_cast<std::size_t>(inkOf[i])].liftoff.concentration(
            *t.patches[i].liftoffsMm[static_cast<std::size_t>(inkOf[i])]);
        PatchError e{t.patches[i].id, t.patches[i].label, labOf(mm.reflectance[i]), mixer.lab(c), 0};
        e.deltaE00 = deltaE2000(e.measured, e.predicted);
        out.errors.push_back(e);
    }
    return out;
}

namespace {

// Eq. 6's data term: one band of a skin patch. Blocks: K_s, S_s, and (ink patches) c.
struct SkinBand {
    bool inked;
    double Ki, Si, measured, weight;
    template <typename T> bool operator()(T const* const* p, T* r) const {
        T K = p[0][0], S = p[1][0];
        if (inked) {
            const T c = p[2][0];
            K = c * T(Ki) + (T(1.0) - c) * K;
            S = c * T(Si) + (T(1.0) - c) * S;
        }
        r[0] = (kmReflectance(K, S) - T(measured)) * T(weight);
        return true;
    }
};

} // namespace

Result<SkinFit> fitSkin(const MatchedMeasurements& mm, const Device& device, const std::string& id,
                        const std::string& name, const CalibrationOptions& o) {
    if (!mm.target || mm.target->kind != TargetKind::Skin)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("Eq. 6 needs measurements of the skin target"));
    const CalibrationTarget& t = *mm.target;
    const int n = t.inkCount();
    if (n != device.inkCount())
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the skin target and the device have different inks"));
    const int bare = barePatch(t);
    if (bare < 0)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the skin target has no bare patch"));
    double baseS = 0;
    for (int b = 0; b < kB; ++b) baseS += device.base.material.S[b] / kB;
    const double sMax = std::max(o.inkScatterMax, o.skinScatterFactor * baseS);
    std::vector<int> inkOf(t.patches.size(), -1);
    for (std::size_t i = 0; i < t.patches.size(); ++i)
        for (int k = 0; k < n; ++k)
            if (t.patches[i].levels[static_cast<std::size_t>(k)]) inkOf[i] = k;

    SkinFit best;
    double bestCost = 1e300;
    ceres::Solver::Summary bestSummary;
    const double scales[] = {1.0, 0.6, 1.4};
    for (int s = 0; s < 3; ++s) {
        if (cancelled(o))
            return cancelledError();
        std::vector<double> K(kB), S(kB), c(static_cast<std::size_t>(n));
        const Spectrum& Rb = mm.reflectance[static_cast<std::size_t>(bare)];
        for (int b = 0; b < kB; ++b) {
            const double R = std::clamp(Rb[b], 1e-4, 0.9999);
            S[static_cast<std::size_t>(b)] = std::min(sMax, device.base.material.S[b]);
            K[static_cast<std::size_t>(b)] = S[static_cast<std::size_t>(b)] * (1 - R) * (1 - R) / (2 * R);
        }
        for (int k = 0; k < n; ++k)
            c[static_cast<std::size_t>(k)] = std::clamp(scales[s] * device.maxConcentration(k), 0.01, 0.99);
        ceres::Problem problem;
        const double weight = std::sqrt(2.0 * kDl / static_cast<double>(t.patches.size()));
        for (std::size_t i = 0; i < t.patches.size(); ++i)
            for (int b = 0; b < kB; ++b) {
                const bool inked = inkOf[i] >= 0;
                const Material* m = inked ? &device.inks[static_cast<std::size_t>(inkOf[i])].material : nullptr;
                auto* cost = new ceres::DynamicAutoDiffCostFunction<SkinBand, 4>(
                    new SkinBand{inked, m ? m->K[b] : 0.0, m ? m->S[b] : 0.0, mm.reflectance[i][b], weight});
                std::vector<double*> blocks{&K[static_cast<std::size_t>(b)], &S[static_cast<std::size_t>(b)]};
                cost->AddParameterBlock(1);
                cost->AddParameterBlock(1);
                if (inked) {
                    blocks.push_back(&c[static_cast<std::size_t>(inkOf[i])]);
                    cost->AddParameterBlock(1);
                }
                cost->SetNumResiduals(1);
                problem.AddResidualBlock(cost, nullptr, blocks);
            }
        addSmoothness(problem, K.data(), o.wReg);
        addSmoothness(problem, S.data(), o.wReg);
        for (int b = 0; b < kB; ++b) {
            problem.SetParameterLowerBound(&K[static_cast<std::size_t>(b)], 0, 0.0);
            problem.SetParameterLowerBound(&S[static_cast<std::size_t>(b)], 0, 1e-4);
            problem.SetParameterUpperBound(&S[static_cast<std::size_t>(b)], 0, sMax);
        }
        for (int k = 0; k < n; ++k)
            if (problem.HasParameterBlock(&c[static_cast<std::size_t>(k)])) {
                problem.SetParameterLowerBound(&c[static_cast<std::size_t>(k)], 0, 0.0);
                problem.SetParameterUpperBound(&c[static_cast<std::size_t>(k)], 0, 1.0);
            }
        ceres::Solver::Summary summary;
        if (!solveCancellable(problem, o, summary))
            return cancelledError();
        if (summary.final_cost >= bestCost)
            continue;
        bestCost = summary.final_cost;
        bestSummary = summary;
        best.substrate.id = id;
        best.substrate.name = name;
        for (int b = 0; b < kB; ++b) {
            best.substrate.material.K[b] = K[static_cast<std::size_t>(b)];
            best.substrate.material.S[b] = S[static_cast<std::size_t>(b)];
        }
        best.concentrations = c;
    }
    if (bestSummary.termination_type != ceres::CONVERGENCE)
        return makeError(ErrorCode::NotConverged, SKS_MSG("the skin fit (Eq. 6) did not converge (%1); the library is unchanged", bestSummary.message));
    const Mixer mixer(device, best.substrate, Colorimeter());
    for (std::size_t i = 0; i < t.patches.size(); ++i) {
        Concentrations c = Concentrations::Zero(n);
        if (inkOf[i] >= 0)
            c(inkOf[i]) = best.concentrations[static_cast<std::size_t>(inkOf[i])];
        PatchError e{t.patches[i].id, t.patches[i].label, labOf(mm.reflectance[i]), mixer.lab(c), 0};
        e.deltaE00 = deltaE2000(e.measured, e.predicted);
        best.errors.push_back(e);
    }
    best.stats = ErrorStats::of(best.errors);
    std::ostringstream prov;
    prov.precision(3);
    prov << "Fitted by Skin-Screen Studio (method Eq. 6) from " << t.patches.size()
         << " measured patches with the inks of '" << device.name << "' held fixed; reproduces them to mean "
         << best.stats.mean << ", max " << best.stats.max << " dE00 (D65, 2 deg).";
    best.substrate.provenance = prov.str();
    return best;
}

Result<DeviceCalibration> calibrateDevice(const MatchedMeasurements& primaries, const MatchedMeasurements* ramps,
                                          const Device& prior, int folds, const CalibrationOptions& o) {
    DeviceCalibration out;
    const double cvShare = folds >= 2 ? 0.7 : 0.0, fullShare = (ramps ? 0.95 : 1.0) - cvShare;
    auto stage = [&](double from, double span) {
        CalibrationOptions so = o;
        so.run = o.run.part(from, from + span);
        return so;
    };
    if (folds >= 2) {
        auto cv = crossValidatePrimaries(primaries, prior, folds, stage(0, cvShare));
        if (!cv)
            return cv.error();
        out.crossValidation = *cv;
    }
    auto fit = fitPrimaries(primaries, prior, stage(cvShare, fullShare));
    if (!fit)
        return fit.error();
    out.primaries = *fit;
    out.device = fit->device;
    const CalibrationTarget& t = *primaries.target;
    if (ramps) {
        auto r = fitRamps(*ramps, out.device, stage(0.95, 0.05));
        if (!r)
            return r.error();
        for (std::size_t k = 0; k < r->inks.size(); ++k)
            out.device.inks[k].liftoff = r->inks[k].model;
        out.ramps = *r;
    } else {
        for (int k = 0; k < t.inkCount(); ++k) {
            auto m = fitLiftoffModel(t.levelLiftoffsMm[static_cast<std::size_t>(k)],
                                     fit->levelConcentrations[static_cast<std::size_t>(k)], prior.limits.minMm);
            if (!m)
                return makeError(ErrorCode::NotConverged, SKS_MSG("ink %1: the level concentrations do not fall with liftoff, so no liftoff model fits; measure the ramps target too", t.inkIds[static_cast<std::size_t>(k)]));
            out.device.inks[static_cast<std::size_t>(k)].liftoff = *m;
        }
    }
    std::ostringstream prov;
    prov.precision(3);
    prov << "Calibrated by Skin-Screen Studio: inks and base sheet from " << t.patches.size()
         << " primaries patches (method Eq. 4, w_reg " << o.wReg << ")";
    if (out.ramps)
        prov << ", liftoff models from " << ramps->target->patches.size() << " ramp patches (Eq. 5)";
    else
        prov << ", liftoff models through the four coverage levels";
    if (out.crossValidation)
        prov << "; " << out.crossValidation->folds << "-fold cross-validation mean "
             << out.crossValidation->stats.mean << ", std " << out.crossValidation->stats.std << ", max "
             << out.crossValidation->stats.max << " dE00 (D65, 2 deg)";
    out.device.provenance = prov.str() + ".";
    out.device.base.provenance = "Fitted with the inks (method Eq. 4); S's mean held at " +
                                 std::to_string(o.substrateScatter) + " to fix the KM scale.";
    if (Status s = out.device.validate(); !s)
        return makeError(ErrorCode::NotConverged, SKS_MSG("the fitted device is not usable: %1", s.error()));
    o.run.report(1.0, SKS_MSG("calibration done"));
    return out;
}

Result<DeviceCalibration> calibrateDeviceFromMeasurements(const NamedMeasurements& primaries,
                                                          const NamedMeasurements* ramps, const Device& prior,
                                                          int folds, const CalibrationOptions& options) {
    if (!primaries.measurements)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the calibration needs the measurements of the primaries target"));
    auto pt = primariesTarget(prior);
    if (!pt) return pt.error();
    auto pm = matchMeasurements(*pt, *primaries.measurements, primaries.source);
    if (!pm) return pm.error();
    std::optional<CalibrationTarget> rt;
    std::optional<MatchedMeasurements> rm;
    if (ramps && ramps->measurements) {
        auto t = rampsTarget(prior);
        if (!t) return t.error();
        rt = std::move(t).value();
        auto m = matchMeasurements(*rt, *ramps->measurements, ramps->source);
        if (!m) return makeError(m.error().code, SKS_MSG("%1 (the ramps measurements; remove them to calibrate from the primaries alone)", m.error()));
        rm = std::move(m).value();
    }
    return calibrateDevice(*pm, rm ? &*rm : nullptr, prior, folds, options);
}

} // namespace skinscreen
