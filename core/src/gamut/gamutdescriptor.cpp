#include <skinscreen/gamut/gamutdescriptor.h>

#include <skinscreen/separation/separator.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>

namespace skinscreen {
namespace {

constexpr double kSector = 360.0 / GamutDescriptor::kHueSectors;
// Chroma below this (ΔE*ab) is treated as reaching the neutral axis: near-neutral samples land
// in a few hue sectors only, and the sampling grid leaves gaps of about this size.
constexpr double kAxisSnap = 4.0;

double wrapHue(double h) {
    h = std::fmod(h, 360.0);
    return h < 0 ? h + 360.0 : h;
}

} // namespace

namespace {

// The sampling in ordered pieces (the grid's combinations a chunk at a time, the ridges a row
// at a time, the interior a chunk at a time), so that the pieces can run on an executor and their
// samples, joined in piece order, are those of one thread in its order.
class GamutSampler {
public:
    GamutSampler(const Mixer& mixer, const Device& device, const GamutSamplingOptions& o) : m_mixer(mixer), m_device(device), m_o(o) {
        const int n = device.inkCount();
        double step = o.liftoffStepMm;
        for (;;) {
            m_levels.assign(static_cast<std::size_t>(n), {0.0});
            double combos = 1;
            for (int p = 0; p < n; ++p) {
                auto& lv = m_levels[static_cast<std::size_t>(p)];
                for (double l = device.limits.minMm; l <= device.limits.maxMm + 1e-9; l += step) {
                    const double c = device.inks[static_cast<std::size_t>(p)].liftoff.concentration(l);
                    if (c > 0 && std::none_of(lv.begin(), lv.end(), [&](double x) { return std::abs(x - c) < 1e-12; }))
                        lv.push_back(c); // a saturated plateau gives the same concentration repeatedly
                }
                combos *= static_cast<double>(lv.size());
            }
            if (combos <= static_cast<double>(o.maxCombinations) || step > 1.0)
                break;
            step *= 1.5;
        }
        m_combos = 1;
        for (const auto& lv : m_levels) m_combos *= lv.size();
        m_gridPieces = (m_combos + kChunk - 1) / kChunk;
        m_fine = 10 * static_cast<int>(std::lround((device.limits.maxMm - device.limits.minMm) / step));
        for (int p = 0; p < n; ++p)
            for (int q = p; q < n; ++q)
                for (int i = 0; i <= m_fine; ++i) m_rows.push_back({p, q, i});
        m_interiorPieces = (o.interiorSamples + kChunk - 1) / kChunk;
    }

    std::size_t pieces() const { return m_gridPieces + m_rows.size() + m_interiorPieces; }

    // Piece k's samples into `out` (appended); false if cancelled meanwhile.
    bool run(std::size_t k, GamutSamples& out) const {
        if (m_o.cancel && m_o.cancel->load()) return false;
        if (k < m_gridPieces) return grid(k * kChunk, std::min(m_combos, (k + 1) * kChunk), out);
        k -= m_gridPieces;
        if (k < m_rows.size()) return ridge(m_rows[k], out);
        k -= m_rows.size();
        return interior(k * kChunk + 1, std::min(m_o.interiorSamples, (k + 1) * kChunk) + 1, out);
    }

private:
    static constexpr std::size_t kChunk = 4096; // also how often the grid and interior poll the cancel flag
    struct Row { int p, q, i; };

    void add(const Concentrations& c, GamutSamples& out) const {
        out.colours.push_back(m_mixer.lab(c));
        if (m_o.keepConcentrations) out.concentrations.push_back(c);
    }

    // Combinations [from, to) of the grid levels, the first ink's level changing fastest.
    bool grid(std::size_t from, std::size_t to, GamutSamples& out) const {
        const int n = m_device.inkCount();
        Concentrations c(n);
        for (std::size_t k = from; k < to; ++k) {
            std::size_t rest = k;
            double sum = 0;
            for (int p = 0; p < n; ++p) {
                const auto& lv = m_levels[static_cast<std::size_t>(p)];
                c(p) = lv[rest % lv.size()];
                rest /= lv.size();
                sum += c(p);
            }
            if (sum <= 1.0 + 1e-12) add(c, out);
        }
        return true;
    }

