// SPDX-License-Identifier: Apache-2.0
#include "learning/median_table.h"

#include <cmath>
#include <stdexcept>

namespace calligraphy {

namespace {

constexpr std::size_t kVector = 8;  // doubles per AVX-512 vector
constexpr auto kPoints = static_cast<std::size_t>(kShapePoints);

// Adds, for every median m, the distance from shape point i to median point i to forward[m]
// and to median point kShapePoints − 1 − i to backward[m], for i = 0, 1, … in turn: the order
// of a median-at-a-time sum. Cloned for AVX-512; this file is built without errno (std::sqrt
// is one instruction) and without contraction into fused multiply-adds, so every clone rounds
// every operation as the scalar code does.
__attribute__((target_clones("avx512f", "default"))) void sumDistances(
    const double* x, const double* y, std::size_t stride, const double* shapeX,
    const double* shapeY, double* forward, double* backward) {
    for (int i = 0; i < kShapePoints; ++i) {
        const double px = shapeX[i], py = shapeY[i];
        const std::size_t same = static_cast<std::size_t>(i) * stride;
        const std::size_t mirrored = static_cast<std::size_t>(kShapePoints - 1 - i) * stride;
        for (std::size_t m = 0; m < stride; ++m) {
            const double dx = px - x[same + m], dy = py - y[same + m];
            forward[m] += std::sqrt(dx * dx + dy * dy);
            const double ex = px - x[mirrored + m], ey = py - y[mirrored + m];
            backward[m] += std::sqrt(ex * ex + ey * ey);
        }
    }
}

}  // namespace

MedianTable::MedianTable(const std::vector<PathShape>& medians)
    : count_(medians.size()), stride_((medians.size() + kVector - 1) / kVector * kVector) {
    x_.assign(stride_ * kPoints, 0.0);
    y_.assign(stride_ * kPoints, 0.0);
    for (std::size_t m = 0; m < count_; ++m) {
        if (medians[m].x.size() != kPoints || medians[m].y.size() != kPoints) {
            throw std::invalid_argument("MedianTable: a median shape without kShapePoints points");
        }
        for (std::size_t i = 0; i < kPoints; ++i) {
            x_[i * stride_ + m] = medians[m].x[i];
            y_[i * stride_ + m] = medians[m].y[i];
        }
    }
}

double MedianTable::directionAgreement(const PathShape& shape) const {
    if (count_ == 0) {
        return 1.0;
    }
    if (shape.x.size() != kPoints || shape.y.size() != kPoints) {
        throw std::invalid_argument("directionAgreement: a shape without kShapePoints points");
    }
    std::vector<double> forward(stride_, 0.0), backward(stride_, 0.0);
    sumDistances(x_.data(), y_.data(), stride_, shape.x.data(), shape.y.data(), forward.data(),
                 backward.data());
    int forwards = 0;
    for (std::size_t m = 0; m < count_; ++m) {
        forwards += forward[m] <= backward[m] ? 1 : 0;
    }
    return static_cast<double>(forwards) / static_cast<double>(count_);
}

}  // namespace calligraphy
