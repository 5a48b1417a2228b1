// SPDX-License-Identifier: Apache-2.0
// `--batch export gallery|trajectory|joints|program` through the real binary, on a run folder
// written directly (model.json files; no learning): every format parses back, programs stay
// inside the work area, and bad input exits 2 with a reason.

#include <gtest/gtest.h>

#include <expat.h>

#include <fstream>
#include <iterator>
#include <sstream>

#include <nlohmann/json.hpp>

#include "export/learned_run_fixture.h"
#include "export/trajectory_export.h"
#include "machine/machine_program.h"
#include "support/run_studio.h"
#include "support/test_files.h"

using calligraphy::testing::contains;
using calligraphy::testing::quoted;
using calligraphy::testing::runStudio;
namespace fs = std::filesystem;

namespace {

const fs::path& folder() {
    static const fs::path path = [] {
        const fs::path made = calligraphy::testing::freshFolder("export");
        calligraphy::testing::writeTestRun(made / "run");
        return made;
    }();
    return path;
}

std::string run() {
    return quoted(folder() / "run");
}

std::string contents(const fs::path& file) {
    std::ifstream stream(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
}

// Every X Y Z position a G-code program moves to (modal), and the first one below the paper.
std::vector<Eigen::Vector3d> gcodePositions(const std::string& text) {
    std::vector<Eigen::Vector3d> positions;
    Eigen::Vector3d at(0, 0, 0);
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        line = line.substr(0, line.find(';'));
        if (line.rfind("G0 ", 0) != 0 && line.rfind("G1 ", 0) != 0) {
            continue;
        }
        std::istringstream words(line.substr(3));  // "X12.5 Y3 Z-1 F900"
        for (std::string word; words >> word;) {
            if (word[0] == 'X' || word[0] == 'Y' || word[0] == 'Z') {
                at[word[0] - 'X'] = std::stod(word.substr(1));
            }
        }
        positions.push_back(at);
    }
    return positions;
}

void expectBadInput(const std::string& arguments, const std::string& reason) {
    const auto result = runStudio("--batch " + arguments);
    EXPECT_EQ(result.status, 2) << arguments << "\n" << result.err;
    EXPECT_TRUE(contains(result.err, reason)) << arguments << "\n" << result.err;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
}

}  // namespace

TEST(BatchExport, GalleryInThreeFormats) {
    for (const char* name : {"sheet.png", "sheet.pdf"}) {
        const auto result = runStudio("--batch export gallery --run " + run() +
                                      " --class na --out " + quoted(folder() / name));
        ASSERT_EQ(result.status, 0) << result.err;
        EXPECT_GT(fs::file_size(folder() / name), 10000u) << name;
    }
    // Without --class: every class the run has (two here).
    const auto all = runStudio("--batch export gallery --run " + run() + " --out " +
                               quoted(folder() / "all.svg"));
    ASSERT_EQ(all.status, 0) << all.err;
    EXPECT_TRUE(contains(all.out, "2 classes")) << all.out;
    const std::string svg = contents(folder() / "all.svg");
    XML_Parser parser = XML_ParserCreate(nullptr);
    EXPECT_EQ(XML_Parse(parser, svg.data(), static_cast<int>(svg.size()), 1), XML_STATUS_OK)
        << XML_ErrorString(XML_GetErrorCode(parser));
    XML_ParserFree(parser);
    const std::string pdf = contents(folder() / "sheet.pdf");
    EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
    EXPECT_TRUE(contains(pdf, "/Type /Page\n") || contains(pdf, "/Type /Page ") ||
                contains(pdf, "/Type /Page/"));
}

TEST(BatchExport, TrajectoryCsvReadsBackAndJsonParses) {
    const fs::path csv = folder() / "heng.csv";
    const auto result = runStudio("--batch export trajectory --run " + run() +
                                  " --class heng --out " + quoted(csv));
    ASSERT_EQ(result.status, 0) << result.err;
    const calligraphy::TrajectoryExport exported =
        calligraphy::parseTrajectoryExportCsv(contents(csv), csv.string());
    ASSERT_EQ(exported.points.size(), 6u);
    EXPECT_EQ(exported.points.front().stroke.x, 0.1);  // written from its first point
    EXPECT_EQ(exported.points.back().stroke.x, 0.9);
    EXPECT_GT(exported.steps.size(), 200u);
    EXPECT_EQ(calligraphy::trajectoryExportCsv(exported), contents(csv));

    const fs::path json = folder() / "na.json";
    const auto samples = runStudio("--batch export trajectory --run " + run() +
                                   " --class na --samples 4 --seed 9 --out " + quoted(json));
    ASSERT_EQ(samples.status, 0) << samples.err;
    const nlohmann::json document = nlohmann::json::parse(contents(json));
    EXPECT_EQ(document["samples"].size(), 4u);
    EXPECT_TRUE(contains(document["source"].get<std::string>(), "seed 9"));

    const fs::path joints = folder() / "joints.csv";
    const auto angles =
        runStudio("--batch export joints --run " + run() + " --class heng --out " + quoted(joints));
    ASSERT_EQ(angles.status, 0) << angles.err;
    const auto lines = calligraphy::testing::readLines(joints);
    ASSERT_GT(lines.size(), 3u);
    EXPECT_EQ(lines[2],
              "sample,step,t_s,phase,theta1_deg,theta2_deg,theta3_deg,theta4_deg,tip_x_mm,"
              "tip_y_mm,tip_z_mm");
    EXPECT_EQ(lines.size() - 3, exported.steps.size());
}

