#pragma once
// The studio's one pattern for background work — the preview's bake and apply, job planning and
// calibration alike: a function runs on the studio's pool with a cancel flag (which the core's
// algorithms poll) and a progress callback; progress (0–1000, with a text) and the result come
// back through a QFuture, so a QFutureWatcher delivers them on the GUI thread. Cancelling asks the
// work to stop at its next check; the work still returns its (cancelled) result, so the watcher's
// finished() always has one.

#include "studiopool.h"

#include <QFuture>
#include <QPromise>
#include <QString>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <atomic>
#include <functional>
#include <memory>

namespace skinscreen::ui {

template <typename T> class BackgroundTask {
public:
    /// Progress from the worker: a fraction 0–1 of the whole and what is being done.
    using Progress = std::function<void(double fraction, const QString& what)>;

    BackgroundTask() = default;

    /// Runs `work(cancel, progress)` on the studio's pool.
    template <typename Work> static BackgroundTask start(Work work) {
        BackgroundTask t;
        t.m_cancel = std::make_shared<std::atomic<bool>>(false);
        t.m_future = QtConcurrent::run(studioPool(), [work = std::move(work), cancel = t.m_cancel](QPromise<T>& promise) mutable {
            promise.setProgressRange(0, 1000);
            const Progress progress = [&promise](double x, const QString& what) {
                promise.setProgressValueAndText(int(std::clamp(x, 0.0, 1.0) * 1000), what);
            };
            promise.addResult(work(static_cast<const std::atomic<bool>&>(*cancel), progress));
        });
        return t;
    }

    QFuture<T> future() const { return m_future; }
    /// Asks the work to stop at its next check.
    void cancel() const {
        if (m_cancel) m_cancel->store(true);
    }
    bool cancelRequested() const { return m_cancel && m_cancel->load(); }
    bool isRunning() const { return m_future.isRunning(); }
    void waitForFinished() const {
        QFuture<T> f = m_future;
        f.waitForFinished();
    }
    /// After it finished.
    T result() const { return m_future.result(); }

private:
    QFuture<T> m_future;
    std::shared_ptr<std::atomic<bool>> m_cancel;
};

} // namespace skinscreen::ui
