// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/gray_image.h"
#include "core/settings_table.h"
#include "evaluation/stroke_evaluator.h"
#include "learning/differential_evolution.h"
#include "learning/stroke_fitness.h"
#include "robot/stroke_writer.h"
#include "strokes/stroke_class.h"

namespace calligraphy {

/// The settings of one stroke's learning run (Algorithm 1). Defaults: the paper's §4.3
/// (T = 6, Np = 60, G = 2000, F = 0.9, Cr = 0.6), l = 8 samples per model, and the points
/// written in their own order (our choice, measured; see `order`).
struct LearnSettings {
    StrokeClass stroke = StrokeClass::Heng;
    // Defaults and limits: core/settings_table.h.
    int generations = static_cast<int>(settings::kGenerations.integerDefault);
    int populationSize = static_cast<int>(settings::kPopulation.integerDefault);
    int samples = static_cast<int>(settings::kSamples.integerDefault);
    int points = kDefaultTrajectoryPoints;
    double F = settings::kF.numberDefault;
    double Cr = settings::kCr.numberDefault;
    std::uint64_t seed = static_cast<std::uint64_t>(settings::kSeed.integerDefault);
    /// The points' own order, not the paper's sort by (x, y) (§3.3.1): measured on all nine
    /// classes (Np = 30, l = 4, G = 150, seed 1), as-given reached a higher final mean fitness in
    /// 8 of 9 classes (the ninth tied) and its galleries were recognised by the independent check
    /// in every class, while sorted-xy cannot write strokes that double back in x: 横撇 0 %,
    /// 横折钩 0 %, 长撇 12 % recognised (docs/learner.md, "Point order").
    PointOrder order = PointOrder::AsGiven;
    WriterKind writer = WriterKind::Kinematic;
    /// The class fitness by default; FitnessKind::Paper is the paper's Eq. 14.
    FitnessKind fitness = FitnessKind::Class;
    /// DE populations of Np each learning side by side (DeSettings::islands): 1 is the paper's
    /// one population; I islands write and score I·Np models a generation, in one batch.
    int islands = static_cast<int>(settings::kIslands.integerDefault);
    /// Generations between migrations along the ring of islands (with more than one).
    int migrationInterval = static_cast<int>(settings::kMigrationInterval.integerDefault);

    /// Every field equal (what resuming a checkpoint requires).
    bool operator==(const LearnSettings& other) const;
    bool operator!=(const LearnSettings& other) const { return !(*this == other); }
};
static_assert(settings::kPoints.integerDefault == kDefaultTrajectoryPoints);

/// InputError naming the bad setting when G, Np, l, T, F, Cr, the islands or the migration
/// interval is outside its range in core/settings_table.h (G ∈ 1 … 10⁸, Np ∈ 4 … 100000,
/// l ∈ 1 … 1000, T ∈ 2 … 32, F ∈ (0, 2], Cr ∈ [0, 1], islands ∈ 1 … 64).
void checkLearnSettings(const LearnSettings& settings);

/// The DE configuration Algorithm 1 uses: targets re-evaluated on fresh samples each generation
/// (lines 12–14), bounce-back repair (the spreads' optimum lies near their lower bound).
DeSettings learnerDeSettings(const LearnSettings& settings);

inline constexpr int kLearningStages = 15;  ///< the paper's Fig. 7
/// The generation after which stage k (1…15) is recorded: round(k·G/15), at least 1.
int stageGeneration(int stage, int generations);

/// Everything a run has produced so far; what a checkpoint holds.
struct LearnState {
    LearnSettings settings;
    DePopulation population;
    std::vector<DeLogLine> history;      ///< one line per generation, 1…population.generation
    std::vector<GrayImage> bestSamples;  ///< the l strokes of ω_Δ (Algorithm 1, line 18)
    std::vector<GrayImage> stages;       ///< first best sample at each stage passed so far
    /// The class fitness's style archive (learning/style_archive.h): the best model of each
    /// style cell scored so far, by cell. Empty for the paper's fitness.
    std::vector<StyleElite> styleElites;
    /// The style variants chosen at the end (StrokeLearner::step), re-scored: fitness and style
    /// from kFinalSelectionSamples samples each. Empty before the end, for the paper's fitness,
    /// or when DE met no second style as good as the model (pickStyleVariants).
    std::vector<StyleElite> styleVariants;
    bool finished() const { return population.generation >= settings.generations; }
};

/// The checkpoint codec (encodeCheckpoint, decodeCheckpoint) is in learning/learn_checkpoint.h.

/// Runs Algorithm 1 one generation at a time (so a caller can checkpoint, report, stop).
/// Samples per model in the class fitness's final selection (StrokeLearner::step): the
/// gallery's count, so that the model kept is the one whose gallery-sized draws score best.
inline constexpr int kFinalSelectionSamples = 25;

/// The final selection reads the classifier only among the candidates whose fitness reaches
/// this share of the fittest one's.
inline constexpr double kFinalFitnessShare = 0.85;

class StrokeLearner {
  public:
    /// Checks the settings; the writer and the evaluator must outlive the learner.
    StrokeLearner(const LearnSettings& settings, const StrokeWriter& writer,
                  StrokeEvaluator& evaluator);

