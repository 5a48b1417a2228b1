// SPDX-License-Identifier: Apache-2.0
// train-evaluator → score → evaluate through the real binary, on one class with a short
// training (the full nine-class training is the main job's, not CI's).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "support/run_studio.h"
#include "support/test_files.h"

using calligraphy::testing::quoted;
using calligraphy::testing::readLines;
using calligraphy::testing::runStudio;
namespace fs = std::filesystem;

namespace {

const fs::path& workFolder() {
    static const fs::path folder = calligraphy::testing::freshFolder("evaluator");
    return folder;
}

// Trains once for the whole suite.
const fs::path& models() {
    static const fs::path folder = [] {
        const fs::path path = workFolder() / "models";
        const auto result = runStudio(
            "--batch train-evaluator --class hengxiegou --epochs 3 --out " + quoted(path));
        EXPECT_EQ(result.status, 0) << result.err;
        return path;
    }();
    return folder;
}

}  // namespace

TEST(BatchEvaluator, TrainWritesTheModelAndItsLossHistory) {
    EXPECT_TRUE(fs::exists(models() / "hengxiegou.cae"));
    const auto history = readLines(models() / "hengxiegou.history.csv");
    ASSERT_EQ(history.size(), 4u);
    EXPECT_EQ(history[0], "epoch,train_loss,validation_loss,seconds");
    EXPECT_EQ(history[3].rfind("3,", 0), 0u);
}

TEST(BatchEvaluator, ScoreReadsFoldersAndSkipsWhatIsNotAnImage) {
    const fs::path images = workFolder() / "images";
    fs::create_directories(images / "nested");
    // Real strokes as a user would export them, and one file that is not an image.
    const auto exported = runStudio("--batch dataset export --class hengxiegou --out " +
                                    quoted(workFolder() / "export"));
    ASSERT_EQ(exported.status, 0) << exported.err;
    fs::copy_file(workFolder() / "export" / "hengxiegou" / "test" / "0000.png", images / "a.png");
    fs::copy_file(workFolder() / "export" / "hengxiegou" / "test" / "0001.png",
                  images / "nested" / "b.PNG");
    std::ofstream(images / "nested" / "notes.jpg") << "not a picture";

    const fs::path csv = workFolder() / "scores.csv";
    const auto result =
        runStudio("--batch score --models " + quoted(models()) + " --class hengxiegou --csv " +
                  quoted(csv) + " " + quoted(images));
    EXPECT_EQ(result.status, 2) << "a bad input must be reported";
    EXPECT_NE(result.err.find("notes.jpg: is not an image"), std::string::npos) << result.err;
    const auto rows = readLines(csv);
    ASSERT_EQ(rows.size(), 3u) << "the good images are still scored";
    EXPECT_EQ(rows[0], "path,class,score");
    EXPECT_NE(rows[1].find("a.png,hengxiegou,0."), std::string::npos) << rows[1];

    const auto clean =
        runStudio("--batch score --models " + quoted(models()) + " --class hengxiegou --csv " +
                  quoted(csv) + " " + quoted(images / "a.png"));
    EXPECT_EQ(clean.status, 0) << clean.err;
}

TEST(BatchEvaluator, BadModelsAndBlankImagesAreClearErrors) {
    const fs::path bad = workFolder() / "bad-models";
    fs::create_directories(bad);
    std::ofstream(bad / "heng.cae") << "CSCAE\r\n\x1a truncated";
    // (An image named directly: a folder with no image in it is refused before the models load.)
    const auto corrupt =
        runStudio("--batch score --models " + quoted(bad) + " --class heng --csv " +
                  quoted(workFolder() / "x.csv") + " " + quoted(workFolder() / "x.png"));
    EXPECT_EQ(corrupt.status, 2);
    EXPECT_NE(corrupt.err.find("heng.cae"), std::string::npos) << corrupt.err;
    const auto missing =
        runStudio("--batch score --models " + quoted(bad) + " --class na --csv x.csv a.png");
    EXPECT_EQ(missing.status, 2);
    EXPECT_NE(missing.err.find("na.cae: no such file"), std::string::npos) << missing.err;

    const fs::path blank = workFolder() / "blank.pgm";
    std::ofstream(blank)
        << "P2\n4 4\n255\n255 255 255 255\n255 255 255 255\n255 255 255 255\n255 255 255 255\n";
    const auto empty =
        runStudio("--batch score --models " + quoted(models()) + " --class hengxiegou --csv " +
                  quoted(workFolder() / "blank.csv") + " " + quoted(blank));
    EXPECT_EQ(empty.status, 2);
    EXPECT_NE(empty.err.find("no ink"), std::string::npos) << empty.err;
}

TEST(BatchEvaluator, EvaluateWritesTheFigureSixReport) {
    const fs::path out = workFolder() / "evaluate";
    const auto result = runStudio("--batch evaluate --models " + quoted(models()) +
                                  " --class hengxiegou --out " + quoted(out));
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_TRUE(fs::exists(out / "box_plots.png"));
    EXPECT_TRUE(fs::exists(out / "hengxiegou" / "box_plot.png"));
    EXPECT_TRUE(fs::exists(out / "hengxiegou" / "poor-sheet.png"));
    EXPECT_EQ(readLines(out / "hengxiegou" / "scores.csv").size(), 1u + 3 * 29);
    std::ifstream json(out / "summary.json");
    const auto summary = nlohmann::json::parse(json);
    ASSERT_EQ(summary.size(), 1u);
    EXPECT_EQ(summary[0]["class"], "hengxiegou");
    EXPECT_EQ(summary[0]["counts"]["good"], 29);
    const double auc = summary[0]["auc_good_vs_poor"];
    EXPECT_GE(auc, 0.0);
    EXPECT_LE(auc, 1.0);
    EXPECT_NE(result.out.find("hengxiegou"), std::string::npos);
}
