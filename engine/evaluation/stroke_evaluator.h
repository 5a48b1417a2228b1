// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <vector>

#include "core/gray_image.h"
#include "evaluation/autoencoder.h"
#include "strokes/stroke_class.h"

namespace calligraphy {

/// One epoch of training, as the loss chart and the model file record it.
struct EpochRecord {
    int epoch = 0;              ///< 1-based
    double trainLoss = 0;       ///< mean Eq. 3 loss per image over the epoch's batches
    double validationLoss = 0;  ///< Eq. 3 loss per image on the held-out part
    double seconds = 0;
};

/// What training produced, stored beside the weights.
struct TrainingRecord {
    std::uint64_t seed = 0;
    int epochsRun = 0;
    int bestEpoch = 0;  ///< the weights kept are this epoch's (early stopping)
    bool stoppedEarly = false;
    bool cancelled = false;
    std::size_t trainImages = 0, validationImages = 0;
    std::vector<EpochRecord> history;
    std::string datasetSource;  ///< provenance line of the data it learnt from
};

/// The evaluator of one stroke class: a trained auto-encoder and the Eq. 10 score.
/// A written stroke is judged only against its own class's evaluator.
class StrokeEvaluator {
  public:
    explicit StrokeEvaluator(StrokeClass stroke) : stroke_(stroke) {}

    StrokeClass strokeClass() const { return stroke_; }
    AutoEncoder& autoEncoder() { return autoEncoder_; }
    TrainingRecord& training() { return training_; }
    const TrainingRecord& training() const { return training_; }

    /// Scores normalised 28×28 images (white ink on black), in batches, at the scoring
    /// precision (nn::scoringPrecision(): bf16 where the CPU has it). Throws InputError naming
    /// the image for a wrong size or a non-finite pixel.
    std::vector<double> score(const std::vector<GrayImage>& images);
    /// The same at a chosen precision (to compare precisions).
    std::vector<double> score(const std::vector<GrayImage>& images, nn::Precision precision);
    /// Reconstructions of the images, as 28×28 images (for the studio's side-by-side view).
    std::vector<GrayImage> reconstruct(const std::vector<GrayImage>& images);

  private:
    StrokeClass stroke_;
    AutoEncoder autoEncoder_;
    TrainingRecord training_;
    nn::Tensor batch_;  ///< score()'s input batch, kept between calls
};

/// Packs 28×28 images into a {n, 1, 28, 28} batch; InputError naming image i when it is not
/// 28×28 or holds a NaN/infinite pixel.
nn::Tensor imagesToBatch(const std::vector<GrayImage>& images, std::size_t first,
                         std::size_t count);
/// The same into `batch`, reusing its storage.
void imagesToBatch(const std::vector<GrayImage>& images, std::size_t first, std::size_t count,
                   nn::Tensor& batch);

}  // namespace calligraphy
