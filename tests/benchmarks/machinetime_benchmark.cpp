// Machine time against the needle's own time (issue 17) for three reference designs at 60 mm on
// Monk 05: the sample fish, its outline alone and a solid fill. "pure" is the inked length
// (pixels × pitch) at the tattoo feed; "machine" is GRBL's planner's clock for the job
// (estimateMachineTime), split by what the machine does. Reported, not timed:
//   build/default/tests/studio_benchmarks --benchmark_filter=MachineTime
#include <designloader.h>

#include <skinscreen/fabrication/jobbuilder.h>
#include <skinscreen/library/library.h>

#include <benchmark/benchmark.h>

namespace {

using namespace skinscreen;

Image outlineOf(const Image& d) {
    Image o = Image::filled(d.width, d.height, 0, 0, 0, 0);
    for (int y = 0; y < d.height; ++y)
        for (int x = 0; x < d.width; ++x) {
            const float* p = d.pixel(x, y);
            if (p[3] > 0.5f && p[0] < 0.2f && p[1] < 0.2f && p[2] < 0.2f) std::copy(p, p + 4, o.pixel(x, y));
        }
    return o;
}

Image solidFill(int w, int h) {
    Image o = Image::filled(w, h, 0, 0, 0, 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double u = (x + 0.5) / w - 0.5, v = (y + 0.5) / h - 0.5;
            if (u * u / 0.2 + v * v / 0.2 <= 1) {
                float* p = o.pixel(x, y);
                p[0] = 0.0f, p[1] = 0.66f, p[2] = 0.88f, p[3] = 1; // the fish's cyan
            }
        }
    return o;
}

void machineTime(benchmark::State& state, const Image& design) {
    JobRequest r;
    r.device = referenceDevice();
    r.substrate = *findSubstrate("monk-05");
    r.placement.widthMm = 60;
    MachineTime t;
    double pure = 0;
    for (auto _ : state) {
        auto job = buildJobFromDesign(design, r);
        if (!job) {
            state.SkipWithError(job.error().message.c_str());
            return;
        }
        t = job->machineTime();
        pure = double(job->inkedPixels()) * r.profile.pixelPitchMm / (r.profile.tattooFeedMmPerMin / 60.0);
    }
    state.counters["machine_min"] = t.total() / 60;
    state.counters["pure_min"] = pure / 60;
    state.counters["ratio"] = t.total() / pure;
    state.counters["tattooing_min"] = t.tattooing / 60;
    state.counters["z_min"] = t.z / 60;
    state.counters["hover_min"] = t.hovering / 60;
    state.counters["travel_min"] = (t.travel + t.spinUp) / 60;
}

void BM_MachineTimeFish(benchmark::State& state) { machineTime(state, ui::sampleDesign()); }
void BM_MachineTimeOutline(benchmark::State& state) { machineTime(state, outlineOf(ui::sampleDesign())); }
void BM_MachineTimeSolid(benchmark::State& state) {
    const Image fish = ui::sampleDesign();
    machineTime(state, solidFill(fish.width, fish.height));
}
BENCHMARK(BM_MachineTimeFish)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_MachineTimeOutline)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_MachineTimeSolid)->Unit(benchmark::kMillisecond)->Iterations(1);

} // namespace
