#include <skinscreen/separation/separator.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace skinscreen {
namespace {

constexpr int N = Device::kMaxInks;
using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, N, 1>;
using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, N, N>;

// Box-and-sum constraints on a step d from a feasible point c:
//   −d_p ≤ c_p − l_p,  d_p ≤ u_p − c_p,  Σ d ≤ 1 − Σ c   (l = 0 but for cover-ups, Eq. 10).
// Constraint i < n is the lower bound of ink i, n ≤ i < 2n the upper bound, 2n the sum.
struct Constraints {
    int n;
    Vec c, u, l;
    double rowDot(int i, const Vec& d) const {
        if (i < n) return -d(i);
        if (i < 2 * n) return d(i - n);
        return d.sum();
    }
    double rhs(int i) const {
        if (i < n) return c(i) - l(i);
        if (i < 2 * n) return u(i - n) - c(i - n);
        return 1.0 - c.sum();
    }
    int count() const { return 2 * n + 1; }
};

// Minimises ½ dᵀ H d + gᵀ d subject to the constraints, from d = 0, by a primal active-set
// method (Nocedal & Wright, Algorithm 16.3). Hand-written: Eigen has no QP solver and this is
// ≤ 8 variables solved millions of times, where a general QP library's set-up would dominate.
// Every constraint is a bound (it fixes one variable) or the sum, so each equality-constrained
// subproblem is solved in the null space directly: free variables only, plus one multiplier
// for the sum, with a Cholesky factorisation of the free block of H.
Vec solveStepQp(const Mat& H, const Vec& g, const Constraints& cons) {
    const int n = cons.n;
    Vec d = Vec::Zero(n);
    // state[p]: 0 free, −1 held at its lower bound, +1 held at its upper bound.
    int state[N] = {0};
    bool sumActive = false;
    int bounded = 0;
    for (int p = 0; p < n; ++p) {
        if (cons.rhs(p) <= 1e-12) { state[p] = -1; ++bounded; }
        else if (cons.rhs(n + p) <= 1e-12) { state[p] = 1; ++bounded; }
    }
    sumActive = cons.rhs(2 * n) <= 1e-12 && bounded < n;

    int freeIdx[N];
    Mat Hr;
    Vec qr, ones, x, y;
    for (int iter = 0; iter < 4 * cons.count() + 10; ++iter) {
        int nf = 0;
        for (int p = 0; p < n; ++p)
            if (state[p] == 0)
                freeIdx[nf++] = p;
        if (nf == 0)
            sumActive = false; // every ink held: the sum is implied (or cannot bind)
        const Vec q = H * d + g; // gradient of the QP at d
        Vec step = Vec::Zero(n);
        double lambdaSum = 0;
        if (nf > 0) {
            Hr.resize(nf, nf);
            qr.resize(nf);
            for (int i = 0; i < nf; ++i) {
                qr(i) = q(freeIdx[i]);
                for (int j = 0; j < nf; ++j)
                    Hr(i, j) = H(freeIdx[i], freeIdx[j]);
            }
            const Eigen::LLT<Mat> llt(Hr);
            x = llt.solve(qr);
            if (sumActive) {
                ones = Vec::Ones(nf);
                y = llt.solve(ones);
                lambdaSum = -x.sum() / y.sum();
                x += lambdaSum * y;
            }
            for (int i = 0; i < nf; ++i)
                step(freeIdx[i]) = -x(i);
        }
        if (!step.allFinite())
            return d;
        if (step.norm() <= 1e-13 * (1.0 + d.norm())) {
            // KKT multipliers (q + Σ λ a = 0, λ ≥ 0 for ≤ constraints); release the most
            // negative one, or stop when all are ≥ 0.
            int worst = -1;
            double worstValue = -1e-12;
            for (int p = 0; p < n; ++p) {
                if (state[p] == 0)
                    continue;
                const double lambda = state[p] < 0 ? q(p) + lambdaSum : -(q(p) + lambdaSum);
                if (lambda < worstValue) {
                    worstValue = lambda;
                    worst = p;
                }
            }
            if (sumActive && lambdaSum < worstValue) {
                sumActive = false;
                continue;
            }
            if (worst < 0)
                return d;
            state[worst] = 0;
            continue;
        }
        double alpha = 1.0;
        int blocking = -1;
        for (int i = 0; i < cons.count(); ++i) {
            if (i < 2 * n ? state[i % n] != 0 : sumActive)
                continue;
            const double ap = cons.rowDot(i, step);
            if (ap > 1e-15) {
                const double t = (cons.rhs(i) - cons.rowDot(i, d)) / ap;
                if (t < alpha) {
                    alpha = std::max(t, 0.0);
                    blocking = i;
                }
            }
        }
        d += alpha * step;
        if (blocking >= 0) {
            if (blocking < n) state[blocking] = -1;
            else if (blocking < 2 * n) state[blocking - n] = 1;
            else sumActive = true;
        }
    }
    return d;
}

// Snaps c into the feasible set after a step, against rounding.
void makeFeasible(Vec& c, const Vec& u) {
    for (int p = 0; p < c.size(); ++p)
        c(p) = std::clamp(c(p), 0.0, u(p));
    const double s = c.sum();
    if (s > 1.0)
        c *= 1.0 / s;
}

// The same above lower bounds l (Σ l ≤ 1): what exceeds the sum comes off the parts above l.
void makeFeasible(Vec& c, const Vec& u, const Vec& l) {
    for (int p = 0; p < c.size(); ++p)
        c(p) = std::clamp(c(p), l(p), std::max(l(p), u(p)));
    const double s = c.sum();
    if (s > 1.0) {
        const double above = (c - l).sum();
        if (above > 0) c = l + (c - l) * std::max(0.0, 1.0 - (s - 1.0) / above);
    }
}

} // namespace

