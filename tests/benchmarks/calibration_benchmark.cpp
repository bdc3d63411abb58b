// The calibration fits (issue: "full Eq. 4 fit on 70 patches in a few seconds").
#include <skinscreen/calibration/fit.h>
#include <skinscreen/calibration/virtuallab.h>
#include <skinscreen/library/library.h>

#include <benchmark/benchmark.h>

using namespace skinscreen;

namespace {

struct LabData {
    CalibrationTarget primaries = *primariesTarget(referenceDevice());
    CalibrationTarget ramps = *rampsTarget(referenceDevice());
    SpectralMeasurements p = simulateMeasurements(primaries, virtualLabDevice(), virtualLabDevice().base, {});
    SpectralMeasurements r = simulateMeasurements(ramps, virtualLabDevice(), virtualLabDevice().base, {});
    MatchedMeasurements mp = *matchMeasurements(primaries, p, "p");
    MatchedMeasurements mr = *matchMeasurements(ramps, r, "r");
};

const LabData& lab() {
    static const LabData d;
    return d;
}

// Eq. 4 on the 70 primaries patches, four starts (what `skinscreen calibrate` runs once).
void BM_FitPrimaries70(benchmark::State& state) {
    CalibrationOptions o;
    o.threads = static_cast<int>(state.range(0));
    for (auto _ : state) {
        auto f = fitPrimaries(lab().mp, referenceDevice(), o);
        benchmark::DoNotOptimize(f);
        state.counters["train_mean_dE00"] = ErrorStats::of(f->training).mean;
    }
}
BENCHMARK(BM_FitPrimaries70)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// Eq. 5 on the 80 ramp patches with the liftoff-model fit.
void BM_FitRamps80(benchmark::State& state) {
    const auto dev = fitPrimaries(lab().mp, referenceDevice());
    for (auto _ : state)
        benchmark::DoNotOptimize(fitRamps(lab().mr, dev->device));
}
BENCHMARK(BM_FitRamps80)->Unit(benchmark::kMillisecond);

// The whole calibration: 5-fold cross-validation, the final fit and the ramps.
void BM_CalibrateDevice5Fold(benchmark::State& state) {
    CalibrationOptions o;
    o.threads = 2;
    for (auto _ : state)
        benchmark::DoNotOptimize(calibrateDevice(lab().mp, &lab().mr, referenceDevice(), 5, o));
}
BENCHMARK(BM_CalibrateDevice5Fold)->Unit(benchmark::kMillisecond)->Iterations(1);

} // namespace
