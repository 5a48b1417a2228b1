// SPDX-License-Identifier: Apache-2.0
// `--batch learn` through the real binary on a tiny job: the run folder's layout, resume
// bit-identical to an uninterrupted run, thread-count independence and bad input.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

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

// `learn --help`'s usage line lists every option the parser takes (the Options section is
// printed from the parser's own table), so the synopsis cannot leave options out; and each
// option listed is one the parser knows (not refused as an unknown option, as a made-up one is).
TEST(BatchLearn, TheUsageLineListsEveryOptionTheParserTakes) {
    const auto help = runStudio("--batch learn --help");
    ASSERT_EQ(help.status, 0);
    const std::string& text = help.out;
    ASSERT_EQ(text.rfind("Usage: calligraphy-studio --batch learn ", 0), 0u) << text;
    const std::string usage = text.substr(0, text.find("\n\n"));
    const auto optionsAt = text.find("\nOptions:\n");
    ASSERT_NE(optionsAt, std::string::npos) << text;
    std::istringstream lines(text.substr(optionsAt + 10));
    std::vector<std::string> options;
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("  --", 0) == 0) {
            options.push_back(line.substr(2, line.find(' ', 2) - 2));
        }
    }
    EXPECT_GE(options.size(), 19u) << text;  // 18 options and --help
    for (const std::string& option : options) {
        if (option == "--help") {
            continue;
        }
        // The option as a whole word of the usage: "--F" must not be found inside "--fitness".
        bool found = false;
        for (auto at = usage.find(option); at != std::string::npos && !found;
             at = usage.find(option, at + 1)) {
            const auto end = at + option.size();
            found =
                end == usage.size() || usage[end] == ' ' || usage[end] == ']' || usage[end] == '\n';
        }
        EXPECT_TRUE(found) << option << " is missing from the usage:\n" << usage;
        const auto probe = runStudio("--batch learn " + option + " 1");
        EXPECT_EQ(probe.err.find("unknown option"), std::string::npos)
            << option << ": " << probe.err;
    }
    const auto unknown = runStudio("--batch learn --no-such-option 1");
    EXPECT_EQ(unknown.status, 2);
    EXPECT_NE(unknown.err.find("unknown option --no-such-option"), std::string::npos)
        << unknown.err;
}
