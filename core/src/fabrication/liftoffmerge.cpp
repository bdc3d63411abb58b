#include <skinscreen/fabrication/liftoffmerge.h>

#include <skinscreen/colorimetry/color.h>
#include <skinscreen/km/mixing.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace skinscreen {
namespace {

constexpr std::uint8_t kOff = 255;

// A pixel's inks as Z steps of the liftoff (kOff: no ink), packed for the colour cache: at most
// eight inks of at most 254 steps (2.54 mm at the 10 µm step; the liftoff limits end at 2.4).
struct Key {
    std::uint8_t steps[Device::kMaxInks];
    std::uint64_t packed() const {
        std::uint64_t v = 0;
        for (int k = 0; k < Device::kMaxInks; ++k) v = v << 8 | steps[k];
        return v;
    }
};

class Colours {
public:
    Colours(const Device& d, const Substrate& s, double step) : m_device(d), m_mixer(d, s, Colorimeter()), m_step(step) {}
    struct Entry {
        Lab lab;
        double sum = 0; // Σ c: Eq. 8 keeps it ≤ 1 (the skin is the rest)
    };
    const Entry& at(const Key& key) {
        const std::uint64_t p = key.packed();
        if (auto it = m_cache.find(p); it != m_cache.end()) return it->second;
        Concentrations c = Concentrations::Zero(m_device.inkCount());
        for (int k = 0; k < m_device.inkCount(); ++k)
            if (key.steps[k] != kOff) c(k) = m_device.inks[std::size_t(k)].liftoff.concentration(key.steps[k] * m_step);
        const double sum = c.sum();
        Entry e{m_mixer.lab(sum > 1 ? Concentrations(c / sum) : c), sum}; // a mixture beyond Σ c = 1 is refused below
        return m_cache.emplace(p, e).first->second;
    }
    Lab lab(const Key& key) { return at(key).lab; }

private:
    const Device& m_device;
    Mixer m_mixer;
    double m_step;
    std::unordered_map<std::uint64_t, Entry> m_cache;
};

} // namespace

