// SPDX-License-Identifier: Apache-2.0
// libFuzzer harness: the learning checkpoint (learning/learn_checkpoint.h). What decodes must
// encode to bytes that decode again to the same state (the validation accepts everything the
// writer writes; not byte-equality with the input, whose varints need not be minimal).
#include <cstdlib>

#include "fuzz_support.h"
#include "learning/learn_checkpoint.h"
#include "learning/learned_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace calligraphy;
    fuzz::refusingOnlyWithInputError(
        [&] { (void)decodeCheckpoint(fuzz::bytesOf(data, size), "fuzz.checkpoint"); });
    fuzz::refusingOnlyWithInputError([&] {
        const std::vector<std::uint8_t> bytes = fuzz::resealed(fuzz::bytesOf(data, size));
        const LearnState state = decodeCheckpoint(bytes, "fuzz.checkpoint");
        const std::vector<std::uint8_t> written = encodeCheckpoint(state);
        if (fuzz::mustAccept([&] { return encodeCheckpoint(decodeCheckpoint(written, "w")); }) !=
            written) {
            std::abort();
        }
        (void)trajectoryModelJson(state);
    });
    return 0;
}
