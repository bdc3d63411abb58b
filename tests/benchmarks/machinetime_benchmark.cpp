// Machine time against the needle's own time (issue 17) for three reference designs at 60 mm on
// Monk 05: the sample fish, its outline alone and a solid fill. "pure" is the inked length
// (pixels × pitch) at the tattoo feed; "machine" is GRBL's planner's clock for the job
// (estimateMachineTime), split by what the machine does. Reported, not timed:
//   build/default/tests/studio_benchmarks --benchmark_filter=MachineTime
// SKINSCREEN_MERGE_DELTA_E=0 measures the job without mergeLiftoffsForMachine (issue 32).
// "runs" are the runs onto and off the skin, "height_changes" the liftoff changes along them,
// "raster_bound" the ratio no raster of these runs can beat on the profile's X acceleration:
// every run ends in a reversal from the tattoo feed to rest and back (2 v / a), before any Z.
#include <designloader.h>

#include <skinscreen/fabrication/gcodeinterpreter.h>
#include <skinscreen/fabrication/jobbuilder.h>
#include <skinscreen/library/library.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>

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
    if (const char* m = std::getenv("SKINSCREEN_MERGE_DELTA_E")) r.merge.toleranceDeltaE00 = std::atof(m);
    if (const char* m = std::getenv("SKINSCREEN_MERGE_BRIDGE")) r.merge.maxBridgePixels = std::atoi(m);
    MachineTime t;
    double pure = 0;
    std::size_t runs = 0, changes = 0;
    double zRuns = 0, zChanges = 0;
    DesignSeparation sep;
    for (auto _ : state) {
        auto job = buildJobFromDesign(design, r, {}, &sep);
        if (!job) {
            state.SkipWithError(job.error().message.c_str());
            return;
        }
        t = job->machineTime();
        pure = double(job->inkedPixels()) * r.profile.pixelPitchMm / (r.profile.tattooFeedMmPerMin / 60.0);
        // What the Z time is made of: the runs onto and off the skin, the height changes along them.
        runs = changes = 0;
        zRuns = zChanges = 0;
        for (const JobInk& ink : job->inks) {
            GcodeInterpreter gi;
            std::vector<LineTime> per;
            estimateMachineTime(ink.gcode, job->profile, nullptr, r.profile.cartridgeOffset(ink.id), 15, &per);
            for (std::size_t n = 0; n < ink.gcode.size(); ++n) {
                auto st = gi.execute(ink.gcode[n]);
                if (!st || !st->motion() || !st->gun || std::isnan(st->from[0])) continue;
                const double xy = std::hypot(st->to[0] - st->from[0], st->to[1] - st->from[1]), dz = st->to[2] - st->from[2];
                if (xy > r.profile.skinTransitionMm() || std::abs(dz) < 1e-6) continue;
                const double top = std::max(st->from[2], st->to[2]) - r.profile.cartridgeOffset(ink.id);
                if (top > r.profile.liftoff.maxMm + 1e-3) {
                    runs += dz < 0;
                    zRuns += per[n].seconds;
                } else {
                    ++changes;
                    zChanges += per[n].seconds;
                }
            }
        }
    }
    const double v = r.profile.tattooFeedMmPerMin / 60.0;
    state.counters["runs"] = double(runs);
    state.counters["merge_dropped"] = double(sep.merge.droppedPixels);
    state.counters["merge_bridged"] = double(sep.merge.bridgedPixels);
    state.counters["merge_levelled"] = double(sep.merge.levelledPixels);
    state.counters["merge_mean_de00"] = sep.merge.meanDeltaE00;
    state.counters["height_changes"] = double(changes);
    state.counters["z_runs_min"] = zRuns / 60;       // onto and off the skin
    state.counters["z_changes_min"] = zChanges / 60; // height changes along runs
    state.counters["raster_bound"] = (pure + double(runs) * 2 * v / r.profile.xyAccelMmPerS2) / pure;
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
