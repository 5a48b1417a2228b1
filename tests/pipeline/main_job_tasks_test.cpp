// SPDX-License-Identifier: Apache-2.0
// The main job's tasks (pipeline/main_job_tasks.h), as calligraphy-mpi's ranks run them, in
// this process: each in a scratch folder of its own, its files carried back and placed, then
// the rest of the job. The run must come out the same as runMainJob's, file for file.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "characters/benchmark_set.h"
#include "core/errors.h"
#include "pipeline/main_job.h"
#include "pipeline/main_job_tasks.h"
#include "strokes/dataset_file.h"
#include "strokes/stroke_class.h"
#include "support/run_folders.h"
#include "support/test_files.h"

namespace fs = std::filesystem;
using namespace calligraphy;
namespace support = calligraphy::testing;

namespace {

RunConfig tinyConfig() {
    return parseRunConfig(R"({
          "description": "tasks test",
          "classes": ["heng", "duanpie"],
          "evaluator": {"epochs": 1},
          "classifier": {"epochs": 1, "per_type": 10, "fakes": 60},
          "verification": {"strokes_per_grade": 5},
          "learning": {"population": 6, "generations": 6, "samples": 2, "checkpoint_every": 2},
          "render": {"width": 192, "height": 108}
        })",
                          "test config", fs::path("/"));
}

MainJobOptions optionsFor(const fs::path& out) {
    MainJobOptions options;
    options.out = out;
    return options;
}

// What runs see alike: everything but durations (timings.json, the report's text) and the
// evaluator files, whose training record holds the seconds they took (compared by weights).
std::map<std::string, std::string> comparableFiles(const fs::path& out) {
    return support::filesUnder(
        out, {"timings.json", "tasks.json", "report.html", "summary.json", "evaluators"});
}

}  // namespace

TEST(MainJobTasks, AFreshRunPlansTheClassifierAndEachClasssEvaluatorLearningAndRender) {
    const RunConfig config = tinyConfig();
    const fs::path out = support::freshFolder("tasks-plan");
    prepareMainJobFolder(config, optionsFor(out));
    const MainJobTaskPlan plan = planMainJobTasks(config, optionsFor(out));
    std::vector<std::string> names;
    for (const MainJobTask& task : plan.tasks) {
        names.push_back(task.name());
        EXPECT_GT(task.expectedSeconds, 0) << task.name();
    }
    std::vector<std::string> sorted = names;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(sorted, (std::vector<std::string>{"classifier", "evaluator duanpie", "evaluator heng",
                                                "learning duanpie", "learning heng",
                                                "render duanpie", "render heng"}));
    // A learning task waits for its evaluator and the classifier, and for nothing else.
    const auto find = [&](const std::string& name) {
        return *std::find_if(plan.tasks.begin(), plan.tasks.end(),
                             [&](const MainJobTask& t) { return t.name() == name; });
    };
    EXPECT_TRUE(find("learning heng").needs(find("evaluator heng")));
    EXPECT_TRUE(find("learning heng").needs(find("classifier")));
    EXPECT_FALSE(find("learning heng").needs(find("evaluator duanpie")));
    EXPECT_FALSE(find("evaluator heng").needs(find("classifier")));
    // A render waits for its class's learning only.
    EXPECT_TRUE(find("render heng").needs(find("learning heng")));
    EXPECT_FALSE(find("render heng").needs(find("learning duanpie")));
    EXPECT_FALSE(find("render heng").needs(find("evaluator heng")));
    EXPECT_EQ(plan.cacheFolder.parent_path(), out / "evaluators");
}

std::vector<MainJobTask> refinementsPlanned(const std::string& characters,
                                            const std::string& classes = "") {
    const RunConfig config = parseRunConfig(
        R"({"description": "refinement plan", )" + classes + R"("characters": )" + characters + "}",
        "test config", fs::path("/"));
    const fs::path out = support::freshFolder("tasks-refinement-plan");
    prepareMainJobFolder(config, optionsFor(out));
    std::vector<MainJobTask> refinements;
    for (const MainJobTask& task : planMainJobTasks(config, optionsFor(out)).tasks) {
        if (task.kind == MainJobTaskKind::Refinement) {
            refinements.push_back(task);
        }
    }
    return refinements;
}

