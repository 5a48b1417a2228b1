// SPDX-License-Identifier: Apache-2.0
// libFuzzer harness: the brush profile `write --brush` reads (calibration/brush_profile_file.h).
#include "calibration/brush_profile_file.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace calligraphy;
    fuzz::refusingOnlyWithInputError([&] {
        const BrushProfile profile = parseBrushProfileJson(fuzz::textOf(data, size), "fuzz");
        (void)brushFromProfile(profile);
    });
    return 0;
}
