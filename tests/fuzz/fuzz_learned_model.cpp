// SPDX-License-Identifier: Apache-2.0
// libFuzzer harness: a run's model.json (learning/learned_model.h parseLearnedModelJson).
#include "fuzz_support.h"
#include "learning/learned_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace calligraphy;
    fuzz::refusingOnlyWithInputError([&] {
        const LearnedModel learned = parseLearnedModelJson(fuzz::textOf(data, size), "fuzz");
        (void)meanTrajectory(learned);
    });
    return 0;
}
