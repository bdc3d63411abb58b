#pragma once
// Executor: the core's parallel-for. Work is split into items that a pool's threads and the
// calling thread claim one at a time from a shared counter, so a parallelFor called from inside
// another one (a bake's slices from a task already on the pool) never waits on a queue that its
// own caller holds: the caller does the items nobody else is free for. The studio hands its own
// pool in (`Executor(threads, submit)`, through QThreadPool::start), the CLI and the tests use
// `Executor::shared()`, which owns std::threads.
//
// Hand-written rather than Qt Concurrent, TBB or std::execution: the core has no Qt (style.md),
// Debian 12's libstdc++ runs std::execution::par only through TBB, and a parallel-for over a
// counter with a RunControl is forty lines.

#include <skinscreen/common/runcontrol.h>

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace skinscreen {

class Executor {
public:
    /// Runs a task on some thread of a pool (it must not run it on the calling thread).
    using Submit = std::function<void(std::function<void()>)>;

    /// A pool of its own: `threads` workers (0: the hardware's concurrency, at least 2).
    explicit Executor(int threads = 0);
    /// Over another pool of `threads` threads (the studio's QThreadPool).
    Executor(int threads, Submit submit);
    ~Executor();
    Executor(const Executor&) = delete;
    Executor& operator=(const Executor&) = delete;

    /// The process's default executor (the CLI's, the tests').
    static Executor& shared();

    int threadCount() const { return m_threads; }

    /// Calls `body(i)` for every i in [0, count) on the pool and the calling thread, and returns
    /// when all have run. Once `run` is cancelled the items not yet started are skipped, and it
    /// returns false. `body` must be safe to call concurrently for different i.
    bool parallelFor(std::size_t count, const std::function<void(std::size_t)>& body, const RunControl& run = {});

private:
    void workerLoop();

    int m_threads = 0;
    Submit m_submit;
    // Our own pool (when no Submit was given).
    std::vector<std::thread> m_workers;
    std::deque<std::function<void()>> m_queue;
    std::mutex m_mutex;
    std::condition_variable m_wake;
    bool m_stopping = false;
};

} // namespace skinscreen
