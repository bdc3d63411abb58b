// The studio's responsiveness: while a 12 MP (and a 48 MP) design previews, the skin switches,
// the view zooms and pans, the strategy changes and a key colour is dragged, how long does the
// GUI thread stall? An event-loop latency probe (a 2 ms timer whose lateness is the stall) runs
// through the whole scenario; the benchmark reports the maximum and the 99th percentile stall in
// ms (targets: max ≤ 50, p99 ≤ 16), the time to the first look and, at 48 MP, the time to open
// the file and the peak resident memory. Run:
// QT_QPA_PLATFORM=offscreen build/default/tests/studio_benchmarks
#include <compareview.h>
#include <displaycolour.h>
#include <mainwindow.h>
#include <previewcontroller.h>
#include <previewtask.h>
#include <recolourcontroller.h>
#include <tryonview.h>

#include "peakmemory.h"

#include <skinscreen/io/image.h>

#include <skinscreen/colormanagement/monitor.h>
#include <skinscreen/library/library.h>
#include <skinscreen/preview/tiledpreview.h>

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <thread>

#include <execinfo.h>
#include <pthread.h>
#include <random>

using namespace skinscreen;
using namespace skinscreen::ui;
using skinscreen::testing::peakMemoryMb;
using skinscreen::testing::resetPeakMemory;

namespace {

// A design of `w` × `h` with shading in every channel and a transparent surround.
Image designOf(int w, int h) {
    Image img = Image::filled(w, h, 0, 0, 0, 0);
    std::mt19937 rng(3);
    const double sx = w / 4000.0, sy = h / 3000.0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            float* p = img.pixel(x, y);
            const double dx = (x - w / 2) / sx, dy = (y - h / 2) / sy;
            const bool inked = dx * dx / 4 + dy * dy < 1300.0 * 1300.0;
            p[0] = float((int(x / sx) / 16 + rng() % 8) % 256) / 255.f;
            p[1] = float((int(y / sy) / 12 + rng() % 8) % 256) / 255.f;
            p[2] = float((int((x / sx + y / sy)) / 28 + rng() % 8) % 256) / 255.f;
            p[3] = inked ? 1.f : 0.f;
        }
    return img;
}
Image design12mp() { return designOf(4000, 3000); }

// The GUI thread's stalls: a 2 ms precise timer whose lateness is the stall.
class StallProbe {
public:
    StallProbe() {
        m_clock.start();
        m_last = m_clock.nsecsElapsed();
        m_timer.setTimerType(Qt::PreciseTimer);
        m_timer.setInterval(2);
        QObject::connect(&m_timer, &QTimer::timeout, [this] {
            const qint64 now = m_clock.nsecsElapsed();
            m_stalls.push_back(std::max(0.0, (now - m_last) / 1e6 - 2.0));
            if (qEnvironmentVariableIsSet("SKINSCREEN_STALL_TRACE") && m_stalls.back() > 30)
                std::fprintf(stderr, "stall %.0f ms ending at %.3f s\n", m_stalls.back(), now / 1e9);
            m_last = now;
        });
        m_timer.start();
    }
    double seconds() const { return m_clock.nsecsElapsed() / 1e9; }
    void report(benchmark::State& state) {
        m_timer.stop();
        std::sort(m_stalls.begin(), m_stalls.end());
        state.counters["max_stall_ms"] = m_stalls.empty() ? 0 : m_stalls.back();
        state.counters["p99_stall_ms"] = m_stalls.empty() ? 0 : m_stalls[std::size_t(0.99 * double(m_stalls.size() - 1))];
        state.counters["probes"] = double(m_stalls.size());
    }

private:
    QElapsedTimer m_clock;
    qint64 m_last = 0;
    QTimer m_timer;
    std::vector<double> m_stalls;
};

