// SPDX-License-Identifier: Apache-2.0
#include "evaluation/autoencoder.h"

#include <algorithm>
#include <cmath>

#include "core/random.h"
#include "nn/activations.h"
#include "nn/conv2d.h"
#include "nn/conv_transpose2d.h"
#include "nn/dense.h"
#include "nn/initialization.h"

namespace calligraphy {

using namespace nn;

AutoEncoder::AutoEncoder() {
    network_.add(std::make_unique<Conv2d>(1, 32, 4, 2, 1));
    network_.add(std::make_unique<ReLU>());
    network_.add(std::make_unique<Conv2d>(32, 64, 4, 2, 1));
    network_.add(std::make_unique<ReLU>());
    network_.add(std::make_unique<Conv2d>(64, 128, 4, 2, 2));
    network_.add(std::make_unique<ReLU>());
    network_.add(std::make_unique<Dense>(2048, 1024));
    network_.add(std::make_unique<ReLU>());
    network_.add(std::make_unique<Dense>(1024, 512));
    network_.add(std::make_unique<ReLU>());
    network_.add(std::make_unique<Dense>(512, 1024));
    network_.add(std::make_unique<ReLU>());
    network_.add(std::make_unique<Dense>(1024, 2048));
    network_.add(std::make_unique<ReLU>());
    network_.add(std::make_unique<Reshape>(128, 4, 4));
    network_.add(std::make_unique<ConvTranspose2d>(128, 64, 3, 2, 1));
    network_.add(std::make_unique<ReLU>());
    network_.add(std::make_unique<ConvTranspose2d>(64, 32, 4, 2, 1));
    network_.add(std::make_unique<ReLU>());
    network_.add(std::make_unique<ConvTranspose2d>(32, 1, 4, 2, 1));
    network_.add(std::make_unique<Sigmoid>());
}

void AutoEncoder::initialize(std::uint64_t seed) {
    Random random(seed);
    // Fan-in per weight tensor, in network order. A transposed convolution with stride s sums
    // about Cin·K²/s² inputs into each output pixel; that is its effective fan-in.
    struct Fan {
        double in, out;
        bool beforeSigmoid;
    };
    const std::vector<Fan> fans{
        {1 * 16, 32 * 16 / 4.0, false},
        {32 * 16, 64 * 16 / 4.0, false},
        {64 * 16, 128 * 16 / 4.0, false},
        {2048, 1024, false},
        {1024, 512, false},
        {512, 1024, false},
        {1024, 2048, false},
        {128 * 9 / 4.0, 64 * 9, false},
        {64 * 16 / 4.0, 32 * 16, false},
        {32 * 16 / 4.0, 1 * 16, true},
    };
    std::size_t next = 0;
    for (Parameter& parameter : network_.parameters()) {
        if (parameter.name == "bias") {
            std::fill(parameter.value->begin(), parameter.value->end(), 0.0f);
            continue;
        }
        const Fan& fan = fans.at(next++);
        if (fan.beforeSigmoid) {
            initializeXavier(parameter, fan.in, fan.out, random);
        } else {
            initializeHe(parameter, fan.in, random);
        }
    }
    network_.zeroGradients();
}

void AutoEncoder::setOutputPrior(double meanPixel) {
    const double p = std::clamp(meanPixel, 1e-4, 1 - 1e-4);
    std::vector<Parameter> parameters = network_.parameters();
    std::vector<float>& outputBias = *parameters.back().value;  // the last transposed convolution's
    std::fill(outputBias.begin(), outputBias.end(), static_cast<float>(std::log(p / (1 - p))));
}

const Tensor& AutoEncoder::reconstruct(const Tensor& images, Precision precision) {
    return network_.infer(images, precision);  // no backward follows: no activations kept
}

}  // namespace calligraphy
