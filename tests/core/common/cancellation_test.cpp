// Issue 29: every long core computation takes one RunControl and stops soon after it is
// cancelled, saying it was cancelled: calibration, the ink lab, replication, the cover-up plan
// and job building (the preview's bake, apply and ICC bake: previewengine_test.cpp). How soon is
// a benchmark's figure (BM_CancelLatency, target 0.2 s); the bound here catches a computation
// that does not stop, on a loaded machine too.
#include <skinscreen/calibration/fit.h>
#include <skinscreen/calibration/inklab.h>
#include <skinscreen/calibration/target.h>
#include <skinscreen/calibration/virtuallab.h>
#include <skinscreen/coverup/coverup.h>
#include <skinscreen/fabrication/jobbuilder.h>
#include <skinscreen/library/library.h>
#include <skinscreen/skin/replicate.h>

#include <fishdesign.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <random>
#include <thread>

using namespace skinscreen;

namespace {

struct Latency {
    double seconds = -1;  ///< from the cancel to the return
    bool started = false; ///< the work had reported progress before the cancel
    bool cancelled = false; ///< it returned ErrorCode::Cancelled
};

// Runs `work(run)` on a thread, cancels it once it has reported progress (and `after` more), and
// measures how long it went on.
template <typename Work> Latency cancelOnceRunning(Work work, std::chrono::milliseconds after = std::chrono::milliseconds(30)) {
    std::atomic<bool> reported{false};
    RunControl run([&](double, const Message&) { reported = true; });
    Latency l;
    std::atomic<bool> finished{false};
    std::thread t([&] {
        l.cancelled = work(run);
        finished = true;
    });
    const auto start = std::chrono::steady_clock::now();
    while (!reported && !finished && std::chrono::steady_clock::now() - start < std::chrono::seconds(30))
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    std::this_thread::sleep_for(after);
    l.started = reported && !finished;
    const auto at = std::chrono::steady_clock::now();
    run.cancel();
    t.join();
    l.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - at).count();
    return l;
}

template <typename T> bool isCancelled(const Result<T>& r) { return !r.ok() && r.error().code == ErrorCode::Cancelled; }

Image colourful(int w, int h, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.05f, 0.95f);
    Image img = Image::filled(w, h, 0, 0, 0, 1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* p = img.pixel(x, y);
            p[0] = u(rng), p[1] = u(rng), p[2] = u(rng);
        }
    return img;
}

void expectQuick(const char* what, const Latency& l) {
    std::printf("%s: stopped %.3f s after the cancel\n", what, l.seconds);
    EXPECT_TRUE(l.started) << what << " finished before it could be cancelled: give it more work";
    EXPECT_TRUE(l.cancelled) << what << " did not say it was cancelled";
    EXPECT_LT(l.seconds, 0.5) << what;
}

} // namespace

TEST(Cancellation, EveryLongCoreComputationStopsSoonAfterItsRunControlIsCancelled) {
    const Device& device = referenceDevice();
    const Substrate& monk08 = *findSubstrate("monk-08");
    {
        const CalibrationTarget target = *primariesTarget(device);
        const SpectralMeasurements m = simulateMeasurements(target, virtualLabDevice(), virtualLabDevice().base, VirtualLabOptions::noiseFree());
        expectQuick("calibration", cancelOnceRunning([&](const RunControl& run) {
                        CalibrationOptions o;
                        o.run = run;
                        return isCancelled(calibrateDeviceFromMeasurements({&m, "primaries.txt"}, nullptr, device, 5, o));
                    }));
    }
    expectQuick("ink lab", cancelOnceRunning([&](const RunControl& run) {
                    InkLabOptions o;
                    o.run = run;
                    return isCancelled(designInk(device, monk08, colorCheckerTargets(), o));
                }));
    {
        const Image photo = colourful(400, 300, 7); // 120 000 distinct colours, each separated once
        expectQuick("replication", cancelOnceRunning([&](const RunControl& run) {
                        ReplicationOptions o;
                        o.run = run;
                        return isCancelled(replicateSkin(photo, device, monk08, o));
                    }));
    }
    {
        const Image oldDesign = colourful(200, 150, 3), newDesign = colourful(200, 150, 4);
        const Substrate& skin = *findSubstrate("monk-03");
        const PreviewPipeline oldPipeline(device, skin, MappingStrategy::Direct);
        const Mixer mixer(device, skin, Colorimeter());
        expectQuick("cover-up plan", cancelOnceRunning([&](const RunControl& run) {
                        return isCancelled(planCoverup(oldDesign, oldPipeline, newDesign, mixer, device, {}, {}, run));
                    }));
    }
    {
        const auto fish = skinscreen::testing::fishDesign(1200, 800);
        JobRequest r;
        r.device = device;
        r.substrate = *findSubstrate("monk-05");
        r.placement.widthMm = 120;
        expectQuick("job building", cancelOnceRunning([&](const RunControl& run) { return isCancelled(buildJobFromDesign(*fish, r, run)); }));
    }
}