bool SeparationOptions::isValid(std::string* why) const {
    auto fail = [&](const Message& m) {
        if (why) *why = m.english();
        return false;
    };
    if (maxIterations < 1) return fail(SKS_MSG_IN("skinscreen", "maxIterations must be at least 1"));
    if (!(costTolerance > 0)) return fail(SKS_MSG_IN("skinscreen", "costTolerance must be positive"));
    if (!(inkRegularisation >= 0) || !std::isfinite(inkRegularisation))
        return fail(SKS_MSG_IN("skinscreen", "inkRegularisation must be a finite number ≥ 0"));
    if (warmStartLevels < 2) return fail(SKS_MSG_IN("skinscreen", "warmStartLevels must be at least 2"));
    return true;
}

Separator::Separator(const Mixer& mixer, const Device& device, SeparationOptions options)
    : m_mixer(mixer), m_options(options), m_upper(mixer.inkCount()) {
    const int n = mixer.inkCount();
    for (int p = 0; p < n; ++p)
        m_upper(p) = std::clamp(device.maxConcentration(p), 0.0, 1.0);
    // Warm-start samples: every combination of `levels` evenly spaced concentrations per ink,
    // scaled back into Σ c ≤ 1. Fewer levels for many inks keep the table near a thousand.
    int levels = std::max(2, options.warmStartLevels);
    while (levels > 2 && std::pow(levels, n) > 5000)
        --levels;
    std::vector<int> idx(static_cast<std::size_t>(n), 0);
    while (true) {
        Vec c(n);
        for (int p = 0; p < n; ++p)
            c(p) = m_upper(p) * idx[static_cast<std::size_t>(p)] / (levels - 1);
        makeFeasible(c, m_upper);
        m_samples.push_back(c);
        m_sampleLabs.push_back(m_mixer.lab(c));
        int p = 0;
        while (p < n && ++idx[static_cast<std::size_t>(p)] == levels)
            idx[static_cast<std::size_t>(p++)] = 0;
        if (p == n)
            break;
    }
}

