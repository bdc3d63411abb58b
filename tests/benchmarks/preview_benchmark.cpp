// The tiled preview engine (core/preview): building a design's tiles and pyramid, the whole
// design's prediction tile by tile, and what a view needs after a skin change (the visible
// tiles at the level it shows). Run: build/default/tests/skinscreen_benchmarks --benchmark_filter=Tiled
#include <skinscreen/calibration/fit.h>
#include <skinscreen/calibration/inklab.h>
#include <skinscreen/calibration/target.h>
#include <skinscreen/calibration/virtuallab.h>
#include <skinscreen/coverup/coverup.h>
#include <skinscreen/fabrication/jobbuilder.h>
#include <skinscreen/library/library.h>
#include <skinscreen/skin/replicate.h>
#include <skinscreen/tryon/tryon.h>
#include <skinscreen/ageing/ageing.h>
#include <skinscreen/preview/previewengine.h>

#include <fishdesign.h>
#include <skinscreen/preview/tiledpreview.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <thread>
#include <random>

using namespace skinscreen;

namespace {

Image designOf(int w, int h) {
    Image img = Image::filled(w, h, 0, 0, 0, 0);
    std::mt19937 rng(3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* p = img.pixel(x, y);
            const double dx = (x - w / 2.0) / (w * 0.45), dy = (y - h / 2.0) / (h * 0.45);
            p[0] = float((x / 16 + rng() % 8) % 256) / 255.f;
            p[1] = float((y / 12 + rng() % 8) % 256) / 255.f;
            p[2] = float(((x + y) / 28 + rng() % 8) % 256) / 255.f;
            p[3] = dx * dx + dy * dy < 1 ? 1.f : 0.f;
        }
    return img;
}

const std::shared_ptr<PreviewContext>& baked() {
    static const std::shared_ptr<PreviewContext> ctx = [] {
        auto c = PreviewContext::create(referenceDevice(), *findSubstrate("monk-05"), MappingStrategy::Direct, 33);
        bakePreviewLut(*c, Executor::shared());
        return c;
    }();
    return ctx;
}

// Arguments: the design's long side (4000: 12 MP, 8000: 48 MP).
const std::shared_ptr<const TiledImage>& tiledOf(int side) {
    static std::map<int, std::shared_ptr<const TiledImage>> cache;
    auto& t = cache[side];
    if (!t) t = std::make_shared<const TiledImage>(TiledImage::fromImage(designOf(side, side * 3 / 4), SampleDepth::UInt8));
    return t;
}

void BM_TiledImageBuild(benchmark::State& state) {
    const Image img = designOf(int(state.range(0)), int(state.range(0)) * 3 / 4);
    for (auto _ : state) {
        TiledImage t = TiledImage::fromImage(img, SampleDepth::UInt8);
        benchmark::DoNotOptimize(t.levels());
    }
    state.counters["MPix"] = img.pixelCount() / 1e6;
}

// The whole design at full resolution, the prediction alone, then with every plane.
void BM_TiledPreviewWholeDesign(benchmark::State& state) {
    const auto& design = tiledOf(int(state.range(0)));
    const unsigned planes = state.range(1) ? TilePlanes::All : TilePlanes::Predicted;
    const auto& ctx = baked(); // not timed: the table is baked once
    for (auto _ : state) {
        TiledPreview preview(ctx, design);
        preview.render(0, {0, 0, design->width(), design->height()}, planes);
        benchmark::DoNotOptimize(preview.bytes());
    }
    state.counters["MPix"] = double(design->width()) * design->height() / 1e6;
}

// After a skin change the view (1600 × 1000 screen pixels) shows the whole design fitted: the
// tiles of the level that fits it, nothing more.
void BM_TiledPreviewVisibleAfterASkinChange(benchmark::State& state) {
    const auto& design = tiledOf(int(state.range(0)));
    const double scale = std::min(1600.0 / design->width(), 1000.0 / design->height());
    const int level = design->levelForScale(scale);
    const auto& ctx = baked();
    for (auto _ : state) {
        TiledPreview preview(ctx, design);
        preview.render(level, {0, 0, design->width(level), design->height(level)}, TilePlanes::Predicted);
        benchmark::DoNotOptimize(preview.bytes());
    }
    state.counters["level"] = level;
    state.SetLabel("fitted in 1600 x 1000");
}

// How long each long computation goes on after its RunControl is cancelled, cancelled at a few
// moments into it (the worst of them is the counter; target: 0.2 s): the bake of a new skin
// (its gamut sampling and mapping core, the grid, the refinement), the tiled preview of a 12 MP
// design, and the ICC profile.
template <typename Work> double worstLatency(Work work, std::initializer_list<int> afterMs) {
    double worst = 0;
    for (int ms : afterMs) {
        RunControl run;
        std::thread t([&] { work(run); });
        std::this_thread::sleep_for(std::chrono::milliseconds(ms));
        const auto at = std::chrono::steady_clock::now();
        run.cancel();
        t.join();
        worst = std::max(worst, std::chrono::duration<double>(std::chrono::steady_clock::now() - at).count());
    }
    return worst;
}

void BM_CancelLatency(benchmark::State& state) {
    const auto& ctx = baked();
    const auto& design = tiledOf(4000);
    double bake = 0, tiles = 0, icc = 0;
    for (auto _ : state) {
        bake = worstLatency([](const RunControl& run) {
            auto c = PreviewContext::create(referenceDevice(), *findSubstrate("monk-07"), MappingStrategy::Direct, 33);
            bakePreviewLut(*c, Executor::shared(), run);
        }, {50, 150, 300, 450, 600, 800});
        tiles = worstLatency([&](const RunControl& run) {
            TiledPreview p(ctx, design);
            p.renderAll(TilePlanes::All, Executor::shared(), run);
        }, {20, 80});
        icc = worstLatency([&](const RunControl& run) { (void)bakeIccProfile(*ctx->pipeline, IccProfileOptions{}, Executor::shared(), run); },
                           {50, 300});
    }
    state.counters["bake_s"] = bake;
    state.counters["tiled_preview_s"] = tiles;
    state.counters["icc_s"] = icc;
}

// The other long core computations through the same RunControl (issue 29): calibration, the ink
// lab, replication, the cover-up plan and job building, each cancelled at several points of its
// run; the worst latency of each (target 0.2 s).
void BM_CancelLatencyOfEveryLongComputation(benchmark::State& state) {
    const Device& device = referenceDevice();
    const Substrate& monk08 = *findSubstrate("monk-08");
    const SpectralMeasurements primaries =
        simulateMeasurements(*primariesTarget(device), virtualLabDevice(), virtualLabDevice().base, VirtualLabOptions::noiseFree());
    Image photo = Image::filled(400, 300, 0, 0, 0, 1), fresh = Image::filled(200, 150, 0, 0, 0, 1), old = fresh;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.05f, 0.95f);
    for (Image* img : {&photo, &fresh, &old})
        for (std::size_t i = 0; i < img->pixelCount(); ++i)
            for (int c = 0; c < 3; ++c) img->rgba[4 * i + std::size_t(c)] = u(rng);
    const Substrate& monk03 = *findSubstrate("monk-03");
    const PreviewPipeline oldPipeline(device, monk03, MappingStrategy::Direct);
    const Mixer mixer(device, monk03, Colorimeter());
    const auto fish = skinscreen::testing::fishDesign(1200, 800);
    JobRequest job;
    job.device = device;
    job.substrate = *findSubstrate("monk-05");
    job.placement.widthMm = 120;
    double calibration = 0, inkLab = 0, replication = 0, coverup = 0, building = 0;
    for (auto _ : state) {
        calibration = worstLatency([&](const RunControl& run) {
            CalibrationOptions o;
            o.run = run;
            (void)calibrateDeviceFromMeasurements({&primaries, "primaries.txt"}, nullptr, device, 5, o);
        }, {50, 400, 1500});
        inkLab = worstLatency([&](const RunControl& run) {
            InkLabOptions o;
            o.run = run;
            (void)designInk(device, monk08, colorCheckerTargets(), o);
        }, {50, 400, 1500});
        replication = worstLatency([&](const RunControl& run) {
            ReplicationOptions o;
            o.run = run;
            (void)replicateSkin(photo, device, monk08, o);
        }, {50, 300});
        coverup = worstLatency([&](const RunControl& run) { (void)planCoverup(old, oldPipeline, fresh, mixer, device, {}, {}, run); },
                               {50, 300});
        building = worstLatency([&](const RunControl& run) { (void)buildJobFromDesign(*fish, job, run); }, {50, 300, 900});
    }
    state.counters["calibration_s"] = calibration;
    state.counters["ink_lab_s"] = inkLab;
    state.counters["replication_s"] = replication;
    state.counters["coverup_s"] = coverup;
    state.counters["job_building_s"] = building;
}

} // namespace

