// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <string>

namespace calligraphy {

/// A writer's claim on a folder (a learning run, a main-job run, a studio project): the file
/// FOLDER/.calligraphy-lock, created exclusively, holding "PID HOST". A second writer is
/// refused (InputError naming the owner's process and host); a lock whose owner is gone — same
/// host, no such process — is recovered silently. Released (the file removed) on destruction.
/// A lock of another host is never taken over (its process cannot be checked from here).
/// Creates the folder when missing; InputError when FOLDER is not a folder.
class FolderLock {
  public:
    /// `what` names the folder in messages: "run folder", "project folder".
    FolderLock(const std::filesystem::path& folder, const std::string& what);
    ~FolderLock();
    FolderLock(const FolderLock&) = delete;
    FolderLock& operator=(const FolderLock&) = delete;

    const std::filesystem::path& file() const { return file_; }

  private:
    std::filesystem::path file_;
};

inline constexpr const char* kFolderLockName = ".calligraphy-lock";

/// Removes, anywhere under `folder`, the temporaries an interrupted writer leaves — atomic
/// writes' `NAME.tmp-PID-N` and videos' `.NAME.partial-PID.EXT` — whose process PID is no
/// longer running on this host. Returns how many were removed. Call while holding the folder's
/// lock (so no live writer of ours is inside).
int removeStaleTemporaries(const std::filesystem::path& folder);

/// The host name this process reports in locks.
std::string lockHostName();

}  // namespace calligraphy
