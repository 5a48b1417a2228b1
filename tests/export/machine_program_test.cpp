// SPDX-License-Identifier: Apache-2.0
// Machine programs: every point of every dialect stays inside the work area (parsed back from
// the text), the stroke keeps its direction, the dip macro comes every N strokes, side-by-side
// strokes do not overlap, and a work area that is too small is refused naming the point.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "core/errors.h"
#include "export/learned_run_fixture.h"
#include "export/program_layout.h"
#include "learning/learned_model.h"
#include "machine/machine_program.h"
#include "support/test_files.h"
#include "trajectory/board_mapping.h"

using namespace calligraphy;
using calligraphy::testing::contains;
using calligraphy::testing::errorMessage;

namespace {

struct Fixture {
    WritingSetup setup = defaultWritingSetup();
    std::vector<StrokeTrajectory> trajectories;
    std::vector<std::string> labels{"heng", "na", "heng again"};
};

const Fixture& fixture() {
    static const Fixture f = [] {
        Fixture made;
        const auto run = calligraphy::testing::freshFolder("machine-program");
        calligraphy::testing::writeTestRun(run);
        made.trajectories = {meanTrajectory(readLearnedModel(run, StrokeClass::Heng)),
                             meanTrajectory(readLearnedModel(run, StrokeClass::Na)),
                             meanTrajectory(readLearnedModel(run, StrokeClass::Heng))};
        return made;
    }();
    return f;
}

struct GcodeLine {
    std::string command;
    Eigen::Vector3d at;
    bool hasX = false;
};

// Every G0/G1 of a G-code program with the position it leaves the tool at (modal axes).
std::vector<GcodeLine> parseGcode(const std::string& text) {
    std::vector<GcodeLine> lines;
    Eigen::Vector3d position(std::nan(""), std::nan(""), std::nan(""));
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        line = line.substr(0, line.find(';'));
        if (line.rfind("G0 ", 0) != 0 && line.rfind("G1 ", 0) != 0) {
            continue;
        }
        GcodeLine parsed;
        parsed.command = line.substr(0, 2);
        // Words after the command: a letter and a number each ("X12.5").
        std::istringstream words(line.substr(3));
        for (std::string word; words >> word;) {
            const char axis = word[0];
            const double value = std::stod(word.substr(1));
            if (axis == 'X' || axis == 'Y' || axis == 'Z') {
                position[axis - 'X'] = value;
                parsed.hasX = parsed.hasX || axis == 'X';
            }
        }
        parsed.at = position;
        lines.push_back(parsed);
    }
    return lines;
}

ProgramOptions optionsFor(ProgramDialect dialect, const WritingSetup& setup) {
    ProgramOptions options;
    options.dialect = dialect;
    options.programFromBoard = programFrame(dialect, setup, Eigen::Vector3d(0, 0, 0));
    options.workArea = parseWorkArea("-400,-400,-10,400,400,60");
    return options;
}

}  // namespace

TEST(MachineProgram, GrblStaysInsideTheWorkAreaAndKeepsTheStrokeDirection) {
    const Fixture& f = fixture();
    const std::vector<ToolPath> paths = sideBySideToolPaths(f.setup, f.trajectories, f.labels, 10);
    ProgramOptions options = optionsFor(ProgramDialect::Grbl, f.setup);
    options.workArea = parseWorkArea("0,0,-6,250,120,18");  // three 60 mm boxes, 10 mm apart
    const std::string text = machineProgram(paths, options);
    EXPECT_TRUE(contains(text, "G21")) << "millimetres";
    EXPECT_TRUE(contains(text, "G90"));
    const std::vector<GcodeLine> lines = parseGcode(text);
    ASSERT_GT(lines.size(), 100u);
    for (const GcodeLine& line : lines) {
        if (line.hasX || !std::isnan(line.at.x())) {
            EXPECT_TRUE(options.workArea.contains(line.at))
                << line.command << " " << line.at.transpose();
        }
    }
    // The first point written below the paper is near the trajectory's first point (Eq. 15),
    // and the last one near its last: the stroke is written in its own direction.
    const Eigen::Vector3d first =
        boardPoint(f.setup.mapping, orderedPoints(f.trajectories[0]).front());
    const Eigen::Vector3d last =
        boardPoint(f.setup.mapping, orderedPoints(f.trajectories[0]).back());
    const auto down =
        std::find_if(lines.begin(), lines.end(), [](const GcodeLine& l) { return l.at.z() < 0; });
    ASSERT_NE(down, lines.end());
    EXPECT_EQ(down->command, "G1");
    EXPECT_LT((down->at.head<2>() - first.head<2>()).norm(), 0.5);
    // Stroke 1's last inked point: before the first travel move that follows its writing.
    auto lastDown = down;
    for (auto it = down; it != lines.end() && it->command == "G1"; ++it) {
        if (it->at.z() < 0) {
            lastDown = it;
        }
    }
    EXPECT_LT((lastDown->at.head<2>() - last.head<2>()).norm(), 0.5);
    // Moves between strokes are rapid and above the paper.
    for (const GcodeLine& line : lines) {
        if (line.command == "G0") {
            EXPECT_GT(line.at.z(), 0);
        }
    }
}

