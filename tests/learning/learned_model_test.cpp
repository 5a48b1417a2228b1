// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/errors.h"
#include "learning/learned_model.h"
#include "learning/path_genome.h"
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
    state.settings.fitness = FitnessKind::Paper;  // the paper's free points (Eq. 11)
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

TEST(LearnedModel, APathModelReadsBackAsTheSameDistribution) {
    LearnState state = finishedState();
    state.settings.fitness = FitnessKind::Class;  // learns in the path's coordinates
    Random random(5);
    state.population.bestEver = randomPathGenome(6, 0.7, 0.3, random);
    const LearnedModel learned = parseLearnedModelJson(trajectoryModelJson(state), "test");
    EXPECT_EQ(learned.model.encoding, TrajectoryEncoding::Path);
    ASSERT_EQ(learned.model.genome.size(), state.population.bestEver.size());
    for (std::size_t i = 0; i < learned.model.genome.size(); ++i) {
        EXPECT_DOUBLE_EQ(learned.model.genome[i], state.population.bestEver[i]);
    }
    // Samples are drawn from the genome: the model read back samples exactly what learn's does.
    Random a(9), b(9);
    const StrokeTrajectory fromFile = sampleTrajectory(learned.model, PointOrder::AsGiven, a);
    const StrokeTrajectory fromRun = sampleTrajectory(bestModel(state), PointOrder::AsGiven, b);
    for (std::size_t t = 0; t < fromRun.points.size(); ++t) {
        EXPECT_DOUBLE_EQ(fromFile.points[t].x, fromRun.points[t].x);
        EXPECT_DOUBLE_EQ(fromFile.points[t].pressure, fromRun.points[t].pressure);
    }
}

TEST(LearnedModel, APathGenomeOutsideItsBoundsIsRefused) {
    LearnState state = finishedState();
    state.settings.fitness = FitnessKind::Class;
    Random random(5);
    state.population.bestEver = randomPathGenome(6, 0.7, 0.3, random);
    std::string text = trajectoryModelJson(state);
    const std::size_t genome = text.find("\"genome\"");
    ASSERT_NE(genome, std::string::npos);
    const std::size_t first = text.find_first_of("-0123456789", genome);
    const std::size_t end = text.find_first_of(",\n", first);
    text.replace(first, end - first, "7.5");  // x₀ beyond the stroke box
    EXPECT_TRUE(contains(errorMessage<InputError>([&] { parseLearnedModelJson(text, "m"); }),
                         "\"genome\" entry 1"));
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