double Separator::cost(const Lab& lab, const Lab& t, const Concentrations& c, const Concentrations* lower) const {
    const double dl = lab.L - t.L, da = lab.a - t.a, db = lab.b - t.b;
    return dl * dl + da * da + db * db + m_options.inkRegularisation * (lower ? (c - *lower).squaredNorm() : c.squaredNorm());
}

Separation Separator::refine(const Lab& target, Concentrations c, int maxIterations,
                             double tolerance, double relativeTolerance, const Concentrations* lower) const {
    const int n = m_mixer.inkCount();
    const double w = m_options.inkRegularisation;
    const Vec l = lower ? Vec(*lower) : Vec(Vec::Zero(n));
    LabJacobian J(3, n);
    Lab lab = m_mixer.labWithJacobian(c, J);
    double f = cost(lab, target, c, lower);
    double mu = -1;
    bool converged = false;
    int it = 0;
    while (it < maxIterations && !converged) {
        ++it;
        const Eigen::Vector3d r(lab.L - target.L, lab.a - target.a, lab.b - target.b);
        const Mat JtJ = J.transpose() * J + w * Mat::Identity(n, n);
        const Vec g = J.transpose() * r + w * (c - l);
        if (mu < 0)
            mu = 1e-6 * JtJ.diagonal().maxCoeff();
        const Constraints cons{n, c, m_upper, l};
        bool accepted = false;
        for (int tries = 0; tries < 12 && !accepted; ++tries) {
            const Mat H = JtJ + mu * Mat::Identity(n, n);
            const Vec d = solveStepQp(H, g, cons);
            Vec cNew = c + d;
            if (lower) makeFeasible(cNew, m_upper, l);
            else makeFeasible(cNew, m_upper);
            LabJacobian Jn(3, n);
            const Lab labNew = m_mixer.labWithJacobian(cNew, Jn);
            const double fNew = cost(labNew, target, cNew, lower);
            if (!(fNew < f)) {
                mu = std::max(mu * 4.0, 1e-12);
                if (d.norm() < 1e-12)
                    break; // no feasible descent left: a constrained minimum
                continue;
            }
            // The model's predicted decrease, with the ½ of the Gauss–Newton quadratic undone
            // because cost() is the plain sum of squares (2× the usual ½ ‖r‖²).
            const double predicted = -2.0 * (g.dot(d) + 0.5 * d.dot(JtJ * d));
            const double rho = predicted > 0 ? (f - fNew) / predicted : 0.0;
            mu *= rho > 0.75 ? 0.25 : (rho < 0.25 ? 2.0 : 1.0);
            const double change = f - fNew;
            c = cNew;
            lab = labNew;
            J = Jn;
            f = fNew;
            accepted = true;
            converged = change < tolerance + relativeTolerance * f || d.norm() < 1e-10;
        }
        // Damping cannot find a decrease: stationary within rounding.
        converged = converged || !accepted;
    }
    Separation out;
    out.converged = converged;
    out.concentrations = c;
    out.predicted = lab;
    out.deltaE00 = deltaE2000(lab, target);
    out.iterations = it;
    return out;
}

Separation Separator::separate(const Lab& target) const {
    const int n = m_mixer.inkCount();
    if (!std::isfinite(target.L) || !std::isfinite(target.a) || !std::isfinite(target.b)) {
        Separation s;
        s.concentrations = Concentrations::Zero(n);
        s.predicted = m_mixer.lab(s.concentrations);
        s.deltaE00 = std::numeric_limits<double>::infinity();
        return s;
    }
    // The `warmStarts` nearest samples (by ΔE*ab), kept in a tiny sorted array.
    constexpr int kMaxStarts = 8;
    const int k = std::clamp(m_options.warmStarts, 1, kMaxStarts);
    std::size_t idx[kMaxStarts];
    double dist[kMaxStarts];
    int found = 0;
    for (std::size_t i = 0; i < m_sampleLabs.size(); ++i) {
        const Lab& s = m_sampleLabs[i];
        const double d = (s.L - target.L) * (s.L - target.L) + (s.a - target.a) * (s.a - target.a) +
                         (s.b - target.b) * (s.b - target.b);
        if (found == k && d >= dist[k - 1])
            continue;
        int j = found < k ? found++ : k - 1;
        while (j > 0 && dist[j - 1] > d) {
            dist[j] = dist[j - 1];
            idx[j] = idx[j - 1];
            --j;
        }
        dist[j] = d;
        idx[j] = i;
    }
    Separation best;
    double bestCost = std::numeric_limits<double>::infinity();
    for (int j = 0; j < found; ++j) {
        Separation s = refine(target, m_samples[idx[j]], m_options.maxIterations, m_options.costTolerance,
                              m_options.relativeCostTolerance);
        const double c = cost(s.predicted, target, s.concentrations);
        const bool exact = deltaE76(s.predicted, target) < 1e-2;
        if (c < bestCost) {
            bestCost = c;
            best = std::move(s);
        }
        // A start that reproduces the target leaves nothing for the others to improve but the
        // tie-break, which is convex along the ridge of exact solutions.
        if (exact)
            break;
    }
    return best;
}

