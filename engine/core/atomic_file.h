// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

namespace calligraphy {

/// Writes `bytes` to `path` so that readers see either the old file or the complete new one:
/// the data goes to a temporary file in the same folder, is flushed, then renamed over `path`.
/// Creates missing parent folders. Throws InputError naming the path when it cannot write.
/// Never replaces what is not a regular file: a symbolic link is followed and the file it names
/// replaced (the link stays); a character device or FIFO (/dev/null, a pipe) is written to
/// directly; a folder, block device or socket is refused.
void writeFileAtomically(const std::filesystem::path& path, const void* data, std::size_t size);

inline void writeFileAtomically(const std::filesystem::path& path,
                                const std::vector<std::uint8_t>& bytes) {
    writeFileAtomically(path, bytes.data(), bytes.size());
}

inline void writeFileAtomically(const std::filesystem::path& path, std::string_view text) {
    writeFileAtomically(path, text.data(), text.size());
}

/// Reads a whole file; throws InputError naming the path when it is missing or unreadable.
std::vector<std::uint8_t> readFileBytes(const std::filesystem::path& path);

}  // namespace calligraphy