    // The gamut's outer ridges are mixtures of one or two inks (the rest of the inks only
    // darken and desaturate), so sample those ten times finer along the continuous liftoff
    // range: the boundary between grid levels bulges outward and would otherwise be cut.
    bool ridge(const Row& r, GamutSamples& out) const {
        const int n = m_device.inkCount();
        auto fineLevel = [&](int p, int k) {
            const double l = m_device.limits.maxMm - (m_device.limits.maxMm - m_device.limits.minMm) * k / m_fine;
            return m_device.inks[static_cast<std::size_t>(p)].liftoff.concentration(l);
        };
        Concentrations c(n);
        for (int j = 0; j <= (r.p == r.q ? 0 : m_fine); ++j) {
            c.setZero();
            c(r.p) = fineLevel(r.p, r.i);
            if (r.q != r.p)
                c(r.q) = fineLevel(r.q, j);
            if (c.sum() > 1.0 + 1e-12)
                continue;
            add(c, out);
        }
        return true;
    }

    // And mixtures at continuous liftoffs in between the grid levels (a fixed, reproducible
    // low-discrepancy sequence: additive recurrence with irrational steps), which fill the
    // interior where few grid points fall, such as light, low-chroma colours. Draws [from, to).
    bool interior(std::size_t from, std::size_t to, GamutSamples& out) const {
        static constexpr double phi[Device::kMaxInks] = {0.7548776662, 0.5698402910, 0.4781221744, 0.4273980251,
                                                         0.3952030549, 0.3731643838, 0.3571068087, 0.3448765581};
        const int n = m_device.inkCount();
        Concentrations c(n);
        for (std::size_t k = from; k < to; ++k) {
            for (int p = 0; p < n; ++p) {
                const double u = std::fmod(0.5 + phi[p] * double(k), 1.0);
                // 30 % of draws leave the ink off; the rest spread over the liftoff range.
                c(p) = u < 0.3 ? 0.0 : m_device.inks[static_cast<std::size_t>(p)].liftoff.concentration(
                                           m_device.limits.minMm + (u - 0.3) / 0.7 * (m_device.limits.maxMm - m_device.limits.minMm));
            }
            if (c.sum() > 1.0)
                continue;
            add(c, out);
        }
        return true;
    }

