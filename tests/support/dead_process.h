// SPDX-License-Identifier: Apache-2.0
#pragma once

// A process id that no process has: a child forked, exited and reaped (the kernel does not hand
// the id out again at once), for what must tell a live owner from a dead one.

#include <sys/wait.h>
#include <unistd.h>

namespace calligraphy::testing {

inline long deadProcessId() {
    const pid_t child = ::fork();
    if (child == 0) {
        ::_exit(0);
    }
    ::waitpid(child, nullptr, 0);
    return child;
}

}  // namespace calligraphy::testing
