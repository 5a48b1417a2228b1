// SPDX-License-Identifier: Apache-2.0
#include "nn/loss.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace calligraphy::nn {

double mseLoss(const Tensor& prediction, const Tensor& target, Tensor* gradient) {
    if (prediction.shape() != target.shape() || prediction.shape().n <= 0) {
        throw std::invalid_argument("mseLoss: prediction " + prediction.shape().str() +
                                    " and target " + target.shape().str() + " differ");
    }
    const double batch = prediction.shape().n;
    if (gradient != nullptr) {
        gradient->resize(prediction.shape());
    }
    double sum = 0;
    for (std::size_t i = 0; i < prediction.size(); ++i) {
        const double difference = static_cast<double>(prediction[i]) - target[i];
        sum += difference * difference;
        if (gradient != nullptr) {
            (*gradient)[i] = static_cast<float>(difference / batch);
        }
    }
    return sum / (2.0 * batch);
}

void softmax(const float* logits, int count, double* probabilities) {
    const double largest = *std::max_element(logits, logits + count);
    double sum = 0;
    for (int k = 0; k < count; ++k) {
        probabilities[k] = std::exp(static_cast<double>(logits[k]) - largest);
        sum += probabilities[k];
    }
    for (int k = 0; k < count; ++k) {
        probabilities[k] /= sum;
    }
}

double softmaxCrossEntropyLoss(const Tensor& logits, const std::vector<int>& labels,
                               Tensor* gradient) {
    const Shape& shape = logits.shape();
    if (shape.n <= 0 || labels.size() != static_cast<std::size_t>(shape.n)) {
        throw std::invalid_argument("softmaxCrossEntropyLoss: " + std::to_string(labels.size()) +
                                    " labels for logits " + shape.str());
    }
    const int classes = static_cast<int>(shape.itemSize());
    if (gradient != nullptr) {
        gradient->resize(shape);
    }
    std::vector<double> probabilities(static_cast<std::size_t>(classes));
    double sum = 0;
    for (int i = 0; i < shape.n; ++i) {
        const int label = labels[static_cast<std::size_t>(i)];
        if (label < 0 || label >= classes) {
            throw std::invalid_argument("softmaxCrossEntropyLoss: label " + std::to_string(label) +
                                        " outside 0…" + std::to_string(classes - 1));
        }
        softmax(logits.item(i), classes, probabilities.data());
        sum -= std::log(std::max(probabilities[static_cast<std::size_t>(label)], 1e-300));
        if (gradient != nullptr) {
            float* g = gradient->item(i);
            for (int k = 0; k < classes; ++k) {
                const double target = k == label ? 1.0 : 0.0;
                g[k] = static_cast<float>((probabilities[static_cast<std::size_t>(k)] - target) /
                                          shape.n);
            }
        }
    }
    return sum / shape.n;
}

}  // namespace calligraphy::nn
