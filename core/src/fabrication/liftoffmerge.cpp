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

// One merge: the pixels' inks as Z steps, their colour as separated, and the four steps applied
// to each row of each ink.
class Merge {
public:
    Merge(LiftoffMaps& maps, const Device& device, const Substrate& substrate, const MachineProfile& profile,
          const LiftoffMergeOptions& o)
        : m_maps(maps), m_device(device), m_o(o), m_W(maps.width), m_H(maps.height), m_n(device.inkCount()),
          m_step(profile.zStepMm), m_maxStep(std::uint8_t(std::floor(profile.liftoff.maxMm / profile.zStepMm + 1e-9))),
          m_colours(device, substrate, profile.zStepMm) {
        // The maps' planes of the device's inks, device order.
        m_plane.assign(std::size_t(m_n), -1);
        for (int k = 0; k < m_n; ++k)
            for (int m = 0; m < maps.inkCount(); ++m)
                if (maps.inkIds[std::size_t(m)] == device.inks[std::size_t(k)].id) m_plane[std::size_t(k)] = m;
    }

    /// Runs and liftoff changes along runs in the maps as they stand.
    void count(std::size_t& runs, std::size_t& changes) const {
        runs = changes = 0;
        for (int k = 0; k < m_n; ++k) {
            if (m_plane[std::size_t(k)] < 0) continue;
            const auto& L = m_maps.liftoffMm[std::size_t(m_plane[std::size_t(k)])];
            for (std::size_t row = 0; row < L.size(); row += std::size_t(m_W))
                for (int x = 0; x < m_W; ++x) {
                    const std::uint8_t s = toStep(L[row + std::size_t(x)]);
                    if (s == kOff) continue;
                    const std::uint8_t before = x > 0 ? toStep(L[row + std::size_t(x) - 1]) : kOff;
                    if (before == kOff) ++runs;
                    else if (before != s) ++changes;
                }
        }
    }

    void run(LiftoffMergeStats& st) {
        readKeys();
        // The least visible inks first (light to dark), so that a yellow under a black goes first.
        for (int k : lightToDarkOrder(m_device)) {
            if (m_plane[std::size_t(k)] < 0) continue;
            for (int y = 0; y < m_H; ++y) {
                const std::size_t row = std::size_t(y) * std::size_t(m_W);
                dropInvisibleRuns(k, row, st);
                bridgeShortGaps(k, row, st);
                trimFaintEnds(k, row, st);
                levelRuns(k, row, st);
            }
        }
    }

