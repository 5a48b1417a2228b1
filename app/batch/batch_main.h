// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <vector>

namespace calligraphy::batch {

/// Exit statuses of `calligraphy-studio --batch` (docs/cli.md; a public interface: scripts rely on
/// them).
enum ExitStatus : int {
    kExitSuccess = 0,
    kExitInternalFailure = 1,  ///< a bug or an environment failure: report it
    kExitBadInput = 2,         ///< bad arguments or input files; the reason is on stderr
};

/// Runs one batch command; `arguments` are what follows `--batch`. Never throws. Needs no
/// QApplication and no ui library.
int runBatch(const std::vector<std::string>& arguments);

/// The overview printed by `--batch --help`.
std::string batchOverview();

}  // namespace calligraphy::batch
