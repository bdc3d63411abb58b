#pragma once
// The GRBL emulator behind a real pseudo-terminal (openpty), so that tests drive the studio's
// actual QSerialPort path. A thread moves bytes between the pty and the emulator and advances
// simulated time `speed` times faster than real time.

#include "grblemulator.h"

#include <atomic>
#include <mutex>
#include <string>
#include <thread>

namespace skinscreen::testing {

class PtyGrbl {
public:
    explicit PtyGrbl(double speed = 50.0, GrblEmulator::Options o = {});
    ~PtyGrbl();
    bool ok() const { return m_master >= 0; }
    const std::string& devicePath() const { return m_path; }
    /// Runs `f` on the emulator under its lock.
    template <typename F> auto with(F f) {
        std::lock_guard<std::mutex> lock(m_mutex);
        return f(m_emu);
    }
    /// The device disappears (the master side closes): the sender sees an I/O error.
    void vanish();

private:
    void run();
    GrblEmulator m_emu;
    std::mutex m_mutex;
    int m_master = -1, m_slave = -1;
    std::string m_path;
    double m_speed;
    std::atomic<bool> m_quit{false};
    std::thread m_thread;
};

} // namespace skinscreen::testing
