// SPDX-License-Identifier: Apache-2.0
// libFuzzer harness: the evaluator model file (evaluation/model_file.h decodeEvaluator).
#include "evaluation/model_file.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace calligraphy;
    const auto bytes = fuzz::bytesOf(data, size);
    fuzz::refusingOnlyWithInputError([&] { (void)decodeEvaluator(bytes, "fuzz.cae"); });
    fuzz::refusingOnlyWithInputError([&] {
        StrokeEvaluator evaluator = decodeEvaluator(fuzz::resealed(bytes), "fuzz.cae");
        (void)evaluator.score({GrayImage(28, 28)});
    });
    return 0;
}
