// SPDX-License-Identifier: Apache-2.0
// libFuzzer harness: a user's image through the import path `score` and the studio use
// (strokes/image_import.h importStrokeImage: header checks, decoding, normalisation).
#include "fuzz_support.h"
#include "strokes/image_import.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace calligraphy;
    const auto path = fuzz::writeScratch(data, size, ".img");
    fuzz::refusingOnlyWithInputError([&] { (void)importStrokeImage(path); });
    return 0;
}
