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

} // namespace skinscreen::ui
