// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <atomic>
#include <filesystem>

namespace calligraphy::mpi {

/// A folder of this process's own for its tasks' scratch work, on this machine ($TMPDIR or
/// /tmp): calligraphy-mpi-<host>-pid<pid>. First removes the scratch folders that ranks of
/// earlier jobs on this machine left when they were killed (core/process_scratch.h).
std::filesystem::path prepareScratchFolder();

/// What a rank other than 0 does: says hello (its pid and host), then runs each task rank 0
/// sends in its scratch folder and sends back the result, until rank 0 says quit. `stop`
/// (its signal flag) stops a task at its next boundary, as does a stop from rank 0.
/// Returns the process's exit status.
int runWorkerRank(std::atomic<bool>& stop);

}  // namespace calligraphy::mpi
