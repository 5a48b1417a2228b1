// SPDX-License-Identifier: Apache-2.0
#include "core/atomic_file.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include "core/errors.h"

namespace calligraphy {

namespace fs = std::filesystem;

std::string writeErrorReason(int error) {
    if (error == ENOSPC || error == EDQUOT) {
        return "the disk is full (" + std::string(std::strerror(error)) + ")";
    }
    return std::strerror(error);
}

namespace {

// Where a write to `path` lands: a symbolic link is followed (to the file it names, which may
// not exist yet), so that the link stays and its target is replaced.
fs::path resolveLinks(const fs::path& path) {
    fs::path target = path;
    std::error_code error;
    for (int hops = 0; fs::is_symlink(fs::symlink_status(target, error)); ++hops) {
        if (hops == 40) {
            throw InputError(path.string() + ": too many levels of symbolic links");
        }
        const fs::path next = fs::read_symlink(target, error);
        if (error) {
            throw InputError(path.string() + ": cannot read the link: " + error.message());
        }
        target = next.is_absolute() ? next : target.parent_path() / next;
    }
    return target;
}

// A character device or a FIFO (/dev/null, /dev/stdout, a pipe) is written to as it is: it
// cannot be replaced by a rename, and must not be.
void writeThrough(const fs::path& path, const fs::path& target, const void* data,
                  std::size_t size) {
    std::FILE* file = std::fopen(target.c_str(), "wb");
    if (file == nullptr) {
        throw InputError(path.string() + ": cannot write: " + std::strerror(errno));
    }
    const bool written = std::fwrite(data, 1, size, file) == size && std::fflush(file) == 0;
    const int writeErrno = errno;
    if (std::fclose(file) != 0 || !written) {
        throw InputError(path.string() + ": cannot write: " + writeErrorReason(writeErrno));
    }
}

}  // namespace

namespace {

// checkWritableFolder, its reasons starting "<named>: ".
// `subject` is the path the reasons are about (the folder itself, or a file to go into it).
void probeFolder(const fs::path& folder, const fs::path& subject, const std::string& named,
                 std::size_t probeBytes) {
    // The nearest part of the path that exists: that is where the first new file would go.
    std::error_code error;
    fs::path existing = folder;
    while (!existing.empty() && !fs::exists(fs::symlink_status(existing, error)) &&
           existing.has_parent_path() && existing.parent_path() != existing) {
        existing = existing.parent_path();
    }
    if (existing.empty() || !fs::exists(fs::symlink_status(existing, error))) {
        existing = ".";
    }
    const fs::file_status status = fs::status(existing, error);
    if (!fs::is_directory(status)) {
        throw InputError(named + ": " +
                         (existing == subject ? std::string("exists and is not a folder")
                                              : existing.string() + " is not a folder") +
                         (fs::is_symlink(fs::symlink_status(existing, error)) && !fs::exists(status)
                              ? " (a dangling link)"
                              : ""));
    }
    const fs::path probe = existing / (".calligraphy-probe-" + std::to_string(::getpid()) + "-" +
                                       std::to_string(std::random_device{}()));
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd < 0) {
        const int why = errno;
        throw InputError(named + ": cannot write in " + existing.string() + ": " +
                         writeErrorReason(why));
    }
    // Real bytes, flushed: a full disk still lets an empty file be created.
    const std::vector<char> zeros(std::min<std::size_t>(probeBytes, 1 << 16), 0);
    bool written = true;
    int why = 0;
    for (std::size_t left = probeBytes; left > 0 && written;) {
        const std::size_t chunk = std::min(left, zeros.size());
        const ssize_t n = ::write(fd, zeros.data(), chunk);
        written = n == static_cast<ssize_t>(chunk);
        why = n < 0 ? errno : ENOSPC;  // a short write: the disk filled
        left -= written ? chunk : 0;
    }
    if (written && ::fsync(fd) != 0) {
        written = false;
        why = errno;
    }
    ::close(fd);
    ::unlink(probe.c_str());
    if (!written) {
        throw InputError(named + ": cannot write in " + existing.string() + ": " +
                         writeErrorReason(why));
    }
}

std::string namedFor(const std::string& what, const fs::path& path) {
    return what.empty() ? path.string() : what + " " + path.string();
}

}  // namespace

