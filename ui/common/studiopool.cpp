#include "studiopool.h"

#ifdef __linux__
#include <cerrno>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace skinscreen::ui {

void yieldToTheGuiThread() {
#ifdef __linux__
    // Asked each time (a syscall a task; the pool's threads are reused): a thread_local flag in
    // this position-independent library made the studio need the dynamic loader's __tls_get_addr.
    const auto tid = static_cast<id_t>(syscall(SYS_gettid));
    errno = 0;
    if (getpriority(PRIO_PROCESS, tid) < 5 && errno == 0) setpriority(PRIO_PROCESS, tid, 5);
#endif
}

void yieldToTheStudio() {
#ifdef __linux__
    const auto tid = static_cast<id_t>(syscall(SYS_gettid));
    errno = 0;
    if (getpriority(PRIO_PROCESS, tid) < 15 && errno == 0) setpriority(PRIO_PROCESS, tid, 15);
#endif
}

} // namespace skinscreen::ui
