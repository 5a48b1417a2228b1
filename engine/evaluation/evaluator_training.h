// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/gray_image.h"
#include "core/settings_table.h"
#include "evaluation/stroke_evaluator.h"

namespace calligraphy {

/// How an evaluator is trained (§3.2.1: MSE of Eq. 3, Adam).
struct TrainingOptions {
    // Defaults: core/settings_table.h.
    int maxEpochs = static_cast<int>(settings::kEvaluatorEpochs.integerDefault);
    int batchSize = static_cast<int>(settings::kEvaluatorBatch.integerDefault);
    float learningRate = static_cast<float>(settings::kEvaluatorLearningRate.numberDefault);
    /// held out from the class's training split
    double validationFraction = settings::kEvaluatorValidationFraction.numberDefault;
    /// epochs without a better validation loss before stopping
    int patience = static_cast<int>(settings::kEvaluatorPatience.integerDefault);
    std::uint64_t seed = static_cast<std::uint64_t>(settings::kSeed.integerDefault);
};

/// Progress hooks (tiny-dnn's on_batch / on_epoch). Return false from onEpoch, or set the
/// stop flag, to cancel; the best weights so far are kept.
struct TrainingCallbacks {
    std::function<void(int epoch, int batch, int batches)> onBatch;
    std::function<bool(const EpochRecord&)> onEpoch;
    const std::atomic<bool>* stop = nullptr;
};

/// Trains `evaluator` from a fresh seeded initialisation (with the output prior of
/// AutoEncoder::setOutputPrior at the images' mean intensity) on `images` (normalised 28×28, the
/// class's training split only). A seeded `validationFraction` of them is held out; training
/// stops after `patience` epochs without improvement or at `maxEpochs`, and the evaluator
/// keeps the weights of the best validation epoch. The record lands in evaluator.training().
/// Precondition (InputError otherwise): at least 10 images, positive epochs and batch size,
/// validationFraction in (0, 0.5].
void trainEvaluator(StrokeEvaluator& evaluator, const std::vector<GrayImage>& images,
                    const TrainingOptions& options, const TrainingCallbacks& callbacks = {});

}  // namespace calligraphy
