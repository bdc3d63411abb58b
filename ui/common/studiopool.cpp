#include "studiopool.h"

#ifdef __linux__
#include <cerrno>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace skinscreen::ui {

namespace {
// This thread's nice value raised to `nice` (never lowered: an unprivileged thread cannot).
void lowerThisThreadTo(int nice) {
#ifdef __linux__
    // Asked each time (a syscall a task; the pool's threads are reused): a thread_local flag in
    // this position-independent library made the studio need the dynamic loader's __tls_get_addr.
    const auto tid = static_cast<id_t>(syscall(SYS_gettid));
    errno = 0;
    if (getpriority(PRIO_PROCESS, tid) < nice && errno == 0) setpriority(PRIO_PROCESS, tid, nice);
#else
    (void)nice;
#endif
}
} // namespace

void yieldToTheGuiThread() { lowerThisThreadTo(5); }

void yieldToTheStudio() { lowerThisThreadTo(15); }

} // namespace skinscreen::ui
