// SPDX-License-Identifier: Apache-2.0
// The trajectory model (Eq. 11–13), the Eq. 14 fitness and Algorithm 1 on a small real
// evaluator (one class, trained for 2 epochs on 120 strokes: enough to rank strokes, small
// enough for the sanitiser build).

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>

#include "core/errors.h"
#include "evaluation/evaluator_training.h"
#include "learning/learn_checkpoint.h"
#include "learning/learned_model.h"
#include "learning/stroke_learner.h"
#include "strokes/dataset_file.h"
#include "strokes/training_sets.h"

using namespace calligraphy;

namespace {

StrokeEvaluator& evaluator() {
    static StrokeEvaluator trained = [] {
        StrokeEvaluator e(StrokeClass::Heng);
        const StrokeDataset& dataset = defaultDataset();
        std::vector<SampleSpec> specs = selectClassSamples(dataset, StrokeClass::Heng).train;
        specs.resize(120);
        TrainingOptions options;
        options.maxEpochs = 2;
        trainEvaluator(e, renderSamples(dataset, specs), options, {});
        return e;
    }();
    return trained;
}

const StrokeWriter& writer() {
    static const std::unique_ptr<StrokeWriter> w = makeStrokeWriter(WriterKind::Kinematic);
    return *w;
}

LearnSettings smallRun() {
    LearnSettings s;
    s.stroke = StrokeClass::Heng;
    s.generations = 12;
    s.populationSize = 8;
    s.samples = 2;
    s.seed = 7;
    s.fitness = FitnessKind::Paper;  // Algorithm 1's machinery; the class fitness: below
    return s;
}

}  // namespace

TEST(TrajectoryModel, LayoutBoundsAndSampling) {
    const DeBounds bounds = trajectoryModelBounds(6);
    ASSERT_EQ(bounds.lower.size(), 36u);
    EXPECT_EQ(bounds.upper[2], 5.0);                    // μ_p of point 1
    EXPECT_EQ(bounds.upper[18], kMaxCoordinateSpread);  // σ_x of point 1
    EXPECT_EQ(bounds.upper[20], kMaxPressureSpread);
    EXPECT_THROW(trajectoryModelBounds(1), std::invalid_argument);

    std::vector<double> omega(36);
    for (std::size_t j = 0; j < omega.size(); ++j) {
        omega[j] = bounds.lower[j] + (bounds.upper[j] - bounds.lower[j]) * (0.1 + 0.02 * j);
    }
    const TrajectoryModel model = decodeTrajectoryModel(omega);
    EXPECT_EQ(encodeTrajectoryModel(model), omega);
    EXPECT_DOUBLE_EQ(model.mean[1].y, omega[4]);
    EXPECT_DOUBLE_EQ(model.spread[1].y, omega[22]);
    EXPECT_THROW(decodeTrajectoryModel(std::vector<double>(35)), std::invalid_argument);

    // Zero spread samples the mean; a mean at the frame's edge with spread stays in the frame.
    TrajectoryModel fixed = model;
    for (auto& s : fixed.spread) {
        s = {0, 0, 0};
    }
    Random random(1);
    const StrokeTrajectory exact = sampleTrajectory(fixed, PointOrder::AsGiven, random);
    EXPECT_EQ(exact.points[3].x, model.mean[3].x);
    TrajectoryModel edge = model;
    for (auto& p : edge.mean) {
        p = {1.0, 0.0, 5.0};
    }
    for (int k = 0; k < 50; ++k) {
        for (const TrajectoryPoint& p :
             sampleTrajectory(edge, PointOrder::SortedXY, random).points) {
            EXPECT_LE(p.x, 1.0);
            EXPECT_GE(p.y, 0.0);
            EXPECT_LE(p.pressure, 5.0);
        }
    }
}

