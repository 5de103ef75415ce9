#pragma once
// A PID that no process has, for tests of what a killed process leaves behind.
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

namespace testing {

/// A child's PID once the child has exited and been reaped (Linux hands PIDs out in increasing
/// order, so it is not reused within a test).
inline pid_t deadPid() {
    const pid_t pid = ::fork();
    if (pid == 0)
        ::_exit(0);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return pid;
}

} // namespace testing
