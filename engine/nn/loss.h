#pragma once

#include "nn/tensor.h"

namespace calligraphy::nn {

/// The paper's Eq. 3, with N the number of images in the batch and x_i, y_i whole images:
/// error = 1/(2N) Σ_i ‖x_i − y_i‖². Writes d(error)/d(prediction) = (y − x)/N to `gradient`
/// when it is given. Throws std::invalid_argument when the shapes differ.
double mseLoss(const Tensor& prediction, const Tensor& target, Tensor* gradient = nullptr);

}  // namespace calligraphy::nn
