// SPDX-License-Identifier: Apache-2.0
// The inputs fuzz_dataset_file once crashed on (tests/fuzz/regressions/dataset_file/), read as
// the harness reads them — as they are and with the envelope's size and CRC made right — must
// now be refused with an InputError or read. Under the ASan + UBSan preset this also catches
// the undefined behaviour (a signed overflow) one of them caused.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "strokes/dataset_file.h"
#include "support/test_files.h"

using namespace calligraphy;
namespace fs = std::filesystem;

TEST(DatasetFuzzRegressions, EachIsRefusedCleanly) {
    const fs::path folder =
        fs::path(CALLIGRAPHY_SOURCE_DIR) / "tests/fuzz/regressions/dataset_file";
    int count = 0;
    for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
        std::vector<std::uint8_t> bytes = readFileBytes(entry.path());
        for (int resealed = 0; resealed < 2; ++resealed) {
            if (resealed == 1 && bytes.size() >= 20) {
                const auto size = static_cast<std::uint32_t>(bytes.size() - 20);
                for (int i = 0; i < 4; ++i) {
                    bytes[12 + static_cast<std::size_t>(i)] =
                        static_cast<std::uint8_t>(size >> (8 * i));
                }
                calligraphy::testing::resealChecksum(bytes);
            }
            try {
                (void)decodeDataset(bytes, entry.path().filename().string());
            } catch (const InputError&) {
            }
        }
        ++count;
    }
    EXPECT_GE(count, 2);
}
