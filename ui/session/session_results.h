// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QString>
#include <cstdint>
#include <vector>

#include "characters/character_evaluation.h"
#include "core/gray_image.h"
#include "evaluation/stroke_evaluator.h"
#include "grading/stroke_grade.h"
#include "learning/stroke_learner.h"
#include "learning/stroke_style.h"
#include "trajectory/stroke_trajectory.h"

namespace calligraphy::ui {

/// One learning run of the session: its state so far (what a checkpoint holds), whether it is
/// finished, and whether a worker is running it now.
struct LearningRun {
    LearnState state;
    bool running = false;
};

/// One sampled stroke of an individual, for the Evolution panel's "what the numbers look like".
struct IndividualStroke {
    GrayImage image;  ///< 28×28 as scored (empty when the sample could not be written)
    double fitness = 0;
};

/// What a learning worker reports, at most ~25 times a second (the screen's pace, not the
/// learner's): the generations finished since the last report and pictures of where it is.
/// What the stroke-type classifier read a set of a run's strokes as, shown beside
/// them: how many of `count` it recognised as the run's class, and their diversity (mean pairwise
/// difference) beside 25 real test strokes' of the class. count 0: not read (no classifier).
struct StrokeReadout {
    int recognised = 0, count = 0;
    double diversity = 0, realDiversity = 0;
    /// The brushwork against real strokes (learning/brushwork.h), where it was measured (the
    /// gallery): mean shape fidelity beside the round pen's, and the blobs among the strokes.
    double shapeFidelity = -1, roundPenFidelity = -1;
    int blobs = -1;
};

struct LearningSnapshot {
    int run = -1;
    LearnState state;                      ///< the whole run so far (history, stages, best samples)
    std::vector<DeLogLine> newLines;       ///< generations since the previous snapshot, in order
    IndividualStroke best, median, worst;  ///< of the current generation, by their fitness
    GrayImage bestResample;     ///< a fresh sample of ω_Δ (empty: not refreshed this time)
    StrokeReadout bestReadout;  ///< the classifier's reading of ω_Δ's l samples (state.bestSamples)
    bool paused = false;
};

/// The Evaluator panel's side-by-side view: test strokes, their reconstructions, scores.
struct EvaluatorInspection {
    StrokeClass stroke = StrokeClass::Heng;
    std::vector<GrayImage> inputs;
    std::vector<GrayImage> reconstructions;
    std::vector<double> scores;
};

/// A user's picture scored against one class.
struct ImageScore {
    QString path;
    StrokeClass stroke = StrokeClass::Heng;
    GrayImage normalized;      ///< what was scored
    GrayImage reconstruction;  ///< the class's evaluator's reconstruction of it
    double score = 0;
};

/// Learnt styles the Gallery panel shows at most (its 2 × 2 grid).
inline constexpr std::size_t kStudioStylesShown = 4;

/// Samples of a run's best model ω_Δ (the Gallery panel): the strokes, their scores, the
/// trajectories that wrote them, and a k-means split of the images into style variants.
struct GallerySample {
    int run = -1;
    std::uint64_t seed = 0;
    std::vector<GrayImage> images;
    std::vector<double> scores;
    std::vector<StrokeTrajectory> trajectories;
    std::vector<int> variant;  ///< cluster of each image, 0 … variants − 1
    int variants = 0;
    /// The learnt styles (class fitness, LearnState::styleVariants): a sample of ω_Δ, then one of
    /// each style variant, with its style (length, width, slant). Empty for the paper's fitness
    /// or while the run is not finished; then the panel shows the k-means split.
    std::vector<GrayImage> styleImages;
    std::vector<StrokeStyle> styles;
    TrajectoryModel model;  ///< ω_Δ, for the envelope
    StrokeReadout readout;  ///< the classifier's reading of the images
};

/// What the Characters panel asks for (docs/characters.md): text composed from learnt models,
/// written by the kinematic arm in the 60 mm character box and measured against the glyphs.
struct CharacterRequest {
    QString text;
    CompositionStyle style = CompositionStyle::Neat;
    bool refine = false;  ///< each stroke refined against the glyph (stroke_refinement.h)
    std::uint64_t seed = 1;
    /// A run folder whose RUN/<class>/model.json to use; empty: this session's runs (the
    /// latest with a model, per class).
    QString modelsFolder;
};

/// The characters written for a request, in the text's order.
struct WrittenText {
    CharacterRequest request;
    WritingSetup setup;  ///< the character writing set-up (the arm's board and box)
    std::vector<EvaluatedCharacter> characters;
};

/// A student's stroke for the Practice panel to grade (docs/studio.md#practice): stroke
/// `stroke` of dataset character `character`, as written (font units, pressure, pen time).
struct PracticeRequest {
    std::uint32_t character = 0;
    int stroke = 0;
    grading::PenStroke written;
    bool checkOrder = true;  ///< against the character's later strokes (off for one stroke)
    int id = 0;              ///< the asker's number, returned with the grade
};

/// The engine's grade of it (grading/stroke_grade.h), and beside it the robot's own stroke of
/// the type graded the same way: the stroke's median written with the robot's brush.
struct PracticeGrade {
    PracticeRequest request;
    grading::StrokeGrade grade;
    std::optional<double> robotScore, robotPercentile;
};

}  // namespace calligraphy::ui
