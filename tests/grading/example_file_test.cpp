// SPDX-License-Identifier: Apache-2.0
// resources/examples/yong_strokes.json is derived from the dataset's medians of 永 (see
// example_strokes.h), not typed by hand: it must be exactly that derivation, and its strokes
// pass the quiz check. CALLIGRAPHY_REFRESH_EXAMPLES=1 rewrites it.

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "grading/example_strokes.h"
#include "grading/grade_json.h"
#include "grading/quiz_check.h"
#include "strokes/dataset_file.h"

namespace calligraphy::grading {
namespace {

const std::filesystem::path kExample =
    std::filesystem::path(CALLIGRAPHY_SOURCE_DIR) / "resources/examples/yong_strokes.json";

TEST(ExampleStrokes, TheYongFileIsTheMediansDerivation) {
    const StrokeDataset& dataset = defaultDataset();
    const CharacterRecord& yong = dataset.characters()[*dataset.findCharacter("永")];
    const std::string derived = writtenStrokesToJson({testing::penStrokesAlongMedians(yong)});
    if (const char* refresh = std::getenv("CALLIGRAPHY_REFRESH_EXAMPLES");
        refresh && std::string(refresh) == "1") {
        std::ofstream(kExample, std::ios::binary) << derived;
    }
    std::ifstream file(kExample, std::ios::binary);
    ASSERT_TRUE(file) << kExample;
    std::ostringstream text;
    text << file.rdbuf();
    EXPECT_EQ(text.str(), derived) << "regenerate with CALLIGRAPHY_REFRESH_EXAMPLES=1";

    const std::vector<WrittenCharacter> read = readWrittenStrokesFile(kExample);
    ASSERT_EQ(read.size(), 1u);
    EXPECT_EQ(read[0].character, "永");
    ASSERT_EQ(read[0].strokes.size(), yong.strokes.size());
    for (std::size_t i = 0; i < yong.strokes.size(); ++i) {
        validatePenStroke(read[0].strokes[i], "stroke");
        const QuizCheck check =
            checkPathAgainstMedian(positionsOf(read[0].strokes[i]), yong, static_cast<int>(i));
        EXPECT_TRUE(check.accepted) << i << ": " << check.hint;
    }
}

}  // namespace
}  // namespace calligraphy::grading