    const Mixer& m_mixer;
    const Device& m_device;
    GamutSamplingOptions m_o;
    std::vector<std::vector<double>> m_levels;
    std::size_t m_combos = 1, m_gridPieces = 0, m_interiorPieces = 0;
    int m_fine = 0;
    std::vector<Row> m_rows;
};

GamutSamples joined(std::vector<GamutSamples>& parts) {
    GamutSamples out;
    std::size_t n = 0;
    for (const auto& p : parts) n += p.colours.size();
    out.colours.reserve(n);
    out.concentrations.reserve(n);
    for (auto& p : parts) {
        out.colours.insert(out.colours.end(), p.colours.begin(), p.colours.end());
        std::move(p.concentrations.begin(), p.concentrations.end(), std::back_inserter(out.concentrations));
    }
    return out;
}

} // namespace

GamutSamples sampleGamut(const Mixer& mixer, const Device& device, const GamutSamplingOptions& o) {
    const GamutSampler sampler(mixer, device, o);
    GamutSamples out;
    for (std::size_t k = 0; k < sampler.pieces(); ++k)
        if (!sampler.run(k, out)) break; // cancelled: what it has is partial
    return out;
}

GamutSamples sampleGamut(const Mixer& mixer, const Device& device, const GamutSamplingOptions& o, Executor& executor) {
    const GamutSampler sampler(mixer, device, o);
    std::vector<GamutSamples> parts(sampler.pieces());
    executor.parallelFor(parts.size(), [&](std::size_t k) { sampler.run(k, parts[k]); });
    return joined(parts);
}

GamutSamplingOptions GamutSamplingOptions::sketch() {
    GamutSamplingOptions o;
    o.liftoffStepMm = 0.3;
    o.interiorSamples = 20000;
    o.coreBisections = 5;
    o.coreRelativeTolerance = 1e-4;
    return o;
}

namespace {

GamutDescriptor descriptorOf(const Device& device, const Substrate& substrate, GamutSamplingOptions o,
                             const std::atomic<bool>* cancel, Executor* executor) {
    const Mixer mixer(device, substrate, Colorimeter());
    o.cancel = cancel;
    o.keepConcentrations = false;
    GamutSamples samples = executor ? sampleGamut(mixer, device, o, *executor) : sampleGamut(mixer, device, o);
    if (cancel && cancel->load()) return {}; // partial samples: no hull worth building (the caller discards it)
    GamutDescriptor g = GamutDescriptor::fromSamples(samples.colours, mixer.substrateLab());
    if (cancel && cancel->load()) return g;
    SeparationOptions so = SeparationOptions::preview();
    so.relativeCostTolerance = o.coreRelativeTolerance;
    g.buildMappingCore(Separator(mixer, device, so), GamutDescriptor::kCoreToleranceDeltaE, cancel, executor, o.coreBisections);
    return g;
}

} // namespace

GamutDescriptor GamutDescriptor::fromDevice(const Device& device, const Substrate& substrate, const std::atomic<bool>* cancel) {
    return descriptorOf(device, substrate, {}, cancel, nullptr);
}

GamutDescriptor GamutDescriptor::fromDevice(const Device& device, const Substrate& substrate, const GamutSamplingOptions& sampling,
                                            Executor& executor) {
    return descriptorOf(device, substrate, sampling, sampling.cancel, &executor);
}

void GamutDescriptor::buildMappingCore(const Separator& separator, double tolerance, const std::atomic<bool>* cancel,
                                       Executor* executor, int bisections) {
    // Without an executor on the calling thread: the core starts no threads of its own
    // (architecture.md, Threads).
    auto core = std::make_shared<GamutDescriptor>(*this);
    core->m_core.reset();
    auto sector = [&](std::size_t sectorIndex) {
        const int h = int(sectorIndex);
        if (cancel && cancel->load()) return;
        const double hue = (h + 0.5) * kSector;
        for (int l = 0; l < kLightnessSlabs; ++l) {
            Cell& c = core->cell(h, l);
            if (c.empty())
                continue;
            // Interpolation between cell centres returns a cell's own interval at its centre,
            // so that is where the cell is checked.
            const double L = (l + 0.5) * kLightnessStep;
            auto reached = [&](double C) {
                const Lab target = lchToLab({L, C, hue});
                return deltaE76(target, separator.separate(target).predicted) <= tolerance;
            };
            // Where the inner bound is not reproduced either, the cell stays as it is: which
            // part of it is reachable is then not known without a scan, and narrowing it from
            // inside opens holes that focal lines cross (measured: the mapping then jumps, and
            // dropping such cells outright loses reachable colours, such as light yellows on
            // medium skins).
            if (reached(c.cMax) || !reached(c.cMin))
                continue;
            double in = c.cMin, out = c.cMax;
            for (int i = 0; i < bisections; ++i) { // to 1/2^bisections (1/128 by default) of the cell's interval
                const double mid = 0.5 * (in + out);
                (reached(mid) ? in : out) = mid;
            }
            c.cMax = static_cast<float>(in);
        }
    };
    if (executor)
        executor->parallelFor(kHueSectors, sector); // each sector polls `cancel` itself
    else
        for (int h = 0; h < kHueSectors; ++h) sector(std::size_t(h));
    if (cancel && cancel->load()) return;
    for (int i = 0; i <= 200; ++i)
        core->m_axisReached[static_cast<std::size_t>(i)] = core->axisReachedAt(i * 0.5);
    m_core = std::move(core);
}

GamutDescriptor GamutDescriptor::fromSamples(const std::vector<Lab>& colours, const Lab& white) {
    GamutDescriptor g;
    g.m_white = white;
    g.m_cells.assign(static_cast<std::size_t>(kHueSectors * kLightnessSlabs), Cell{});
    g.m_hueLightness.assign(kHueSectors, {1e9f, -1e9f});
    g.m_cusps.assign(kHueSectors, {50.f, -1.f});
    g.m_lMin = 1e9;
    g.m_lMax = -1e9;
    std::vector<double> sa(kLightnessSlabs, 0), sb(kLightnessSlabs, 0), sn(kLightnessSlabs, 0);
    // Per slab and direction u_k: the largest projection u_k · (a*, b*) of its colours. The
    // neutral axis is inside a slab's footprint when every direction has a positive one.
    std::vector<double> reachOut(static_cast<std::size_t>(kLightnessSlabs * kHueSectors), -1e9);
    double dirCos[kHueSectors], dirSin[kHueSectors];
    for (int k = 0; k < kHueSectors; ++k) {
        dirCos[k] = std::cos((k + 0.5) * kSector * std::numbers::pi / 180);
        dirSin[k] = std::sin((k + 0.5) * kSector * std::numbers::pi / 180);
    }
    for (const Lab& lab : colours) {
        const int slab = std::clamp(static_cast<int>(lab.L / kLightnessStep), 0, kLightnessSlabs - 1);
        for (int k = 0; k < kHueSectors; ++k) {
            double& r = reachOut[static_cast<std::size_t>(slab * kHueSectors + k)];
            r = std::max(r, lab.a * dirCos[k] + lab.b * dirSin[k]);
        }
        sa[static_cast<std::size_t>(slab)] += lab.a;
        sb[static_cast<std::size_t>(slab)] += lab.b;
        sn[static_cast<std::size_t>(slab)] += 1;
        const LCh p = labToLch(lab);
        const int h = std::clamp(static_cast<int>(p.h / kSector), 0, kHueSectors - 1);
        const int l = std::clamp(static_cast<int>(p.L / kLightnessStep), 0, kLightnessSlabs - 1);
        Cell& c = g.cell(h, l);
        if (c.empty()) {
            c.cMin = c.cMax = static_cast<float>(p.C);
        } else {
            c.cMin = std::min(c.cMin, static_cast<float>(p.C));
            c.cMax = std::max(c.cMax, static_cast<float>(p.C));
        }
        auto& hl = g.m_hueLightness[static_cast<std::size_t>(h)];
        hl.first = std::min(hl.first, static_cast<float>(p.L));
        hl.second = std::max(hl.second, static_cast<float>(p.L));
        auto& cu = g.m_cusps[static_cast<std::size_t>(h)];
        if (p.C > cu.second)
            cu = {static_cast<float>(p.L), static_cast<float>(p.C)};
        g.m_lMin = std::min(g.m_lMin, p.L);
        g.m_lMax = std::max(g.m_lMax, p.L);
    }
    for (int l = 0; l < kLightnessSlabs; ++l) {
        const double n = sn[static_cast<std::size_t>(l)];
        g.m_slabCentres.emplace_back(n > 0 ? sa[static_cast<std::size_t>(l)] / n : std::nan(""),
                                     n > 0 ? sb[static_cast<std::size_t>(l)] / n : std::nan(""));
    }
    g.closeSamplingGaps(reachOut);
    g.smoothAcrossHueAndChroma();
    // Where the neutral axis can serve as focal point, on a 0.5 L* grid (focalPoint()).
    for (int i = 0; i <= 200; ++i)
        g.m_axisReached.push_back(g.axisReachedAt(i * 0.5));
    g.footprintFromWhite(colours, white);
    return g;
}

// Closes the gaps the sampling grid leaves (within a sector, across hue) and lets the slabs whose
// footprint surrounds the neutral axis reach it in every hue plane.
void GamutDescriptor::closeSamplingGaps(const std::vector<double>& reachOut) {
    // Close the gaps the sampling grid leaves: within a sector, between its lowest and highest
    // slab; then empty sectors from their neighbours.
    for (int h = 0; h < kHueSectors; ++h) {
        int first = -1, last = -1;
        for (int l = 0; l < kLightnessSlabs; ++l)
            if (!cell(h, l).empty()) {
                if (first < 0) first = l;
                last = l;
            }
        for (int l = first + 1; first >= 0 && l < last; ++l) {
            if (!cell(h, l).empty())
                continue;
            int lo = l - 1, hi = l + 1;
            while (cell(h, hi).empty()) ++hi;
            const float t = float(l - lo) / float(hi - lo);
            Cell& c = cell(h, l);
            c.cMin = cell(h, lo).cMin + t * (cell(h, hi).cMin - cell(h, lo).cMin);
            c.cMax = cell(h, lo).cMax + t * (cell(h, hi).cMax - cell(h, lo).cMax);
        }
        for (int l = 0; l < kLightnessSlabs; ++l)
            if (!cell(h, l).empty() && cell(h, l).cMin < kAxisSnap)
                cell(h, l).cMin = 0;
    }
    // Close notches in each sector's lightness extent across hue as well (up to three sectors
    // on each side): sparse sampling leaves some sectors short of their neighbours' top.
    for (int k = 1; k <= 3; ++k) {
        const auto hl = m_hueLightness;
        for (int h = 0; h < kHueSectors; ++h) {
            const auto& a = hl[static_cast<std::size_t>((h - k + kHueSectors) % kHueSectors)];
            const auto& b = hl[static_cast<std::size_t>((h + k) % kHueSectors)];
            auto& c = m_hueLightness[static_cast<std::size_t>(h)];
            if (a.second < a.first || b.second < b.first || c.second < c.first)
                continue;
            c.first = std::min(c.first, std::max(a.first, b.first));
            c.second = std::max(c.second, std::min(a.second, b.second));
        }
    }
    // Slabs whose footprint surrounds the neutral axis reach it in every hue plane.
    for (int l = 0; l < kLightnessSlabs; ++l) {
        bool surrounds = true;
        for (int k = 0; k < kHueSectors && surrounds; ++k)
            surrounds = reachOut[static_cast<std::size_t>(l * kHueSectors + k)] > 0;
        if (surrounds)
            for (int h = 0; h < kHueSectors; ++h)
                if (!cell(h, l).empty())
                    cell(h, l).cMin = 0;
    }
}

// The boundary made smooth and safe for interpolation: hue notches closed, chroma dilated.
void GamutDescriptor::smoothAcrossHueAndChroma() {
    // Across hue, close the notches the discrete ink levels leave (a sector whose neighbours on
    // both sides reach further): a one-dimensional morphological closing per slab.
    for (int pass = 1; pass <= 2; ++pass)
        for (int l = 0; l < kLightnessSlabs; ++l) {
            std::vector<Cell> row(kHueSectors);
            for (int h = 0; h < kHueSectors; ++h)
                row[static_cast<std::size_t>(h)] = cell(h, l);
            for (int h = 0; h < kHueSectors; ++h) {
                const Cell& a = row[static_cast<std::size_t>((h - pass + kHueSectors) % kHueSectors)];
                const Cell& b = row[static_cast<std::size_t>((h + pass) % kHueSectors)];
                if (a.empty() || b.empty())
                    continue;
                Cell& c = cell(h, l);
                const float reach = std::min(a.cMax, b.cMax), floor = std::max(a.cMin, b.cMin);
                if (c.empty()) {
                    c.cMin = floor;
                    c.cMax = reach;
                } else {
                    c.cMax = std::max(c.cMax, reach);
                    c.cMin = std::min(c.cMin, floor);
                }
            }
        }
    // Dilate the chroma maxima (erode the minima) over each 3 × 3 neighbourhood. Bilinear
    // interpolation between cell centres is then never below any sample of the cell it falls
    // in — every sampled colour stays inside — while the boundary stays smooth (continuous in
    // hue and lightness), which gamut mapping and the baked LUT need. The price is an outward
    // margin of at most one cell (5°, 2 L*).
    {
        const std::vector<Cell> orig = m_cells;
        for (int h = 0; h < kHueSectors; ++h)
            for (int l = 0; l < kLightnessSlabs; ++l) {
                Cell& c = cell(h, l);
                // Empty cells next to occupied ones are grown into, so that interpolation
                // toward the (now further out) empty cells never cuts an occupied one.
                for (int dh = -1; dh <= 1; ++dh)
                    for (int dl = -1; dl <= 1; ++dl) {
                        const int ll = l + dl;
                        if (ll < 0 || ll >= kLightnessSlabs)
                            continue;
                        const Cell& o = orig[static_cast<std::size_t>(((h + dh + kHueSectors) % kHueSectors) * kLightnessSlabs + ll)];
                        if (o.empty())
                            continue;
                        if (c.empty()) {
                            c = o;
                            continue;
                        }
                        c.cMax = std::max(c.cMax, o.cMax);
                        c.cMin = std::min(c.cMin, o.cMin);
                    }
            }
    }
    for (const Cell& c : m_cells)
        if (!c.empty())
            m_chromaMax = std::max(m_chromaMax, double(c.cMax));
}

// The footprint seen from the white, and the white's offset from its centroid.
void GamutDescriptor::footprintFromWhite(const std::vector<Lab>& colours, const Lab& white) {
    // The footprint seen from the white, for the white's offset.
    std::vector<double> reach(kHueSectors, 0.0);
    for (const Lab& lab : colours) {
        const double da = lab.a - white.a, db = lab.b - white.b;
        const double r = std::hypot(da, db);
        const int s = std::clamp(static_cast<int>(wrapHue(std::atan2(db, da) * 180 / std::numbers::pi) / kSector), 0, kHueSectors - 1);
        reach[static_cast<std::size_t>(s)] = std::max(reach[static_cast<std::size_t>(s)], r);
    }
    for (int s = 0; s < kHueSectors; ++s) {
        const double r = reach[static_cast<std::size_t>(s)];
        const double a = (s + 0.5) * kSector * std::numbers::pi / 180;
        m_footprint.emplace_back(white.a + r * std::cos(a), white.b + r * std::sin(a));
    }
    // The white's offset from the footprint's centroid, relative to the footprint's mean radius.
    double ca = 0, cb = 0, meanR = 0;
    for (const auto& [a, b] : m_footprint) {
        ca += a / kHueSectors;
        cb += b / kHueSectors;
    }
    for (const auto& [a, b] : m_footprint)
        meanR += std::hypot(a - ca, b - cb) / kHueSectors;
    m_whiteOffset = meanR > 0 ? std::hypot(white.a - ca, white.b - cb) / meanR : 0.0;
}

std::pair<double, double> GamutDescriptor::lightnessRange(double hueDeg) const {
    // Linear between sector centres (continuous in hue); an empty sector contributes its
    // neighbour's. No margin beyond the sampled extremes: the sampling reaches the lightest and
    // darkest mixtures exactly (bare substrate, full coverage), and a margin there is colour no
    // mixture makes, at the very top of a dark skin's gamut where light design colours land.
    const double x = wrapHue(hueDeg) / kSector - 0.5;
    const int h0 = static_cast<int>(std::floor(x));
    const double t = x - h0;
    auto a = m_hueLightness[static_cast<std::size_t>((h0 + kHueSectors) % kHueSectors)];
    auto b = m_hueLightness[static_cast<std::size_t>((h0 + 1) % kHueSectors)];
    const bool ea = a.second < a.first, eb = b.second < b.first;
    if (ea && eb)
        return {1, 0};
    if (ea)
        a = b;
    if (eb)
        b = a;
    return {a.first + t * (b.first - a.first), a.second + t * (b.second - a.second)};
}

std::optional<std::pair<double, double>> GamutDescriptor::chromaRange(double L, double hueDeg) const {
    const auto [lo, hi] = lightnessRange(hueDeg);
    return chromaRangeWithin(L, hueDeg, lo, hi);
}

std::optional<std::pair<double, double>> GamutDescriptor::chromaRangeWithin(double L, double hueDeg, double lo,
                                                                             double hi) const {
    if (!(L >= lo - 1e-9 && L <= hi + 1e-9))
        return std::nullopt;
    const double x = wrapHue(hueDeg) / kSector - 0.5;
    const double y = std::clamp(L / kLightnessStep - 0.5, 0.0, kLightnessSlabs - 1.0);
    const int h0 = static_cast<int>(std::floor(x));
    const int l0 = std::min(static_cast<int>(std::floor(y)), kLightnessSlabs - 2);
    const double tx = x - h0, ty = y - l0;
    double wsum = 0, cmin = 0, cmax = 0;
    bool any = false;
    for (int dh = 0; dh < 2; ++dh)
        for (int dl = 0; dl < 2; ++dl) {
            const Cell& c = cell((h0 + dh + kHueSectors) % kHueSectors, l0 + dl);
            const double w = (dh ? tx : 1 - tx) * (dl ? ty : 1 - ty);
            // An empty cell counts as the interval [0, 0]: the gamut narrows continuously toward
            // it instead of ending abruptly at a cell border.
            if (!c.empty()) {
                cmin += w * c.cMin;
                cmax += w * c.cMax;
                any = true;
            }
            wsum += w;
        }
    if (!any || cmax <= 1e-12)
        return std::nullopt;
    return std::make_pair(cmin, cmax);
}

bool GamutDescriptor::contains(const Lab& lab, double tol) const {
    if (!std::isfinite(lab.L) || !std::isfinite(lab.a) || !std::isfinite(lab.b))
        return false;
    const LCh p = labToLch(lab);
    const auto r = chromaRange(p.L, p.h);
    if (r && p.C >= r->first - tol && p.C <= r->second + tol)
        return true;
    if (p.C >= kAxisSnap)
        return false;
    // Near the neutral axis hue means little: inside if any hue plane reaches this point.
    for (int h = 0; h < kHueSectors; ++h) {
        const auto q = chromaRange(p.L, (h + 0.5) * kSector);
        if (q && q->first <= p.C + tol && q->second + tol >= 0)
            return true;
    }
    return false;
}

std::pair<double, double> GamutDescriptor::cusp(double hueDeg) const {
    // Linear between sector centres, like every other query: SGCK's focal point sits at the
    // cusp's lightness, and a step at each sector border would make its mapping jump there.
    const double x = wrapHue(hueDeg) / kSector - 0.5;
    const int h0 = static_cast<int>(std::floor(x));
    const double t = x - h0;
    auto a = m_cusps[static_cast<std::size_t>((h0 + kHueSectors) % kHueSectors)];
    auto b = m_cusps[static_cast<std::size_t>((h0 + 1) % kHueSectors)];
    if (a.second < 0) a = b; // an empty sector takes its neighbour's
    if (b.second < 0) b = a;
    return {a.first + t * (b.first - a.first), std::max(0.0, a.second + t * (b.second - a.second))};
}

std::optional<Lab> GamutDescriptor::boundaryAlong(const Lab& inside, const Lab& toward) const {
    if (!contains(inside, 1e-3))
        return std::nullopt;
    if (contains(toward))
        return toward;
    const double len = deltaE76(inside, toward);
    auto at = [&](double t) {
        return Lab{inside.L + t * (toward.L - inside.L), inside.a + t * (toward.a - inside.a),
                   inside.b + t * (toward.b - inside.b)};
    };
    // Nothing outside the gamut's bounding cylinder (its L* range, its largest chroma) is
    // inside, so the search ends where the segment leaves the cylinder: a colour far outside a
    // dark skin's small gamut then costs a few steps instead of one per ΔE*ab of its distance
    // (the mapping's largest cost). The cylinder is convex and holds `inside`, so the segment
    // leaves it once, at tEnd.
    double tEnd = 1.0;
    const double dL = toward.L - inside.L, da = toward.a - inside.a, db = toward.b - inside.b;
    constexpr double kSlackL = 0.01; // L*: float rounding of the per-sector lightness extents
    if (dL > 0)
        tEnd = std::min(tEnd, (m_lMax + kSlackL - inside.L) / dL);
    else if (dL < 0)
        tEnd = std::min(tEnd, (m_lMin - kSlackL - inside.L) / dL);
    const double A = da * da + db * db;
    if (A > 0) { // |ab(t)|² = R² at the larger root (`inside` has |ab| ≤ R, so it is real)
        // C*: above the largest cell bound plus contains()'s largest tolerance (1e-3).
        const double R = m_chromaMax + 2e-3, B = inside.a * da + inside.b * db;
        const double Cq = inside.a * inside.a + inside.b * inside.b - R * R;
        tEnd = std::min(tEnd, (-B + std::sqrt(std::max(0.0, B * B - A * Cq))) / A);
    }
    tEnd = std::clamp(tEnd, 0.0, 1.0);
    // 1 ΔE*ab steps: half the descriptor's cell size, then bisection to 1e-9 of the segment.
    const int steps = std::max(2, static_cast<int>(std::ceil(len * tEnd / 1.0)));
    const double dt = tEnd / steps;
    // The farthest crossing, not the first: a skin gamut is not star-shaped around every focal
    // point, and stopping at a dent would make the mapping jump between neighbouring colours.
    double tIn = 0, tOut = dt;
    for (int i = 1; i <= steps; ++i) {
        const double t = i * dt;
        if (contains(at(t))) {
            tIn = t;
            tOut = std::min(1.0, t + dt);
        }
    }
    for (int i = 0; i < 16; ++i) { // the 1 ΔE step shrinks to 1.5e-5 ΔE
        const double t = 0.5 * (tIn + tOut);
        (contains(at(t)) ? tIn : tOut) = t;
    }
    return at(tIn);
}

std::pair<double, LCh> GamutDescriptor::nearestInPlane(double L, double C, double hueDeg) const {
    // The plane's lightness range in 0.25 L* steps, each step's chroma interval clamping C.
    const auto [lo, hi] = lightnessRange(hueDeg);
    double bestD = 1e300;
    LCh bestP{L, 0, hueDeg};
    for (double l = lo; l <= hi + 1e-9; l += 0.25) {
        const auto r = chromaRangeWithin(l, hueDeg, lo, hi);
        if (!r)
            continue;
        const double c = std::clamp(C, r->first, r->second);
        const double d = (l - L) * (l - L) + (c - C) * (c - C);
        if (d < bestD) {
            bestD = d;
            bestP = {l, c, hueDeg};
        }
    }
    return {bestD, bestP};
}

Lab GamutDescriptor::insideOrOnBoundary(const LCh& q) const {
    // The plane's interpolated bounds can put the nearest point a hair outside contains()'s
    // reading (the near-axis rule, 1e-3 of tolerance): pull it in from the white.
    Lab out = lchToLab(q);
    if (!contains(out, 1e-3)) {
        auto b = boundaryAlong(m_white, out);
        if (b)
            out = *b;
    }
    return out;
}

Lab GamutDescriptor::nearestInHuePlane(const Lab& lab) const {
    if (contains(lab))
        return lab;
    const LCh p = labToLch(lab);
    const auto [d, q] = nearestInPlane(p.L, p.C, p.h);
    if (d > 1e299) // this hue has no colours at all (dark skins): fall back to the white
        return m_white;
    return insideOrOnBoundary(q);
}

Lab GamutDescriptor::nearestToNeutral(double L) const {
    const Lab neutral{L, 0, 0};
    if (contains(neutral))
        return neutral;
    // Every hue plane is equally near the axis point, so the nearest colour overall is the
    // nearest of the planes' own (at the sector centres, which the descriptor interpolates).
    double bestD = 1e300;
    LCh best{L, 0, 0};
    for (int h = 0; h < kHueSectors; ++h) {
        const auto [d, q] = nearestInPlane(L, 0, (h + 0.5) * kSector);
        if (d < bestD) {
            bestD = d;
            best = q;
        }
    }
    if (bestD > 1e299)
        return m_white;
    return insideOrOnBoundary(best);
}

bool GamutDescriptor::axisReachedAt(double L) const {
    // The neutral serves where nearly every hue plane reaches the axis at this lightness, so
    // that lines from it toward (almost) any hue start inside.
    int reaching = 0;
    for (int h = 0; h < kHueSectors; ++h) {
        const auto r = chromaRange(L, (h + 0.5) * kSector);
        reaching += r && r->first <= 1e-9 ? 1 : 0;
    }
    return reaching >= kHueSectors * 9 / 10;
}

Lab GamutDescriptor::focalPoint(double L) const {
    const Lab neutral{L, 0, 0};
    const int i = std::clamp(static_cast<int>(std::lround(L * 2)), 0, static_cast<int>(m_axisReached.size()) - 1);
    if (m_axisReached[static_cast<std::size_t>(i)])
        return neutral;
    // Interpolate the slab centroids, skipping empty slabs.
    const double y = std::clamp(L / kLightnessStep - 0.5, 0.0, kLightnessSlabs - 1.0);
    int lo = static_cast<int>(std::floor(y)), hi = std::min(lo + 1, kLightnessSlabs - 1);
    while (lo > 0 && std::isnan(m_slabCentres[static_cast<std::size_t>(lo)].first)) --lo;
    while (hi < kLightnessSlabs - 1 && std::isnan(m_slabCentres[static_cast<std::size_t>(hi)].first)) ++hi;
    const auto& a = m_slabCentres[static_cast<std::size_t>(lo)];
    const auto& b = m_slabCentres[static_cast<std::size_t>(hi)];
    if (std::isnan(a.first) && std::isnan(b.first))
        return neutral;
    if (std::isnan(a.first))
        return {L, b.first, b.second};
    if (std::isnan(b.first) || hi == lo)
        return {L, a.first, a.second};
    const double t = std::clamp((y - lo) / double(hi - lo), 0.0, 1.0);
    return {L, a.first + t * (b.first - a.first), a.second + t * (b.second - a.second)};
}

double GamutDescriptor::volume() const {
    double v = 0;
    const double dh = kSector * std::numbers::pi / 180;
    for (const Cell& c : m_cells)
        if (!c.empty())
            v += 0.5 * (double(c.cMax) * c.cMax - double(c.cMin) * c.cMin) * dh * kLightnessStep;
    return v;
}

double GamutDescriptor::srgbCoverage() const {
    int inside = 0, total = 0;
    for (int r = 0; r <= 16; ++r)
        for (int g = 0; g <= 16; ++g)
            for (int b = 0; b <= 16; ++b) {
                ++total;
                inside += contains(srgbToLab({r / 16.0, g / 16.0, b / 16.0})) ? 1 : 0;
            }
    return double(inside) / total;
}

} // namespace skinscreen
