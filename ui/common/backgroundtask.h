#pragma once
// The studio's one pattern for background work — the preview's bake and apply, job planning and
// calibration alike: a function runs on the studio's pool with the core's RunControl (its cancel
// flag, which the core's algorithms poll, and its progress reports); progress (0–1000, with the
// report's Message translated) and the result come back through a QFuture, so a QFutureWatcher
// delivers them on the GUI thread. Cancelling asks the work to stop at its next check; the work
// still returns its (cancelled) result, so the watcher's finished() always has one.

#include "errortext.h"
#include "studiopool.h"

#include <skinscreen/common/runcontrol.h>

#include <QFuture>
#include <QPromise>
#include <QString>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <atomic>
#include <memory>

namespace skinscreen::ui {

template <typename T> class BackgroundTask {
public:
    BackgroundTask() = default;

    /// Runs `work(run)` on the studio's pool; `run` is cancelled by cancel(), and what it reports
    /// becomes the future's progress value and text.
    template <typename Work> static BackgroundTask start(Work work) { return startOn(studioPool(), &yieldToTheGuiThread, std::move(work)); }
    /// The same for work nobody waits to see (a large design's palette fit): on its own thread
    /// at a lower priority than the studio's other work (studioIdlePool()).
    template <typename Work> static BackgroundTask startIdle(Work work) { return startOn(studioIdlePool(), &yieldToTheStudio, std::move(work)); }

    QFuture<T> future() const { return m_future; }
    /// Asks the work to stop at its next check.
    void cancel() const { m_run.cancel(); }
    bool cancelRequested() const { return m_run.cancelled(); }
    bool isRunning() const { return m_future.isRunning(); }
    void waitForFinished() const {
        QFuture<T> f = m_future;
        f.waitForFinished();
    }
    /// After it finished.
    T result() const { return m_future.result(); }

private:
    template <typename Work> static BackgroundTask startOn(QThreadPool* pool, void (*lower)(), Work work) {
        BackgroundTask t;
        // The listener reaches the promise only while the work runs (the work owns it).
        auto promiseSlot = std::make_shared<std::atomic<QPromise<T>*>>(nullptr);
        t.m_run = RunControl([promiseSlot](double fraction, const Message& what) {
            if (QPromise<T>* p = promiseSlot->load())
                p->setProgressValueAndText(int(std::clamp(fraction, 0.0, 1.0) * 1000), translated(what));
        });
        t.m_future = QtConcurrent::run(pool, [work = std::move(work), run = t.m_run, promiseSlot, lower](QPromise<T>& promise) mutable {
            lower();
            promise.setProgressRange(0, 1000);
            *promiseSlot = &promise;
            promise.addResult(work(static_cast<const RunControl&>(run)));
            *promiseSlot = nullptr;
        });
        return t;
    }

    QFuture<T> m_future;
    RunControl m_run;
};

} // namespace skinscreen::ui