TEST(MachineProgram, SideBySideStrokesAreShiftedByBoxAndGap) {
    const Fixture& f = fixture();
    const std::vector<ToolPath> paths = sideBySideToolPaths(f.setup, f.trajectories, f.labels, 10);
    ASSERT_EQ(paths.size(), 3u);
    // Strokes 1 and 3 are the same trajectory, 2·(60 + 10) mm apart.
    ASSERT_EQ(paths[0].board.size(), paths[2].board.size());
    for (std::size_t i = 0; i < paths[0].board.size(); i += 50) {
        EXPECT_NEAR(paths[2].board[i].x() - paths[0].board[i].x(), 140, 1e-9);
        EXPECT_NEAR(paths[2].board[i].y(), paths[0].board[i].y(), 1e-9);
    }
}

TEST(MachineProgram, InkDipComesEveryNStrokes) {
    const Fixture& f = fixture();
    const std::vector<ToolPath> paths = sideBySideToolPaths(f.setup, f.trajectories, f.labels, 10);
    ProgramOptions options = optionsFor(ProgramDialect::Grbl, f.setup);
    options.dip.everyStrokes = 2;
    options.dip.at = {-20, 60, 2};
    const std::vector<ProgramMove> moves = programMoves(paths, options);
    // The strokes before which the brush was dipped.
    std::vector<int> dippedBefore;
    bool dipping = false;
    for (const ProgramMove& move : moves) {
        if (move.stroke < 0) {
            EXPECT_TRUE(options.workArea.contains(move.at));
            dipping = true;
        } else if (dipping) {
            dippedBefore.push_back(move.stroke);
            dipping = false;
        }
        if (move.kind == ProgramMove::Kind::Dwell) {
            EXPECT_EQ(move.at, options.dip.at);
            EXPECT_EQ(move.dwell, 0.5);
        }
    }
    EXPECT_EQ(dippedBefore, (std::vector<int>{0, 2}));
    const std::string text = machineProgram(paths, options);
    EXPECT_TRUE(contains(text, "G4 P0.500"));
}

TEST(MachineProgram, ArmDialectsWriteInTheBaseFrame) {
    const Fixture& f = fixture();
    const std::vector<ToolPath> paths =
        sideBySideToolPaths(f.setup, {f.trajectories[0]}, f.labels, 10);
    const Eigen::Vector3d first =
        robotPoint(f.setup, boardPoint(f.setup.mapping, orderedPoints(f.trajectories[0]).front()));

    const std::string uarm = machineProgram(paths, optionsFor(ProgramDialect::UArm, f.setup));
    EXPECT_TRUE(contains(uarm, "M2120 V0"));
    const std::vector<GcodeLine> lines = parseGcode(uarm);
    const auto down =
        std::find_if(lines.begin(), lines.end(), [](const GcodeLine& l) { return l.at.z() < 0; });
    ASSERT_NE(down, lines.end());
    EXPECT_LT((down->at.head<2>() - first.head<2>()).norm(), 0.5);

    // --offset moves every point; the Dobot list has x,y,z,r and a velocity in mm/s.
    ProgramOptions dobot = optionsFor(ProgramDialect::Dobot, f.setup);
    dobot.programFromBoard = programFrame(ProgramDialect::Dobot, f.setup, {0, 0, -40});
    dobot.workArea = parseWorkArea("100,-100,-50,300,100,0");
    const std::vector<ProgramMove> moves = programMoves(paths, dobot);
    const std::string text = machineProgram(paths, dobot);
    EXPECT_TRUE(contains(text, "index,stroke,kind,x_mm,y_mm,z_mm,r_deg,velocity_mm_s,dwell_s"));
    const auto touch = std::find_if(moves.begin(), moves.end(),
                                    [](const ProgramMove& m) { return m.at.z() < -40; });
    ASSERT_NE(touch, moves.end());
    EXPECT_LT((touch->at.head<2>() - first.head<2>()).norm(), 0.5);
}