BENCHMARK(BM_CancelLatency)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_CancelLatencyOfEveryLongComputation)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_TiledImageBuild)->Arg(4000)->Arg(8000)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_TiledPreviewWholeDesign)->ArgsProduct({{4000}, {0, 1}})->ArgNames({"side", "all_planes"})->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_TiledPreviewVisibleAfterASkinChange)->Arg(4000)->Arg(8000)->Unit(benchmark::kMillisecond)->Iterations(5)->UseRealTime();

// Tools ▸ Try On…: one corner's move re-renders the view's copy of the photo (at most 1,600 px:
// 1600 × 1067 of a 24 MP phone photo) with the layer shrunk to 1,024 px, the design over about
// 40 % of it (target ≤ 50 ms on two cores). Each iteration moves the top-left corner a pixel.
void BM_TryOnCornerMove(benchmark::State& state) {
    const Image photo = Image::filled(1600, 1067, 0.55f, 0.40f, 0.31f, 1.f);
    const Image design = *skinscreen::testing::fishDesign(2400, 1600);
    Image predicted = design; // the layer's cost does not depend on its colours
    for (std::size_t p = 0; p < predicted.pixelCount(); ++p) predicted.rgba[p * 4 + 3] = 1.f;
    auto layer = TryOnLayer::fromPrediction(design, predicted, Lab{55, 14, 20});
    if (!layer) {
        state.SkipWithError(layer.error().message.c_str());
        return;
    }
    const TryOnLayer shown = layer->shrunk(1024);
    TryOnPlacement placement;
    placement.corners = {{{300, 180}, {1290, 230}, {1250, 880}, {340, 850}}};
    std::size_t tattooed = 0;
    for (auto _ : state) {
        placement.corners[0].x += 1;
        auto r = renderTryOn(photo, shown, placement);
        if (!r) {
            state.SkipWithError(r.error().message.c_str());
            return;
        }
        tattooed = r->tattooedPixels;
        benchmark::DoNotOptimize(r->image.rgba.data());
    }
    state.counters["tattooed_pixels"] = double(tattooed);
}
BENCHMARK(BM_TryOnCornerMove)->Unit(benchmark::kMillisecond)->Iterations(20)->UseRealTime();

