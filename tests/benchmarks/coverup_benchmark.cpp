// Cover-ups (issue 16): a 12 MP old/new pair planned in about a second. The old tattoo is the
// fish, the new design the same fish shifted and recoloured, so that thousands of distinct
// (old, new) pairs meet along the anti-aliased edges. Run:
// build/default/tests/skinscreen_benchmarks --benchmark_filter=Coverup
#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/coverup/coverup.h>
#include <skinscreen/library/library.h>

#include <benchmark/benchmark.h>

#include <fishdesign.h>

using namespace skinscreen;

void BM_CoverupPlan12MP(benchmark::State& state) {
    const auto old = skinscreen::testing::fishDesign(4000, 3000, 2, false, true);
    Image fresh = *skinscreen::testing::fishDesign(4000, 3000, 2, true, false);
    for (std::size_t i = 0; i < fresh.pixelCount(); ++i) { // cyan becomes a dark red
        float* p = fresh.rgba.data() + 4 * i;
        const float g = p[1];
        p[1] = p[0] * 0.3f, p[0] = 0.25f + 0.5f * g, p[2] *= 0.4f;
    }
    const Substrate& skin = *findSubstrate("monk-03");
    const PreviewPipeline oldPipeline(referenceDevice(), skin, MappingStrategy::Direct);
    const Mixer mixer(referenceDevice(), skin, Colorimeter());
    std::size_t pairs = 0;
    double mean = 0, naive = 0;
    for (auto _ : state) {
        auto plan = planCoverup(*old, oldPipeline, fresh, mixer, referenceDevice());
        pairs = plan ? plan->pairs.size() : 0;
        mean = plan ? plan->meanDeltaE : 0;
        naive = plan ? plan->naiveMeanDeltaE : 0;
        benchmark::DoNotOptimize(plan);
    }
    state.counters["pairs"] = double(pairs);
    state.counters["plan_mean_dE00"] = mean;
    state.counters["rule_mean_dE00"] = naive;
}
BENCHMARK(BM_CoverupPlan12MP)->Unit(benchmark::kMillisecond)->Iterations(1);
