// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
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

/// Checks, before any work is done, that new files can be written in `folder`: the nearest
/// part of it that exists must be a folder in which a probe file of `probeBytes` bytes can be
/// created, written, flushed to the disk and removed. Creates nothing that stays. InputError
/// "<what> <folder>: …" naming the reason otherwise: not a folder, a read-only file system,
/// permission denied, no space left on the device (ENOSPC, said as "the disk is full").
void checkWritableFolder(const std::filesystem::path& folder, const std::string& what,
                         std::size_t probeBytes = 4096);

/// The same for a file about to be written with writeFileAtomically: an empty name, a folder,
/// a block device or socket there is refused as writeFileAtomically would refuse it, and its
/// folder is checked as above (a character device or FIFO, written straight through, is not
/// probed).
void checkWritableFile(const std::filesystem::path& file, const std::string& what,
                       std::size_t probeBytes = 4096);

/// "the disk is full" for ENOSPC and EDQUOT, else strerror(error).
std::string writeErrorReason(int error);

/// Reads a whole file; throws InputError naming the path when it is missing or unreadable.
std::vector<std::uint8_t> readFileBytes(const std::filesystem::path& path);

}  // namespace calligraphy