Separation Separator::separateReference(const Lab& target, int starts) const {
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t i = 0; i < m_sampleLabs.size(); ++i)
        order.emplace_back(deltaE76(m_sampleLabs[i], target), i);
    const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(std::max(starts, 1)), order.size());
    std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(k), order.end());
    Separation best;
    double bestCost = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < k; ++j) {
        Separation s = refine(target, m_samples[order[j].second], 2000, 1e-14, 0.0, nullptr);
        const double c = cost(s.predicted, target, s.concentrations, nullptr);
        if (c < bestCost) {
            bestCost = c;
            best = s;
        }
    }
    return best;
}

Separation Separator::separateAbove(const Lab& target, const Concentrations& lower,
                                    const std::vector<Concentrations>& extraStarts, int starts, bool tight) const {
    const int n = m_mixer.inkCount();
    Vec l = lower;
    for (int p = 0; p < n; ++p) l(p) = std::clamp(l(p), 0.0, 1.0);
    if (l.sum() > 1.0) l *= 1.0 / l.sum();
    // Starts: the old ink itself, the caller's (the rule of thumb's answer), and the warm-start
    // samples nearest the target, each lifted onto the old ink.
    std::vector<Vec> from{l};
    for (const Concentrations& e : extraStarts) {
        Vec c = e;
        makeFeasible(c, m_upper, l);
        from.push_back(c);
    }
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t i = 0; i < m_sampleLabs.size(); ++i) order.emplace_back(deltaE76(m_sampleLabs[i], target), i);
    const std::size_t k = std::min<std::size_t>(std::size_t(std::max(starts, 0)), order.size());
    std::partial_sort(order.begin(), order.begin() + std::ptrdiff_t(k), order.end());
    for (std::size_t j = 0; j < k; ++j) {
        Vec c = m_samples[order[j].second].cwiseMax(l);
        makeFeasible(c, m_upper, l);
        from.push_back(c);
    }
    // The best in ΔE00 (the figure reported), a start itself included (so a refined answer never
    // loses to the rule of thumb's), and among those within 0.01 ΔE00 of it the least ink added.
    std::vector<Separation> found;
    for (const Vec& c : from) {
        Separation start;
        start.concentrations = c;
        start.predicted = m_mixer.lab(c);
        start.deltaE00 = deltaE2000(start.predicted, target);
        start.converged = true;
        found.push_back(start);
        found.push_back(tight ? refine(target, c, 400, 1e-12, 0.0, &l)
                              : refine(target, c, m_options.maxIterations, m_options.costTolerance, 1e-4, &l));
    }
    double bestDe = std::numeric_limits<double>::infinity();
    for (const Separation& s : found) bestDe = std::min(bestDe, s.deltaE00);
    const Separation* best = nullptr;
    for (const Separation& s : found)
        if (s.deltaE00 <= bestDe + 0.01 && (!best || (s.concentrations - l).sum() < (best->concentrations - l).sum() - 1e-9))
            best = &s;
    return *best;
}

} // namespace skinscreen
