// SPDX-License-Identifier: Apache-2.0
#include "core/process_identity.h"

#include <cerrno>
#include <csignal>

#include <unistd.h>

namespace calligraphy {

std::string thisHostName() {
    char name[256] = {};
    if (::gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') {
        return "unknown-host";
    }
    return name;
}

bool processRunning(long pid) {
    if (pid <= 0) {
        return false;
    }
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH;
}

}  // namespace calligraphy