// What an artist does while a large design previews: the skin changes four times, the view zooms
// and pans, the strategy changes, and a key colour is dragged through the picker (its live
// previews) and let go. `opened` is measured from the file's open to the first look shown.
void artistScenario(MainWindow& w, benchmark::State& state, double openedAt, QElapsedTimer& sinceOpen) {
    bool wholeLook = false;
    QElapsedTimer sinceSkin;
    std::vector<double> skinToLook;
    QObject::connect(w.preview(), &PreviewController::imagesReady, &w, [&](const ViewImage&, const ViewImage&, const ViewImage&, bool) {
        if (!wholeLook) state.counters["open_to_whole_look_s"] = openedAt + sinceOpen.nsecsElapsed() / 1e9;
        wholeLook = true;
        if (sinceSkin.isValid()) { // the first look after a skin change: the visible area at the view's level
            skinToLook.push_back(sinceSkin.nsecsElapsed() / 1e6);
            sinceSkin.invalidate();
        }
    });
    QSignalSpy done(&w, &MainWindow::previewFinished);
    const char* skins[] = {"monk-05", "monk-08", "cie-tcs13", "monk-02"};
    for (int i = 0; i < 4; ++i) {
        QTest::qWait(400);
        sinceSkin.start();
        w.document()->chooseSkin(QString::fromLatin1(skins[i]));
        for (int z = 0; z < 3; ++z) {
            w.compareView()->zoomIn();
            QTest::qWait(30);
        }
        for (int k = 0; k < 5; ++k) {
            w.compareView()->panBy(QPointF(40, 25));
            QTest::qWait(16);
        }
        w.compareView()->fitToWindow();
    }
    w.document()->chooseStrategy(MappingStrategy::Sgck, QStringLiteral("SGCK"));
    while (w.isPreviewRunning()) done.wait(20);
    // The drag: the picker's live previews of the first key, then the release (an edit).
    RecolourController* rc = w.recolour();
    QElapsedTimer fitWait;
    fitWait.start();
    while (fitWait.elapsed() < 120000 && (!rc->palette() || rc->isFitting())) QTest::qWait(20);
    state.counters["palette_wait_s"] = fitWait.nsecsElapsed() / 1e9; // the key colours fitted after the previews
    if (rc->palette() && !rc->palette()->keys().empty()) {
        std::vector<Rgb> colours = rc->currentColours();
        QSignalSpy shown(rc, &RecolourController::livePreviewReady);
        for (int k = 0; k < 12; ++k) { // the picker's colour every 30 ms, as a drag sends it
            colours[0] = {0.2 + 0.05 * k, 0.3, 0.6 - 0.03 * k};
            rc->requestLivePreview(colours);
            QTest::qWait(30);
        }
        for (int i = 0; i < 100 && shown.isEmpty(); ++i) QTest::qWait(10);
        state.counters["drag_previews_shown"] = double(shown.size()); // the latest colour wins: fewer than asked
        rc->endLivePreview();
        rc->setKeyColour(0, colours[0]);
        // The edit's full-size rendering (on the pool for a large design), then its preview: both
        // count in the time and in the peak memory.
        QElapsedTimer renderWait;
        renderWait.start();
        while (renderWait.elapsed() < 60000 && !w.document()->hasRecolouredDesign()) QTest::qWait(20);
        state.counters["recoloured_s"] = renderWait.nsecsElapsed() / 1e9;
    }
    while (w.isPreviewRunning()) done.wait(20);
    QTest::qWait(200);
    if (qEnvironmentVariableIsSet("SKINSCREEN_STALL_TRACE")) // each change, in the order of the skins
        for (std::size_t i = 0; i < skinToLook.size(); ++i) std::fprintf(stderr, "skin change %zu: first look in %.1f ms\n", i + 1, skinToLook[i]);
    std::sort(skinToLook.begin(), skinToLook.end());
    state.counters["skin_to_visible_max_ms"] = skinToLook.empty() ? 0 : skinToLook.back();
}

// The window at the benchmarks' size, shown, its sample's first preview done (not measured).
void settle(MainWindow& w) {
    w.resize(1280, 760);
    w.show();
    QSignalSpy done(&w, &MainWindow::previewFinished);
    while (w.isPreviewRunning()) done.wait(50);
}

void BM_StudioStallsWhileA12MPDesignPreviews(benchmark::State& state) {
    // In tiles at 8 bits, as the studio keeps the 8-bit PNG it stands for once it is opened.
    ImageInfo info;
    info.sourceBitsPerChannel = 8;
    const auto design = StudioDocument::tiledDesign(design12mp(), info);
    for (auto _ : state) {
        MainWindow w;
        settle(w);
        StallProbe probe;
        ProjectDesign src;
        src.storage = ProjectDesign::Storage::Embedded;
        src.fileName = "benchmark-12mp.png";
        QElapsedTimer sinceSet;
        sinceSet.start();
        w.document()->replaceDesign(design, src, info);
        artistScenario(w, state, 0.0, sinceSet);
        probe.report(state);
        state.SetIterationTime(probe.seconds());
    }
}
BENCHMARK(BM_StudioStallsWhileA12MPDesignPreviews)->Unit(benchmark::kMillisecond)->Iterations(1)->UseManualTime();

