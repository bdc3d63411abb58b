// Whole-image preview (per distinct colour, cached) on one core.
#include <skinscreen/library/library.h>
#include <skinscreen/preview/previewrenderer.h>

#include <benchmark/benchmark.h>

using namespace skinscreen;

static void BM_PreviewGradient(benchmark::State& state) {
    const Device& d = referenceDevice();
    const Mixer mixer(d, *findSubstrate("monk-05"), Colorimeter());
    const Separator sep(mixer, d);
    const PreviewRenderer r(sep);
    const int w = 512, h = 512;
    Image img = Image::filled(w, h, 0, 0, 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* p = img.pixel(x, y);
            p[0] = float(x % 64) / 63.f;
            p[1] = float(y % 64) / 63.f;
            p[2] = float((x / 64 + 8 * (y / 64)) % 64) / 63.f; // 64³ = 262,144 distinct colours
        }
    for (auto _ : state)
        benchmark::DoNotOptimize(r.render(img));
    state.counters["Mpixel_per_s"] = benchmark::Counter(double(w) * h * state.iterations() / 1e6, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PreviewGradient)->Unit(benchmark::kMillisecond)->Iterations(2);
