#pragma once
// The thread pool the studio's heavy work runs on (preview bakes and applies, display
// conversions, job planning, calibration). Not QThreadPool::globalInstance(): Qt's own image
// scaling and conversion split their work over the global pool, and a GUI-thread paint waiting
// behind a LUT bake there stalled the studio for up to 0.8 s (studio_benchmarks).

#include <QThreadPool>

namespace skinscreen::ui {

inline QThreadPool* studioPool() {
    static QThreadPool* pool = [] {
        auto* p = new QThreadPool; // lives as long as the process, like the global pool
        p->setMaxThreadCount(std::max(2, QThread::idealThreadCount()));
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
