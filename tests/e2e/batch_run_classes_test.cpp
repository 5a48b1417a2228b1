// SPDX-License-Identifier: Apache-2.0
// `--batch run` class by class: two runs of one configuration and seed, each training its own
// evaluators and classifier from nothing, write byte-identical models; and a class that fails
// does not stop the others: the job finishes them, lists the failure in summary.json and the
// report, and exits 1.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "support/run_studio.h"
#include "support/test_files.h"

using calligraphy::testing::contains;
using calligraphy::testing::quoted;
using calligraphy::testing::runStudio;
namespace fs = std::filesystem;

namespace {

const fs::path& workFolder() {
    static const fs::path folder = calligraphy::testing::freshFolder("run-classes");
    return folder;
}

std::string contents(const fs::path& file) {
    std::ifstream stream(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
}

// The quick preset's pipeline made tiny (the preset itself takes minutes): two classes, one
// training epoch per evaluator, six generations of six models with two samples each.
const fs::path& config() {
    static const fs::path file = [] {
        const fs::path path = workFolder() / "two.json";
        std::ofstream(path) << R"({
          "classes": ["heng", "na"],
          "seed": 5,
          "evaluator": {"epochs": 1},
          "classifier": {"epochs": 1, "per_type": 10, "fakes": 60},
          "verification": {"strokes_per_grade": 5},
          "learning": {"population": 6, "generations": 6, "samples": 2, "checkpoint_every": 2},
          "render": {"enabled": false}
        })";
        return path;
    }();
    return file;
}

// A run into DIR with its own evaluator cache DIR/evaluators (nothing shared).
calligraphy::testing::ProcessResult run(const fs::path& out, const std::string& extra = "") {
    return runStudio("--batch run --config " + quoted(config()) + " --out " + quoted(out) + extra);
}

const fs::path& firstRun() {
    static const fs::path out = [] {
        const fs::path path = workFolder() / "first";
        const auto result = run(path);
        EXPECT_EQ(result.status, 0) << result.err;
        return path;
    }();
    return out;
}

// Every file under `folder`, relative, sorted.
std::vector<fs::path> filesUnder(const fs::path& folder) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::recursive_directory_iterator(folder)) {
        if (entry.is_regular_file()) {
            files.push_back(fs::relative(entry.path(), folder));
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

}  // namespace

TEST(BatchRunClasses, TwoRunsWithOneSeedWriteByteIdenticalModels) {
    const fs::path& first = firstRun();
    const fs::path second = workFolder() / "second";
    const auto result = run(second);
    ASSERT_EQ(result.status, 0) << result.err;
    // The learning folders whole (model.json, checkpoint, history, gallery, stages, quality) and
    // the verification's scores, from the evaluators and classifier each run trained for itself.
    // (The .cae files themselves record their training's wall-clock seconds, so they differ.)
    for (const char* part : {"run", "verification"}) {
        const std::vector<fs::path> files = filesUnder(first / part);
        ASSERT_FALSE(files.empty()) << part;
        EXPECT_EQ(files, filesUnder(second / part)) << part;
        for (const fs::path& file : files) {
            EXPECT_TRUE(contents(first / part / file) == contents(second / part / file))
                << part << "/" << file.string() << " differs";
        }
    }
}

TEST(BatchRunClasses, AFailingClassIsReportedAndTheOthersFinish) {
    const fs::path out = workFolder() / "failing";
    fs::copy(firstRun(), out, fs::copy_options::recursive);
    // heng's learning cannot go on: its checkpoint is damaged and it is not finished.
    fs::remove(out / "run" / "heng" / "quality.json");
    std::ofstream(out / "run" / "heng" / "checkpoint", std::ios::binary | std::ios::trunc)
        << "not a checkpoint";
    // na is learnt again from the start (a fresh run would redo it; --resume keeps it).
    fs::remove_all(out / "run" / "na");
    const auto result = run(out, " --resume");
    EXPECT_EQ(result.status, 1) << result.err;
    EXPECT_TRUE(contains(result.err, "\n  heng: learning:")) << result.err;
    EXPECT_FALSE(contains(result.err, "\n  na: ")) << result.err;

    const nlohmann::json summary = nlohmann::json::parse(contents(out / "summary.json"));
    ASSERT_EQ(summary.at("failures").size(), 1u) << summary.dump(2);
    EXPECT_TRUE(contains(summary["failures"][0].get<std::string>(), "heng: learning:"));
    EXPECT_TRUE(summary["classes"][0].contains("failure"));
    EXPECT_FALSE(summary["classes"][1].contains("failure"));
    EXPECT_TRUE(summary["classes"][1].contains("learning"));
    // na, learnt after heng failed, ends exactly as in the run without a failure.
    for (const char* file : {"model.json", "checkpoint", "history.csv"}) {
        EXPECT_TRUE(contents(out / "run" / "na" / file) ==
                    contents(firstRun() / "run" / "na" / file))
            << file;
    }
    EXPECT_TRUE(contains(contents(out / "report.html"), "failed in learning:"));
    // A character needs every class's model: the report says which is missing.
    EXPECT_TRUE(summary["characters"].is_null());
    EXPECT_TRUE(contains(summary.value("characters_note", ""), "none of 横")) << summary.dump(2);
}