TEST(StrokeFitness, TheParallelBatchEqualsStrokesWrittenOneByOne) {
    StrokeFitness fitness(writer(), evaluator(), 6, 3, PointOrder::SortedXY);
    const DeBounds bounds = fitness.bounds();
    Random random(3);
    std::vector<std::vector<double>> candidates(5, std::vector<double>(36));
    for (auto& c : candidates) {
        for (std::size_t j = 0; j < c.size(); ++j) {
            c[j] = random.uniform(bounds.lower[j], bounds.upper[j]);
        }
    }
    const std::vector<double> batch = fitness.fitness(candidates, 99);
    ASSERT_EQ(batch.size(), 5u);
    // The same strokes, sampled and written serially with the documented seeds, scored alone.
    std::vector<GrayImage> images;
    for (std::size_t s = 0; s < 15; ++s) {
        Random r(mix64(99) ^ mix64(s));
        const StrokeTrajectory t =
            sampleTrajectory(decodeTrajectoryModel(candidates[s / 3]), PointOrder::SortedXY, r);
        images.push_back(writer().write(t, r.next()).scored);
    }
    const std::vector<double> scores = evaluator().score(images);
    for (std::size_t i = 0; i < 5; ++i) {
        EXPECT_DOUBLE_EQ(batch[i], (scores[3 * i] + scores[3 * i + 1] + scores[3 * i + 2]) / 3.0);
        EXPECT_GE(batch[i], 0.0);
        EXPECT_LE(batch[i], 1.0);
    }
    EXPECT_EQ(fitness.fitness(candidates, 99), batch);
    EXPECT_NE(fitness.fitness(candidates, 100), batch);  // fresh samples, other scores
}

TEST(StrokeLearner, AShortRunRaisesTheBestWellAboveTheFirstGenerationsMean) {
    LearnSettings s = smallRun();
    s.generations = 30;
    StrokeLearner learner(s, writer(), evaluator());
    learner.start();
    const double initialMean = deLogLine(learner.state().population, trajectoryModelBounds(6)).mean;
    for (int g = 0; g < s.generations; ++g) {
        learner.step();
    }
    const LearnState& state = learner.state();
    EXPECT_TRUE(state.finished());
    EXPECT_EQ(state.history.size(), 30u);
    EXPECT_GT(state.population.bestEverFitness, initialMean + 0.05)
        << "initial mean " << initialMean;
    EXPECT_EQ(state.stages.size(), 15u);
    ASSERT_EQ(state.bestSamples.size(), 2u);
    EXPECT_EQ(state.bestSamples[0].width, 28);
    EXPECT_EQ(state.population.evaluations, 8u + 30u * 16u);
    std::vector<double> scores;
    const std::vector<GrayImage> gallery = learner.gallery(25, &scores);
    EXPECT_EQ(gallery.size(), 25u);
    EXPECT_NE(gallery[0].pixels, gallery[1].pixels) << "samples of one model must differ";
}

TEST(StrokeLearner, CheckpointRoundTripAndResumeAreBitIdentical) {
    const LearnSettings s = smallRun();
    StrokeLearner whole(s, writer(), evaluator());
    whole.start();
    for (int g = 0; g < s.generations; ++g) {
        whole.step();
    }

    StrokeLearner first(s, writer(), evaluator());
    first.start();
    for (int g = 0; g < 5; ++g) {
        first.step();
    }
    const std::vector<std::uint8_t> checkpoint = encodeCheckpoint(first.state());
    StrokeLearner second(s, writer(), evaluator());
    second.resume(decodeCheckpoint(checkpoint, "checkpoint"));
    EXPECT_EQ(encodeCheckpoint(second.state()), checkpoint);
    while (!second.state().finished()) {
        second.step();
    }
    EXPECT_EQ(encodeCheckpoint(second.state()), encodeCheckpoint(whole.state()));
    EXPECT_EQ(trajectoryModelJson(second.state()), trajectoryModelJson(whole.state()));
    EXPECT_EQ(second.gallery(4)[3].pixels, whole.gallery(4)[3].pixels);

    // Damaged and mismatched checkpoints are refused with a reason.
    std::vector<std::uint8_t> cut(checkpoint.begin(), checkpoint.end() - 9);
    EXPECT_THROW(decodeCheckpoint(cut, "cut"), InputError);
    std::vector<std::uint8_t> bad = checkpoint;
    bad[0] = 'X';
    EXPECT_THROW(decodeCheckpoint(bad, "bad"), InputError);
    LearnSettings other = s;
    other.seed = 8;
    StrokeLearner mismatch(other, writer(), evaluator());
    EXPECT_THROW(mismatch.resume(decodeCheckpoint(checkpoint, "checkpoint")), InputError);
    other = s;
    other.generations = s.generations + 1;  // the stages' schedule depends on G
    StrokeLearner longer(other, writer(), evaluator());
    EXPECT_THROW(longer.resume(decodeCheckpoint(checkpoint, "checkpoint")), InputError);
}

