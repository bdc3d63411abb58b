#pragma once
// The thread pool the studio's heavy work runs on (preview bakes and applies, display
// conversions, job planning, calibration). Not QThreadPool::globalInstance(): Qt's own image
// scaling and conversion split their work over the global pool, and a GUI-thread paint waiting
// behind a LUT bake there stalled the studio for up to 0.8 s (studio_benchmarks).

#include <QThreadPool>


namespace skinscreen::ui {

/// Called by the studio's pool threads as they start a piece of work: on Linux the thread's nice
/// value becomes 5 (nice is per thread there), so that on a machine with few cores the GUI thread
/// is given the CPU first when both want it. Without it a whole-window repaint took 43-65 ms
/// while a 48 MP design decoded and tiled on both cores of the VM (studio_benchmarks). Nice, not
/// SCHED_IDLE: other busy processes must not starve the preview.
void yieldToTheGuiThread();
/// The same for work nobody waits to see (the palette's fit of a large design, tens of seconds
/// on one thread): nice 15, so that what the artist waits for (a new skin's first look, at nice
/// 5) gets nine tenths of a core it shares with it, not half.
void yieldToTheStudio();

inline QThreadPool* studioPool() {
    static QThreadPool* pool = [] {
        auto* p = new QThreadPool; // lives as long as the process, like the global pool
        p->setMaxThreadCount(std::max(2, QThread::idealThreadCount()));
        // Qt splits its own image work over the global pool: smooth scaling and format
        // conversion (which the studio's tasks call) and the raster engine's fills (which the
        // GUI thread's paints wait for). With threads to spare there, a paint never queues
        // behind a task's conversion (48 MP: a 0.37 s stall in QRasterPaintEngine::drawLines).
        QThreadPool* global = QThreadPool::globalInstance();
        global->setMaxThreadCount(std::max(global->maxThreadCount(), 2 * std::max(2, QThread::idealThreadCount()) + 2));
        return p;
    }();
    return pool;
}

/// One thread for work nobody waits to see (BackgroundTask::startIdle): at nice 15, so that on
/// two cores a 48 MP palette fit takes a tenth of the core a new skin's sketch needs, not half
/// of it (a skin change's first look came in 130 ms instead of under 100 while the fit ran).
inline QThreadPool* studioIdlePool() {
    static QThreadPool* pool = [] {
        auto* p = new QThreadPool; // lives as long as the process, like the others
        p->setMaxThreadCount(1);
        return p;
    }();
    return pool;
}

/// The pool for the pieces a studio task splits its work into and waits for (a bake's slices,
/// an apply's row blocks). Separate from studioPool(): a task waiting on the pool it runs on can
/// hold every thread of it while its pieces wait in the queue (two windows' bakes, or a bake
/// started while a cancelled apply still ran, deadlocked a two-thread pool that way).
inline QThreadPool* studioWorkerPool() {
    static QThreadPool* pool = [] {
        auto* p = new QThreadPool;
        p->setMaxThreadCount(std::max(2, QThread::idealThreadCount()));
        return p;
    }();
    return pool;
}

} // namespace skinscreen::ui