TEST(MainJobTasks, TheCharactersRefinementIsPlannedAFewCharactersATaskAfterEveryLearning) {
    const std::vector<MainJobTask> showcase = refinementsPlanned(R"({"text": "永和九年岁"})");
    ASSERT_EQ(showcase.size(), 2u);
    std::vector<std::string> names{showcase[0].name(), showcase[1].name()};
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"refinement showcase-refined 1-4",
                                               "refinement showcase-refined 5-5"}));
    for (const MainJobTask& task : showcase) {
        EXPECT_GT(task.expectedSeconds, 0);
        for (const StrokeClassInfo& info : strokeClassTable()) {
            EXPECT_TRUE(task.needs({MainJobTaskKind::Learning, info.stroke})) << info.id;
            EXPECT_FALSE(task.needs({MainJobTaskKind::Evaluator, info.stroke})) << info.id;
        }
        EXPECT_EQ(decodeMainJobTask(encodeMainJobTask(task)).name(), task.name());
    }
    // characters.refine adds the benchmark set, every character of it once.
    std::map<std::uint32_t, std::uint32_t> runs;  // first → count
    for (const MainJobTask& task :
         refinementsPlanned(R"({"text": "永和九年岁", "refine": true})")) {
        if (task.text == CharacterText::Benchmark) {
            runs[task.first] = task.count;
        }
    }
    std::uint32_t benchmark = 0;
    for (const auto& [first, count] : runs) {
        EXPECT_EQ(first, benchmark);
        benchmark += count;
    }
    EXPECT_EQ(benchmark, characterBenchmarkSet(defaultDataset()).size());
    // No characters, or not every class to write them with: nothing to refine.
    EXPECT_TRUE(refinementsPlanned(R"({"enabled": false})").empty());
    EXPECT_TRUE(refinementsPlanned("{}", R"("classes": ["heng", "duanpie"], )").empty());
}

TEST(MainJobTasks, RunInScratchFoldersAndPlacedTheyMakeTheSameRunAsTheMainJob) {
    const RunConfig config = tinyConfig();
    const fs::path direct = support::freshFolder("tasks-direct");
    ASSERT_EQ(runMainJob(config, optionsFor(direct)).outcome, MainJobOutcome::Finished);

    const fs::path out = support::freshFolder("tasks-placed");
    const MainJobOptions options = optionsFor(out);
    prepareMainJobFolder(config, options);
    MainJobTaskPlan plan = planMainJobTasks(config, options);
    // In an order the dependencies allow: classifier and evaluators, learnings, renders.
    std::stable_sort(plan.tasks.begin(), plan.tasks.end(),
                     [](const auto& a, const auto& b) { return a.kind < b.kind; });
    int checkpoints = 0;
    for (const MainJobTask& task : plan.tasks) {
        MainJobTaskHooks hooks;
        hooks.onCheckpoint = [&](const FileBundle& files) {
            ++checkpoints;
            placeMainJobTaskFiles(plan, files);
        };
        // The round trip a rank's message makes.
        const MainJobTask sent = decodeMainJobTask(encodeMainJobTask(task));
        EXPECT_EQ(sent.name(), task.name());
        const MainJobTaskResult result =
            runMainJobTask(config, sent, support::freshFolder("tasks-scratch"),
                           mainJobTaskInputs(plan, sent), hooks);
        ASSERT_TRUE(result.finished) << task.name() << ": " << result.failure;
        placeMainJobTaskResult(plan, options, task, result);
    }
    EXPECT_EQ(checkpoints, 2 * 2);  // generations 2 and 4 of each class (6 is the result)
    MainJobOptions rest = options;
    rest.resume = true;
    for (const MainJobTask& task : planMainJobTasks(config, rest).tasks) {
        EXPECT_EQ(task.kind, MainJobTaskKind::Render) << task.name() << " is not done";
    }
    rest.evaluatorsTrainedElsewhere = config.classes;  // by the tasks: not "from the cache"
    rest.rendersMadeElsewhere = config.classes;
    ASSERT_EQ(runMainJob(config, rest).outcome, MainJobOutcome::Finished);
    const auto a = comparableFiles(direct), b = comparableFiles(out);
    EXPECT_GT(a.size(), 20u);
    for (const auto& [path, bytes] : a) {
        const auto it = b.find(path);
        ASSERT_NE(it, b.end()) << path << " is missing";
        EXPECT_TRUE(it->second == bytes) << path << " differs";
    }
    EXPECT_EQ(a.size(), b.size());
    EXPECT_EQ(support::summaryWithoutTimings(direct), support::summaryWithoutTimings(out));
    for (const StrokeClass stroke : config.classes) {
        EXPECT_TRUE(support::sameEvaluatorWeights(
            plan.cacheFolder, direct / "evaluators" / plan.cacheFolder.filename(), stroke))
            << strokeClassId(stroke);
    }
}

TEST(MainJobTasks, ATaskThatCannotRunSaysWhyInsteadOfThrowing) {
    RunConfig config = tinyConfig();
    config.dataset = "/nonexistent/strokes.json";
    const MainJobTask task{MainJobTaskKind::Evaluator, StrokeClass::Heng};
    const MainJobTaskResult result =
        runMainJobTask(config, task, support::freshFolder("tasks-bad"), {}, {});
    EXPECT_FALSE(result.finished);
    EXPECT_NE(result.failure.find("/nonexistent/strokes.json"), std::string::npos)
        << result.failure;
    EXPECT_THROW(decodeMainJobTask("not a task"), InputError);
}
