// SPDX-License-Identifier: Apache-2.0
#pragma once

// Small file helpers the tests share: scratch folders, shell quoting, reading lines back, and
// re-sealing a deliberately damaged file so that only validation, not the checksum, objects.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <zlib.h>

namespace calligraphy::testing {

/// An empty folder `<build>/test-scratch/<name>` (emptied if it was there). Under the build
/// tree, not the system temp folder: CTest runs several test executables at once, and two
/// checkouts (a worktree and a CI clone) may run their tests at once; names are unique across
/// the test executables of one tree.
inline std::filesystem::path freshFolder(const std::string& name) {
    const std::filesystem::path folder = std::filesystem::path(CALLIGRAPHY_TEST_SCRATCH_DIR) / name;
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    return folder;
}

/// A path in single quotes, for the command lines runStudio() hands to the shell.
inline std::string quoted(const std::filesystem::path& path) {
    return "'" + path.string() + "'";
}

inline std::vector<std::string> readLines(const std::filesystem::path& file) {
    std::ifstream stream(file);
    std::vector<std::string> lines;
    for (std::string line; std::getline(stream, line);) {
        lines.push_back(line);
    }
    return lines;
}

inline bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

/// The message of the exception of type Error that `action` throws, or "" when it throws none.
template <typename Error, typename Action>
std::string errorMessage(Action action) {
    try {
        action();
    } catch (const Error& error) {
        return error.what();
    }
    return "";
}

/// Rewrites the CRC-32 of a sealed file (core/sealed_file.h: bytes 16–19 cover the payload
/// from byte 20) after a test has changed its payload on purpose.
inline void resealChecksum(std::vector<std::uint8_t>& bytes) {
    const auto crc = static_cast<std::uint32_t>(
        ::crc32(::crc32(0L, Z_NULL, 0), bytes.data() + 20, static_cast<uInt>(bytes.size() - 20)));
    for (int i = 0; i < 4; ++i) {
        bytes[16 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(crc >> (8 * i));
    }
}

}  // namespace calligraphy::testing
