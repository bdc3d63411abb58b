// Click-to-recolour (issue 15): proposals within 200 ms of the click on a 12 MP design, and a
// dragged colour re-previewed on a view-sized proxy at 30 frames/s or more. The palette fit runs
// once per design, in the background (measured too). Run:
// build/default/tests/skinscreen_benchmarks --benchmark_filter=Recolour
#include <skinscreen/library/library.h>
#include <skinscreen/lut/separationlut.h>
#include <skinscreen/recolour/recolour.h>

#include <benchmark/benchmark.h>

#include <fishdesign.h>

#include <cmath>
#include <memory>

using namespace skinscreen;

namespace {

// A 4000 × 3000 fish like the sample (2 × 2 supersampled, a wavy belly edge).
std::shared_ptr<const Image> fish12mp() {
    static const std::shared_ptr<const Image> img = skinscreen::testing::fishDesign(4000, 3000, 2, false, true);
    return img;
}

struct Setup {
    std::shared_ptr<const DesignPalette> palette;
    SeparationLut lut;
    Lab skin;
};

const Setup& setup() {
    static const Setup s = [] {
        Setup x;
        x.palette = std::make_shared<const DesignPalette>(DesignPalette::fit(fish12mp()).value());
        const PreviewPipeline pipe(referenceDevice(), *findSubstrate("monk-08"), MappingStrategy::Adapted);
        x.lut = bakeLut(pipe, 33).value();
        x.skin = pipe.substrateLab();
        return x;
    }();
    return s;
}

} // namespace

// Once per design, in the background: the histogram, k-means, triads and every pixel's sail colour.
void BM_RecolourFitPalette12MP(benchmark::State& state) {
    const auto design = fish12mp();
    for (auto _ : state) benchmark::DoNotOptimize(DesignPalette::fit(design));
}

// The same from the design in 8-bit tiles, as the studio keeps it (a band of rows decoded at a
// time), and the recoloured design made in tiles.
void BM_RecolourFitPalette12MPTiled(benchmark::State& state) {
    const auto tiles = std::make_shared<const TiledImage>(TiledImage::fromImage(*fish12mp(), SampleDepth::UInt8));
    for (auto _ : state) benchmark::DoNotOptimize(DesignPalette::fit(tiles));
}
void BM_RecolourRenderTiled12MP(benchmark::State& state) {
    const auto tiles = std::make_shared<const TiledImage>(TiledImage::fromImage(*fish12mp(), SampleDepth::UInt8));
    const auto palette = DesignPalette::fit(tiles).value();
    std::vector<Rgb> colours = palette.originalColours();
    colours[0] = {0.9, 0.2, 0.6};
    for (auto _ : state) benchmark::DoNotOptimize(palette.renderTiled(colours));
}

// The click: the key under the pointer, every key reviewed, the skin's gamut sampled from the
// preview's table (33³ design colours) and Eq. 9 searched over it.
void BM_RecolourClickToProposals12MP(benchmark::State& state) {
    const Setup& s = setup();
    std::size_t proposals = 0;
    for (auto _ : state) {
        const int key = s.palette->keyAt(2000, 2300); // the belly
        const std::vector<Rgb> colours = s.palette->originalColours();
        const auto reports = reviewKeys(colours, s.lut, s.skin);
        const SkinGamutSamples gamut = sampleGamut(s.lut);
        std::vector<Lab> drawn;
        for (const KeyColour& k : s.palette->keys()) drawn.push_back(k.lab);
        auto p = proposeReplacements(colours, drawn, reports, key, gamut, s.skin);
        proposals = p ? p->size() : 0;
        benchmark::DoNotOptimize(p);
    }
    state.counters["proposals"] = double(proposals);
}

// Dragging a vertex: the proxy (1024 × 768) recoloured and previewed through the table, a frame.
void BM_RecolourDragProxyFrame(benchmark::State& state) {
    const Setup& s = setup();
    const Image proxy = downscaleToFit(*fish12mp(), 1024);
    std::vector<Rgb> colours = s.palette->originalColours();
    Image out;
    PreviewImages shown = PreviewImages::allocate(proxy.width, proxy.height);
    int frame = 0;
    for (auto _ : state) {
        colours[0].r = 0.3 + 0.2 * std::sin(frame++ * 0.1); // the drag moves the vertex each frame
        s.palette->renderProxy(colours, proxy, out);
        PreviewStats stats;
        applyLutRows(s.lut, s.skin, out, 0, out.height, shown, stats);
        benchmark::DoNotOptimize(shown.predicted.rgba.data());
    }
    state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_RecolourFitPalette12MP)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_RecolourFitPalette12MPTiled)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_RecolourRenderTiled12MP)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_RecolourClickToProposals12MP)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RecolourDragProxyFrame)->Unit(benchmark::kMillisecond);
