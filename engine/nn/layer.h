// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "nn/activation.h"
#include "nn/precision.h"
#include "nn/tensor.h"

namespace calligraphy::nn {

/// A trainable array of a layer (weights or biases) with its gradient, same size.
struct Parameter {
    std::string name;  ///< "weight" / "bias"
    Shape shape;       ///< for files and reports (a 4-D weight, or {1, n, 1, 1})
    std::vector<float>* value;
    std::vector<float>* gradient;
};

/// One layer of a network over batches in NCHW order (tiny-dnn's contract).
///
/// forward(input, output): output gets outputShape(input.shape()).
/// backward(input, output, gradOutput, gradInput): given the forward pass's input and output
/// and dL/d(output), ADDS dL/d(parameters) to the parameters' gradients and WRITES
/// dL/d(input) to gradInput (resized to the input's shape).
/// Layers keep scratch buffers between calls to avoid reallocation, so one layer object must
/// not run two passes at once; the pass itself may use several threads.
class Layer {
  public:
    virtual ~Layer() = default;

    /// Architecture line, e.g. "conv2d 1->32 k4 s2 p1" (model files compare these).
    virtual std::string describe() const = 0;
    /// Throws std::invalid_argument naming the layer when the input shape does not fit.
    virtual Shape outputShape(const Shape& input) const = 0;
    virtual void forward(const Tensor& input, Tensor& output) = 0;
    /// forward() for inference at `precision`. This default (and every layer at fp32) is
    /// forward(); the layers with matrix products override it to run them in bf16.
    virtual void infer(const Tensor& input, Tensor& output, Precision precision) {
        (void)precision;
        forward(input, output);
    }
    /// infer() followed by `activation` over the output. This default runs the two one after
    /// the other; the layers with matrix products override it to apply the activation as they
    /// store their results (the same values, one pass over memory fewer).
    virtual void inferActivated(const Tensor& input, Tensor& output, Precision precision,
                                Activation activation) {
        infer(input, output, precision);
        activateInParallel(activation, output.data(), output.data(), output.size());
    }
    /// The activation this layer is, where it is one: Sequential::infer then hands it to the
    /// layer before (inferActivated) instead of running it.
    virtual Activation activation() const { return Activation::None; }
    virtual void backward(const Tensor& input, const Tensor& output, const Tensor& gradOutput,
                          Tensor& gradInput) = 0;
    virtual std::vector<Parameter> parameters() { return {}; }

    /// True for the elementwise layers (and reshapes), which can write their forward result
    /// over their input: inference (Sequential::infer) then keeps no copy and moves half the
    /// memory. forwardInPlace is forward() with `data` as both input and output; this default
    /// is correct for any layer, the in-place ones override it.
    virtual bool worksInPlace() const { return false; }
    virtual void forwardInPlace(Tensor& data) {
        Tensor output;
        forward(data, output);
        data = std::move(output);
    }
};

using LayerPtr = std::unique_ptr<Layer>;

}  // namespace calligraphy::nn
