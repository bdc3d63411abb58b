// Preview LUT: applying a baked 33³ table to a 12-megapixel RGB8 image (target ≥ 100 Mpixel/s
// per core), beside LittleCMS 2 applying an equivalent 33³ device link; and baking the table on
// 2 cores (target ≤ 0.5 s), and refining it for a new design. Run:
// build/default/tests/skinscreen_benchmarks --benchmark_filter=Lut
#include <skinscreen/library/library.h>
#include <skinscreen/lut/iccprofile.h>
#include <skinscreen/lut/separationlut.h>
#include <skinscreen/preview/previewengine.h>

#include <benchmark/benchmark.h>
#include <lcms2.h>

#include <memory>
#include <random>
#include <thread>

using namespace skinscreen;

namespace {

constexpr std::size_t kPixels = 4000 * 3000; // 12 MP

const SeparationLut& sharedLut() {
    static const SeparationLut lut = [] {
        const PreviewPipeline pipe(referenceDevice(), *findSubstrate("monk-05"), MappingStrategy::Direct);
        return bakeLut(pipe, 33).value();
    }();
    return lut;
}

const std::vector<std::uint8_t>& image12mp() {
    static const std::vector<std::uint8_t> img = [] {
        std::vector<std::uint8_t> v(kPixels * 3);
        std::mt19937 rng(1);
        // Smooth gradients with noise: a photo-like access pattern, not a cache-friendly constant.
        for (std::size_t i = 0; i < kPixels; ++i) {
            const std::size_t x = i % 4000, y = i / 4000;
            v[i * 3 + 0] = std::uint8_t((x / 16 + rng() % 8) & 255);
            v[i * 3 + 1] = std::uint8_t((y / 12 + rng() % 8) & 255);
            v[i * 3 + 2] = std::uint8_t(((x + y) / 28 + rng() % 8) & 255);
        }
        return v;
    }();
    return img;
}

// The same 12 MP image as a design (float RGBA), for the footprint and the refocus.
const Image& design12mp() {
    static const Image img = [] {
        const auto& bytes = image12mp();
        Image d = Image::filled(4000, 3000, 0, 0, 0, 1);
        for (std::size_t i = 0; i < kPixels; ++i)
            for (int c = 0; c < 3; ++c)
                d.rgba[i * 4 + c] = bytes[i * 3 + c] / 255.f;
        return d;
    }();
    return img;
}

void BM_LutApplyRgb8_12MP(benchmark::State& state) {
    const SeparationLut& lut = sharedLut();
    const auto& src = image12mp();
    std::vector<std::uint8_t> dst(src.size());
    for (auto _ : state) {
        applyLutRgb8(lut, src.data(), dst.data(), kPixels, 3, 3);
        benchmark::ClobberMemory();
    }
    state.counters["Mpixel_per_s"] = benchmark::Counter(double(kPixels) * state.iterations() / 1e6, benchmark::Counter::kIsRate);
}

struct LcmsCloser {
    void operator()(void* p) const { cmsDeleteTransform(p); }
};

void BM_LittleCmsDeviceLink33_12MP(benchmark::State& state) {
    const SeparationLut& lut = sharedLut();
    // The same 33³ table as a LittleCMS device link (RGB → RGB CLUT stage).
    const int N = lut.size;
    std::vector<cmsUInt16Number> table(lut.nodeCount() * 3);
    // LittleCMS orders CLUT nodes with the first channel slowest; ours has red fastest.
    std::size_t k = 0;
    for (int r = 0; r < N; ++r)
        for (int g = 0; g < N; ++g)
            for (int b = 0; b < N; ++b) {
                const std::size_t i = (std::size_t(b) * N + g) * N + r;
                for (int c = 0; c < 3; ++c)
                    table[k++] = cmsUInt16Number(lut.display[i * 3 + c] * 65535.f + 0.5f);
            }
    cmsPipeline* pipe = cmsPipelineAlloc(nullptr, 3, 3);
    cmsPipelineInsertStage(pipe, cmsAT_BEGIN, cmsStageAllocCLut16bit(nullptr, N, 3, 3, table.data()));
    cmsHPROFILE link = cmsCreateProfilePlaceholder(nullptr);
    cmsSetDeviceClass(link, cmsSigLinkClass);
    cmsSetColorSpace(link, cmsSigRgbData);
    cmsSetPCS(link, cmsSigRgbData);
    cmsWriteTag(link, cmsSigAToB0Tag, pipe);
    std::unique_ptr<void, LcmsCloser> xf(
        cmsCreateTransform(link, TYPE_RGB_8, nullptr, TYPE_RGB_8, INTENT_PERCEPTUAL, 0));
    cmsPipelineFree(pipe);
    cmsCloseProfile(link);
    if (!xf) {
        state.SkipWithError("LittleCMS could not build the device link");
        return;
    }
    const auto& src = image12mp();
    std::vector<std::uint8_t> dst(src.size());
    for (auto _ : state) {
        cmsDoTransform(xf.get(), src.data(), dst.data(), static_cast<cmsUInt32Number>(kPixels));
        benchmark::ClobberMemory();
    }
    state.counters["Mpixel_per_s"] = benchmark::Counter(double(kPixels) * state.iterations() / 1e6, benchmark::Counter::kIsRate);
}

// The refinement's two stages on two workers, in interleaved chunks of points as on the studio's
// thread pool.
void refineOnTwoThreads(SeparationLut& lut, const PreviewPipeline& pipe, const LutFocus* focus) {
    LutRefiner::Options options;
    options.focus = focus;
    LutRefiner refiner(lut, options);
    do {
        constexpr std::size_t kChunk = 256;
        auto refine = [&](std::size_t first) {
            for (std::size_t p = first * kChunk; p < refiner.pointCount(); p += 2 * kChunk)
                refiner.evaluate(pipe, p, p + kChunk);
        };
        std::thread r0(refine, 0), r1(refine, 1);
        r0.join();
        r1.join();
    } while (refiner.nextStage());
    refiner.apply();
}

// state.range(0): strategy; state.range(1): LUT size (17 = the studio's first look, 33);
// state.range(2): 0 Monk 05, 1 Monk 08 (a dark skin, where the refinement has most to do).
void BM_LutBake_TwoThreads(benchmark::State& state) {
    const auto strategy = static_cast<MappingStrategy>(state.range(0));
    const int size = static_cast<int>(state.range(1));
    const char* skin = state.range(2) ? "monk-08" : "monk-05";
    const PreviewPipeline pipe(referenceDevice(), *findSubstrate(skin), strategy);
    std::size_t refined = 0;
    for (auto _ : state) {
        SeparationLut lut = SeparationLut::allocate(size, pipe.device().inkCount());
        // Two workers take interleaved blue slices, as the studio's thread pool does, then
        // interleaved chunks of the refinement's points.
        auto work = [&](int first) {
            for (int b = first; b < size; b += 2)
                bakeLutSlices(lut, pipe, b, b + 1);
        };
        std::thread t0(work, 0), t1(work, 1);
        t0.join();
        t1.join();
        refineOnTwoThreads(lut, pipe, nullptr);
        refined = lut.refinedCells();
        benchmark::DoNotOptimize(lut.display.data());
    }
    state.counters["refined_cells"] = double(refined);
    state.SetLabel(toString(strategy) + " on " + skin);
}

// What a new design costs once the grid is baked (the studio keeps it): the design's footprint
// over a 12 MP image and the refinement for it, on two threads. state.range(0): strategy, on
// Monk 08.
void BM_LutRefocus12MP_TwoThreads(benchmark::State& state) {
    const auto strategy = static_cast<MappingStrategy>(state.range(0));
    const PreviewPipeline pipe(referenceDevice(), *findSubstrate("monk-08"), strategy);
    SeparationLut grid = SeparationLut::allocate(33, pipe.device().inkCount());
    bakeLutSlices(grid, pipe, 0, 33);
    const Image& design = design12mp();
    std::size_t refined = 0, footprint = 0;
    for (auto _ : state) {
        SeparationLut lut = grid;
        const LutFocus focus = LutFocus::ofImage(design, 33);
        refineOnTwoThreads(lut, pipe, &focus);
        refined = lut.refinedCells();
        footprint = focus.cellCount();
        benchmark::DoNotOptimize(lut.blocks.data());
    }
    state.counters["footprint_cells"] = double(footprint);
    state.counters["refined_cells"] = double(refined);
    state.SetLabel(toString(strategy) + " on monk-08");
}

void BM_LutFocus12MP(benchmark::State& state) {
    const Image& img = design12mp();
    for (auto _ : state)
        benchmark::DoNotOptimize(LutFocus::ofImage(img, 33).used.data());
    state.counters["Mpixel_per_s"] = benchmark::Counter(double(kPixels) * state.iterations() / 1e6, benchmark::Counter::kIsRate);
}

// The ICC output profile of a skin (File > Export > ICC Profile, `skinscreen icc`), on one thread:
// the forward table (25^4 model evaluations) and the three 33^3 inverse tables (a pipeline
// evaluation and a colorimetric separation per node). The studio spreads the inverse nodes over
// its worker pool. state.range(0): strategy, on Monk 08.
void BM_IccProfile(benchmark::State& state) {
    const auto strategy = static_cast<MappingStrategy>(state.range(0));
    const PreviewPipeline pipe(referenceDevice(), *findSubstrate("monk-08"), strategy);
    std::size_t bytes = 0;
    for (auto _ : state) {
        auto profile = buildIccProfile(pipe);
        bytes = profile.ok() ? profile->size() : 0;
        benchmark::DoNotOptimize(bytes);
    }
    state.counters["bytes"] = double(bytes);
    state.SetLabel(toString(strategy) + " on monk-08");
}

void BM_PipelineBuild(benchmark::State& state) {
    for (auto _ : state)
        benchmark::DoNotOptimize(PreviewPipeline(referenceDevice(), *findSubstrate("monk-05"), MappingStrategy::Direct));
}

// What a change to a skin the studio has not seen costs before its first look (issue 29): the
// skin's gamut and the 17³ table, the white sheet's gamut already kept. arg 0: the sketch
// (GamutSamplingOptions::sketch(), the grid unrefined); arg 1: the full gamut and refined table,
// both now on the executor (the gamut was built on one thread inside the pipeline before).
void BM_FirstTableOfANewSkin(benchmark::State& state) {
    static const char* skins[] = {"monk-02", "monk-05", "monk-08"};
    const char* skin = skins[state.range(1)];
    const Device& device = referenceDevice();
    static const auto white = std::make_shared<const GamutDescriptor>(GamutDescriptor::fromDevice(device, device.base));
    for (auto _ : state) {
        auto ctx = PreviewContext::create(device, *findSubstrate(skin), MappingStrategy::Direct, state.range(0) == 0 ? kSketchLutSize : 17);
        ctx->sketch = state.range(0) == 0;
        ctx->whiteGamut = white;
        if (!bakePreviewLut(*ctx, Executor::shared())) state.SkipWithError("bake failed");
    }
    state.SetLabel(std::string(state.range(0) == 0 ? "sketch" : "full") + " on " + skin);
}

} // namespace

