// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <map>
#include <vector>

#include "learning/stroke_learner.h"
#include "strokes/stroke_class.h"

namespace calligraphy {

/// What a folder written by `--batch run` or `--batch learn` holds for someone who wants to
/// look at it or continue it (the studio's File ▸ Open run folder…).
struct RunFolderContents {
    /// <class>.cae per class with an evaluator: a `run` folder's evaluator cache (the folder
    /// its summary.json names, else the one under DIR/evaluators/); a `learn` folder has none.
    std::map<StrokeClass, std::filesystem::path> evaluators;
    /// Each class's learning state from its checkpoint (finished or not), in the classes' order.
    std::vector<LearnState> runs;
};

/// Reads DIR as a `run` folder (DIR/run/<class>/checkpoint, DIR/summary.json or
/// DIR/evaluators/<hash>/) or else as a `learn` folder (DIR/<class>/checkpoint). InputError
/// naming DIR when it holds neither, or naming a checkpoint that does not read.
RunFolderContents readRunFolder(const std::filesystem::path& folder);

}  // namespace calligraphy
