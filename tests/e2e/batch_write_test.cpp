// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/image_file.h"
#include "support/run_studio.h"
#include "support/test_files.h"

using calligraphy::testing::freshFolder;
using calligraphy::testing::runStudio;
namespace fs = std::filesystem;

namespace {

std::string fixture(const std::string& name) {
    return "'" + std::string(CALLIGRAPHY_SOURCE_DIR) + "/resources/trajectories/" + name + ".json'";
}

}  // namespace

TEST(BatchWrite, HelpAndOverviewNameTheCommand) {
    const auto overview = runStudio("--batch --help");
    EXPECT_NE(overview.out.find("write"), std::string::npos);
    const auto help = runStudio("--batch write --help");
    EXPECT_EQ(help.status, 0);
    EXPECT_NE(help.out.find("--trajectory FILE"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("simulated"), std::string::npos);
}

TEST(BatchWrite, WritesAFixtureWithBothWriters) {
    const fs::path folder = freshFolder("write");
    const auto kinematic = runStudio("--batch write --trajectory " + fixture("na") + " --out '" +
                                     (folder / "na.png").string() + "'");
    ASSERT_EQ(kinematic.status, 0) << kinematic.err;
    const auto image = calligraphy::readGrayImageFile(folder / "na.png");
    EXPECT_EQ(image.width, 28);
    EXPECT_EQ(image.height, 28);

    const auto simulated =
        runStudio("--batch write --writer simulated --seed 3 --trajectory " + fixture("shuwangou") +
                  " --out '" + (folder / "hook.png").string() + "' --raw-out '" +
                  (folder / "photo.png").string() + "'");
    ASSERT_EQ(simulated.status, 0) << simulated.err;
    EXPECT_NE(simulated.out.find("tracking error: rms"), std::string::npos) << simulated.out;
    EXPECT_EQ(calligraphy::readGrayImageFile(folder / "hook.png").width, 28);
    EXPECT_EQ(calligraphy::readGrayImageFile(folder / "photo.png").width, 512);
}

TEST(BatchWrite, BadInputExitsTwoWithAReason) {
    const fs::path folder = freshFolder("write-bad");
    const std::string out = " --out '" + (folder / "x.png").string() + "'";
    const auto missing = runStudio("--batch write --trajectory /nonexistent.json" + out);
    EXPECT_EQ(missing.status, 2);
    EXPECT_NE(missing.err.find("no such file"), std::string::npos) << missing.err;

    const fs::path nan = folder / "nan.json";
    std::ofstream(nan) << R"({"format":"calligraphy-trajectory","version":1,)"
                       << R"("points":[[0.1,0.5,1],[0.5,null,2]]})";
    const auto bad = runStudio("--batch write --trajectory '" + nan.string() + "'" + out);
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("point 2"), std::string::npos) << bad.err;

    const auto writer =
        runStudio("--batch write --writer magic --trajectory " + fixture("heng") + out);
    EXPECT_EQ(writer.status, 2);
    EXPECT_NE(writer.err.find("unknown writer"), std::string::npos) << writer.err;
    EXPECT_FALSE(fs::exists(folder / "x.png"));
}
