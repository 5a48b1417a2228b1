// SPDX-License-Identifier: Apache-2.0
// libFuzzer harness: a project's practice.json (learning/practice_log.h parsePracticeLogJson,
// what the studio's Open Project reads). A log that is accepted must print to one that reads
// back with the same sessions and attempts, and export to CSV.
#include <cstdlib>

#include "fuzz_support.h"
#include "learning/practice_log.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace calligraphy;
    fuzz::refusingOnlyWithInputError([&] {
        const std::vector<PracticeSession> log =
            parsePracticeLogJson(fuzz::textOf(data, size), "practice.json");
        const std::vector<PracticeSession> again =
            fuzz::mustAccept([&] { return parsePracticeLogJson(practiceLogJson(log), "printed"); });
        if (again.size() != log.size()) {
            std::abort();
        }
        for (std::size_t i = 0; i < log.size(); ++i) {
            if (again[i].student != log[i].student ||
                again[i].attempts.size() != log[i].attempts.size()) {
                std::abort();
            }
        }
        practiceCsv(log);
    });
    return 0;
}
