// SPDX-License-Identifier: Apache-2.0
// The whole grade (grading/stroke_grade.h): the quiz check plus the brushwork — the stroke
// written with the robot's brush and read by an evaluator and the stroke-type classifier.
// The models are tiny real ones (a few seconds of training), so the test checks what the
// grade is made of and its rules, not how good tiny models are; the quiz check's agreement
// figures are quiz_check_test's.

#include "grading/stroke_grade.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "evaluation/evaluator_training.h"
#include "grading/example_strokes.h"
#include "grading/grade_json.h"
#include "learning/stroke_type_training.h"
#include "strokes/dataset_file.h"
#include "strokes/training_sets.h"

namespace calligraphy::grading {
namespace {

const CharacterRecord& yong() {
    const StrokeDataset& dataset = defaultDataset();
    return dataset.characters()[*dataset.findCharacter("永")];
}

// 永's strokes as a pen gives them (its medians, see example_strokes.h).
const std::vector<PenStroke>& yongWritten() {
    static const std::vector<PenStroke> strokes = testing::penStrokesAlongMedians(yong()).strokes;
    return strokes;
}

GradingModels& tinyModels() {
    static GradingModels models = [] {
        const StrokeDataset& dataset = defaultDataset();
        SelectionOptions selection;
        selection.trainSize = 20;
        StrokeEvaluator evaluator(StrokeClass::Na);
        TrainingOptions training;
        training.maxEpochs = 1;
        trainEvaluator(
            evaluator,
            renderSamples(dataset, selectClassSamples(dataset, StrokeClass::Na, selection).train),
            training);
        StrokeTypeTrainingOptions options;
        options.perLabel = 10;
        options.fakes = 60;
        options.epochs = 1;
        std::vector<StrokeEvaluator> evaluators;
        evaluators.push_back(std::move(evaluator));
        return GradingModels(dataset, std::move(evaluators),
                             trainStrokeTypeClassifier(dataset, options));
    }();
    return models;
}

TEST(StrokeGrade, WithoutModelsTheMedianDecidesAndTheInkIsWritten) {
    const CharacterGrade grade = gradeCharacter(yongWritten(), yong(), nullptr);
    ASSERT_EQ(grade.strokes.size(), 5u);
    EXPECT_TRUE(grade.accepted);
    EXPECT_EQ(grade.acceptedCount, 5);
    EXPECT_FALSE(grade.meanScore);
    ASSERT_TRUE(grade.seconds);
    EXPECT_GT(*grade.seconds, 1.0);
    for (const StrokeGrade& stroke : grade.strokes) {
        EXPECT_EQ(stroke.problem, "none");
        EXPECT_EQ(stroke.brushwork.image.width, 28);
        float ink = 0;
        for (const float v : stroke.brushwork.image.pixels) {
            ink += v;
        }
        EXPECT_GT(ink, 5.0f);
        EXPECT_GT(stroke.brushwork.inkWidthMm, 0);
        EXPECT_FALSE(stroke.brushwork.score);
    }
    // 捺 runs right and down: its ink is wider than tall on the sheet.
    EXPECT_GT(grade.strokes[4].brushwork.inkWidthMm, grade.strokes[4].brushwork.inkHeightMm);
}

TEST(StrokeGrade, PressureWidensTheInk) {
    PenStroke light = yongWritten()[4], heavy = yongWritten()[4];
    for (PenPoint& p : light) {
        p.pressure = 0.2;
    }
    for (PenPoint& p : heavy) {
        p.pressure = 0.8;
    }
    const BrushworkGrade thin =
        gradeBrushwork(light, yong().strokes[4], nullptr, defaultWritingSetup());
    const BrushworkGrade thick =
        gradeBrushwork(heavy, yong().strokes[4], nullptr, defaultWritingSetup());
    EXPECT_GT(thick.inkHeightMm, thin.inkHeightMm + 1.0);
}

TEST(StrokeGrade, ModelsGiveTheScoreItsPercentileAndTheReading) {
    GradingModels& models = tinyModels();
    const StrokeGrade grade = gradeStroke(yongWritten()[4], yong(), 4, &models);
    ASSERT_TRUE(grade.brushwork.score);
    EXPECT_GE(*grade.brushwork.score, 0.0);
    EXPECT_LE(*grade.brushwork.score, 1.0);
    ASSERT_TRUE(grade.brushwork.percentile);
    EXPECT_GE(*grade.brushwork.percentile, 0.0);
    EXPECT_LE(*grade.brushwork.percentile, 100.0);
    EXPECT_EQ(grade.brushwork.referenceCount,
              selectClassSamples(defaultDataset(), StrokeClass::Na).test.size());
    ASSERT_TRUE(grade.brushwork.lowScoreLimit);
    ASSERT_TRUE(grade.brushwork.brushPercentile);
    EXPECT_GE(*grade.brushwork.brushPercentile, 0.0);
    EXPECT_LE(*grade.brushwork.brushPercentile, 100.0);
    EXPECT_EQ(models.brushReferenceScores(StrokeClass::Na).size(), grade.brushwork.referenceCount);
    ASSERT_TRUE(grade.brushwork.reading);
    EXPECT_FALSE(grade.brushwork.readingLabel.empty());
    EXPECT_TRUE(grade.brushwork.classifierKnowsTarget);
    // A type without an evaluator has no score, but is still read.
    const StrokeGrade dian = gradeStroke(yongWritten()[0], yong(), 0, &models);
    EXPECT_FALSE(dian.brushwork.score);
    EXPECT_TRUE(dian.brushwork.reading);

    const std::string json = strokeGradeJson(grade);
    for (const char* key : {"\"stroke\":5", "\"type\":\"na\"", "\"score\":", "\"percentile\":",
                            "\"reading\":", "\"median\":", "\"hint\":"}) {
        EXPECT_NE(json.find(key), std::string::npos) << key << " in " << json;
    }
}

TEST(StrokeGrade, TheVerdictTakesTheQuizFirstThenTheBrushwork) {
    GradingModels& models = tinyModels();
    PenStroke backwards(yongWritten()[4].rbegin(), yongWritten()[4].rend());
    for (std::size_t i = 0; i < backwards.size(); ++i) {
        backwards[i].time = 0.01 * static_cast<double>(i);
    }
    const StrokeGrade back = gradeStroke(backwards, yong(), 4, &models);
    EXPECT_FALSE(back.accepted);
    EXPECT_EQ(back.problem, "backwards");
    EXPECT_EQ(back.hint, "written backwards: start at the left end");

    GradeRules strict;
    strict.minScore = 2;  // no score can reach it
    const StrokeGrade low =
        gradeStroke(yongWritten()[4], yong(), 4, &models, defaultWritingSetup(), strict);
    EXPECT_TRUE(low.quiz.accepted);
    EXPECT_FALSE(low.accepted);
    if (low.brushProblem != BrushProblem::ReadsAsOther &&
        low.brushProblem != BrushProblem::NotAStroke) {
        EXPECT_EQ(low.problem, "low-score");
        EXPECT_NE(low.hint.find("brushwork"), std::string::npos);
    }
}

TEST(StrokeGrade, BadStrokesAreRefusedNamingWhatIsWrong) {
    const auto refused = [](const std::vector<PenStroke>& strokes, const std::string& words) {
        try {
            (void)gradeCharacter(strokes, yong(), nullptr);
            ADD_FAILURE() << "accepted: " << words;
        } catch (const InputError& error) {
            EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
        }
    };
    std::vector<PenStroke> strokes = yongWritten();
    refused({strokes.begin(), strokes.begin() + 4}, "4 strokes written; 永 has 5");
    std::vector<PenStroke> bad = strokes;
    bad[2][3].pressure = 1.5;
    refused(bad, "stroke 3: point 4 has pressure");
    bad = strokes;
    bad[1][5].time = -1;
    refused(bad, "stroke 2: point 6 is earlier");
    bad = strokes;
    bad[0].resize(1);
    refused(bad, "stroke 1: 1 point(s)");
    bad = strokes;
    bad[4][2].x = std::nan("");
    refused(bad, "stroke 5: point 3 has a NaN");
    bad = strokes;
    for (PenPoint& p : bad[3]) {
        p.pressure = 0;
    }
    refused(bad, "left no ink");
}

TEST(StrokeGrade, TheStrokesFileIsParsedStrictly) {
    const auto refused = [](const std::string& text, const std::string& words) {
        try {
            (void)parseWrittenStrokesJson(text, "test.json");
            ADD_FAILURE() << "accepted: " << text;
        } catch (const InputError& error) {
            EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
        }
    };
    const std::string head = R"({"format": "calligraphy-strokes", "version": 1, )";
    refused(R"({"format": "calligraphy-trajectory", "version": 1})", "not a written-strokes");
    refused(head + R"("strokes": [{"points": [[1, 2], [3, null]]}]})", "point 2 is not");
    refused(head + R"("strokes": [{"points": [[1, 2], [3, NaN]]}]})", "not valid JSON");
    refused(head + R"("strokes": [{"dots": []}]})", "stroke 1: must be an object");
    refused(head + R"("characters": [{"character": 5, "strokes": []}]})", "must be a string");
    const auto one = parseWrittenStrokesJson(
        head + R"("character": "一", "strokes": [{"points": [[1, 2, 0.3, 0.5], [3, 4]]}]})",
        "test.json");
    ASSERT_EQ(one.size(), 1u);
    EXPECT_EQ(one[0].character, "一");
    ASSERT_EQ(one[0].strokes[0].size(), 2u);
    EXPECT_DOUBLE_EQ(one[0].strokes[0][0].pressure, 0.3);
    EXPECT_EQ(one[0].strokes[0][0].time, 0.5);
    EXPECT_DOUBLE_EQ(one[0].strokes[0][1].pressure, 0.5);
    EXPECT_FALSE(one[0].strokes[0][1].time);
    const auto again = parseWrittenStrokesJson(writtenStrokesToJson(one), "round trip");
    EXPECT_EQ(again[0].strokes[0][0].x, 1);
    EXPECT_EQ(again[0].strokes[0][1].y, 4);
}

}  // namespace
}  // namespace calligraphy::grading