TEST(StrokeLearner, AnInterruptedGenerationLeavesTheStateAndIsRedoneIdentically) {
    const LearnSettings s = smallRun();
    StrokeLearner plain(s, writer(), evaluator());
    plain.start();
    plain.step();
    plain.step();

    StrokeLearner paused(s, writer(), evaluator());
    std::atomic<bool> interrupt{false};
    paused.setInterrupt(&interrupt);
    paused.start();
    paused.step();
    const std::vector<std::uint8_t> before = encodeCheckpoint(paused.state());
    interrupt = true;  // as the studio's pause does while a generation is being written
    EXPECT_THROW(paused.step(), GenerationInterrupted);
    EXPECT_EQ(encodeCheckpoint(paused.state()), before) << "an interrupted step changed the run";
    interrupt = false;  // resume: the same generation again
    paused.step();
    EXPECT_EQ(encodeCheckpoint(paused.state()), encodeCheckpoint(plain.state()));
    // The gallery is never interrupted.
    interrupt = true;
    EXPECT_EQ(paused.gallery(2)[1].pixels, plain.gallery(2)[1].pixels);
}

TEST(StrokeLearner, ImpossibleSettingsAreRefusedByName) {
    const auto message = [](LearnSettings s) {
        try {
            StrokeLearner learner(s, writer(), evaluator());
        } catch (const InputError& error) {
            return std::string(error.what());
        }
        return std::string("accepted");
    };
    LearnSettings s = smallRun();
    s.populationSize = 3;
    EXPECT_NE(message(s).find("Np must be at least 4"), std::string::npos) << message(s);
    s = smallRun();
    s.samples = 0;
    EXPECT_NE(message(s).find("samples per model l"), std::string::npos);
    s = smallRun();
    s.Cr = 2;
    EXPECT_NE(message(s).find("Cr"), std::string::npos);
    s = smallRun();
    s.stroke = StrokeClass::Na;  // the evaluator is heng's
    EXPECT_NE(message(s).find("evaluator is for class 'heng'"), std::string::npos) << message(s);
}

// The island model through the learner: every island's members written and scored each
// generation, a checkpoint between migrations resumes bit for bit, the islands are part of the
// settings a checkpoint must match, and model.json says how the model was found.
TEST(StrokeLearner, IslandsLearnTogetherAndResumeBitIdentically) {
    LearnSettings s = smallRun();
    s.generations = 8;
    s.islands = 2;
    s.migrationInterval = 3;
    StrokeLearner whole(s, writer(), evaluator());
    whole.start();
    EXPECT_EQ(whole.state().population.members.size(), 16u);
    for (int g = 0; g < s.generations; ++g) {
        whole.step();
    }
    // 16 initial members, then 16 trials and 16 re-scored targets a generation.
    EXPECT_EQ(whole.state().population.evaluations, 16u + 8u * 32u);

    StrokeLearner first(s, writer(), evaluator());
    first.start();
    for (int g = 0; g < 4; ++g) {  // past the first migration, before the second
        first.step();
    }
    const std::vector<std::uint8_t> checkpoint = encodeCheckpoint(first.state());
    StrokeLearner second(s, writer(), evaluator());
    second.resume(decodeCheckpoint(checkpoint, "checkpoint"));
    while (!second.state().finished()) {
        second.step();
    }
    EXPECT_EQ(encodeCheckpoint(second.state()), encodeCheckpoint(whole.state()));

    LearnSettings oneIsland = s;
    oneIsland.islands = 1;
    StrokeLearner mismatch(oneIsland, writer(), evaluator());
    EXPECT_THROW(mismatch.resume(decodeCheckpoint(checkpoint, "checkpoint")), InputError);
    LearnSettings otherInterval = s;
    otherInterval.migrationInterval = 4;
    StrokeLearner later(otherInterval, writer(), evaluator());
    EXPECT_THROW(later.resume(decodeCheckpoint(checkpoint, "checkpoint")), InputError);

    const LearnedModel learned = parseLearnedModelJson(trajectoryModelJson(whole.state()), "m");
    EXPECT_EQ(learned.islands, 2);
    EXPECT_EQ(learned.populationSize, 8);
    // One population leaves model.json as before the island model: no "islands" key.
    StrokeLearner plain(smallRun(), writer(), evaluator());
    plain.start();
    EXPECT_EQ(trajectoryModelJson(plain.state()).find("islands"), std::string::npos);

    LearnSettings none = s;
    none.islands = 0;
    EXPECT_THROW(StrokeLearner(none, writer(), evaluator()), InputError);
}
