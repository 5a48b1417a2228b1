#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/errors.h"
#include "learning/learned_model.h"
#include "learning/stroke_learner.h"
#include "support/test_files.h"

using namespace calligraphy;
using namespace calligraphy::testing;
namespace fs = std::filesystem;

namespace {

LearnState finishedState() {
    LearnState state;
    state.settings.stroke = StrokeClass::Na;
    state.settings.generations = 40;
    state.settings.seed = 77;
    TrajectoryModel model;
    for (int t = 0; t < 6; ++t) {
        model.mean.push_back({0.1 + 0.15 * t, 0.8 - 0.12 * t, 0.5 + 0.4 * t});
        model.spread.push_back({0.01, 0.02, 0.1});
    }
    state.population.bestEver = encodeTrajectoryModel(model);
    state.population.bestEverFitness = 0.91;
    state.population.bestEverGeneration = 33;
    state.population.generation = 40;
    return state;
}

}  // namespace

TEST(LearnedModel, ReadsBackWhatLearnWrites) {
    const LearnState state = finishedState();
    const LearnedModel learned = parseLearnedModelJson(trajectoryModelJson(state), "test");
    EXPECT_EQ(learned.stroke, StrokeClass::Na);
    EXPECT_EQ(learned.order, state.settings.order);
    EXPECT_EQ(learned.writer, WriterKind::Kinematic);
    EXPECT_DOUBLE_EQ(learned.fitness, 0.91);
    EXPECT_EQ(learned.foundAtGeneration, 33);
    EXPECT_EQ(learned.generations, 40);
    EXPECT_EQ(learned.populationSize, 60);
    EXPECT_EQ(learned.seed, 77u);
    const TrajectoryModel expected = decodeTrajectoryModel(state.population.bestEver);
    ASSERT_EQ(learned.model.mean.size(), 6u);
    for (std::size_t t = 0; t < 6; ++t) {
        EXPECT_DOUBLE_EQ(learned.model.mean[t].x, expected.mean[t].x);
        EXPECT_DOUBLE_EQ(learned.model.spread[t].pressure, expected.spread[t].pressure);
    }
    const StrokeTrajectory mean = meanTrajectory(learned);
    EXPECT_EQ(mean.order, learned.order);
    EXPECT_DOUBLE_EQ(mean.points[2].y, expected.mean[2].y);
}

TEST(LearnedModel, BadFilesNameTheProblem) {
    const std::string good = trajectoryModelJson(finishedState());
    EXPECT_TRUE(contains(errorMessage<InputError>([] { parseLearnedModelJson("{", "m"); }),
                         "not valid JSON"));
    std::string wrongClass = good;
    wrongClass.replace(wrongClass.find("\"na\""), 4, "\"xx\"");
    EXPECT_TRUE(contains(errorMessage<InputError>([&] { parseLearnedModelJson(wrongClass, "m"); }),
                         "'xx'"));
    std::string noFitness = good;
    noFitness.replace(noFitness.find("\"fitness\""), 9, "\"fitnesz\"");
    EXPECT_TRUE(contains(errorMessage<InputError>([&] { parseLearnedModelJson(noFitness, "m"); }),
                         "\"fitness\""));
}

TEST(LearnedModel, MissingRunOrClassIsAClearError) {
    const fs::path run = freshFolder("learned_model_test");
    EXPECT_TRUE(contains(
        errorMessage<InputError>([&] { readLearnedModel(run / "nope", StrokeClass::Heng); }),
        "does not exist"));
    EXPECT_TRUE(contains(
        errorMessage<InputError>([&] { readLearnedModel(run, StrokeClass::Heng); }), "'heng'"));
    fs::create_directories(run / "na");
    std::ofstream(run / "na" / "model.json") << trajectoryModelJson(finishedState());
    EXPECT_EQ(readLearnedModel(run, StrokeClass::Na).foundAtGeneration, 33);
}
