// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace calligraphy {

/// A file carried between processes (the MPI ranks of calligraphy-mpi): its path relative to a
/// root the receiver chooses, and its bytes.
struct BundledFile {
    std::string path;  ///< "run/heng/checkpoint": relative, '/'-separated, no "..", no "."
    std::string bytes;
};

/// Files travelling together, in path order (so the same files always encode the same).
using FileBundle = std::vector<BundledFile>;

/// Every regular file under root/folder, recursively, with paths relative to root; nothing
/// when the folder does not exist. InputError naming a file that cannot be read.
FileBundle bundleFolder(const std::filesystem::path& root, const std::string& folder);

/// Appends root/path (path relative to root); InputError when it cannot be read.
void bundleFile(FileBundle& bundle, const std::filesystem::path& root, const std::string& path);

/// Writes each file under root, creating folders, each atomically; the files named `last`
/// (a folder's "this is finished" marker) after all the others, so that a reader never sees the
/// marker before what it vouches for. InputError for a path that is absolute or climbs out of
/// root (a damaged or hostile message must not write elsewhere).
void writeBundle(const FileBundle& bundle, const std::filesystem::path& root,
                 const std::string& last = "");

/// The bundle as bytes, and back. decodeFileBundle throws InputError naming `source` and what
/// is wrong (truncated, a bad path, trailing bytes) for anything encodeFileBundle did not make.
std::vector<std::uint8_t> encodeFileBundle(const FileBundle& bundle);
FileBundle decodeFileBundle(const std::uint8_t* data, std::size_t size, const std::string& source);

/// Whether `path` is one a bundle may carry (relative, no "." or ".." parts, not empty).
bool isSafeBundlePath(const std::string& path);

}  // namespace calligraphy
