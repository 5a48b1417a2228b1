// SPDX-License-Identifier: Apache-2.0
// `--batch calibrate sheet|measure` through the real binary: a sheet written with a known
// brush, photographed by the simulated camera, measured back into that brush's profile, which
// `write --brush` then uses; the sheet as a program; bad photos exit 2.

#include <gtest/gtest.h>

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

const fs::path& folder() {
    static const fs::path path = calligraphy::testing::freshFolder("calibrate");
    return path;
}

std::string contents(const fs::path& file) {
    std::ifstream stream(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST(BatchCalibrate, SheetPhotoMeasureRecoversTheBrush) {
    std::ofstream(folder() / "known.json")
        << R"({"format":"calligraphy-brush-profile","version":1,"k":1.4,"e":0.7})"
        << "\n";
    const auto sheet = runStudio("--batch calibrate sheet --out " + quoted(folder() / "sheet.png") +
                                 " --brush " + quoted(folder() / "known.json") + " --photo-out " +
                                 quoted(folder() / "photo.png") + " --seed 4");
    ASSERT_EQ(sheet.status, 0) << sheet.err;
    const auto measure =
        runStudio("--batch calibrate measure --photo " + quoted(folder() / "photo.png") +
                  " --out " + quoted(folder() / "brush.json"));
    ASSERT_EQ(measure.status, 0) << measure.err;
    EXPECT_TRUE(contains(measure.out, "fit: width = 2 * ")) << measure.out;
    const nlohmann::json profile = nlohmann::json::parse(contents(folder() / "brush.json"));
    EXPECT_EQ(profile["format"], "calligraphy-brush-profile");
    EXPECT_NEAR(profile["k"].get<double>(), 1.4, 0.04);
    EXPECT_NEAR(profile["e"].get<double>(), 0.7, 0.03);
    EXPECT_EQ(profile["measurements"].size(), 6u);

    // The profile is a brush the robot writes with.
    std::ofstream(folder() / "line.json")
        << R"({"format": "calligraphy-trajectory", "version": 1, "order": "as-given", "points": [[0.1, 0.5, 2.0],
        [0.5, 0.5, 2.5], [0.9, 0.5, 2.0]]})";
    const auto write =
        runStudio("--batch write --trajectory " + quoted(folder() / "line.json") + " --brush " +
                  quoted(folder() / "brush.json") + " --out " + quoted(folder() / "line.png"));
    EXPECT_EQ(write.status, 0) << write.err;
}

TEST(BatchCalibrate, SheetAsAProgram) {
    const auto result = runStudio("--batch calibrate sheet --depths 1,2,3 --out " +
                                  quoted(folder() / "sheet.gcode"));
    ASSERT_EQ(result.status, 0) << result.err;
    const std::string text = contents(folder() / "sheet.gcode");
    EXPECT_TRUE(contains(text, "G21"));
    EXPECT_TRUE(contains(text, "; stroke 3: test line 3 at depth 3.00 mm"));
    EXPECT_TRUE(contains(text, "Z-3.000"));
    EXPECT_FALSE(contains(text, "; stroke 4"));
}

TEST(BatchCalibrate, BadInputExitsTwoWithAReason) {
    const auto missing =
        runStudio("--batch calibrate measure --photo " + quoted(folder() / "none.png") + " --out " +
                  quoted(folder() / "b.json"));
    EXPECT_EQ(missing.status, 2);
    EXPECT_TRUE(contains(missing.err, "none.png")) << missing.err;
    // The printed sheet is not a camera photo: wrong size, named.
    ASSERT_EQ(runStudio("--batch calibrate sheet --out " + quoted(folder() / "plain.png")).status,
              0);
    const auto notPhoto =
        runStudio("--batch calibrate measure --photo " + quoted(folder() / "plain.png") +
                  " --out " + quoted(folder() / "b.json"));
    EXPECT_EQ(notPhoto.status, 2);
    EXPECT_TRUE(contains(notPhoto.err, "the board camera's are 512x384")) << notPhoto.err;
    const auto badDepths =
        runStudio("--batch calibrate sheet --depths 1,x --out " + quoted(folder() / "s.png"));
    EXPECT_EQ(badDepths.status, 2);
    EXPECT_TRUE(contains(badDepths.err, "'x' is not a number")) << badDepths.err;
    const auto badBrush =
        runStudio("--batch calibrate sheet --brush " + quoted(folder() / "none.json") + " --out " +
                  quoted(folder() / "s.png"));
    EXPECT_EQ(badBrush.status, 2);
    EXPECT_FALSE(fs::exists(folder() / "b.json"));
    for (const char* command : {"sheet", "measure"}) {
        EXPECT_EQ(runStudio(std::string("--batch calibrate ") + command + " --help").status, 0);
    }
}