TEST(MachineProgram, TooSmallAWorkAreaIsRefusedNamingThePoint) {
    const Fixture& f = fixture();
    const std::vector<ToolPath> paths = sideBySideToolPaths(f.setup, f.trajectories, f.labels, 10);
    ProgramOptions options = optionsFor(ProgramDialect::Grbl, f.setup);
    options.workArea = defaultWorkArea(f.setup, options.programFromBoard);  // one board
    const std::string message = errorMessage<InputError>([&] { programMoves(paths, options); });
    EXPECT_TRUE(contains(message, "stroke 2 'na'")) << message;
    EXPECT_TRUE(contains(message, "leaves the work area x 0.00..120.00")) << message;
    EXPECT_TRUE(contains(message, "mm (")) << message;

    EXPECT_TRUE(contains(errorMessage<InputError>([] { programDialectFromName("marlin"); }),
                         "grbl, uarm or dobot"));
    EXPECT_TRUE(
        contains(errorMessage<InputError>([] { parseWorkArea("0,0,0,1,1"); }), "six numbers"));
    EXPECT_TRUE(contains(errorMessage<InputError>([] { parseWorkArea("0,0,0,1,x,1"); }),
                         "'x' is not a number"));
    EXPECT_TRUE(contains(errorMessage<InputError>([] { parseWorkArea("0,0,0,1,-1,1"); }),
                         "below its maximum"));
}

// A program sent to a real arm never holds a number that is not finite or beyond any
// machine's size, whatever the options say.
TEST(MachineProgram, NumbersBeyondTheMachinesLimitsAreRefused) {
    const Fixture& f = fixture();
    const std::vector<ToolPath> paths = sideBySideToolPaths(f.setup, f.trajectories, f.labels, 10);
    const auto refused = [&](const ProgramOptions& options) {
        return errorMessage<InputError>([&] { machineProgram(paths, options); });
    };
    const double inf = std::numeric_limits<double>::infinity();
    ProgramOptions options = optionsFor(ProgramDialect::UArm, f.setup);
    options.programFromBoard =
        programFrame(ProgramDialect::UArm, f.setup, Eigen::Vector3d(1e308, 1e308, 1e308));
    EXPECT_TRUE(contains(refused(options), "offset must be finite")) << refused(options);

    options = optionsFor(ProgramDialect::Grbl, f.setup);
    options.workArea.max.x() = inf;
    EXPECT_TRUE(contains(refused(options), "finite number within")) << refused(options);
    EXPECT_TRUE(
        contains(errorMessage<InputError>([] { parseWorkArea("0,0,0,inf,1,1"); }), "finite"));
    EXPECT_TRUE(
        contains(errorMessage<InputError>([] { parseWorkArea("0,0,0,1e6,1,1"); }), "10000 mm"));

    options = optionsFor(ProgramDialect::Grbl, f.setup);
    options.dip.everyStrokes = 1;
    options.dip.at = Eigen::Vector3d(10, 10, 0);
    options.dip.dwellSeconds = 1e308;
    EXPECT_TRUE(contains(refused(options), "dip's wait")) << refused(options);
    options.dip.dwellSeconds = 0.5;
    options.dip.at.z() = std::nan("");
    EXPECT_TRUE(contains(refused(options), "ink well")) << refused(options);

    options = optionsFor(ProgramDialect::Grbl, f.setup);
    options.travelFeed = 1e300;
    EXPECT_TRUE(contains(refused(options), "travel feed")) << refused(options);

    // A path of NaNs (nothing the studio writes): refused, never written as "nan".
    std::vector<ToolPath> broken = paths;
    broken[0].board[3] = Eigen::Vector3d::Constant(std::nan(""));
    options = optionsFor(ProgramDialect::Grbl, f.setup);
    EXPECT_TRUE(contains(errorMessage<InputError>([&] { machineProgram(broken, options); }),
                         "not a finite position"));
}