LiftoffMergeStats mergeLiftoffsForMachine(LiftoffMaps& maps, const Device& device, const Substrate& substrate,
                                          const MachineProfile& profile, const LiftoffMergeOptions& o,
                                          std::vector<std::vector<float>>* concentrations) {
    LiftoffMergeStats st;
    const int W = maps.width, H = maps.height, n = device.inkCount();
    const double step = profile.zStepMm, tol = o.toleranceDeltaE00;
    // The maps' planes of the device's inks, device order.
    std::vector<int> plane(std::size_t(n), -1);
    for (int k = 0; k < n; ++k)
        for (int m = 0; m < maps.inkCount(); ++m)
            if (maps.inkIds[std::size_t(m)] == device.inks[std::size_t(k)].id) plane[std::size_t(k)] = m;
    auto toStep = [&](float l) -> std::uint8_t {
        if (std::isnan(l)) return kOff;
        return std::uint8_t(std::clamp<long>(std::lround(double(l) / step), 0, 254));
    };
    // Runs and changes, to report what the machine saves.
    auto count = [&](std::size_t& runs, std::size_t& changes) {
        runs = changes = 0;
        for (int k = 0; k < n; ++k) {
            if (plane[std::size_t(k)] < 0) continue;
            const auto& L = maps.liftoffMm[std::size_t(plane[std::size_t(k)])];
            for (int y = 0; y < H; ++y)
                for (int x = 0; x < W; ++x) {
                    const std::uint8_t s = toStep(L[std::size_t(y) * W + x]);
                    if (s == kOff) continue;
                    const std::uint8_t before = x > 0 ? toStep(L[std::size_t(y) * W + x - 1]) : kOff;
                    if (before == kOff) ++runs;
                    else if (before != s) ++changes;
                }
        }
    };
    count(st.runsBefore, st.changesBefore);
    if (!(tol > 0) || W <= 0 || H <= 0) {
        st.runsAfter = st.runsBefore, st.changesAfter = st.changesBefore;
        return st;
    }
    const std::size_t N = std::size_t(W) * H;
    // The pixels' inks as the planner will tattoo them, and their colour as separated.
    std::vector<Key> keys(N);
    for (std::size_t i = 0; i < N; ++i) {
        std::fill(std::begin(keys[i].steps), std::end(keys[i].steps), kOff);
        for (int k = 0; k < n; ++k)
            if (plane[std::size_t(k)] >= 0) keys[i].steps[k] = toStep(maps.liftoffMm[std::size_t(plane[std::size_t(k)])][i]);
    }
    Colours colours(device, substrate, step);
    std::vector<Lab> ref(N);
    std::vector<float> refSum(N);
    for (std::size_t i = 0; i < N; ++i) {
        const auto& e = colours.at(keys[i]);
        ref[i] = e.lab, refSum[i] = float(e.sum);
    }
    // Whether pixel i with ink k at `s` (kOff: without it) still looks as separated, and holds
    // no more ink than the model allows (Σ c ≤ 1, or what the separation itself asked).
    auto within = [&](std::size_t i, int k, std::uint8_t s) {
        Key t = keys[i];
        t.steps[k] = s;
        const auto& e = colours.at(t);
        return e.sum <= std::max(1.0, double(refSum[i])) + 1e-9 && deltaE2000(e.lab, ref[i]) <= tol;
    };
    const std::uint8_t maxStep = std::uint8_t(std::floor(profile.liftoff.maxMm / step + 1e-9));
    // The least visible inks first (light to dark), so that a yellow under a black goes first.
    for (int k : lightToDarkOrder(device)) {
        if (plane[std::size_t(k)] < 0) continue;
        for (int y = 0; y < H; ++y) {
            const std::size_t row = std::size_t(y) * W;
            auto on = [&](int x) { return keys[row + std::size_t(x)].steps[k] != kOff; };
            auto runsOfRow = [&] {
                std::vector<std::pair<int, int>> runs;
                for (int x = 0; x < W;) {
                    if (!on(x)) { ++x; continue; }
                    int e = x;
                    while (e + 1 < W && on(e + 1)) ++e;
                    runs.emplace_back(x, e);
                    x = e + 1;
                }
                return runs;
            };
            // 1. A run the skin would not miss: dropped whole.
            for (auto [a, b] : runsOfRow()) {
                bool all = true;
                for (int x = a; x <= b && all; ++x) all = within(row + std::size_t(x), k, kOff);
                if (!all) continue;
                for (int x = a; x <= b; ++x) keys[row + std::size_t(x)].steps[k] = kOff;
                st.droppedPixels += std::size_t(b - a + 1);
            }
            // 2. A short gap between two runs: tattooed faintly, one run instead of two.
            {
                const auto runs = runsOfRow();
                for (std::size_t r = 1; r < runs.size(); ++r) {
                    const int a = runs[r - 1].second + 1, b = runs[r].first - 1;
                    if (b - a + 1 > o.maxBridgePixels) continue;
                    bool all = true;
                    for (int x = a; x <= b && all; ++x) all = within(row + std::size_t(x), k, maxStep);
                    if (!all) continue;
                    for (int x = a; x <= b; ++x) keys[row + std::size_t(x)].steps[k] = maxStep;
                    st.bridgedPixels += std::size_t(b - a + 1);
                }
            }
            // 3. A run's faint ends: trimmed while the skin would not miss them.
            for (auto [a, b] : runsOfRow()) {
                while (a < b && within(row + std::size_t(a), k, kOff)) keys[row + std::size_t(a++)].steps[k] = kOff, ++st.droppedPixels;
                while (b > a && within(row + std::size_t(b), k, kOff)) keys[row + std::size_t(b--)].steps[k] = kOff, ++st.droppedPixels;
            }
            // 4. Along a run, one liftoff for neighbours that look the same at it: the longest
            // stretch from each pixel on at one of its members' liftoffs.
            for (auto [a, b] : runsOfRow()) {
                for (int x = a; x <= b;) {
                    std::uint8_t level = keys[row + std::size_t(x)].steps[k];
                    int e = x;
                    while (e < b) {
                        const std::uint8_t next = keys[row + std::size_t(e + 1)].steps[k];
                        if (next == level) { ++e; continue; }
                        if (within(row + std::size_t(e + 1), k, level)) { ++e; continue; }
                        // The next pixel's own liftoff for the whole stretch so far.
                        bool all = true;
                        for (int u = x; u <= e && all; ++u) all = within(row + std::size_t(u), k, next);
                        if (!all) break;
                        level = next;
                        ++e;
                    }
                    for (int u = x; u <= e; ++u) {
                        std::uint8_t& s = keys[row + std::size_t(u)].steps[k];
                        if (s != level) s = level, ++st.levelledPixels;
                    }
                    x = e + 1;
                }
            }
        }
    }
    // Back into the maps (and the concentrations): only what changed.
    double sum = 0;
    std::size_t inked = 0;
    for (std::size_t i = 0; i < N; ++i) {
        bool any = false;
        for (int k = 0; k < n; ++k) {
            const int m = plane[std::size_t(k)];
            if (m < 0) continue;
            float& l = maps.liftoffMm[std::size_t(m)][i];
            const std::uint8_t s = keys[i].steps[k];
            any |= s != kOff || !std::isnan(l);
            if (toStep(l) == s) continue;
            l = s == kOff ? std::numeric_limits<float>::quiet_NaN() : float(s * step);
            if (concentrations && std::size_t(m) < concentrations->size())
                (*concentrations)[std::size_t(m)][i] =
                    s == kOff ? std::numeric_limits<float>::quiet_NaN() : float(device.inks[std::size_t(k)].liftoff.concentration(s * step));
        }
        if (!any) continue;
        const double d = deltaE2000(colours.lab(keys[i]), ref[i]);
        sum += d, ++inked;
        st.maxDeltaE00 = std::max(st.maxDeltaE00, d);
    }
    st.meanDeltaE00 = inked ? sum / double(inked) : 0.0;
    count(st.runsAfter, st.changesAfter);
    return st;
}

} // namespace skinscreen
