// SPDX-License-Identifier: Apache-2.0
#include "pipeline/run_folder_contents.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/json_reading.h"
#include "core/run_folder_layout.h"
#include "learning/learning_run_folder.h"

namespace calligraphy {

namespace fs = std::filesystem;

namespace {

// The evaluator cache a `run` folder used: the one its summary.json names when it is still
// there, else the only (or first) hash folder under DIR/evaluators/ holding models.
fs::path evaluatorFolder(const fs::path& folder) {
    const fs::path summary = RunFolderLayout(folder).summary();
    if (fs::exists(summary)) {
        const auto json = readOutsideJson(summary, summary.string());
        const auto cache = json.find("evaluator_cache");
        if (cache != json.end() && cache->is_object() && cache->contains("folder") &&
            (*cache)["folder"].is_string()) {
            const fs::path named = (*cache)["folder"].get<std::string>();
            if (fs::is_directory(named)) {
                return named;
            }
        }
    }
    std::vector<fs::path> candidates;
    const fs::path evaluators = RunFolderLayout(folder).evaluators();
    if (fs::is_directory(evaluators)) {
        for (const auto& entry : fs::directory_iterator(evaluators)) {
            if (entry.is_directory()) {
                candidates.push_back(entry.path());
            }
        }
    }
    std::sort(candidates.begin(), candidates.end());
    return candidates.empty() ? fs::path() : candidates.front();
}

std::vector<LearnState> readRuns(const fs::path& runFolder) {
    std::vector<LearnState> runs;
    for (const StrokeClassInfo& info : strokeTypeTable()) {
        if (auto state = readLearningCheckpoint(learningClassFolder(runFolder, info.stroke))) {
            runs.push_back(std::move(*state));
        }
    }
    return runs;
}

}  // namespace

RunFolderContents readRunFolder(const fs::path& folder) {
    if (!fs::is_directory(folder)) {
        throw InputError(folder.string() + ": not a folder");
    }
    RunFolderContents contents;
    const fs::path learnFolders = RunFolderLayout(folder).learnFolders();
    const bool mainJob = fs::is_directory(learnFolders);
    contents.runs = readRuns(mainJob ? learnFolders : folder);
    if (mainJob) {
        const fs::path models = evaluatorFolder(folder);
        for (const StrokeClassInfo& info : strokeTypeTable()) {
            const fs::path file = models / (std::string(info.id) + ".cae");
            if (!models.empty() && fs::exists(file)) {
                contents.evaluators[info.stroke] = file;
            }
        }
    }
    if (contents.runs.empty() && contents.evaluators.empty()) {
        throw InputError(folder.string() +
                         ": holds no learning checkpoint and no evaluator (open the folder that "
                         "`--batch run --out DIR` or `--batch learn --out RUN` wrote)");
    }
    return contents;
}

}  // namespace calligraphy
