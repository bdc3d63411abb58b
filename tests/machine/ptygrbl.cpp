#include "ptygrbl.h"

#include <chrono>
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

namespace skinscreen::testing {

PtyGrbl::PtyGrbl(double speed, GrblEmulator::Options o) : m_emu(o), m_speed(speed) {
    char name[128] = {};
    termios raw{};
    cfmakeraw(&raw);
    if (openpty(&m_master, &m_slave, name, &raw, nullptr) != 0) {
        m_master = m_slave = -1;
        return;
    }
    m_path = name;
    fcntl(m_master, F_SETFL, fcntl(m_master, F_GETFL) | O_NONBLOCK);
    m_thread = std::thread([this] { run(); });
}

PtyGrbl::~PtyGrbl() {
    m_quit = true;
    if (m_thread.joinable()) m_thread.join();
    if (m_master >= 0) close(m_master);
    if (m_slave >= 0) close(m_slave);
}

void PtyGrbl::vanish() {
    std::lock_guard<std::mutex> lock(m_mutex);
    if (m_slave >= 0) close(m_slave);
    if (m_master >= 0) close(m_master);
    m_master = m_slave = -1;
}

void PtyGrbl::run() {
    auto last = std::chrono::steady_clock::now();
    char buf[4096];
    while (!m_quit) {
        int fd;
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            fd = m_master;
        }
        if (fd < 0) {
            // Gone from the wire; the controller itself runs on.
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
            std::lock_guard<std::mutex> lock(m_mutex);
            m_emu.tick(0.002 * m_speed);
            m_emu.takeOutput();
            continue;
        }
        pollfd p{fd, POLLIN, 0};
        ::poll(&p, 1, 1);
        std::lock_guard<std::mutex> lock(m_mutex);
        if (m_master < 0) continue;
        if (p.revents & POLLIN) {
            const ssize_t n = ::read(m_master, buf, sizeof buf);
            if (n > 0) m_emu.receive(std::string_view(buf, std::size_t(n)));
        }
        const auto now = std::chrono::steady_clock::now();
        const double dt = std::chrono::duration<double>(now - last).count();
        last = now;
        // Advance in small steps so that blocks finish in order even at high speed factors.
        double left = dt * m_speed;
        while (left > 0) {
            const double step = std::min(left, 0.01);
            m_emu.tick(step);
            left -= step;
        }
        const std::string out = m_emu.takeOutput();
        std::size_t off = 0;
        while (off < out.size()) {
            const ssize_t w = ::write(m_master, out.data() + off, out.size() - off);
            if (w <= 0) break;
            off += std::size_t(w);
        }
    }
}

} // namespace skinscreen::testing
