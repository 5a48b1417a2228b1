// SPDX-License-Identifier: Apache-2.0
// libFuzzer harness: the trajectory JSON `write --trajectory` reads
// (trajectory/trajectory_json.h), written back and read again.
#include "fuzz_support.h"
#include "trajectory/trajectory_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace calligraphy;
    fuzz::refusingOnlyWithInputError([&] {
        const StrokeTrajectory trajectory = parseTrajectoryJson(fuzz::textOf(data, size), "fuzz");
        fuzz::mustAccept(
            [&] { return parseTrajectoryJson(trajectoryToJson(trajectory), "printed"); });
    });
    return 0;
}
