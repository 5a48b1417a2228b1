// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "learning/trajectory_model.h"
#include "robot/stroke_writer.h"
#include "strokes/stroke_class.h"
#include "trajectory/stroke_trajectory.h"

namespace calligraphy {

struct LearnState;  // learning/stroke_learner.h

/// A run's result for one class as `learn` leaves it in RUN/<class>/model.json (written by
/// trajectoryModelJson): the best model ω_Δ with the settings that found it. What `render`,
/// `export` and the studio's gallery start from.
struct LearnedModel {
    StrokeClass stroke = StrokeClass::Heng;
    PointOrder order = PointOrder::AsGiven;
    WriterKind writer = WriterKind::Kinematic;
    TrajectoryModel model;
    double fitness = 0;
    int foundAtGeneration = 0;
    int generations = 0;     ///< generations run so far
    int populationSize = 0;  ///< Np of each island
    int islands = 1;         ///< "islands" in model.json, written only when more than one
    int samples = 0;
    double F = 0;
    double Cr = 0;
    std::uint64_t seed = 0;
};

/// Parses model.json; InputError naming `where` and the bad key for anything else (not JSON,
/// another format or version, a missing or mistyped key, means outside the stroke box).
LearnedModel parseLearnedModelJson(const std::string& text, const std::string& where);

/// model.json's text for a run as it stands: the best model ω_Δ as means and spreads per point,
/// with its fitness and settings (what parseLearnedModelJson reads).
std::string trajectoryModelJson(const LearnState& state);

/// RUN/<class>/model.json.
std::filesystem::path learnedModelPath(const std::filesystem::path& run, StrokeClass stroke);

/// Reads RUN/<class>/model.json; InputError when the run folder does not exist, or has no model
/// for the class (it names the file and says to run `learn` first), or the file is bad.
LearnedModel readLearnedModel(const std::filesystem::path& run, StrokeClass stroke);

/// The model's most likely stroke: its means, in its point order (what `render` draws).
StrokeTrajectory meanTrajectory(const LearnedModel& learned);

}  // namespace calligraphy
