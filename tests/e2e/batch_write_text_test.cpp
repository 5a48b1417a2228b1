// SPDX-License-Identifier: Apache-2.0
// `--batch write-text` and `character-benchmark` through the real binary, with models that a
// tiny real learning run makes (heng only: 一二三 and 十 need no other class, since 竖 is
// written by heng's model; then 竖 learnt as a type of its own, which takes over), and bad
// input: text, models, box.

#include <gtest/gtest.h>

#include <filesystem>

#include "support/run_studio.h"
#include "support/test_files.h"

using calligraphy::testing::quoted;
using calligraphy::testing::readLines;
using calligraphy::testing::runStudio;
namespace fs = std::filesystem;

namespace {

const fs::path& workFolder() {
    static const fs::path folder = calligraphy::testing::freshFolder("write-text");
    return folder;
}

// Learns one class or type for real into `run`, at tiny settings (one evaluator epoch, six
// generations, the paper's fitness), its evaluator and a tiny classifier in `models`.
void learnTiny(const std::string& id, const fs::path& models, const fs::path& run) {
    const auto trained =
        runStudio("--batch train-evaluator --class " + id + " --epochs 1 --out " + quoted(models));
    ASSERT_EQ(trained.status, 0) << trained.err;
    EXPECT_TRUE(fs::exists(models / (id + ".cae")));
    // `learn` judges its gallery with the stroke-type classifier: a tiny one.
    const auto classifier = runStudio(
        "--batch train-classifier --per-type 10 --fakes 60 --epochs 1 --out " + quoted(models));
    ASSERT_EQ(classifier.status, 0) << classifier.err;
    const auto learnt = runStudio("--batch learn --models " + quoted(models) + " --out " +
                                  quoted(run) + " --class " + id +
                                  " --generations 6 --population 6 --samples 2 "
                                  "--fitness paper --seed 2");
    ASSERT_EQ(learnt.status, 0) << learnt.err;
    EXPECT_TRUE(fs::exists(run / id / "model.json"));
}

// A heng model learnt for real.
const fs::path& run() {
    static const fs::path folder = [] {
        const fs::path path = workFolder() / "run";
        learnTiny("heng", workFolder() / "models", path);
        return path;
    }();
    return folder;
}

// A stroke type beyond the nine goes through the same pipeline as a class: its own
// evaluator and its own learnt model, which then writes its strokes instead of the stand-in.
TEST(BatchWriteText, ATypeLearntOfItsOwnWritesItsStrokes) {
    const fs::path withShu = workFolder() / "run-shu";
    fs::create_directories(withShu);
    fs::copy(run() / "heng", withShu / "heng", fs::copy_options::recursive);
    learnTiny("shu", workFolder() / "shu-models", withShu);

    const fs::path out = workFolder() / "text-shu";
    const auto result = runStudio("--batch write-text --models " + quoted(withShu) +
                                  " --text 十 --pixels 128 --out " + quoted(out));
    ASSERT_EQ(result.status, 0) << result.err;
    const auto strokes = readLines(out / "strokes.csv");
    ASSERT_EQ(strokes.size(), 3u);
    EXPECT_EQ(strokes[1].rfind("十,U+5341,1,heng,heng,", 0), 0u) << strokes[1];
    EXPECT_EQ(strokes[2].rfind("十,U+5341,2,shu,shu,", 0), 0u) << strokes[2];
    const auto types = readLines(out / "types.csv");
    ASSERT_EQ(types.size(), 3u);
    EXPECT_EQ(types[2].rfind("shu,竖,shu,", 0), 0u) << types[2];

    // A type too rare to learn is refused, naming it, its count and its stand-in.
    const auto rare = runStudio("--batch train-evaluator --class hengzhezhezhe --epochs 1 --out " +
                                quoted(workFolder() / "rare"));
    EXPECT_EQ(rare.status, 2);
    EXPECT_NE(rare.err.find("hengzhezhezhe (横折折折) has 1 real training stroke,"),
              std::string::npos)
        << rare.err;
}

TEST(BatchWriteText, WritesImagesSheetAndMetrics) {
    const fs::path out = workFolder() / "text";
    const auto result = runStudio("--batch write-text --models " + quoted(run()) +
                                  " --text '一二 三十' --pixels 128 --out " + quoted(out));
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_NE(result.out.find("4 characters"), std::string::npos) << result.out;
    for (const char* file : {"U+4E00.png", "U+4E8C.png", "U+4E09.png", "U+5341.png", "sheet.png",
                             "metrics.csv", "strokes.csv", "types.csv", "summary.csv"}) {
        EXPECT_TRUE(fs::exists(out / file)) << file;
    }
    const auto metrics = readLines(out / "metrics.csv");
    ASSERT_EQ(metrics.size(), 5u);
    EXPECT_EQ(metrics[0].rfind("character,codepoint,strokes,iou,chamfer_units,xor_pixels", 0), 0u);
    EXPECT_EQ(metrics[4].rfind("十,U+5341,2,", 0), 0u) << metrics[4];
    const auto strokes = readLines(out / "strokes.csv");
    ASSERT_EQ(strokes.size(), 1u + 1 + 2 + 3 + 2);
    EXPECT_EQ(strokes.back().rfind("十,U+5341,2,shu,heng,", 0), 0u) << strokes.back();
}

TEST(BatchWriteText, TheSimulatedArmWritesItsOwnInk) {
    const auto write = [&](const std::string& writer) {
        const fs::path out = workFolder() / ("writer-" + writer);
        const auto result =
            runStudio("--batch write-text --models " + quoted(run()) +
                      " --text 十 --pixels 128 --writer " + writer + " --out " + quoted(out));
        EXPECT_EQ(result.status, 0) << result.err;
        EXPECT_NE(result.out.find(writer + " writer"), std::string::npos) << result.out;
        return readLines(out / "U+5341.png");
    };
    EXPECT_NE(write("kinematic"), write("simulated"));
}

TEST(BatchWriteText, TheWholeTextOnOneBoardAsAProgramAndAVideo) {
    const fs::path out = workFolder() / "board";
    const auto result = runStudio(
        "--batch write-text --models " + quoted(run()) + " --text 一二 --pixels 64 --out " +
        quoted(out) + " --refine --refine-generations 2 --layout columns --per-line 1 " +
        "--program grbl --dip-every 2 --dip-at 5,5,2 --video " + quoted(out / "text.avi") +
        " --video-size 64x48 --video-fps 2 --video-speed 20");
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_NE(result.out.find("refined"), std::string::npos) << result.out;
    const auto program = readLines(out / "program.gcode");
    std::vector<std::string> strokes;
    int dips = 0;
    for (const std::string& line : program) {
        if (line.rfind("; stroke ", 0) == 0) {
            strokes.push_back(line);
        }
        dips += line.find("ink dip") != std::string::npos ? 1 : 0;
    }
    ASSERT_EQ(strokes.size(), 3u);  // 一, then 二's two strokes, in stroke order
    EXPECT_EQ(strokes[0].rfind("; stroke 1: 一 1/1", 0), 0u) << strokes[0];
    EXPECT_EQ(strokes[2].rfind("; stroke 3: 二 2/2", 0), 0u) << strokes[2];
    EXPECT_GE(dips, 1);
    EXPECT_GT(fs::file_size(out / "text.avi"), 1000u);

    // A board the arm cannot reach is refused, naming the character.
    const auto wide =
        runStudio("--batch write-text --models " + quoted(run()) +
                  " --text 一二三一二三一二三一二三 --pixels 64 --per-line 12 --out " +
                  quoted(out) + " --program grbl");
    EXPECT_EQ(wide.status, 2) << wide.err;
    EXPECT_NE(wide.err.find("character 1 of 12"), std::string::npos) << wide.err;
}

TEST(BatchWriteText, BadInputIsExitTwoNamingWhatAndWhy) {
    const std::string base = "--batch write-text --models " + quoted(run()) + " --out " +
                             quoted(workFolder() / "bad") + " --text ";
    const auto expectError = [&](const std::string& arguments, const std::string& part) {
        const auto result = runStudio(arguments);
        EXPECT_EQ(result.status, 2) << arguments << "\n" << result.err;
        EXPECT_NE(result.err.find(part), std::string::npos) << arguments << "\n" << result.err;
    };
    expectError(base + "''", "text: empty");
    expectError(base + "'永a'", "\"a\" (U+0061), is not in the dataset");
    std::string many;
    for (int i = 0; i < 10000; ++i) {
        many += "一";
    }
    expectError(base + many, "10000 characters");
    // 永 needs classes this run has not learnt.
    expectError(base + "永", "no learned model for class");
    expectError(base + "一 --size 400", "character box of 400 mm");
    expectError(base + "一 --style bold", "style \"bold\"");
    expectError("--batch write-text --models " + quoted(workFolder() / "none") + " --out " +
                    quoted(workFolder() / "bad") + " --text 一",
                "no such run folder");
    expectError("--batch write-text --models " + quoted(run()) + " --text 一", "--out");
    EXPECT_EQ(runStudio("--batch write-text --help").status, 0);
    EXPECT_EQ(runStudio("--batch character-benchmark --help").status, 0);
}

}  // namespace