TEST(BatchExport, ProgramsStayInsideTheWorkArea) {
    const fs::path gcode = folder() / "two.gcode";
    const std::string area = "0,0,-6,200,120,18";
    const auto result = runStudio("--batch export program --run " + run() +
                                  " --class heng --class na --dialect grbl --work-area " + area +
                                  " --dip-every 1 --dip-at 190,10,3 --out " + quoted(gcode));
    ASSERT_EQ(result.status, 0) << result.err;
    const std::string text = contents(gcode);
    const calligraphy::WorkArea workArea = calligraphy::parseWorkArea(area);
    const std::vector<Eigen::Vector3d> positions = gcodePositions(text);
    ASSERT_GT(positions.size(), 100u);
    for (const Eigen::Vector3d& p : positions) {
        EXPECT_TRUE(workArea.contains(p)) << p.transpose();
    }
    // heng's first point (0.1, 0.52) → board (36, 61.2): where the brush first goes down.
    const auto down = std::find_if(positions.begin(), positions.end(),
                                   [](const Eigen::Vector3d& p) { return p.z() < 0; });
    ASSERT_NE(down, positions.end());
    EXPECT_NEAR(down->x(), 36, 0.5);
    EXPECT_NEAR(down->y(), 61.2, 0.5);
    std::size_t dips = 0;
    for (std::size_t at = text.find("; ink dip\n"); at != std::string::npos;
         at = text.find("; ink dip\n", at + 1)) {
        ++dips;
    }
    EXPECT_EQ(dips, 2u);  // before each of the two strokes

    for (const char* dialect : {"uarm", "dobot"}) {
        const auto arm =
            runStudio("--batch export program --run " + run() + " --class na --dialect " + dialect +
                      " --out " + quoted(folder() / (std::string(dialect) + ".txt")));
        EXPECT_EQ(arm.status, 0) << dialect << ": " << arm.err;
    }
}

TEST(BatchExport, ABrushProfileChangesTheDepthsNotThePath) {
    std::ofstream(folder() / "thin.json")
        << R"({"format":"calligraphy-brush-profile","version":1,"k":1.2,"e":0.6})"
        << "\n";
    const fs::path plain = folder() / "plain.gcode", thin = folder() / "thin.gcode";
    ASSERT_EQ(runStudio("--batch export program --run " + run() +
                        " --class heng --dialect grbl --out " + quoted(plain))
                  .status,
              0);
    const auto result = runStudio("--batch export program --run " + run() +
                                  " --class heng --dialect grbl --brush " +
                                  quoted(folder() / "thin.json") + " --out " + quoted(thin));
    ASSERT_EQ(result.status, 0) << result.err;
    const auto a = gcodePositions(contents(plain)), b = gcodePositions(contents(thin));
    double deepestPlain = 0, deepestThin = 0;
    for (const auto& p : a) {
        deepestPlain = std::min(deepestPlain, p.z());
    }
    for (const auto& p : b) {
        deepestThin = std::min(deepestThin, p.z());
    }
    EXPECT_LT(deepestThin, deepestPlain - 0.5);  // a thinner brush presses deeper
    EXPECT_TRUE(contains(contents(thin), "brush: profile"));
}

TEST(BatchExport, BadInputExitsTwoWithAReason) {
    expectBadInput("export program --run " + run() + " --class heng --dialect marlin --out " +
                       quoted(folder() / "x.gcode"),
                   "unknown program dialect 'marlin'");
    expectBadInput("export program --run " + run() +
                       " --class heng --class na --dialect grbl --out " +
                       quoted(folder() / "x.gcode"),
                   "leaves the work area");
    expectBadInput("export trajectory --run " + quoted(folder() / "missing") +
                       " --class heng --out " + quoted(folder() / "x.csv"),
                   "does not exist");
    expectBadInput("export trajectory --run " + run() + " --class shuwangou --out " +
                       quoted(folder() / "x.csv"),
                   "run `learn` for it first");
    expectBadInput(
        "export trajectory --run " + run() + " --class heng --out " + quoted(folder() / "x.txt"),
        ".csv or .json");
    expectBadInput("export program --run " + run() + " --class heng --dialect grbl " +
                       "--dip-every 2 --out " + quoted(folder() / "x.gcode"),
                   "--dip-every N and --dip-at X,Y,Z go together");
    EXPECT_FALSE(fs::exists(folder() / "x.gcode"));
    const auto help = runStudio("--batch export program --help");
    EXPECT_EQ(help.status, 0);
    EXPECT_TRUE(contains(help.out, "--work-area")) << help.out;
}