void checkWritableFolder(const fs::path& folder, const std::string& what, std::size_t probeBytes) {
    if (folder.empty()) {
        throw InputError(what + ": an empty name; give a folder");
    }
    probeFolder(folder, folder, namedFor(what, folder), probeBytes);
}

void checkWritableFile(const fs::path& file, const std::string& what, std::size_t probeBytes) {
    const std::string named = namedFor(what, file);
    if (file.empty()) {
        throw InputError(what + ": an empty file name; give the name of a file to write");
    }
    std::error_code error;
    const fs::path target = resolveLinks(file);
    switch (fs::status(target, error).type()) {
        case fs::file_type::directory:
            throw InputError(named + ": is a folder; give the name of a file to write");
        case fs::file_type::character:
        case fs::file_type::fifo:
            return;  // written straight through (writeThrough)
        case fs::file_type::block:
        case fs::file_type::socket:
        case fs::file_type::unknown:
            throw InputError(named +
                             ": is a device or socket, not a file; refusing to write to it");
        default:
            break;
    }
    probeFolder(target.has_parent_path() ? target.parent_path() : fs::path("."), file, named,
                probeBytes);
}

void writeFileAtomically(const fs::path& path, const void* data, std::size_t size) {
    if (path.empty()) {
        throw InputError("an empty file name; give the name of a file to write");
    }
    std::error_code error;
    const fs::path target = resolveLinks(path);
    switch (fs::status(target, error).type()) {
        case fs::file_type::directory:
            throw InputError(path.string() + ": is a folder; give the name of a file to write");
        case fs::file_type::character:
        case fs::file_type::fifo:
            writeThrough(path, target, data, size);
            return;
        case fs::file_type::block:
        case fs::file_type::socket:
        case fs::file_type::unknown:
            throw InputError(path.string() + ": is a device or socket, not a file; refusing " +
                             "to write to it");
        default:
            break;  // a regular file or none yet
    }
    if (target.has_parent_path()) {
        fs::create_directories(target.parent_path(), error);
        if (error) {
            throw InputError(path.string() + ": cannot create its folder: " + error.message());
        }
    }
    // A unique temporary name beside the target, so the final rename stays on one file system.
    // (An interrupted writer leaves it; core/folder_lock.h removeStaleTemporaries cleans up.)
    const fs::path temporary = target.string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                               std::to_string(std::random_device{}());
    std::FILE* file = std::fopen(temporary.c_str(), "wb");
    if (file == nullptr) {
        throw InputError(path.string() + ": cannot write: " + writeErrorReason(errno));
    }
    const bool written = std::fwrite(data, 1, size, file) == size && std::fflush(file) == 0 &&
                         ::fsync(::fileno(file)) == 0;
    int writeErrno = errno;
    const bool closed = std::fclose(file) == 0;
    if (written && !closed) {
        writeErrno = errno;
    }
    std::error_code ignored;
    if (!written || !closed) {
        fs::remove(temporary, ignored);
        throw InputError(path.string() + ": cannot write: " + writeErrorReason(writeErrno) +
                         "; the file there (if any) is unchanged");
    }
    fs::rename(temporary, target, error);
    if (error) {
        fs::remove(temporary, ignored);
        throw InputError(path.string() + ": cannot replace: " + error.message());
    }
}

std::vector<std::uint8_t> readFileBytes(const fs::path& path) {
    std::error_code error;
    if (!fs::is_regular_file(path, error)) {
        throw InputError(path.string() + ": " +
                         (fs::exists(path, error) ? "is not a regular file" : "no such file"));
    }
    std::ifstream stream(path, std::ios::binary);
    if (!stream) {
        throw InputError(path.string() + ": cannot open: " + std::strerror(errno));
    }
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(stream)),
                                    std::istreambuf_iterator<char>());
    if (stream.bad()) {
        throw InputError(path.string() + ": read error");
    }
    return bytes;
}

}  // namespace calligraphy
