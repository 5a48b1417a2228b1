// SPDX-License-Identifier: Apache-2.0
#pragma once

// Shared by the libFuzzer harnesses (docs/reliability.md). A reader of outside bytes may
// refuse them only with InputError (exit status 2 at the command line); any other exception,
// a crash, a sanitizer report, a leak or a timeout is a bug the fuzzer reports.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>
#include <zlib.h>

#include "core/errors.h"

namespace calligraphy::fuzz {

inline std::vector<std::uint8_t> bytesOf(const std::uint8_t* data, std::size_t size) {
    return std::vector<std::uint8_t>(data, data + size);
}

inline std::string textOf(const std::uint8_t* data, std::size_t size) {
    return std::string(reinterpret_cast<const char*>(data), size);
}

/// The same bytes with the sealed envelope's size and CRC-32 made right (core/sealed_file.h:
/// 8-byte magic, u32 version, u32 size, u32 CRC, payload), so that mutations reach the payload's
/// decoder instead of stopping at the checksum. Inputs shorter than the header stay as they are.
inline std::vector<std::uint8_t> resealed(std::vector<std::uint8_t> bytes) {
    constexpr std::size_t kHeader = 20;
    if (bytes.size() < kHeader) {
        return bytes;
    }
    const auto put32 = [&](std::size_t at, std::uint32_t value) {
        for (int i = 0; i < 4; ++i) {
            bytes[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(value >> (8 * i));
        }
    };
    const std::size_t size = bytes.size() - kHeader;
    put32(12, static_cast<std::uint32_t>(size));
    put32(16, static_cast<std::uint32_t>(::crc32(::crc32(0L, Z_NULL, 0), bytes.data() + kHeader,
                                                 static_cast<uInt>(size))));
    return bytes;
}

/// The scratch files this process wrote, removed when it exits (libFuzzer ends a timed run
/// with exit(): without this every run left its files in /tmp).
struct ScratchFiles {
    std::vector<std::filesystem::path> paths;
    ~ScratchFiles() {
        for (const std::filesystem::path& path : paths) {
            std::error_code ignored;
            std::filesystem::remove(path, ignored);
        }
    }
};

/// Readers that take a path get the bytes through a file of this process's own (on /tmp).
inline std::filesystem::path writeScratch(const std::uint8_t* data, std::size_t size,
                                          const char* extension) {
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() /
        ("calligraphy-fuzz-" + std::to_string(::getpid()) + extension);
    static ScratchFiles written;
    if (std::find(written.paths.begin(), written.paths.end(), path) == written.paths.end()) {
        written.paths.push_back(path);
    }
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (file == nullptr || std::fwrite(data, 1, size, file) != size) {
        std::abort();
    }
    std::fclose(file);
    return path;
}

/// Runs `body`, which must not throw at all: what the engine wrote itself it must read back.
template <typename Body>
auto mustAccept(Body body) {
    try {
        return body();
    } catch (const std::exception& error) {
        std::fprintf(stderr, "refused its own output: %s\n", error.what());
        std::abort();
    }
}

/// Runs `body`; an InputError is the reader refusing the input, which is fine.
template <typename Body>
void refusingOnlyWithInputError(Body body) {
    try {
        body();
    } catch (const InputError&) {
    }
}

}  // namespace calligraphy::fuzz
