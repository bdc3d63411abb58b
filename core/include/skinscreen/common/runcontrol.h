#pragma once
// RunControl: the one handle by which a long core computation is cancelled and reports how far
// it got (a fraction 0–1 of the whole and what it is doing, as a Message to translate in the
// studio). The caller makes one, perhaps with a listener, and hands it down; a computation made
// of steps gives each step a part of its range (`part`), so the steps report 0–1 of their own
// work and the listener hears one rising fraction.
//
//   RunControl run([](double f, const Message& what) { ... });   // any thread may call it
//   bakeLut(ctx, run.part(0.0, 0.7));
//   applyLut(ctx, design, run.part(0.7, 1.0));
//
// Copies share the cancel flag and the listener: cancelling any of them stops all. A
// default-constructed RunControl is never cancelled and reports to nobody.

#include <skinscreen/common/message.h>

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>

namespace skinscreen {

class RunControl {
public:
    using Listener = std::function<void(double fraction, const Message& what)>;

    RunControl() : m_state(std::make_shared<State>()) {}
    explicit RunControl(Listener listener) : RunControl() { m_state->listener = std::move(listener); }

    /// Asks the work to stop at its next check (from any thread).
    void cancel() const { m_state->cancelled.store(true, std::memory_order_relaxed); }
    bool cancelled() const { return m_state->cancelled.load(std::memory_order_relaxed); }
    /// The flag itself, for the algorithms that poll a `const std::atomic<bool>*`.
    const std::atomic<bool>* cancelFlag() const { return &m_state->cancelled; }

    /// This much of this control's range is done (0–1), doing `what`. Thread-safe; the listener
    /// hears it under a lock, so it sees one report at a time, and never a fraction lower than
    /// one it already heard (parts that finish out of order).
    void report(double fraction, const Message& what = {}) const;
    /// The fraction of the whole last reported (0–1).
    double fraction() const;

    /// A control for the part [from, to) of this one's range: the same cancel flag and listener.
    /// With `describe`, what the part reports is said through it first (a step that names its
    /// own stages inside the whole's: "fold 2 of 5: …").
    using Describe = std::function<Message(const Message&)>;
    RunControl part(double from, double to, Describe describe = {}) const;

private:
    struct State {
        std::atomic<bool> cancelled{false};
        Listener listener;
        std::mutex mutex;
        double last = 0;
    };
    std::shared_ptr<State> m_state;
    double m_from = 0, m_to = 1;
    std::shared_ptr<const Describe> m_describe; // this part's, already composed with its parents
};

} // namespace skinscreen
