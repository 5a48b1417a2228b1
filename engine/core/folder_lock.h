// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <optional>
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

/// Whether `name` is a temporary an interrupted writer of this project leaves (an atomic
/// write's `NAME.tmp-PID-N` or a video's `.NAME.partial-PID.EXT`), whatever its process.
bool isWriterTemporaryName(const std::string& name);

/// Removes, anywhere under `folder`, the temporaries an interrupted writer leaves — atomic
/// writes' `NAME.tmp-PID-N` and videos' `.NAME.partial-PID.EXT` — whose process PID is no
/// longer running on this host. Returns how many were removed. Call while holding the folder's
/// lock (so no live writer of ours is inside).
int removeStaleTemporaries(const std::filesystem::path& folder);

/// The host name this process reports in locks.
std::string lockHostName();

/// The mark that makes a folder one of the project's run folders, and the only thing that does:
/// FOLDER/.calligraphy-run, two lines — "calligraphy-studio run folder <version>" and
/// "kind <kind>", the command that made it ("run": `--batch run`'s main-job folder; "learn":
/// `--batch learn`'s). Written when the command creates (or first takes) the folder; a folder
/// without it that holds anything is the user's, and the writers refuse it
/// (pipeline/run_folder_guard.h).
inline constexpr const char* kRunFolderMarkName = ".calligraphy-run";
inline constexpr int kRunFolderMarkVersion = 1;

/// The kind the mark in `folder` names; nullopt when there is none. InputError naming the file
/// when something is there that is not a mark this project wrote (not a regular file, another
/// first line, a newer version).
std::optional<std::string> readRunFolderMark(const std::filesystem::path& folder);

/// Writes the mark (atomically); InputError naming the file when it cannot.
void writeRunFolderMark(const std::filesystem::path& folder, const std::string& kind);

}  // namespace calligraphy
