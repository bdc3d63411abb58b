// The studio's responsiveness: while a 12 MP design previews, the skin switches and the view
// zooms, how long does the GUI thread stall? An event-loop latency probe (a 2 ms timer whose
// lateness is the stall) runs through the whole scenario; the benchmark reports the maximum and
// the 99th percentile stall in ms (target: no stall above 50 ms). Run:
// QT_QPA_PLATFORM=offscreen build/default/tests/studio_benchmarks
#include <commands/setdesigncommand.h>
#include <commands/setsubstratecommand.h>
#include <displaycolour.h>
#include <mainwindow.h>
#include <previewtask.h>

#include <skinscreen/colormanagement/monitor.h>
#include <skinscreen/library/library.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>

using namespace skinscreen;
using namespace skinscreen::ui;

namespace {

Image design12mp() {
    Image img = Image::filled(4000, 3000, 0, 0, 0, 0);
    std::mt19937 rng(3);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            float* p = img.pixel(x, y);
            const bool inked = (x - 2000) * (x - 2000) / 4 + (y - 1500) * (y - 1500) < 1300 * 1300;
            p[0] = float((x / 16 + rng() % 8) % 256) / 255.f;
            p[1] = float((y / 12 + rng() % 8) % 256) / 255.f;
            p[2] = float(((x + y) / 28 + rng() % 8) % 256) / 255.f;
            p[3] = inked ? 1.f : 0.f;
        }
    return img;
}

void BM_StudioStallsWhileA12MPDesignPreviews(benchmark::State& state) {
    const auto design = std::make_shared<const Image>(design12mp());
    for (auto _ : state) {
        MainWindow w;
        w.resize(1280, 760);
        w.show();
        QSignalSpy done(&w, &MainWindow::previewFinished);
        while (w.isPreviewRunning()) done.wait(50); // the sample's first preview, not measured

        std::vector<double> stalls;
        QElapsedTimer clock;
        clock.start();
        qint64 last = clock.nsecsElapsed();
        QTimer probe;
        probe.setTimerType(Qt::PreciseTimer);
        probe.setInterval(2);
        QObject::connect(&probe, &QTimer::timeout, [&] {
            const qint64 now = clock.nsecsElapsed();
            stalls.push_back(std::max(0.0, (now - last) / 1e6 - 2.0));
            last = now;
        });
        probe.start();

        ProjectDesign src;
        src.storage = ProjectDesign::Storage::Embedded;
        src.fileName = "benchmark-12mp.png";
        w.document()->undoStack()->push(new SetDesignCommand(w.document(), design, src));
        // While it previews: switch skins and zoom the view, as an artist would.
        const char* skins[] = {"monk-05", "monk-08", "cie-tcs13", "monk-02"};
        for (int i = 0; i < 4; ++i) {
            QTest::qWait(400);
            w.document()->undoStack()->push(new SetSubstrateCommand(w.document(), QString::fromLatin1(skins[i])));
            for (int z = 0; z < 3; ++z) {
                w.compareView()->zoomIn();
                QTest::qWait(30);
            }
            w.compareView()->fitToWindow();
        }
        while (w.isPreviewRunning()) done.wait(20);
        QTest::qWait(200);
        probe.stop();
        std::sort(stalls.begin(), stalls.end());
        const double p99 = stalls.empty() ? 0 : stalls[std::size_t(0.99 * double(stalls.size() - 1))];
        state.counters["max_stall_ms"] = stalls.empty() ? 0 : stalls.back();
        state.counters["p99_stall_ms"] = p99;
        state.counters["probes"] = double(stalls.size());
        state.SetIterationTime(clock.nsecsElapsed() / 1e9);
    }
}
BENCHMARK(BM_StudioStallsWhileA12MPDesignPreviews)->Unit(benchmark::kMillisecond)->Iterations(1)->UseManualTime();

// The monitor transform's cost on the preview (issue 20): the LUT apply of a design, then the
// display conversion of its prediction (toDisplayImage: 8-bit QImage, then LittleCMS to the
// monitor), with an sRGB monitor (the identity: nothing to do) and a Display P3 one.
// Arguments: monitor (0 sRGB, 1 Display P3), long side of the design (1024: the proxy of a large
// design; 4000: a 12 MP design at full size).
void BM_PreviewApplyAndDisplay(benchmark::State& state) {
    const bool p3 = state.range(0) == 1;
    const int side = int(state.range(1));
    static const Image full = design12mp();
    const auto design = std::make_shared<const Image>(side >= 4000 ? full : downscaleToFit(full, side));
    auto ctx = PreviewContext::create(referenceDevice(), *findSubstrate("monk-05"), MappingStrategy::Direct, 33);
    ctx->focus = design;
    startLutBake(ctx).waitForFinished();
    if (p3) {
        auto t = MonitorTransform::fromIccProfile(standardIccProfile(StandardRgb::DisplayP3));
        DisplayColour::setMonitor(std::make_shared<const MonitorTransform>(std::move(t).value()));
    } else {
        DisplayColour::setMonitor(nullptr);
    }
    double applyMs = 0, displayMs = 0;
    for (auto _ : state) {
        QElapsedTimer clock;
        clock.start();
        PreviewJob job = startLutApply(ctx, design);
        job.task.waitForFinished();
        applyMs += clock.nsecsElapsed() / 1e6;
        clock.restart();
        QImage shown = toDisplayImage(job.output->predicted);
        benchmark::DoNotOptimize(shown.constBits());
        displayMs += clock.nsecsElapsed() / 1e6;
    }
    DisplayColour::setMonitor(nullptr);
    const double n = double(state.iterations());
    state.counters["apply_ms"] = applyMs / n;
    state.counters["display_ms"] = displayMs / n;
    state.counters["MPix"] = design->pixelCount() / 1e6;
    state.SetLabel(p3 ? "Display P3 monitor" : "sRGB monitor");
}
BENCHMARK(BM_PreviewApplyAndDisplay)
    ->ArgsProduct({{0, 1}, {1024, 4000}})
    ->ArgNames({"p3", "side"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

} // namespace

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("Skin-Screen-Benchmarks"));
    QCoreApplication::setApplicationName(QStringLiteral("studio_benchmarks"));
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
