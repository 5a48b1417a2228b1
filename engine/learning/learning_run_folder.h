// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <array>
#include <atomic>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/gray_image.h"
#include "evaluation/stroke_type_classifier.h"
#include "learning/stroke_learner.h"
#include "learning/stroke_priors.h"
#include "learning/stroke_type_check.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy {

/// The folder one class's learning run leaves behind, RUN/<class>/, shared by `--batch learn`
/// and the main job `--batch run` (so `render --run` and `export --run` read either):
///
///   history.csv      generation,mean,min,max,best (Fig. 8; best = best-ever fitness)
///   gallery/NNN.png  fresh samples of the best model, 28×28 as scored (Fig. 10; 25 by default)
///   stages/NN.png    15 learning stages (Fig. 7): a sample of the best model so far at
///                    generation round(k·G/15)
///   model.json       the best model (means and spreads per point; learning/learned_model.h)
///   checkpoint       the whole run state (stroke_learner.h), every N generations and at the end
///   gallery.png, stages.png  the two contact sheets
///   quality.json     the independent stroke-type check's recognition rate of the gallery and
///                    its diversity beside real strokes'
///
/// Everything but the checkpoint is written once, when the run has finished; a folder with
/// quality.json is a finished run.

/// RUN/<class id>.
std::filesystem::path learningClassFolder(const std::filesystem::path& run, StrokeClass stroke);

/// What quality.json records: how the project's stroke-type classifier reads the gallery
/// (the measure of "is it the stroke"), the k-NN check's second opinion, the mean path's motion
/// and direction, the samples' true-scale size, and the gallery's variety beside real strokes'.
struct LearningQuality {
    double galleryMeanScore = 0;           ///< mean Eq. 10 score of the gallery samples
    double recognisedAsClass = 0;          ///< fraction the classifier accepts as the class, [0, 1]
    double knnRecognised = -1;             ///< the k-NN check's fraction (−1: not measured)
    double galleryPairwiseDifference = 0;  ///< diversity of the gallery (meanPairwiseDifference)
    double realPairwiseDifference = 0;     ///< the same for 25 real test strokes of the class
    double meanPathDirection = -1;  ///< directionAgreement of the mean path (−1: not measured)
    double meanPathRetrace = -1;  ///< path / ink centre line of the mean path (−1: not measured)
    double extentInRange = -1;    ///< fraction of samples within the class's 5–95 % true-scale
                                  ///< length, aspect and width (−1: not measured)
    double meanLengthMm = 0;      ///< mean longer side of the samples' ink, mm
    double meanAspect = 0;        ///< mean width / height of the samples' ink
    /// The class's real strokes at true scale (StrokePriors): 5 % and 95 % quantiles.
    double realLengthLowMm = 0, realLengthHighMm = 0, realAspectLow = 0, realAspectHigh = 0;
    double meanStrokeWidthMm = 0;  ///< mean brush width along the samples' paths, mm
    double realWidthLowMm = 0, realWidthHighMm = 0;
    /// What the classifier read each gallery sample as: label → count (the class's own id
    /// included; "unrecognised" for the rejected ones).
    std::map<std::string, int> readAs;
    /// Brushwork (learning/brushwork.h): the samples' mean overlap with the nearest real test
    /// stroke, beside the round pen's on the same strokes (−1: not measured).
    double shapeFidelity = -1, roundPenFidelity = -1;
    int blobSamples = -1;  ///< gallery samples whose ink is a blob (isInkBlob; −1: not measured)
    /// The samples' mean widthAgreement with the class's real width band, beside the real test
    /// strokes' own (−1: not measured).
    double widthAgreement = -1, realWidthAgreement = -1;
    WidthProfileMm galleryWidthMm{};  ///< per station, the samples' median width
    WidthBand realWidthBand;          ///< the class's real 10 / 50 / 90 % widths
};

/// The samples not read as `stroke`, most frequent first: e.g.
/// "横折钩 hengzhegou 20, not-a-stroke 3, unrecognised 2"; empty when there are none.
std::string describeMisreadings(const LearningQuality& quality, StrokeClass stroke);

/// What judges a finished run's gallery. The classifier is not thread-safe.
struct QualityJudge {
    StrokeTypeClassifier* classifier = nullptr;  ///< required
    const StrokeTypeCheck* knn = nullptr;        ///< optional second opinion
    const StrokePriors* priors = nullptr;        ///< required: the class's real strokes
};

/// Writes the finished run's results (everything above but the checkpoint) into `folder`.
/// Returns the quality figures and, through `galleryOut`, the gallery images.
LearningQuality writeLearningResults(const std::filesystem::path& folder, StrokeLearner& learner,
                                     const QualityJudge& judge, int galleryCount = 25,
                                     std::vector<GrayImage>* galleryOut = nullptr);

/// Measures a gallery (images and their SampleMeasure) and the run's mean path.
LearningQuality judgeGallery(const std::vector<GrayImage>& gallery,
                             const std::vector<SampleMeasure>& measures,
                             const StrokeTrajectory& meanPath, const WritingSetup& setup,
                             StrokeClass stroke, const QualityJudge& judge);

/// True when `folder` holds a finished run (its quality.json exists).
bool isFinishedLearningFolder(const std::filesystem::path& folder);
/// Reads quality.json back; InputError naming the file when it is missing or malformed.
LearningQuality readLearningQuality(const std::filesystem::path& folder);
/// Reads gallery/NNN.png back in order (white ink on black, as written).
std::vector<GrayImage> readLearningGallery(const std::filesystem::path& folder);

std::filesystem::path learningCheckpointPath(const std::filesystem::path& folder);
void writeLearningCheckpoint(const std::filesystem::path& folder, const LearnState& state);
/// The checkpoint in `folder`, if there is one; InputError naming it when it is corrupt.
std::optional<LearnState> readLearningCheckpoint(const std::filesystem::path& folder);

/// How runLearningGenerations steps a learner.
struct LearningLoop {
    int checkpointEvery = 50;  ///< a checkpoint after every N-th generation (and when it stops)
    int stopAfter = 0;         ///< stop after this generation (0: run to the end)
    /// Set from another thread or a signal handler: stop at the next generation boundary.
    const std::atomic<bool>* stop = nullptr;
    /// Called after each generation with its log line.
    std::function<void(const DeLogLine&)> onGeneration;
};

/// Steps a started (or resumed) learner until it finishes, reaches loop.stopAfter or is told to
/// stop, writing checkpoints into `folder`; a stopped run always leaves a checkpoint of its
/// last generation. Returns true when the run finished.
bool runLearningGenerations(const std::filesystem::path& folder, StrokeLearner& learner,
                            const LearningLoop& loop);

}  // namespace calligraphy
