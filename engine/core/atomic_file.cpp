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

void writeFileAtomically(const fs::path& path, const void* data, std::size_t size) {
    std::error_code error;
    if (path.has_parent_path()) {
        fs::create_directories(path.parent_path(), error);
        if (error) {
            throw InputError(path.string() + ": cannot create its folder: " + error.message());
        }
    }
    // A unique temporary name beside the target, so the final rename stays on one file system.
    const fs::path temporary = path.string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                               std::to_string(std::random_device{}());
    std::FILE* file = std::fopen(temporary.c_str(), "wb");
    if (file == nullptr) {
        throw InputError(path.string() + ": cannot write: " + std::strerror(errno));
    }
    const bool written = std::fwrite(data, 1, size, file) == size && std::fflush(file) == 0 &&
                         ::fsync(::fileno(file)) == 0;
    const int writeErrno = errno;
    const bool closed = std::fclose(file) == 0;
    if (!written || !closed) {
        fs::remove(temporary, error);
        throw InputError(path.string() + ": cannot write: " + std::strerror(writeErrno));
    }
    fs::rename(temporary, path, error);
    if (error) {
        fs::remove(temporary, error);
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
