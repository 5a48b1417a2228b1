// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>

namespace calligraphy {

/// α of Eq. 10: keeps the denominator positive for an all-black image or reconstruction.
inline constexpr double kScoreAlpha = 1e-6;

/// The paper's Eq. 10, the cosine similarity between an image x and its reconstruction x̂:
///   Score = x·x̂ / (‖x‖ · ‖x̂‖ + α).
/// As printed, Eq. 10 divides by √(Σxᵢ)·√(Σx̂ᵢ + α): the squares are missing (without them it
/// is not a cosine and is not bounded by 1), and α sits inside one root. We read it as the
/// cosine similarity the text names, with α added to the product of the norms. For images in
/// [0, 1] the score is in [0, 1].
double strokeScore(const float* image, const float* reconstruction, std::size_t size,
                   double alpha = kScoreAlpha);

}  // namespace calligraphy
