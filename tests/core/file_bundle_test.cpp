// SPDX-License-Identifier: Apache-2.0
// FileBundle: the files calligraphy-mpi's ranks send each other. What a rank sends must arrive
// byte for byte, and bytes that are not a bundle, or a path that would climb out of the run
// folder, must be refused before anything is written.

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "core/errors.h"
#include "core/file_bundle.h"
#include "support/test_files.h"

namespace fs = std::filesystem;
using calligraphy::BundledFile;
using calligraphy::FileBundle;
using calligraphy::InputError;

namespace {

std::string contents(const fs::path& file) {
    std::ifstream stream(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
}

FileBundle sample() {
    std::string binary(300, '\0');
    for (std::size_t i = 0; i < binary.size(); ++i) {
        binary[i] = static_cast<char>(i * 7);
    }
    return {{"run/heng/checkpoint", binary},
            {"run/heng/gallery/000.png", "png"},
            {"run/heng/quality.json", "{}"},
            {"cache/empty.txt", ""}};
}

}  // namespace

TEST(FileBundle, AFolderTravelsByteForByte) {
    const fs::path from = calligraphy::testing::freshFolder("bundle-from");
    const fs::path to = calligraphy::testing::freshFolder("bundle-to");
    calligraphy::writeBundle(sample(), from);
    const FileBundle read = calligraphy::bundleFolder(from, "run");
    ASSERT_EQ(read.size(), 3u);  // run/ only, in path order
    EXPECT_EQ(read[0].path, "run/heng/checkpoint");
    EXPECT_EQ(read[2].path, "run/heng/quality.json");
    const std::vector<std::uint8_t> bytes = calligraphy::encodeFileBundle(read);
    const FileBundle arrived = calligraphy::decodeFileBundle(bytes.data(), bytes.size(), "test");
    calligraphy::writeBundle(arrived, to, "quality.json");
    for (const BundledFile& file : sample()) {
        if (file.path.rfind("run/", 0) == 0) {
            EXPECT_EQ(contents(to / file.path), file.bytes) << file.path;
        }
    }
    EXPECT_TRUE(calligraphy::bundleFolder(from, "absent").empty());
}

TEST(FileBundle, APathOutsideTheFolderIsRefusedAndNothingIsWritten) {
    const fs::path to = calligraphy::testing::freshFolder("bundle-hostile");
    for (const std::string path :
         {"../escape", "/etc/passwd", "run/../../x", "run//x", "./x", ""}) {
        EXPECT_FALSE(calligraphy::isSafeBundlePath(path)) << path;
        const FileBundle hostile{{"run/fine", "a"}, {path, "b"}};
        EXPECT_THROW(calligraphy::writeBundle(hostile, to), InputError) << path;
    }
    EXPECT_FALSE(fs::exists(to / "run" / "fine"));  // checked before the first write
    EXPECT_TRUE(calligraphy::isSafeBundlePath("run/heng/gallery/000.png"));
}

TEST(FileBundle, BytesThatAreNotABundleAreRefusedNamingTheSource) {
    const std::vector<std::uint8_t> good = calligraphy::encodeFileBundle(sample());
    const auto refuses = [](std::vector<std::uint8_t> bytes, const std::string& what) {
        try {
            calligraphy::decodeFileBundle(bytes.data(), bytes.size(), "rank 2's result");
            ADD_FAILURE() << "accepted: " << what;
        } catch (const InputError& error) {
            EXPECT_NE(std::string(error.what()).find("rank 2's result"), std::string::npos)
                << error.what();
        }
    };
    for (std::size_t cut = 0; cut < good.size(); cut += 37) {
        refuses({good.begin(), good.begin() + static_cast<std::ptrdiff_t>(cut)}, "truncated");
    }
    std::vector<std::uint8_t> trailing = good;
    trailing.push_back(0);
    refuses(trailing, "a trailing byte");
    std::vector<std::uint8_t> magic = good;
    magic[0] ^= 0xff;
    refuses(magic, "a bad magic number");
    const std::vector<std::uint8_t> unsafe = calligraphy::encodeFileBundle({{"../outside", "x"}});
    refuses(unsafe, "an unsafe path");
}