BENCHMARK(BM_FirstTableOfANewSkin)->ArgsProduct({{0, 1}, {0, 1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_LutApplyRgb8_12MP)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LittleCmsDeviceLink33_12MP)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LutBake_TwoThreads)
    ->Args({static_cast<int>(MappingStrategy::Direct), 33, 0})
    ->Args({static_cast<int>(MappingStrategy::Morph), 33, 0})
    ->Args({static_cast<int>(MappingStrategy::Sgck), 33, 0})
    ->Args({static_cast<int>(MappingStrategy::Direct), 17, 0})
    ->Args({static_cast<int>(MappingStrategy::Direct), 33, 1})
    ->Args({static_cast<int>(MappingStrategy::Hpminde), 33, 1})
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);
BENCHMARK(BM_LutRefocus12MP_TwoThreads)
    ->Arg(static_cast<int>(MappingStrategy::Sgck))
    ->Arg(static_cast<int>(MappingStrategy::Hpminde))
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);
BENCHMARK(BM_LutFocus12MP)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_IccProfile)
    ->Arg(static_cast<int>(MappingStrategy::Direct))
    ->Arg(static_cast<int>(MappingStrategy::Sgck))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);
BENCHMARK(BM_PipelineBuild)->Unit(benchmark::kMillisecond)->Iterations(3);
