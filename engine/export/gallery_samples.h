// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <vector>

#include "learning/learned_model.h"
#include "trajectory/stroke_trajectory.h"

namespace calligraphy {

/// `count` samples of a trajectory model drawn exactly as the learner draws one candidate's
/// samples (StrokeFitness::writeBatch): sample s from Random(mix64(seed) ^ mix64(s)), Eq. 13.
std::vector<StrokeTrajectory> modelSamples(const TrajectoryModel& model, PointOrder order,
                                           int count, std::uint64_t seed);

/// The trajectories behind RUN/<class>/gallery/NNN.png: the learner's gallery seed derived from
/// `runSeed` as StrokeLearner::gallery derives it, so sample i here is gallery image i (a test
/// checks they agree pixel for pixel). `runSeed` is normally learned.seed.
std::vector<StrokeTrajectory> galleryTrajectories(const LearnedModel& learned, int count,
                                                  std::uint64_t runSeed);

inline std::vector<StrokeTrajectory> galleryTrajectories(const LearnedModel& learned, int count) {
    return galleryTrajectories(learned, count, learned.seed);
}

}  // namespace calligraphy