    /// Line 1: the initial population (Eq. 6), evaluated.
    void start();
    /// Continues from a checkpoint; InputError when its settings (G included) differ from this
    /// learner's.
    void resume(LearnState state);
    /// One generation (lines 3–21); returns its log line. With the class fitness the last
    /// generation (G) ends with the final selection: every member and ω_Δ re-scored from
    /// kFinalSelectionSamples fresh samples each, the best of them becoming ω_Δ; then the style
    /// archive's elites of other styles are re-scored the same way and the style variants
    /// chosen among them (pickStyleVariants).
    DeLogLine step();
    /// Lets step() be abandoned part-way (the studio's pause and stop, which must answer within
    /// a second even with the simulated writer's slow generations): while *flag is true, step()
    /// stops writing within about one stroke per thread and throws GenerationInterrupted,
    /// leaving the state exactly as it was, so the generation is redone identically later (its
    /// random numbers come from the seed and the generation number alone). nullptr (default):
    /// never interrupted. start(), resume() and gallery() are not interrupted.
    void setInterrupt(const std::atomic<bool>* flag) { interrupt_ = flag; }
    /// The classifier and priors the class fitness needs (before start() or resume()); they must
    /// outlive the learner. With them the class fitness also keeps a style archive.
    void setGuide(const FitnessGuide& guide);

    const LearnState& state() const { return state_; }
    /// `count` fresh samples of ω_Δ, written and scored (the final gallery; seeded by the run's
    /// seed, so identical for a resumed run).
    std::vector<GrayImage> gallery(int count, std::vector<double>* scores = nullptr,
                                   std::vector<SampleMeasure>* measures = nullptr);

    /// `count` fresh samples of style variant `variant` (LearnState::styleVariants), written and
    /// scored (seeded by the run's seed and the variant's number).
    std::vector<GrayImage> styleGallery(std::size_t variant, int count,
                                        std::vector<SampleMeasure>* measures = nullptr);

    const WritingSetup& writingSetup() const { return fitness_.writer().setup(); }
    double writingSeconds() const { return fitness_.writingSeconds(); }
    double scoringSeconds() const { return fitness_.scoringSeconds(); }
    double deSeconds() const { return totalSeconds_ - writingSeconds() - scoringSeconds(); }

  private:
    void recordStages();
    void selectFinalModel(DeLogLine& line);
    void selectStyleVariants(const StrokeStyle& modelStyle, double modelFitness,
                             double modelFidelity);

    LearnState state_;
    StrokeFitness fitness_;
    StyleArchive styleArchive_;
    const StrokePriors* priors_ = nullptr;
    double totalSeconds_ = 0;
    const std::atomic<bool>* interrupt_ = nullptr;
};

/// The best model ω_Δ, decoded in the coordinates its fitness learns in.
TrajectoryModel bestModel(const LearnState& state);

/// model.json is written by trajectoryModelJson (learning/learned_model.h), beside its reader.

}  // namespace calligraphy
