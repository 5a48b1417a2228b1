// `--batch learn` through the real binary on a tiny job: the run folder's layout, resume
// bit-identical to an uninterrupted run, thread-count independence and bad input.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include <nlohmann/json.hpp>

#include "support/run_studio.h"
#include "support/test_files.h"

using calligraphy::testing::runStudio;
namespace fs = std::filesystem;

namespace {

const fs::path& workFolder() {
    static const fs::path folder = calligraphy::testing::freshFolder("learn");
    return folder;
}

std::string quoted(const fs::path& path) {
    return "'" + path.string() + "'";
}

std::string contents(const fs::path& file) {
    std::ifstream stream(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
}

// A small evaluator, trained once for the suite (hengxiegou: the smallest class).
const fs::path& models() {
    static const fs::path folder = [] {
        const fs::path path = workFolder() / "models";
        const auto result = runStudio(
            "--batch train-evaluator --class hengxiegou --epochs 2 --out " + quoted(path));
        EXPECT_EQ(result.status, 0) << result.err;
        // The stroke-type classifier learn judges (and the class fitness learns) with: tiny.
        const auto classifier = runStudio(
            "--batch train-classifier --per-type 10 --fakes 60 "
            "--epochs 1 --out " +
            quoted(path));
        EXPECT_EQ(classifier.status, 0) << classifier.err;
        return path;
    }();
    return folder;
}

const std::string kTiny =
    " --class hengxiegou --generations 6 --population 6 --samples 2 "
    "--checkpoint-every 2 --seed 3";

calligraphy::testing::ProcessResult learn(const fs::path& run, const std::string& extra = "") {
    return runStudio("--batch learn --models " + quoted(models()) + " --out " + quoted(run) +
                     kTiny + extra);
}

// The files whose bytes must not depend on how the run was split or threaded.
void expectSameResults(const fs::path& a, const fs::path& b) {
    for (const char* name : {"history.csv", "model.json", "checkpoint", "gallery/000.png",
                             "gallery/024.png", "stages/15.png"}) {
        EXPECT_EQ(contents(a / "hengxiegou" / name), contents(b / "hengxiegou" / name)) << name;
    }
}

}  // namespace

TEST(BatchLearn, WritesTheRunFolderOfDesignMd) {
    const fs::path run = workFolder() / "whole";
    const auto result = learn(run);
    ASSERT_EQ(result.status, 0) << result.err;
    const fs::path folder = run / "hengxiegou";
    std::istringstream history(contents(folder / "history.csv"));
    std::string line;
    std::getline(history, line);
    EXPECT_EQ(line, "generation,mean,min,max,best");
    int rows = 0;
    while (std::getline(history, line)) {
        ++rows;
    }
    EXPECT_EQ(rows, 6);
    for (int i = 0; i < 25; ++i) {
        char name[16];
        std::snprintf(name, sizeof name, "%03d.png", i);
        EXPECT_TRUE(fs::exists(folder / "gallery" / name)) << name;
    }
    EXPECT_FALSE(fs::exists(folder / "gallery" / "025.png"));
    EXPECT_TRUE(fs::exists(folder / "stages" / "01.png"));
    EXPECT_TRUE(fs::exists(folder / "stages" / "15.png"));
    EXPECT_TRUE(fs::exists(folder / "checkpoint"));
    const auto model = nlohmann::json::parse(contents(folder / "model.json"));
    EXPECT_EQ(model["class"], "hengxiegou");
    EXPECT_EQ(model["mean"].size(), 6u);
    EXPECT_EQ(model["spread"].size(), 6u);
    const auto quality = nlohmann::json::parse(contents(folder / "quality.json"));
    EXPECT_GE(quality["recognised_as_class"].get<double>(), 0.0);
    EXPECT_LE(quality["recognised_as_class"].get<double>(), 1.0);
    EXPECT_GT(quality["real_mean_pairwise_difference"].get<double>(), 0.0);
    int readAs = 0;  // every gallery sample was read as one class or none
    for (const auto& [name, count] : quality["read_as"].items()) {
        readAs += count.get<int>();
    }
    EXPECT_EQ(readAs, 25);
    EXPECT_DOUBLE_EQ(quality["read_as"]["hengxiegou"].get<int>() / 25.0,
                     quality["recognised_as_class"].get<double>());
    EXPECT_NE(result.out.find("timing:"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("scoring"), std::string::npos);
}

TEST(BatchLearn, AResumedRunEndsBitIdenticalToAnUninterruptedOne) {
    const fs::path whole = workFolder() / "whole-2";
    ASSERT_EQ(learn(whole).status, 0);
    const fs::path split = workFolder() / "split";
    const auto stopped = learn(split, " --stop-after 3");
    ASSERT_EQ(stopped.status, 0) << stopped.err;
    EXPECT_NE(stopped.out.find("stopped after generation 3"), std::string::npos) << stopped.out;
    EXPECT_FALSE(fs::exists(split / "hengxiegou" / "model.json"));
    const auto resumed = learn(split, " --resume");
    ASSERT_EQ(resumed.status, 0) << resumed.err;
    EXPECT_NE(resumed.err.find("resuming after generation 3"), std::string::npos) << resumed.err;
    expectSameResults(whole, split);
}

TEST(BatchLearn, OneThreadGivesTheSameRunAsTwo) {
    const fs::path two = workFolder() / "two-threads";
    ASSERT_EQ(learn(two).status, 0);
    setenv("CALLIGRAPHY_THREADS", "1", 1);
    const fs::path one = workFolder() / "one-thread";
    const auto result = learn(one);
    unsetenv("CALLIGRAPHY_THREADS");
    ASSERT_EQ(result.status, 0) << result.err;
    expectSameResults(one, two);
}

TEST(BatchLearn, BadInputGetsAClearError) {
    const fs::path run = workFolder() / "bad";
    auto result = runStudio("--batch learn --models " + quoted(models()) + " --out " + quoted(run) +
                            " --class nosuch");
    EXPECT_EQ(result.status, 2);
    EXPECT_NE(result.err.find("nosuch"), std::string::npos) << result.err;
    result = runStudio("--batch learn --models " + quoted(workFolder() / "no-models") + " --out " +
                       quoted(run) + " --class hengxiegou --generations 2");
    EXPECT_EQ(result.status, 2);
    EXPECT_NE(result.err.find("hengxiegou.cae"), std::string::npos) << result.err;
    result = learn(run, " --population 3");
    EXPECT_EQ(result.status, 2);
    EXPECT_NE(result.err.find("--population"), std::string::npos) << result.err;
    result = runStudio("--batch learn --models " + quoted(models()) + " --out " + quoted(run));
    EXPECT_EQ(result.status, 2);
    EXPECT_NE(result.err.find("--class"), std::string::npos) << result.err;
    EXPECT_EQ(runStudio("--batch learn --help").status, 0);
}
