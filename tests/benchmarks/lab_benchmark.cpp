// The lab (issue 18): the ink lab on a dark skin, and a skin photo replicated. Run:
// build/default/tests/skinscreen_benchmarks --benchmark_filter=Lab
#include <skinscreen/calibration/inklab.h>
#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/km/mixing.h>
#include <skinscreen/library/library.h>
#include <skinscreen/skin/replicate.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

using namespace skinscreen;

// Eq. 11 for the 24 ColorChecker colours on Monk 08, every start, and the gamuts before and after.
void BM_LabInkDesign(benchmark::State& state) {
    const Substrate& skin = *findSubstrate("monk-08");
    double mean = 0;
    for (auto _ : state) {
        auto r = designInk(referenceDevice(), skin, colorCheckerTargets());
        mean = r ? r->meanAfter : -1;
    }
    state.counters["targets_mean_dE00_after"] = mean;
}
BENCHMARK(BM_LabInkDesign)->Unit(benchmark::kMillisecond)->Iterations(1);

// A 2 MP photo of model skin with sensor noise (so that it has as many colours as a real photo:
// the replication separates each distinct 8-bit colour once).
void BM_LabReplicate2MP(benchmark::State& state) {
    const Substrate& skin = *findSubstrate("monk-03");
    const Mixer mixer(referenceDevice(), skin, Colorimeter());
    const int w = 1600, h = 1250;
    Image photo = Image::filled(w, h, 0, 0, 0, 1);
    std::mt19937 rng(3);
    std::normal_distribution<float> noise(0, 0.006f);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double r = std::hypot(x - 800.0, (y - 625.0) * 1.2) / 500.0, m = std::max(0.0, 1 - r * r);
            Concentrations c(4);
            c << 0.004 + 0.01 * m, 0.01 + 0.03 * m, 0.02 + 0.05 * m, 0.005 + 0.02 * m * m;
            const Rgb e = labToSrgb(mixer.lab(c));
            float* p = photo.pixel(x, y);
            p[0] = float(e.r) + noise(rng), p[1] = float(e.g) + noise(rng), p[2] = float(e.b) + noise(rng);
        }
    std::size_t pixels = 0;
    double mean = 0;
    for (auto _ : state) {
        auto r = replicateSkin(photo, referenceDevice(), skin);
        pixels = r ? r->stats.pixels : 0;
        mean = r ? r->stats.mean : -1;
    }
    state.counters["Mpixel"] = double(pixels) / 1e6;
    state.counters["mean_dE00"] = mean;
}
BENCHMARK(BM_LabReplicate2MP)->Unit(benchmark::kMillisecond)->Iterations(1);
