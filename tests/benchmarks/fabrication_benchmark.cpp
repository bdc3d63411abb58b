// A full-bed design (1435 x 952 machine pixels, four inks) becomes a job (issue: ≤ 2 s).
#include <skinscreen/fabrication/job.h>
#include <skinscreen/library/library.h>
#include <skinscreen/lut/separationlut.h>
#include <skinscreen/lut/previewpipeline.h>

#include <benchmark/benchmark.h>

#include <cmath>

using namespace skinscreen;

namespace {

struct FullBed {
    LiftoffMaps maps;
    FullBed() {
        const PreviewPipeline pipe(referenceDevice(), *findSubstrate("monk-03"), MappingStrategy::Direct);
        const SeparationLut lut = *bakeLut(pipe, 17);
        Image img = Image::filled(1435, 952, 0, 0, 0, 1);
        // Smooth colour fields with flat regions and transparent holes: a busy, real-looking
        // design that covers the whole bed.
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x) {
                float* p = img.pixel(x, y);
                p[0] = 0.5f + 0.5f * std::sin(x * 0.01f);
                p[1] = 0.5f + 0.4f * std::cos(y * 0.013f);
                p[2] = float((x / 60 + y / 60) % 3) / 2.0f;
                p[3] = ((x / 90) % 5 == 4 && (y / 70) % 3 == 1) ? 0.f : 1.f;
            }
        maps = liftoffMapsFromDesign(img, lut, referenceDevice());
    }
};

const FullBed& bed() {
    static const FullBed b;
    return b;
}

void BM_FullBedJob(benchmark::State& state) {
    const MachineProfile profile;
    JobOptions o;
    o.inkOrder = lightToDarkOrder(referenceDevice());
    std::size_t bytes = 0, pixels = 0;
    double hours = 0;
    const FullBed& b = bed(); // the design's maps are made once, outside the timing
    for (auto _ : state) {
        auto job = buildJob(b.maps, profile, {1435 * 0.209, 0, 0}, o);
        bytes = job->gcodeBytes();
        pixels = job->inkedPixels();
        hours = job->estimatedSeconds() / 3600;
        benchmark::DoNotOptimize(job);
    }
    state.counters["gcode_MB"] = double(bytes) / 1e6;
    state.counters["bytes_per_inked_pixel"] = double(bytes) / double(pixels);
    state.counters["bytes_per_bed_pixel"] = double(bytes) / (1435.0 * 952.0 * 4);
    state.counters["estimated_hours"] = hours;
}
BENCHMARK(BM_FullBedJob)->Unit(benchmark::kMillisecond);

// The liftoff maps of the same design from a baked LUT.
void BM_FullBedLiftoffMaps(benchmark::State& state) {
    const PreviewPipeline pipe(referenceDevice(), *findSubstrate("monk-03"), MappingStrategy::Direct);
    const SeparationLut lut = *bakeLut(pipe, 17);
    const Image img = Image::filled(1435, 952, 0.3f, 0.5f, 0.7f, 1);
    for (auto _ : state)
        benchmark::DoNotOptimize(liftoffMapsFromDesign(img, lut, referenceDevice()));
    state.counters["Mpixel/s"] = benchmark::Counter(1435.0 * 952 / 1e6, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_FullBedLiftoffMaps)->Unit(benchmark::kMillisecond);

} // namespace
