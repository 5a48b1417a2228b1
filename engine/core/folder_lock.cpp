// SPDX-License-Identifier: Apache-2.0
#include "core/folder_lock.h"

#include <cctype>

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <vector>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/process_identity.h"

namespace calligraphy {

namespace fs = std::filesystem;

namespace {

bool tryCreate(const fs::path& file, const std::string& content) {
    const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) {
        if (errno == EEXIST) {
            return false;
        }
        throw InputError(file.string() + ": cannot create the lock file: " + std::strerror(errno));
    }
    const ssize_t n = ::write(fd, content.data(), content.size());
    // A short write is what a disk with no room left gives.
    const int why = n < 0 ? errno : ENOSPC;
    const bool written = n == static_cast<ssize_t>(content.size()) && ::fsync(fd) == 0;
    const int syncWhy = errno;
    ::close(fd);
    if (!written) {
        ::unlink(file.c_str());
        throw InputError(
            file.string() + ": cannot write the lock file: " +
            writeErrorReason(n == static_cast<ssize_t>(content.size()) ? syncWhy : why));
    }
    return true;
}

}  // namespace

std::string lockHostName() {
    return thisHostName();
}

FolderLock::FolderLock(const fs::path& folder, const std::string& what) {
    std::error_code error;
    if (fs::exists(folder, error) && !fs::is_directory(folder, error)) {
        throw InputError(what + " " + folder.string() + ": exists and is not a folder");
    }
    fs::create_directories(folder, error);
    if (error) {
        throw InputError(what + " " + folder.string() + ": cannot create it: " + error.message());
    }
    file_ = folder / kFolderLockName;
    // Only a regular file can be a lock of ours: a link (dangling or not) or a folder of that
    // name would read as "being claimed" for ever.
    const fs::file_status existing = fs::symlink_status(file_, error);
    if (fs::exists(existing) && !fs::is_regular_file(existing)) {
        throw InputError(what + " " + folder.string() + ": " + file_.string() + " is " +
                         (fs::is_symlink(existing)     ? "a symbolic link"
                          : fs::is_directory(existing) ? "a folder"
                                                       : "not a regular file") +
                         ", not a lock file this program wrote; remove it if no run is using " +
                         "the folder");
    }
    const std::string host = lockHostName();
    const std::string mine = std::to_string(::getpid()) + " " + host + "\n";
    // Twice at most: the second try follows the removal of a stale lock.
    for (int attempt = 0; attempt < 2; ++attempt) {
        if (tryCreate(file_, mine)) {
            return;
        }
        std::ifstream stream(file_);
        long pid = 0;
        std::string owner;
        stream >> pid >> owner;
        if (pid <= 0 || owner.empty()) {
            // Unreadable: another writer between creating and filling it (a moment), or one
            // that died right there. Only an old one is taken as stale.
            const auto age = fs::file_time_type::clock::now() - fs::last_write_time(file_, error);
            if (!error && age > std::chrono::seconds(10)) {
                fs::remove(file_, error);
                continue;
            }
            throw InputError(what + " " + folder.string() + " is being claimed by another " +
                             "process (lock file " + file_.string() + ")");
        }
        if (owner == host && !processRunning(pid)) {
            fs::remove(file_, error);  // stale: its owner is gone
            continue;
        }
        throw InputError(what + " " + folder.string() + " is in use by process " +
                         std::to_string(pid) + " on " + owner + " (lock file " + file_.string() +
                         "); wait for it to finish, or remove the lock file " +
                         "if that process is gone");
    }
    throw InputError(what + " " + folder.string() + ": cannot take its lock " + file_.string());
}

FolderLock::~FolderLock() {
    std::error_code error;
    fs::remove(file_, error);
}

