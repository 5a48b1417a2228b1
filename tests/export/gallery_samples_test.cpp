// SPDX-License-Identifier: Apache-2.0
// The gallery sheet shows the gallery's own samples: the trajectories re-sampled from model.json
// with the run's seed, written again, give the learner's gallery images pixel for pixel.

#include <gtest/gtest.h>

#include "evaluation/stroke_evaluator.h"
#include "export/gallery_samples.h"
#include "learning/learned_model.h"
#include "learning/stroke_learner.h"
#include "robot/stroke_writer.h"

using namespace calligraphy;

TEST(GallerySamples, AreTheTrajectoriesBehindTheLearnersGallery) {
    // A tiny run with an untrained evaluator: its scores do not matter here, only which strokes
    // the learner draws and writes for its gallery.
    StrokeEvaluator evaluator(StrokeClass::Na);
    evaluator.autoEncoder().initialize(3);
    const auto writer = makeStrokeWriter(WriterKind::Kinematic);
    LearnSettings settings;
    settings.stroke = StrokeClass::Na;
    settings.generations = 2;
    settings.populationSize = 4;
    settings.samples = 1;
    settings.seed = 11;
    settings.fitness = FitnessKind::Paper;  // no classifier needed to check the sampling
    StrokeLearner learner(settings, *writer, evaluator);
    learner.start();
    learner.step();
    learner.step();
    const std::vector<GrayImage> gallery = learner.gallery(6);

    const LearnedModel learned =
        parseLearnedModelJson(trajectoryModelJson(learner.state()), "model.json");
    const std::vector<StrokeTrajectory> trajectories = galleryTrajectories(learned, 6);
    ASSERT_EQ(trajectories.size(), gallery.size());
    for (std::size_t s = 0; s < gallery.size(); ++s) {
        const WrittenStroke written = writer->write(trajectories[s], 0);
        EXPECT_EQ(written.scored.pixels, gallery[s].pixels) << "sample " << s;
    }
    // Another seed draws other samples.
    const std::vector<StrokeTrajectory> other = galleryTrajectories(learned, 1, 12);
    EXPECT_NE(other[0].points[0].x, trajectories[0].points[0].x);
}
