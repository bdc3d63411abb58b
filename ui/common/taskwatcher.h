#pragma once
// A BackgroundTask and its QFutureWatcher, wired once for every dialog that runs long core work
// (the ink lab, replication, calibration, preparing a job): start() runs the work on the
// studio's pool; its progress and step go to a ProgressRow (and to `onStep`, when a dialog shows
// the step elsewhere); the row's Cancel asks the work to stop; `finished` runs on the GUI thread
// with the result ready. Destroying it cancels the work and waits for it, so that no result
// arrives at a dialog that is gone.

#include "backgroundtask.h"
#include "progressrow.h"

#include <QFutureWatcher>
#include <QObject>
#include <QPushButton>

#include <functional>
#include <type_traits>

namespace skinscreen::ui {

template <typename T> class TaskWatcher {
public:
    /// `context`: the dialog (the connections die with it); `finished`: called once per run.
    TaskWatcher(QObject* context, std::function<void()> finished) : m_context(context) {
        QObject::connect(&m_watcher, &QFutureWatcherBase::finished, context, [this, finished = std::move(finished)] {
            if (m_row) m_row->end(succeeded());
            finished();
        });
        QObject::connect(&m_watcher, &QFutureWatcherBase::progressValueChanged, context, [this](int v) {
            if (m_row) m_row->setProgress(v);
        });
        QObject::connect(&m_watcher, &QFutureWatcherBase::progressTextChanged, context, [this](const QString& t) {
            if (m_row) m_row->setStep(t);
            if (m_onStep) m_onStep(t);
        });
    }
    ~TaskWatcher() { cancelAndWait(); }
    TaskWatcher(const TaskWatcher&) = delete;
    TaskWatcher& operator=(const TaskWatcher&) = delete;

    /// The row that shows this work's progress; its Cancel button cancels it.
    void attach(ProgressRow* row) {
        m_row = row;
        QObject::connect(row->cancelButton(), &QPushButton::clicked, m_context, [this] { cancel(); });
    }
    /// Where the step's words go besides the row (a summary label).
    void onStep(std::function<void(const QString&)> f) { m_onStep = std::move(f); }

    /// Runs `work(run)` (see BackgroundTask::start).
    template <typename Work> void start(Work work) {
        m_task = BackgroundTask<T>::start(std::move(work));
        m_watcher.setFuture(m_task.future());
        if (m_row) m_row->begin();
    }
    void cancel() { m_task.cancel(); }
    void cancelAndWait() {
        m_task.cancel();
        m_task.waitForFinished();
    }
    bool isRunning() const { return m_watcher.isRunning(); }
    /// The finished work's result (a cancelled run's too).
    T result() const { return m_task.result(); }

private:
    bool succeeded() const {
        if constexpr (std::is_constructible_v<bool, const T&>) return bool(m_task.result());
        else return true;
    }

    QObject* m_context;
    BackgroundTask<T> m_task;
    QFutureWatcher<T> m_watcher;
    ProgressRow* m_row = nullptr;
    std::function<void(const QString&)> m_onStep;
};

/// For work started and forgotten (a large design converted for display, an ICC profile
/// baked behind a progress dialog): `f(result)` runs on the GUI thread once `task` has finished,
/// unless `context` is gone by then. The watcher deletes itself; it is returned for further
/// connections (progress).
template <typename T, typename F> QFutureWatcher<T>* whenFinished(QObject* context, const BackgroundTask<T>& task, F f) {
    auto* watcher = new QFutureWatcher<T>(context);
    QObject::connect(watcher, &QFutureWatcherBase::finished, context, [watcher, task, f = std::move(f)]() mutable {
        watcher->deleteLater();
        f(task.result());
    });
    watcher->setFuture(task.future());
    return watcher;
}

} // namespace skinscreen::ui
