// SPDX-License-Identifier: Apache-2.0
// libFuzzer harness: the run configuration (pipeline/run_config.h parseRunConfig). A config
// that is accepted must print (runConfigJson) to a config that reads back the same.
#include <cstdlib>

#include "fuzz_support.h"
#include "pipeline/run_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace calligraphy;
    fuzz::refusingOnlyWithInputError([&] {
        const RunConfig config = parseRunConfig(fuzz::textOf(data, size), "fuzz.json", "/fuzz");
        const RunConfig again = fuzz::mustAccept(
            [&] { return parseRunConfig(runConfigJson(config), "printed", "/fuzz"); });
        if (!firstConfigDifference(config, again).empty()) {
            std::abort();
        }
    });
    return 0;
}
