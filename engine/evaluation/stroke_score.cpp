// SPDX-License-Identifier: Apache-2.0
#include "evaluation/stroke_score.h"

#include <cmath>

namespace calligraphy {

double strokeScore(const float* image, const float* reconstruction, std::size_t size,
                   double alpha) {
    double dot = 0, imageNorm = 0, reconstructionNorm = 0;
    for (std::size_t i = 0; i < size; ++i) {
        dot += static_cast<double>(image[i]) * reconstruction[i];
        imageNorm += static_cast<double>(image[i]) * image[i];
        reconstructionNorm += static_cast<double>(reconstruction[i]) * reconstruction[i];
    }
    return dot / (std::sqrt(imageNorm) * std::sqrt(reconstructionNorm) + alpha);
}

}  // namespace calligraphy
