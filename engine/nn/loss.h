// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <vector>

#include "nn/tensor.h"

namespace calligraphy::nn {

/// The paper's Eq. 3, with N the number of images in the batch and x_i, y_i whole images:
/// error = 1/(2N) Σ_i ‖x_i − y_i‖². Writes d(error)/d(prediction) = (y − x)/N to `gradient`
/// when it is given. Throws std::invalid_argument when the shapes differ.
double mseLoss(const Tensor& prediction, const Tensor& target, Tensor* gradient = nullptr);

/// Softmax cross-entropy of a batch of logits {n, K, 1, 1} against class labels (0 ≤ label < K):
/// error = −1/N Σ_i log softmax(z_i)[label_i], computed with the max subtracted so no exp
/// overflows. Writes d(error)/dz = (softmax(z) − onehot(label))/N to `gradient` when it is
/// given. Throws std::invalid_argument for a label count other than n or a label out of range.
double softmaxCrossEntropyLoss(const Tensor& logits, const std::vector<int>& labels,
                               Tensor* gradient = nullptr);

/// softmax(z) of one row of K logits, into `probabilities` (K values summing to 1).
void softmax(const float* logits, int count, double* probabilities);

}  // namespace calligraphy::nn