    void write(LiftoffMergeStats& st, std::vector<std::vector<float>>* concentrations) {
        double sum = 0;
        std::size_t inked = 0;
        for (std::size_t i = 0; i < m_keys.size(); ++i) {
            bool any = false;
            for (int k = 0; k < m_n; ++k) {
                const int m = m_plane[std::size_t(k)];
                if (m < 0) continue;
                float& l = m_maps.liftoffMm[std::size_t(m)][i];
                const std::uint8_t s = m_keys[i].steps[k];
                any |= s != kOff || !std::isnan(l);
                if (toStep(l) == s) continue; // only what changed
                l = s == kOff ? std::numeric_limits<float>::quiet_NaN() : float(s * m_step);
                if (concentrations && std::size_t(m) < concentrations->size())
                    (*concentrations)[std::size_t(m)][i] = s == kOff ? std::numeric_limits<float>::quiet_NaN()
                                                                     : float(m_device.inks[std::size_t(k)].liftoff.concentration(s * m_step));
            }
            if (!any) continue;
            const double d = deltaE2000(m_colours.lab(m_keys[i]), m_ref[i]);
            sum += d, ++inked;
            st.maxDeltaE00 = std::max(st.maxDeltaE00, d);
        }
        st.meanDeltaE00 = inked ? sum / double(inked) : 0.0;
    }

private:
    std::uint8_t toStep(float l) const {
        if (std::isnan(l)) return kOff;
        return std::uint8_t(std::clamp<long>(std::lround(double(l) / m_step), 0, 254));
    }
    // The pixels' inks as the planner will tattoo them, and their colour as separated.
    void readKeys() {
        const std::size_t N = std::size_t(m_W) * std::size_t(m_H);
        m_keys.resize(N);
        m_ref.resize(N);
        m_refSum.resize(N);
        for (std::size_t i = 0; i < N; ++i) {
            std::fill(std::begin(m_keys[i].steps), std::end(m_keys[i].steps), kOff);
            for (int k = 0; k < m_n; ++k)
                if (m_plane[std::size_t(k)] >= 0) m_keys[i].steps[k] = toStep(m_maps.liftoffMm[std::size_t(m_plane[std::size_t(k)])][i]);
            const auto& e = m_colours.at(m_keys[i]);
            m_ref[i] = e.lab, m_refSum[i] = float(e.sum);
        }
    }
    // Whether pixel i with ink k at `s` (kOff: without it) still looks as separated, and holds no
    // more ink than the model allows (Σ c ≤ 1, or what the separation itself asked).
    bool within(std::size_t i, int k, std::uint8_t s) {
        Key t = m_keys[i];
        t.steps[k] = s;
        const auto& e = m_colours.at(t);
        return e.sum <= std::max(1.0, double(m_refSum[i])) + 1e-9 && deltaE2000(e.lab, m_ref[i]) <= m_o.toleranceDeltaE00;
    }
    std::uint8_t& at(int k, std::size_t row, int x) { return m_keys[row + std::size_t(x)].steps[k]; }
    std::vector<std::pair<int, int>> runsOf(int k, std::size_t row) {
        std::vector<std::pair<int, int>> runs;
        for (int x = 0; x < m_W;) {
            if (at(k, row, x) == kOff) { ++x; continue; }
            int e = x;
            while (e + 1 < m_W && at(k, row, e + 1) != kOff) ++e;
            runs.emplace_back(x, e);
            x = e + 1;
        }
        return runs;
    }
    // Pixels a..b of ink k's row set to liftoff step `s`, if every one of them stays within the
    // bound so (else none); how many were set.
    std::size_t setWhereUnseen(int k, std::size_t row, int a, int b, std::uint8_t s) {
        for (int x = a; x <= b; ++x)
            if (!within(row + std::size_t(x), k, s)) return 0;
        for (int x = a; x <= b; ++x) at(k, row, x) = s;
        return std::size_t(b - a + 1);
    }
    // 1. A run the skin would not miss: dropped whole.
    void dropInvisibleRuns(int k, std::size_t row, LiftoffMergeStats& st) {
        for (auto [a, b] : runsOf(k, row)) st.droppedPixels += setWhereUnseen(k, row, a, b, kOff);
    }
    // 2. A short gap between two runs: tattooed faintly, one run instead of two.
    void bridgeShortGaps(int k, std::size_t row, LiftoffMergeStats& st) {
        const auto runs = runsOf(k, row);
        for (std::size_t r = 1; r < runs.size(); ++r) {
            const int a = runs[r - 1].second + 1, b = runs[r].first - 1;
            if (b - a + 1 <= m_o.maxBridgePixels) st.bridgedPixels += setWhereUnseen(k, row, a, b, m_maxStep);
        }
    }
    // 3. A run's faint ends: trimmed while the skin would not miss them.
    void trimFaintEnds(int k, std::size_t row, LiftoffMergeStats& st) {
        for (auto [a, b] : runsOf(k, row)) {
            while (a < b && within(row + std::size_t(a), k, kOff)) at(k, row, a++) = kOff, ++st.droppedPixels;
            while (b > a && within(row + std::size_t(b), k, kOff)) at(k, row, b--) = kOff, ++st.droppedPixels;
        }
    }
    // 4. Along a run, one liftoff for neighbours that look the same at it: the longest stretch
    // from each pixel on at one of its members' liftoffs.
    void levelRuns(int k, std::size_t row, LiftoffMergeStats& st) {
        for (auto [a, b] : runsOf(k, row))
            for (int x = a; x <= b;) {
                std::uint8_t level = at(k, row, x);
                int e = x;
                while (e < b) {
                    const std::uint8_t next = at(k, row, e + 1);
                    if (next == level || within(row + std::size_t(e + 1), k, level)) { ++e; continue; }
                    // The next pixel's own liftoff for the whole stretch so far.
                    bool all = true;
                    for (int u = x; u <= e && all; ++u) all = within(row + std::size_t(u), k, next);
                    if (!all) break;
                    level = next;
                    ++e;
                }
                for (int u = x; u <= e; ++u)
                    if (at(k, row, u) != level) at(k, row, u) = level, ++st.levelledPixels;
                x = e + 1;
            }
    }

    LiftoffMaps& m_maps;
    const Device& m_device;
    LiftoffMergeOptions m_o;
    int m_W, m_H, m_n;
    double m_step;
    std::uint8_t m_maxStep;
    Colours m_colours;
    std::vector<int> m_plane;
    std::vector<Key> m_keys;
    std::vector<Lab> m_ref;
    std::vector<float> m_refSum;
};

} // namespace

LiftoffMergeStats mergeLiftoffsForMachine(LiftoffMaps& maps, const Device& device, const Substrate& substrate,
                                          const MachineProfile& profile, const LiftoffMergeOptions& o,
                                          std::vector<std::vector<float>>* concentrations) {
    LiftoffMergeStats st;
    Merge merge(maps, device, substrate, profile, o);
    merge.count(st.runsBefore, st.changesBefore);
    if (!(o.toleranceDeltaE00 > 0) || maps.width <= 0 || maps.height <= 0) {
        st.runsAfter = st.runsBefore, st.changesAfter = st.changesBefore;
        return st;
    }
    merge.run(st);
    merge.write(st, concentrations);
    merge.count(st.runsAfter, st.changesAfter);
    return st;
}

} // namespace skinscreen
