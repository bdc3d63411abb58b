// The core's parallel-for and run control (core/common/executor.h, runcontrol.h).
#include <skinscreen/common/executor.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

using namespace skinscreen;

TEST(Executor, RunsEveryItemOnceOverThePoolAndTheCaller) {
    Executor ex(3);
    std::vector<std::atomic<int>> hits(10000);
    std::mutex m;
    std::set<std::thread::id> threads;
    std::atomic<bool> second{false};
    EXPECT_TRUE(ex.parallelFor(hits.size(), [&](std::size_t i) {
        ++hits[i];
        {
            std::lock_guard lock(m);
            threads.insert(std::this_thread::get_id());
            if (threads.size() > 1) second = true;
        }
        // The first item waits (up to 5 s) for another thread to take one: the work is spread.
        for (int k = 0; i == 0 && !second && k < 5000; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }));
    for (const auto& h : hits) ASSERT_EQ(h.load(), 1);
    EXPECT_GE(threads.size(), 2u) << "the work was spread";
    EXPECT_TRUE(ex.parallelFor(0, [](std::size_t) { FAIL(); }));
}

TEST(Executor, ANestedLoopOnAFullPoolFinishesThroughItsCaller) {
    // Every worker of a two-thread pool inside an outer loop, each starting an inner one: the
    // inner loops' helpers wait in the queue, and the callers do their items themselves.
    Executor ex(2);
    std::atomic<int> inner{0};
    EXPECT_TRUE(ex.parallelFor(4, [&](std::size_t) {
        ex.parallelFor(50, [&](std::size_t) {
            ++inner;
            std::this_thread::sleep_for(std::chrono::microseconds(200));
        });
    }));
    EXPECT_EQ(inner.load(), 200);
}

TEST(Executor, OverAnotherPool) {
    // The studio's way: a Submit that hands each task to a pool it owns (here, threads).
    std::vector<std::thread> pool;
    std::mutex m;
    Executor ex(2, [&](std::function<void()> task) {
        std::lock_guard lock(m);
        pool.emplace_back(std::move(task));
    });
    std::atomic<long> sum{0};
    EXPECT_TRUE(ex.parallelFor(1000, [&](std::size_t i) { sum += long(i); }));
    EXPECT_EQ(sum.load(), 999L * 1000 / 2);
    for (std::thread& t : pool) t.join();
}

TEST(Executor, CancelSkipsWhatIsLeftAndAnExceptionReachesTheCaller) {
    Executor ex(2);
    RunControl run;
    std::atomic<int> done{0};
    EXPECT_FALSE(ex.parallelFor(100000, [&](std::size_t i) {
        if (i == 10) run.cancel();
        ++done;
    }, run));
    EXPECT_LT(done.load(), 1000) << "items after the cancel were skipped";
    EXPECT_THROW(ex.parallelFor(100, [](std::size_t i) { if (i == 7) throw std::runtime_error("boom"); }), std::runtime_error);
    // The executor is still usable afterwards.
    std::atomic<int> n{0};
    EXPECT_TRUE(ex.parallelFor(10, [&](std::size_t) { ++n; }));
    EXPECT_EQ(n.load(), 10);
}

TEST(RunControl, PartsMapTheirFractionsIntoTheWholeWhichOnlyRises) {
    std::vector<double> heard;
    std::vector<std::string> what;
    RunControl run([&](double f, const Message& m) {
        heard.push_back(f);
        what.push_back(m.english());
    });
    const RunControl bake = run.part(0.0, 0.8), apply = run.part(0.8, 1.0);
    bake.part(0.5, 1.0).report(0.5, SKS_MSG("refining"));
    EXPECT_DOUBLE_EQ(heard.back(), 0.6);
    EXPECT_EQ(what.back(), "refining");
    bake.report(0.25); // an earlier part reporting late: the whole stays where it was
    EXPECT_DOUBLE_EQ(heard.back(), 0.6);
    apply.report(0.5);
    EXPECT_DOUBLE_EQ(heard.back(), 0.9);
    EXPECT_DOUBLE_EQ(run.fraction(), 0.9);
    EXPECT_FALSE(apply.cancelled());
    bake.cancel();
    EXPECT_TRUE(run.cancelled() && apply.cancelled() && *apply.cancelFlag()) << "copies and parts share the flag";
}
