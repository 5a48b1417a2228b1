// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <vector>

#include "nn/layer.h"

namespace calligraphy::nn {

/// Layers applied in order. forward() keeps every activation so that backward() can run the
/// chain rule back through them; gradients accumulate until zeroGradients().
class Sequential {
  public:
    void add(LayerPtr layer);

    /// Runs the batch through every layer; the result stays valid until the next forward().
    const Tensor& forward(const Tensor& input);
    /// The output alone, for inference: no activations are kept (no backward() may follow),
    /// an activation after a layer is applied by that layer as it stores its output
    /// (Layer::inferActivated), and other elementwise layers run in place. At fp32 the same values
    /// as forward(); at bf16 the matrix products round their operands to bf16 (nn/precision.h).
    /// Valid until the next infer().
    const Tensor& infer(const Tensor& input, Precision precision = Precision::Fp32);
    /// Back-propagates dL/d(output of the last forward()) and accumulates parameter gradients.
    /// Returns dL/d(input).
    const Tensor& backward(const Tensor& gradOutput);
    void zeroGradients();

    std::vector<Parameter> parameters();
    std::size_t parameterCount();
    /// One describe() line per layer: the architecture, as model files record it.
    std::vector<std::string> architecture() const;
    /// Checks that the layers chain for this input; throws std::invalid_argument otherwise.
    Shape outputShape(const Shape& input) const;

    std::size_t size() const { return layers_.size(); }
    Layer& layer(std::size_t i) { return *layers_[i]; }
    /// Activation i of the last forward(): 0 is the input, i + 1 the output of layer i.
    const Tensor& activation(std::size_t i) const { return activations_[i]; }

  private:
    std::vector<LayerPtr> layers_;
    std::vector<Tensor> activations_;
    Tensor gradient_, gradientScratch_;
    std::vector<Tensor> inference_;
};

}  // namespace calligraphy::nn