namespace {

bool allOf(const std::string& text, std::size_t from, std::size_t to, int (*test)(int)) {
    if (from >= to) {
        return false;
    }
    for (std::size_t i = from; i < to; ++i) {
        if (!test(static_cast<unsigned char>(text[i]))) {
            return false;
        }
    }
    return true;
}

// The writing process's id in a temporary's name — "<name>.tmp-<pid>-<n>" (atomic_file) or
// ".<name>.partial-<pid>.<ext>" (videos) — or -1 for any other name. (Hand-parsed: GCC 12's
// <regex> trips -Wmaybe-uninitialized in the sanitizer build.)
long temporaryOwner(const std::string& name) {
    const std::size_t tmp = name.rfind(".tmp-");
    if (tmp != std::string::npos) {
        const std::size_t pidStart = tmp + 5;
        const std::size_t dash = name.find('-', pidStart);
        if (dash != std::string::npos && allOf(name, pidStart, dash, isdigit) &&
            allOf(name, dash + 1, name.size(), isdigit) && dash - pidStart < 10) {
            return std::stol(name.substr(pidStart, dash - pidStart));
        }
    }
    const std::size_t partial = name.rfind(".partial-");
    if (!name.empty() && name[0] == '.' && partial != std::string::npos && partial > 0) {
        const std::size_t pidStart = partial + 9;
        const std::size_t dot = name.find('.', pidStart);
        if (dot != std::string::npos && allOf(name, pidStart, dot, isdigit) &&
            allOf(name, dot + 1, name.size(), isalnum) && dot - pidStart < 10) {
            return std::stol(name.substr(pidStart, dot - pidStart));
        }
    }
    return -1;
}

}  // namespace

bool isWriterTemporaryName(const std::string& name) {
    return temporaryOwner(name) >= 0;
}

std::optional<std::string> readRunFolderMark(const fs::path& folder) {
    const fs::path file = folder / kRunFolderMarkName;
    std::error_code error;
    const fs::file_status status = fs::symlink_status(file, error);
    if (!fs::exists(status)) {
        return std::nullopt;
    }
    if (!fs::is_regular_file(status)) {
        throw InputError(file.string() + ": is not a regular file, so not the run-folder mark " +
                         "this program writes");
    }
    std::ifstream stream(file);
    std::string first, second;
    std::getline(stream, first);
    std::getline(stream, second);
    const std::string head = "calligraphy-studio run folder ";
    if (first.rfind(head, 0) != 0 || !allOf(first, head.size(), first.size(), isdigit) ||
        first.size() - head.size() > 6 || second.rfind("kind ", 0) != 0 || second.size() < 6 ||
        second.size() > 40) {
        throw InputError(file.string() + ": is not a run-folder mark of this program (it must " +
                         "read \"" + head + std::to_string(kRunFolderMarkVersion) +
                         "\" and \"kind run|learn\")");
    }
    const int version = std::stoi(first.substr(head.size()));
    if (version > kRunFolderMarkVersion) {
        throw InputError(file.string() + ": a run folder of a newer version (" +
                         std::to_string(version) + "; this program writes " +
                         std::to_string(kRunFolderMarkVersion) + "); use that version");
    }
    return second.substr(5);
}

void writeRunFolderMark(const fs::path& folder, const std::string& kind) {
    writeFileAtomically(folder / kRunFolderMarkName, "calligraphy-studio run folder " +
                                                         std::to_string(kRunFolderMarkVersion) +
                                                         "\nkind " + kind + "\n");
}

int removeStaleTemporaries(const fs::path& folder) {
    std::error_code error;
    if (!fs::is_directory(folder, error)) {
        return 0;
    }
    int removed = 0;
    std::vector<fs::path> stale;
    for (auto it = fs::recursive_directory_iterator(
             folder, fs::directory_options::skip_permission_denied, error);
         !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
        if (it->is_symlink(error) || !it->is_regular_file(error)) {
            continue;
        }
        const std::string name = it->path().filename().string();
        const long owner = temporaryOwner(name);
        if (owner >= 0 && !processRunning(owner)) {
            stale.push_back(it->path());
        }
    }
    for (const fs::path& path : stale) {
        if (fs::remove(path, error)) {
            ++removed;
        }
    }
    return removed;
}

}  // namespace calligraphy
