// SPDX-License-Identifier: Apache-2.0
#pragma once

// Scratch folders that belong to one process of one machine, and the removal of those whose
// process has died. A process removes its own scratch folder when it ends; one killed (SIGKILL,
// the OOM killer, a rank ended by mpirun) cannot, and its folder would stay in $TMPDIR for good.

#include <filesystem>
#include <string>

namespace calligraphy {

/// BASE/<prefix>-<host>-pid<pid>: the folder of this process on this machine. The host is in the
/// name so that processes of several machines sharing one $TMPDIR never take each other's.
std::filesystem::path processScratchFolder(const std::filesystem::path& base,
                                           const std::string& prefix);

/// Removes BASE's folders named as processScratchFolder names them, for this host and `prefix`,
/// whose process no longer exists (kill(pid, 0) says so) and which this user owns; never this
/// process's own, another host's or anything named otherwise. Returns how many it removed;
/// errors (a folder removed meanwhile by another process) are ignored.
int removeDeadProcessScratch(const std::filesystem::path& base, const std::string& prefix);

}  // namespace calligraphy
