// Eq. 8 separation throughput: the target is ≥ 50,000 solves/s on one core (issue 2).
// Run: build/default/tests/skinscreen_benchmarks --benchmark_filter=Separat
#include <skinscreen/library/library.h>
#include <skinscreen/separation/separator.h>

#include <benchmark/benchmark.h>

#include <random>

using namespace skinscreen;

namespace {

std::vector<Lab> targets(std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Lab> t;
    for (std::size_t i = 0; i < n; ++i)
        t.push_back(srgbToLab({u(rng), u(rng), u(rng)}));
    return t;
}

void BM_SeparateRandomSrgb(benchmark::State& state, const char* skin) {
    const Device& d = referenceDevice();
    const Mixer mixer(d, *findSubstrate(skin), Colorimeter());
    const Separator sep(mixer, d);
    const auto t = targets(4096, 5);
    std::size_t i = 0;
    double iterations = 0;
    for (auto _ : state) {
        const Separation s = sep.separate(t[i++ & 4095]);
        iterations += s.iterations;
        benchmark::DoNotOptimize(s);
    }
    state.counters["mean_iterations"] = iterations / static_cast<double>(state.iterations());
    state.SetItemsProcessed(state.iterations());
    state.counters["solves_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_SeparateInGamut(benchmark::State& state) {
    const Device& d = referenceDevice();
    const Mixer mixer(d, *findSubstrate("monk-03"), Colorimeter());
    const Separator sep(mixer, d);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(0.0, 0.25);
    std::vector<Lab> t;
    for (int i = 0; i < 4096; ++i) {
        Concentrations c(4);
        c << u(rng), u(rng), u(rng), u(rng);
        t.push_back(mixer.lab(c));
    }
    std::size_t i = 0;
    for (auto _ : state)
        benchmark::DoNotOptimize(sep.separate(t[i++ & 4095]));
    state.SetItemsProcessed(state.iterations());
    state.counters["solves_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// Accuracy beside speed: the mean and worst ΔE00 between the fast solve and the reference.
void BM_SeparationAccuracyVsReference(benchmark::State& state) {
    const Device& d = referenceDevice();
    const Mixer mixer(d, *findSubstrate("monk-05"), Colorimeter());
    const Separator sep(mixer, d);
    const auto t = targets(200, 17);
    double worst = 0, sum = 0;
    for (auto _ : state) {
        worst = sum = 0;
        for (const Lab& x : t) {
            const Separation f = sep.separate(x), r = sep.separateReference(x);
            const double gap = f.deltaE00 > r.deltaE00 ? deltaE2000(f.predicted, r.predicted) : 0.0;
            worst = std::max(worst, gap);
            sum += gap;
        }
    }
    state.counters["mean_gap_dE00"] = sum / t.size();
    state.counters["max_gap_dE00"] = worst;
}

} // namespace

BENCHMARK_CAPTURE(BM_SeparateRandomSrgb, white_silicone, "white-silicone");
BENCHMARK_CAPTURE(BM_SeparateRandomSrgb, monk_05, "monk-05");
BENCHMARK_CAPTURE(BM_SeparateRandomSrgb, monk_10, "monk-10");
BENCHMARK(BM_SeparateInGamut);
BENCHMARK(BM_SeparationAccuracyVsReference)->Iterations(1)->Unit(benchmark::kMillisecond);
