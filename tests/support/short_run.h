// SPDX-License-Identifier: Apache-2.0
#pragma once

// A real learning state for the tests of what carries one (checkpoints, project files): a short
// run of the paper's fitness (no stroke-type classifier to train) against an untrained
// evaluator, which is enough for every codec.

#include "learning/stroke_learner.h"
#include "robot/stroke_writer.h"

namespace calligraphy::testing {

/// `steps` generations of a run of G = `generations` learning 捺 with the kinematic writer.
inline LearnState shortPaperRun(int generations, int population, int samples, int steps) {
    StrokeEvaluator evaluator(StrokeClass::Na);
    const auto writer = makeStrokeWriter(WriterKind::Kinematic);
    LearnSettings s;
    s.stroke = StrokeClass::Na;
    s.generations = generations;
    s.populationSize = population;
    s.samples = samples;
    s.fitness = FitnessKind::Paper;
    StrokeLearner learner(s, *writer, evaluator);
    learner.start();
    for (int g = 0; g < steps; ++g) {
        learner.step();
    }
    return learner.state();
}

}  // namespace calligraphy::testing
