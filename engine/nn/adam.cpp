// SPDX-License-Identifier: Apache-2.0
#include "nn/adam.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace calligraphy::nn {

Adam::Adam(std::vector<Parameter> parameters, const AdamOptions& options)
    : parameters_(std::move(parameters)), options_(options) {
    if (!(options.learningRate > 0)) {
        throw std::invalid_argument("Adam: learning rate must be positive, not " +
                                    std::to_string(options.learningRate));
    }
    if (!(options.beta1 >= 0 && options.beta1 < 1) || !(options.beta2 >= 0 && options.beta2 < 1)) {
        throw std::invalid_argument("Adam: beta1 and beta2 must be in [0, 1)");
    }
    if (!(options.epsilon > 0)) {
        throw std::invalid_argument("Adam: epsilon must be positive");
    }
    for (const Parameter& parameter : parameters_) {
        m_.emplace_back(parameter.value->size(), 0.0f);
        v_.emplace_back(parameter.value->size(), 0.0f);
    }
}

void Adam::step() {
    ++t_;
    const double correction1 =
        1.0 - std::pow(static_cast<double>(options_.beta1), static_cast<double>(t_));
    const double correction2 =
        1.0 - std::pow(static_cast<double>(options_.beta2), static_cast<double>(t_));
    // Folding both corrections into the step size is Kingma & Ba's "more efficient order".
    const float stepSize =
        static_cast<float>(options_.learningRate * std::sqrt(correction2) / correction1);
    const float epsilonHat = static_cast<float>(options_.epsilon * std::sqrt(correction2));
    const float b1 = options_.beta1, b2 = options_.beta2;
    for (std::size_t p = 0; p < parameters_.size(); ++p) {
        float* theta = parameters_[p].value->data();
        const float* g = parameters_[p].gradient->data();
        float* m = m_[p].data();
        float* v = v_[p].data();
        for (std::size_t i = 0, n = parameters_[p].value->size(); i < n; ++i) {
            m[i] = b1 * m[i] + (1 - b1) * g[i];
            v[i] = b2 * v[i] + (1 - b2) * g[i] * g[i];
            theta[i] -= stepSize * m[i] / (std::sqrt(v[i]) + epsilonHat);
        }
    }
}

}  // namespace calligraphy::nn
