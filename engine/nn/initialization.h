// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "core/random.h"
#include "nn/layer.h"

namespace calligraphy::nn {

/// He (Kaiming) normal initialisation, N(0, 2/fanIn), for weights feeding a ReLU
/// (He et al. 2015); biases zero.
void initializeHe(Parameter& weight, double fanIn, Random& random);

/// Xavier (Glorot) uniform, U(±√(6/(fanIn + fanOut))), for the weights feeding the output
/// sigmoid (Glorot & Bengio 2010); biases zero.
void initializeXavier(Parameter& weight, double fanIn, double fanOut, Random& random);

}  // namespace calligraphy::nn
