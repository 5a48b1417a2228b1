// SPDX-License-Identifier: Apache-2.0
#include "core/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <string>

#include <unistd.h>

#include "core/errors.h"

namespace calligraphy {

namespace fs = std::filesystem;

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
        throw InputError(path.string() + ": cannot write: " + std::strerror(writeErrno));
    }
}

}  // namespace

void writeFileAtomically(const fs::path& path, const void* data, std::size_t size) {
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
        throw InputError(path.string() + ": cannot write: " + std::strerror(errno));
    }
    const bool written = std::fwrite(data, 1, size, file) == size && std::fflush(file) == 0 &&
                         ::fsync(::fileno(file)) == 0;
    const int writeErrno = errno;
    const bool closed = std::fclose(file) == 0;
    std::error_code ignored;
    if (!written || !closed) {
        fs::remove(temporary, ignored);
        throw InputError(path.string() + ": cannot write: " + std::strerror(writeErrno));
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