// The same at 8000 × 6000 (48 MP, a forearm at 300 dpi drawn in Procreate), opened from its PNG
// file as the artist opens it (File ▸ Open: decoded on the pool behind a progress dialog), with
// the peak resident memory while it is open and previewed (target 1.5 GB).
void BM_StudioStallsWhileA48MPDesignPreviews(benchmark::State& state) {
    const QString path = QDir::temp().filePath(QStringLiteral("skinscreen-benchmark-48mp.png"));
    if (!QFileInfo::exists(path)) {
        if (Status s = saveImage(path.toStdString(), designOf(8000, 6000), 8); !s) {
            state.SkipWithError(s.error().message.c_str());
            return;
        }
    }
    for (auto _ : state) {
        MainWindow w;
        settle(w);
        resetPeakMemory();
        const double before = peakMemoryMb();
        StallProbe probe;
        QElapsedTimer open;
        open.start();
        bool firstLook = false; // of the rows decoded so far, or of the whole design
        QObject::connect(w.preview(), &PreviewController::imagesReady, &w, [&](const ViewImage&, const ViewImage&, const ViewImage&, bool) {
            if (!firstLook) state.counters["open_to_first_look_s"] = open.nsecsElapsed() / 1e9;
            firstLook = true;
        });
        if (!w.openDesign(path)) {
            state.SkipWithError("the 48 MP design did not open");
            return;
        }
        const double openedAt = open.nsecsElapsed() / 1e9;
        state.counters["open_s"] = openedAt;
        QElapsedTimer sinceOpen;
        sinceOpen.start();
        artistScenario(w, state, openedAt, sinceOpen);
        probe.report(state);
        state.counters["peak_rss_mb"] = peakMemoryMb();
        state.counters["rss_before_mb"] = before;
        state.SetIterationTime(probe.seconds());
    }
}
BENCHMARK(BM_StudioStallsWhileA48MPDesignPreviews)->Unit(benchmark::kMillisecond)->Iterations(1)->UseManualTime();

