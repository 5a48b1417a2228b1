// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "nn/sequential.h"

namespace calligraphy {

/// The convolutional auto-encoder of the paper's Table 1 (§3.2.1), as we read it.
///
/// Table 1 as printed cannot be built: a 4×4 kernel with stride 2 and padding 1 takes 7×7 to
/// 3×3, not 4×4, and three fully connected layers (1024, 512, 1024) cannot feed a 128×4×4
/// decoder. Our reading: the third convolution pads by 2 (7 → 4), a fourth
/// dense layer of 2048 = 128·4·4 units is reshaped for the decoder, and the first transposed
/// convolution uses a 3×3 kernel (4 → 7):
///
///   input                                   1×28×28
///   conv 32, 4×4, stride 2, pad 1, ReLU     32×14×14
///   conv 64, 4×4, stride 2, pad 1, ReLU     64×7×7
///   conv 128, 4×4, stride 2, pad 2, ReLU    128×4×4
///   dense 1024, ReLU                        1024
///   dense 512, ReLU  (the latent code)      512
///   dense 1024, ReLU                        1024
///   dense 2048, ReLU, reshaped              128×4×4
///   transposed conv 64, 3×3, s2, p1, ReLU   64×7×7
///   transposed conv 32, 4×4, s2, p1, ReLU   32×14×14
///   transposed conv 1, 4×4, s2, p1, sigmoid 1×28×28
///
/// 5,519,169 parameters; 11.9 M multiply-adds per image forward. The sigmoid output matches
/// the [0, 1] images. Weights: He normal before each ReLU, Xavier uniform before the sigmoid
/// (initializeAutoEncoder).
class AutoEncoder {
  public:
    static constexpr int kImageSize = 28;
    static constexpr std::size_t kParameterCount = 5519169;

    AutoEncoder();

    /// Seeded initialisation: the same seed gives the same weights.
    void initialize(std::uint64_t seed);

    /// Sets the output layer's bias to logit(meanPixel), so the untrained network already
    /// outputs the data's mean intensity instead of 0.5 everywhere. Precondition: meanPixel in
    /// (0, 1). Why: starting from 0.5 grey, the first Adam steps push the whole image towards
    /// black so hard that the decoder's ReLUs die and the output stays constant; that happened
    /// for about half of the seeds we tried, and for none with this prior.
    void setOutputPrior(double meanPixel);

    /// Reconstructs a batch {n, 1, 28, 28} at `precision` (training's validation: fp32; scoring:
    /// nn::scoringPrecision()); the result stays valid until the next call.
    const nn::Tensor& reconstruct(const nn::Tensor& images,
                                  nn::Precision precision = nn::Precision::Fp32);

    nn::Sequential& network() { return network_; }
    std::vector<std::string> architecture() const { return network_.architecture(); }

  private:
    nn::Sequential network_;
};

}  // namespace calligraphy
