// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <vector>

#include "core/byte_stream.h"
#include "core/errors.h"
#include "support/test_files.h"

using namespace calligraphy;
using calligraphy::testing::contains;
using calligraphy::testing::errorMessage;

TEST(ByteStream, StringsRoundTrip) {
    ByteWriter out;
    out.string("横折钩");
    out.string("");
    const std::vector<std::uint8_t> bytes = out.take();
    ByteReader in(bytes.data(), bytes.size(), "s");
    EXPECT_EQ(in.string(), "横折钩");
    EXPECT_EQ(in.string(), "");
    EXPECT_EQ(in.remaining(), 0u);
}

// Found by fuzz_dataset_file (tests/fuzz/regressions/dataset_file/string-length-past-end): a
// length that fits the bytes left only when its own varint is counted was read past the end.
TEST(ByteStream, AStringLongerThanWhatIsLeftIsTruncation) {
    const std::vector<std::uint8_t> bytes = {0x02, 'a'};  // says 2 bytes, 1 follows
    ByteReader in(bytes.data(), bytes.size(), "file.bin");
    const std::string message = errorMessage<InputError>([&] { in.string(); });
    EXPECT_TRUE(contains(message, "file.bin: has a string of 2 bytes where 1 are left")) << message;
    const std::vector<std::uint8_t> longer = {0xC8, 0x01, 'a', 'b'};  // 200 in two bytes
    ByteReader again(longer.data(), longer.size(), "f");
    EXPECT_THROW(again.string(), InputError);
}