// The studio's preview of a design and the monitor transform's cost on it (issues 20, 29): the
// LUT applied to every level-0 tile of the design (TiledPreview, the prediction and the
// statistics, on the studio's executor: what the studio's canvas at 1:1 over the whole design
// and its statistics need), then each tile made ready for the screen (its 8-bit sRGB bytes as a
// QImage, through LittleCMS to the monitor), with an sRGB monitor (the identity: nothing to do)
// and a Display P3 one. Arguments: monitor (0 sRGB, 1 Display P3), long side of the design (1024:
// the proxy of a large design; 4000: a 12 MP design at full size).
void BM_PreviewApplyAndDisplay(benchmark::State& state) {
    const bool p3 = state.range(0) == 1;
    const int side = int(state.range(1));
    static const Image full = design12mp();
    const auto design = std::make_shared<const Image>(side >= 4000 ? full : downscaleToFit(full, side));
    const auto tiled = std::make_shared<const TiledImage>(TiledImage::fromImage(*design, SampleDepth::UInt8, studioExecutor()));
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
        TiledPreview preview(ctx, tiled);
        QElapsedTimer clock;
        clock.start();
        preview.render(0, {0, 0, tiled->width(), tiled->height()}, TilePlanes::Predicted | TilePlanes::Statistics, studioExecutor());
        applyMs += clock.nsecsElapsed() / 1e6;
        clock.restart();
        const std::size_t tiles = std::size_t(tiled->tilesX()) * std::size_t(tiled->tilesY());
        studioExecutor().parallelFor(tiles, [&](std::size_t k) {
            const auto t = preview.tile(0, int(k % std::size_t(tiled->tilesX())), int(k / std::size_t(tiled->tilesX())));
            const QImage bytes(t->predicted.data(), t->rect.width, t->rect.height, t->rect.width * 4, QImage::Format_RGBA8888);
            const QImage shown = toDisplay(bytes);
            benchmark::DoNotOptimize(shown.constBits());
        });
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

// With SKINSCREEN_STALL_TRACE set, every event that keeps the GUI thread over 30 ms is named
// (its receiver's class and the event's type): where a stall comes from, measured, not guessed.
// With SKINSCREEN_STALL_STACKS too, a watchdog prints the GUI thread's stack once an event has
// held it for 150 ms (or as many ms as the variable says).
std::atomic<qint64> g_eventStartMs{-1};
pthread_t g_guiThread;
void printStack(int) {
    void* frames[64];
    const int n = backtrace(frames, 64);
    backtrace_symbols_fd(frames, n, 2);
}
class TracingApplication : public QApplication {
public:
    TracingApplication(int& argc, char** argv) : QApplication(argc, argv) {
        if (!qEnvironmentVariableIsSet("SKINSCREEN_STALL_STACKS")) return;
        g_guiThread = pthread_self();
        std::signal(SIGUSR1, printStack);
        m_clock.start();
        const int limitMs = qEnvironmentVariableIntValue("SKINSCREEN_STALL_STACKS") > 0 ? qEnvironmentVariableIntValue("SKINSCREEN_STALL_STACKS") : 150;
        std::thread([this, limitMs] {
            for (;;) {
                std::this_thread::sleep_for(std::chrono::milliseconds(std::min(20, limitMs / 4 + 1)));
                const qint64 start = g_eventStartMs.load();
                if (start >= 0 && m_clock.elapsed() - start > limitMs && m_lastDumped != start) {
                    m_lastDumped = start;
                    std::fprintf(stderr, "--- GUI thread held for over %d ms:\n", limitMs);
                    pthread_kill(g_guiThread, SIGUSR1);
                }
            }
        }).detach();
    }
    bool notify(QObject* receiver, QEvent* event) override {
        if (!m_trace) return QApplication::notify(receiver, event);
        QElapsedTimer t;
        t.start();
        const bool outer = m_depth++ == 0;
        if (outer && m_clock.isValid()) g_eventStartMs = m_clock.elapsed();
        const int type = int(event->type());
        const char* cls = receiver->metaObject()->className();
        const bool r = QApplication::notify(receiver, event);
        if (outer) g_eventStartMs = -1;
        --m_depth;
        if (t.elapsed() > 30) std::fprintf(stderr, "  %lld ms in %s, event %d\n", t.elapsed(), cls, type);
        return r;
    }

private:
    bool m_trace = qEnvironmentVariableIsSet("SKINSCREEN_STALL_TRACE");
    int m_depth = 0;
    QElapsedTimer m_clock;
    qint64 m_lastDumped = -2;
};

// Tools ▸ Try On… in the studio: a corner dragged on the canvas (TryOnView) with a 24 MP phone
// photo (6000 × 4000, its view copy 1,600 px) and the fish's layer: each move composites the
// view's copy and converts it for the monitor, on the GUI thread with the pool's help (target
// ≤ 50 ms a move at screen resolution).
void BM_TryOnViewCornerDrag(benchmark::State& state) {
    auto photo = std::make_shared<const Image>(Image::filled(6000, 4000, 0.55f, 0.40f, 0.31f, 1.f));
    const Image design = designOf(2400, 1600);
    auto layer = TryOnLayer::asDrawn(design, Lab{55, 14, 20});
    if (!layer) {
        state.SkipWithError(layer.error().message.c_str());
        return;
    }
    TryOnView view;
    view.resize(1200, 800);
    view.setPhoto(photo);
    view.setLayer(std::make_shared<const TryOnLayer>(std::move(layer).value()));
    TryOnPlacement p = TryOnPlacement::upright(2400, 1600, {3000, 2000}, 1.4);
    view.setPlacement(p);
    for (auto _ : state) {
        p.corners[0].x += 3; // a mouse move's worth at this zoom
        view.setPlacement(p);
        benchmark::DoNotOptimize(view.composite().constBits());
    }
    state.counters["tattooed_pixels"] = double(view.tattooedPixels());
}
BENCHMARK(BM_TryOnViewCornerDrag)->Unit(benchmark::kMillisecond)->Iterations(20)->UseRealTime();

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    TracingApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("Skin-Screen-Benchmarks"));
    QCoreApplication::setApplicationName(QStringLiteral("studio_benchmarks"));
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
