// SPDX-License-Identifier: Apache-2.0
#include "nn/initialization.h"

#include <cmath>

namespace calligraphy::nn {

void initializeHe(Parameter& weight, double fanIn, Random& random) {
    const double deviation = std::sqrt(2.0 / fanIn);
    for (float& value : *weight.value) {
        value = static_cast<float>(deviation * random.normal());
    }
}

void initializeXavier(Parameter& weight, double fanIn, double fanOut, Random& random) {
    const double limit = std::sqrt(6.0 / (fanIn + fanOut));
    for (float& value : *weight.value) {
        value = static_cast<float>(random.uniform(-limit, limit));
    }
}

}  // namespace calligraphy::nn
