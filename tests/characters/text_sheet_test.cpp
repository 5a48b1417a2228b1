// SPDX-License-Identifier: Apache-2.0
// A text on one board: rows left to right or columns right to left, every box reachable (or a
// clear refusal naming the character), the arm's movement through every stroke in order with
// pen-up travel between them, and a machine program whose points all lie in the work area.

#include <gtest/gtest.h>

#include "characters/text_sheet.h"
#include "core/errors.h"
#include "export/program_layout.h"
#include "median_models.h"
#include "strokes/dataset_file.h"
#include "support/test_files.h"

namespace calligraphy {
namespace {

TEST(TextSheet, RowsRunLeftToRightAndColumnsTopToBottomFromTheRight) {
    TextSheetLayout layout;
    layout.perLine = 2;
    layout.boxMm = 40;
    const TextSheet rows = layTextSheet(3, layout);
    ASSERT_EQ(rows.cells.size(), 3u);
    const auto& r = rows.cells;
    EXPECT_NEAR(r[1].mapping.originX - r[0].mapping.originX, 45, 1e-9);  // box + 5 mm gap
    EXPECT_NEAR(r[1].mapping.originY, r[0].mapping.originY, 1e-9);
    EXPECT_NEAR(r[2].mapping.originX, r[0].mapping.originX, 1e-9);
    EXPECT_NEAR(r[0].mapping.originY - r[2].mapping.originY, 45, 1e-9);  // the next row lower

    layout.direction = TextDirection::Columns;
    const TextSheet columns = layTextSheet(3, layout);
    const auto& c = columns.cells;
    EXPECT_NEAR(c[1].mapping.originX, c[0].mapping.originX, 1e-9);  // down the first column
    EXPECT_NEAR(c[0].mapping.originY - c[1].mapping.originY, 45, 1e-9);
    EXPECT_NEAR(c[0].mapping.originX - c[2].mapping.originX, 45, 1e-9);  // the next to its left
    for (const WritingSetup& cell : c) {
        EXPECT_GE(cell.mapping.originX, 0);
        EXPECT_LE(cell.mapping.originX + cell.mapping.gamma, columns.board.board.width);
        EXPECT_GE(cell.mapping.originY, 0);
        EXPECT_LE(cell.mapping.originY + cell.mapping.gamma, columns.board.board.height);
    }
    EXPECT_EQ(textDirectionFromName("columns"), TextDirection::Columns);
    EXPECT_NE(
        testing::errorMessage<InputError>([] { textDirectionFromName("spiral"); }).find("rows"),
        std::string::npos);
}

TEST(TextSheet, ABoardBeyondTheArmsReachIsRefusedNamingTheCharacter) {
    TextSheetLayout layout;
    layout.perLine = 12;  // 12 × 65 mm: far wider than the arm reaches
    const std::string message =
        testing::errorMessage<InputError>([&] { layTextSheet(12, layout); });
    EXPECT_NE(message.find("character 1 of 12"), std::string::npos) << message;
    EXPECT_NE(message.find("unreachable"), std::string::npos) << message;
    EXPECT_NE(testing::errorMessage<InputError>([] { layTextSheet(0, {}); }).find("no characters"),
              std::string::npos);
}

TEST(TextSheet, TheArmWritesEveryStrokeInOrderInItsBoxAndTheProgramStaysInside) {
    const StrokeDataset& dataset = defaultDataset();
    const CharacterModels models = testing::medianModels(dataset);
    TextSheetLayout layout;
    layout.direction = TextDirection::Columns;
    layout.perLine = 1;  // 十 in the right column, 二 left of it
    const TextSheet sheet = layTextSheet(2, layout);
    std::vector<ComposedCharacter> text;
    for (const char* c : {"十", "二"}) {
        text.push_back(composeCharacter(dataset, *dataset.findCharacter(c), models, sheet.board));
    }
    const CharacterMotion motion = planTextMotion(sheet, text);
    ASSERT_EQ(motion.strokes.size(), 4u);
    for (std::size_t s = 0; s < motion.strokes.size(); ++s) {
        const WritingSetup& cell = sheet.cells[s < 2 ? 0 : 1];
        const auto [begin, end] = motion.strokes[s];
        for (std::size_t i = begin; i < end; ++i) {
            const Eigen::Vector3d& tip = motion.motion.boardTip[i];
            if (tip.z() < 0) {  // ink: inside the character's own box
                EXPECT_GE(tip.x(), cell.mapping.originX - 1) << "stroke " << s;
                EXPECT_LE(tip.x(), cell.mapping.originX + cell.mapping.gamma + 1) << "stroke " << s;
            }
        }
        if (s > 0) {  // pen up between strokes
            for (std::size_t i = motion.strokes[s - 1].second; i < begin; ++i) {
                EXPECT_GT(motion.motion.boardTip[i].z(), 0);
            }
        }
    }

    const std::vector<ToolPath> paths = textToolPaths(sheet, text);
    ASSERT_EQ(paths.size(), 4u);
    EXPECT_EQ(paths[0].label, "十 1/2 横");
    EXPECT_EQ(paths[3].label, "二 2/2 横");
    ProgramOptions options;
    options.programFromBoard = programFrame(ProgramDialect::Grbl, sheet.board, {});
    options.workArea = defaultWorkArea(sheet.board, options.programFromBoard);
    const std::vector<ProgramMove> moves = programMoves(paths, options);
    ASSERT_FALSE(moves.empty());
    for (const ProgramMove& move : moves) {
        EXPECT_TRUE(options.workArea.contains(move.at));
    }
    EXPECT_EQ(moves.back().stroke, 3);
}

}  // namespace
}  // namespace calligraphy
