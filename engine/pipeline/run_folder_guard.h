// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>

namespace calligraphy {

/// Checks that the main job may write into `out` before it deletes anything there (a fresh
/// run replaces run/, figures/, verification/, renders/ and the report). Allowed: a path that
/// does not exist, an empty folder, a folder holding only an evaluator cache (evaluators/), and
/// a run folder (one with the config.json every run writes first). InputError naming `out`
/// otherwise: an existing file ("exists and is not a folder") or a non-empty folder that is
/// not a run folder, whose contents are the user's.
void checkMainJobFolder(const std::filesystem::path& out);

}  // namespace calligraphy