// The studio's age slider on a 12 MP design (4000 × 3000, 300 mm wide) at screen resolution: the
// view's 1,024-pixel copy is separated once, then each step spreads and fades its inks and
// colours them through the model (target ≤ 100 ms a step on two cores).
void BM_AgeSliderStep(benchmark::State& state) {
    auto ctx = PreviewContext::create(referenceDevice(), *findSubstrate("monk-05"), MappingStrategy::Direct, 17);
    if (!bakePreviewLut(*ctx, Executor::shared())) {
        state.SkipWithError("the bake failed");
        return;
    }
    const auto design = skinscreen::testing::fishDesign(4000, 3000);
    const Image view = downscaleToFit(*design, 1024);
    auto in = ageingInput(view, ctx->lut, referenceDevice(), ctx->pipeline->substrateLab(), 300);
    if (!in) {
        state.SkipWithError(in.error().message.c_str());
        return;
    }
    const ConcentrationColours colours(Mixer(referenceDevice(), *findSubstrate("monk-05"), Colorimeter()));
    double years = 0;
    std::size_t risks = 0;
    for (auto _ : state) {
        years = years >= 30 ? 1 : years + 1;
        auto aged = ageDesign(*in, referenceDevice(), colours, years, AgeingSettings{}, AgeingOutputs{.deltaE00 = false, .details = true});
        if (!aged) {
            state.SkipWithError(aged.error().message.c_str());
            return;
        }
        risks = aged->atRisk.size();
        benchmark::DoNotOptimize(aged->image.rgba.data());
    }
    state.counters["details_at_risk"] = double(risks);
}
BENCHMARK(BM_AgeSliderStep)->Unit(benchmark::kMillisecond)->Iterations(30)->UseRealTime();
