// The studio's one background-task pattern: work on the studio's pool, progress and the result
// delivered on the GUI thread by a QFutureWatcher, and a cancel the work sees at its next check.
#include <backgroundtask.h>

#include <QCoreApplication>
#include <QFutureWatcher>
#include <QSignalSpy>
#include <QThread>

#include <gtest/gtest.h>

using namespace skinscreen::ui;

TEST(BackgroundTask, ProgressAndTheResultArriveOnTheGuiThread) {
    QFutureWatcher<int> watcher;
    QList<int> values;
    QStringList texts;
    bool onGui = true;
    QObject::connect(&watcher, &QFutureWatcherBase::progressValueChanged, [&](int v) {
        values << v;
        onGui = onGui && QThread::currentThread() == qApp->thread();
    });
    QObject::connect(&watcher, &QFutureWatcherBase::progressTextChanged, [&](const QString& t) { texts << t; });
    QSignalSpy finished(&watcher, &QFutureWatcherBase::finished);
    auto task = BackgroundTask<int>::start([](const skinscreen::RunControl& run) {
        EXPECT_NE(QThread::currentThread(), qApp->thread());
        for (int i = 1; i <= 4; ++i) {
            run.report(i / 4.0, QStringLiteral("step %1").arg(i).toStdString());
            QThread::msleep(20);
        }
        return 42;
    });
    watcher.setFuture(task.future());
    ASSERT_TRUE(finished.wait(5000));
    EXPECT_EQ(task.result(), 42);
    EXPECT_TRUE(onGui);
    ASSERT_FALSE(values.isEmpty());
    EXPECT_EQ(values.last(), 1000);
    EXPECT_TRUE(texts.contains(QStringLiteral("step 4")));
}

TEST(BackgroundTask, CancelReachesTheWorkWhichStillReturnsItsResult) {
    std::atomic<bool> started{false};
    auto task = BackgroundTask<int>::start([&](const skinscreen::RunControl& run) {
        started = true;
        int spins = 0;
        while (!run.cancelled() && spins < 500) {
            QThread::msleep(10);
            ++spins;
        }
        return run.cancelled() ? -1 : spins;
    });
    while (!started) QThread::msleep(1);
    EXPECT_TRUE(task.isRunning());
    task.cancel();
    EXPECT_TRUE(task.cancelRequested());
    task.waitForFinished();
    EXPECT_EQ(task.result(), -1) << "stopped at its next check, well before 5 s";
}
