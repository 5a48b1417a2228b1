// SPDX-License-Identifier: Apache-2.0
#include "core/process_scratch.h"

#include <sys/stat.h>
#include <unistd.h>

#include "core/process_identity.h"

namespace calligraphy {

namespace fs = std::filesystem;

namespace {

std::string namePrefix(const std::string& prefix) {
    return prefix + "-" + thisHostName() + "-pid";
}

// The pid a scratch folder's name gives after its prefix, or 0 for another name.
pid_t pidFromName(const std::string& name, const std::string& start) {
    if (name.size() <= start.size() || name.compare(0, start.size(), start) != 0) {
        return 0;
    }
    const std::string digits = name.substr(start.size());
    if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) {
        return 0;
    }
    return static_cast<pid_t>(std::stol(digits));
}

bool ownedByThisUser(const fs::path& path) {
    struct stat info {};
    return ::lstat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode) && info.st_uid == ::getuid();
}

}  // namespace

fs::path processScratchFolder(const fs::path& base, const std::string& prefix) {
    return base / (namePrefix(prefix) + std::to_string(::getpid()));
}

int removeDeadProcessScratch(const fs::path& base, const std::string& prefix) {
    const std::string start = namePrefix(prefix);
    std::error_code error;
    fs::directory_iterator entries(base, error);
    if (error) {
        return 0;
    }
    int removed = 0;
    for (const fs::directory_entry& entry : entries) {
        const pid_t pid = pidFromName(entry.path().filename().string(), start);
        if (pid <= 0 || pid == ::getpid() || processRunning(pid) || !ownedByThisUser(entry)) {
            continue;
        }
        std::error_code ignored;
        if (fs::remove_all(entry.path(), ignored) > 0) {
            ++removed;
        }
    }
    return removed;
}

}  // namespace calligraphy
