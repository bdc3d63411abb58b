#include <skinscreen/common/executor.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <memory>

namespace skinscreen {

void RunControl::report(double fraction, const Message& what) const {
    const double f = m_from + (m_to - m_from) * std::clamp(fraction, 0.0, 1.0);
    std::lock_guard lock(m_state->mutex);
    // Parts finishing out of order: the whole never goes back (what it does may still change).
    m_state->last = std::max(m_state->last, f);
    if (m_state->listener) m_state->listener(m_state->last, m_describe ? (*m_describe)(what) : what);
}

double RunControl::fraction() const {
    std::lock_guard lock(m_state->mutex);
    return m_state->last;
}

RunControl RunControl::part(double from, double to, Describe describe) const {
    RunControl p = *this;
    p.m_from = m_from + (m_to - m_from) * std::clamp(from, 0.0, 1.0);
    p.m_to = m_from + (m_to - m_from) * std::clamp(to, 0.0, 1.0);
    if (describe) {
        if (m_describe)
            p.m_describe = std::make_shared<const Describe>([outer = m_describe, inner = std::move(describe)](const Message& m) {
                return (*outer)(inner(m));
            });
        else
            p.m_describe = std::make_shared<const Describe>(std::move(describe));
    }
    return p;
}

Executor::Executor(int threads) : m_threads(threads > 0 ? threads : std::max(2, int(std::thread::hardware_concurrency()))) {
    for (int i = 0; i < m_threads; ++i) m_workers.emplace_back([this] { workerLoop(); });
    m_submit = [this](std::function<void()> task) {
        {
            std::lock_guard lock(m_mutex);
            m_queue.push_back(std::move(task));
        }
        m_wake.notify_one();
    };
}

Executor::Executor(int threads, Submit submit) : m_threads(std::max(1, threads)), m_submit(std::move(submit)) {}

Executor::~Executor() {
    {
        std::lock_guard lock(m_mutex);
        m_stopping = true;
    }
    m_wake.notify_all();
    for (std::thread& t : m_workers) t.join();
}

Executor& Executor::shared() {
    static Executor executor;
    return executor;
}

void Executor::workerLoop() {
    for (;;) {
        std::function<void()> task;
        {
            std::unique_lock lock(m_mutex);
            m_wake.wait(lock, [this] { return m_stopping || !m_queue.empty(); });
            if (m_queue.empty()) return; // stopping
            task = std::move(m_queue.front());
            m_queue.pop_front();
        }
        task();
    }
}

bool Executor::parallelFor(std::size_t count, const std::function<void(std::size_t)>& body, const RunControl& run) {
    if (count == 0) return !run.cancelled();
    // What the helpers and the caller share; the helpers hold it alive, since one may be
    // dequeued only after the caller has returned (it then finds no item left).
    struct Shared {
        std::atomic<std::size_t> next{0};
        std::mutex mutex;
        std::condition_variable done;
        std::size_t active = 0; // helpers inside the loop
        std::exception_ptr error;
    };
    auto shared = std::make_shared<Shared>();
    auto claimLoop = [shared, count, &body, run]() {
        for (;;) {
            if (run.cancelled()) return;
            const std::size_t i = shared->next.fetch_add(1);
            if (i >= count) return;
            try {
                body(i);
            } catch (...) {
                std::lock_guard lock(shared->mutex);
                if (!shared->error) shared->error = std::current_exception();
                shared->next.store(count); // the others stop at their next claim
                return;
            }
        }
    };
    const std::size_t helpers = std::min<std::size_t>(std::size_t(std::max(0, m_threads)), count - 1);
    for (std::size_t h = 0; h < helpers; ++h)
        m_submit([shared, claimLoop, count]() mutable {
            // A helper that starts only after the caller is done (its pool was busy: a nested
            // parallelFor) finds no item and never touches the caller's `body`.
            {
                std::lock_guard lock(shared->mutex);
                if (shared->next.load() >= count) return;
                ++shared->active;
            }
            claimLoop();
            std::lock_guard lock(shared->mutex);
            --shared->active;
            shared->done.notify_all();
        });
    // The caller works too, so the loop finishes even when no helper ever gets a thread.
    claimLoop();
    {
        // No helper enters once `next` has passed the end: waiting for the ones inside is
        // waiting for the last items.
        std::unique_lock lock(shared->mutex);
        shared->next.store(count);
        shared->done.wait(lock, [&] { return shared->active == 0; });
    }
    if (shared->error) std::rethrow_exception(shared->error);
    return !run.cancelled();
}

} // namespace skinscreen
