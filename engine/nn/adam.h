// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <vector>

#include "nn/layer.h"

namespace calligraphy::nn {

/// Adam (Kingma & Ba 2015, "Adam: A method for stochastic optimization", Algorithm 1), the
/// optimiser the paper's §3.2.1 names, with bias-corrected moment estimates:
///   m ← β1·m + (1 − β1)·g,  v ← β2·v + (1 − β2)·g²,
///   θ ← θ − α · m̂ / (√v̂ + ε),  m̂ = m/(1 − β1^t),  v̂ = v/(1 − β2^t).
struct AdamOptions {
    float learningRate = 1e-3f;
    float beta1 = 0.9f;
    float beta2 = 0.999f;
    float epsilon = 1e-8f;
};

class Adam {
  public:
    /// Precondition: learning rate > 0, β1, β2 in [0, 1), ε > 0 (std::invalid_argument naming
    /// the value otherwise). The parameters must outlive the optimiser.
    Adam(std::vector<Parameter> parameters, const AdamOptions& options = {});

    /// One update from the parameters' current gradients (which the caller then zeroes).
    void step();
    long steps() const { return t_; }

  private:
    std::vector<Parameter> parameters_;
    AdamOptions options_;
    std::vector<std::vector<float>> m_, v_;
    long t_ = 0;
};

}  // namespace calligraphy::nn
