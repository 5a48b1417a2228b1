// SPDX-License-Identifier: Apache-2.0
// The gate before any image decoder: which formats are read, the dimensions each header gives,
// and the refusals (a format the studio does not read, a header cut short, too many pixels),
// each an InputError naming the file. The DICOM case is the fuzzer's find: OpenCV handed it to
// GDCM, which aborted the process on a failed assertion.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/errors.h"
#include "io/image_file.h"
#include "io/image_format.h"
#include "io/image_header.h"

namespace fs = std::filesystem;
using namespace calligraphy;

namespace {

std::vector<std::uint8_t> bytes(const std::string& text) {
    return {text.begin(), text.end()};
}

std::string refusal(const std::string& text) {
    try {
        checkImageBeforeDecoding(bytes(text), "photo");
    } catch (const InputError& e) {
        return e.what();
    }
    return "(accepted)";
}

std::optional<ImageHeader> headerOf(const std::string& text) {
    const auto b = bytes(text);
    return readImageHeader(b.data(), b.size());
}

// A big-endian classic TIFF whose first directory holds ImageWidth and ImageLength as LONGs.
std::string bigEndianTiff(std::uint32_t width, std::uint32_t height) {
    const auto be16 = [](std::uint32_t v) {
        return std::string{static_cast<char>(v >> 8), static_cast<char>(v)};
    };
    const auto be32 = [&](std::uint32_t v) { return be16(v >> 16) + be16(v & 0xFFFF); };
    std::string tiff = std::string("MM\0*", 4) + be32(8) + be16(2);
    tiff += be16(256) + be16(4) + be32(1) + be32(width);
    tiff += be16(257) + be16(4) + be32(1) + be32(height);
    return tiff + be32(0);
}

// A little-endian BigTIFF with the two tags as LONG8.
std::string littleEndianBigTiff(std::uint64_t width, std::uint64_t height) {
    const auto le = [](std::uint64_t v, int n) {
        std::string s;
        for (int i = 0; i < n; ++i) {
            s += static_cast<char>(v >> (8 * i));
        }
        return s;
    };
    std::string tiff = std::string("II+\0", 4) + le(8, 2) + le(0, 2) + le(16, 8) + le(2, 8);
    tiff += le(256, 2) + le(16, 2) + le(1, 8) + le(width, 8);
    tiff += le(257, 2) + le(16, 2) + le(1, 8) + le(height, 8);
    return tiff + le(0, 8);
}

fs::path scratch(const std::string& name) {
    const fs::path folder =
        fs::temp_directory_path() / ("image-header-test-" + std::to_string(::getpid()));
    fs::create_directories(folder);
    return folder / name;
}

void write(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

}  // namespace

TEST(ImageFormat, IsToldByTheSignatureOpenCvDecodesBy) {
    const auto sniff = [](const std::string& text) {
        const auto b = bytes(text);
        return sniffImageFormat(b.data(), b.size());
    };
    EXPECT_EQ(sniff("\x89PNG\r\n\x1a\nrest"), ImageFormat::Png);
    EXPECT_EQ(sniff("\xFF\xD8\xFF\xE0"), ImageFormat::Jpeg);
    EXPECT_EQ(sniff("BM...."), ImageFormat::Bmp);
    EXPECT_EQ(sniff(std::string("II*\0", 4)), ImageFormat::Tiff);
    EXPECT_EQ(sniff(std::string("MM\0*", 4)), ImageFormat::Tiff);
    EXPECT_EQ(sniff(std::string("II+\0", 4)), ImageFormat::Tiff);
    EXPECT_EQ(sniff("P5\n4 4\n255\n"), ImageFormat::Pnm);
    EXPECT_EQ(sniff("P1 2 2"), ImageFormat::Pnm);
    // Formats OpenCV has decoders for and the studio does not read.
    EXPECT_EQ(sniff(std::string(128, '\0') + "DICM"), std::nullopt);  // DICOM (GDCM)
    EXPECT_EQ(sniff("\x76\x2f\x31\x01"), std::nullopt);               // OpenEXR
    EXPECT_EQ(sniff("#?RADIANCE\n"), std::nullopt);                   // Radiance HDR
    EXPECT_EQ(sniff("PF\n4 4\n-1\n"), std::nullopt);                  // PFM
    EXPECT_EQ(sniff("P7\nWIDTH 4\n"), std::nullopt);                  // PAM
    EXPECT_EQ(sniff("RIFF\0\0\0\0WEBPVP8 "), std::nullopt);           // WebP
    EXPECT_EQ(sniff("P5"), std::nullopt);                             // too short to say
    EXPECT_EQ(sniff(""), std::nullopt);
}

TEST(ImageHeader, ReadsTheDimensionsOfEveryFormatOpenCvWrites) {
    const cv::Mat picture(23, 37, CV_8UC1, cv::Scalar(200));
    for (const std::string extension : {".png", ".jpg", ".bmp", ".tiff", ".pgm", ".ppm", ".pbm"}) {
        std::vector<std::uint8_t> encoded;
        const cv::Mat colour(23, 37, CV_8UC3, cv::Scalar(200, 180, 160));  // PPM writes BGR only
        ASSERT_TRUE(cv::imencode(extension, extension == ".ppm" ? colour : picture, encoded))
            << extension;
        const auto header = readImageHeader(encoded.data(), encoded.size());
        ASSERT_TRUE(header) << extension;
        EXPECT_EQ(header->width, 37u) << extension;
        EXPECT_EQ(header->height, 23u) << extension;
        EXPECT_NO_THROW(checkImageBeforeDecoding(encoded, "picture" + extension)) << extension;
    }
}

TEST(ImageHeader, ReadsBigEndianTiffBigTiffAndCommentedPnm) {
    const auto tiff = headerOf(bigEndianTiff(640, 480));
    ASSERT_TRUE(tiff);
    EXPECT_EQ(tiff->width, 640u);
    EXPECT_EQ(tiff->height, 480u);
    const auto big = headerOf(littleEndianBigTiff(300, 200));
    ASSERT_TRUE(big);
    EXPECT_EQ(big->width, 300u);
    EXPECT_EQ(big->height, 200u);
    const auto pnm = headerOf("P6\n# scanned at 300 dpi\n  1200\t# width\n900\n255\n");
    ASSERT_TRUE(pnm);
    EXPECT_EQ(pnm->width, 1200u);
    EXPECT_EQ(pnm->height, 900u);
}

TEST(ImageHeader, RefusesWhatTheStudioDoesNotReadNamingTheFormats) {
    const std::string dicom = refusal(std::string(128, '\0') + "DICM");
    EXPECT_NE(dicom.find("photo: is not an image this studio reads"), std::string::npos) << dicom;
    EXPECT_NE(dicom.find("PNG, JPEG, BMP, TIFF or PNM"), std::string::npos) << dicom;
    EXPECT_NE(refusal("just some words").find("not an image"), std::string::npos);
}

TEST(ImageHeader, RefusesAHeaderWithoutDimensionsAsTruncated) {
    EXPECT_NE(refusal("P5\n640").find("truncated or corrupt PNM"), std::string::npos);
    EXPECT_NE(refusal("P5\n# only a comment\n").find("truncated or corrupt PNM"),
              std::string::npos);
    // The first directory past the end of the file; a directory without ImageLength.
    std::string pastTheEnd = bigEndianTiff(64, 64);
    pastTheEnd[7] = '\x7F';
    EXPECT_NE(refusal(pastTheEnd).find("truncated or corrupt TIFF"), std::string::npos);
    EXPECT_NE(refusal(bigEndianTiff(64, 64).substr(0, 22)).find("truncated or corrupt TIFF"),
              std::string::npos);
    EXPECT_NE(refusal("BM short").find("truncated or corrupt BMP"), std::string::npos);
}

TEST(ImageHeader, RefusesTooManyPixelsWithTheFiguresAndNoOverflow) {
    const std::string tiff = refusal(bigEndianTiff(100000, 100000));
    EXPECT_NE(tiff.find("TIFF of 100000×100000 = 10000 megapixels"), std::string::npos) << tiff;
    // 2⁶⁴ would wrap a 64-bit product to 0.
    const std::string big =
        refusal(littleEndianBigTiff(std::uint64_t{1} << 32, std::uint64_t{1} << 32));
    EXPECT_NE(big.find("megapixels, more than the 40"), std::string::npos) << big;
    const std::string pnm = refusal("P5 99999999999999999999999 99999999999999999999999 255\n");
    EXPECT_NE(pnm.find("megapixels, more than the 40"), std::string::npos) << pnm;
    EXPECT_NE(refusal("P5 0 10 255\n").find("holds no image"), std::string::npos);
}

TEST(ImageFile, ReadsEachFormatAsTheSameGreyImage) {
    cv::Mat picture(23, 37, CV_8UC1, cv::Scalar(255));
    cv::line(picture, {3, 3}, {30, 18}, cv::Scalar(0), 3);
    std::optional<GrayImage> first;
    for (const std::string extension : {".png", ".bmp", ".tiff", ".pgm"}) {
        const fs::path path = scratch("stroke" + extension);
        ASSERT_TRUE(cv::imwrite(path.string(), picture)) << extension;
        const GrayImage image = readGrayImageFile(path);
        ASSERT_EQ(image.width, 37) << extension;
        ASSERT_EQ(image.height, 23) << extension;
        if (!first) {
            first = image;
        } else {
            EXPECT_EQ(image.pixels, first->pixels) << extension;
        }
    }
}

TEST(ImageFile, RefusesADicomFileInsteadOfAborting) {
    // The calibration-photo fuzzer's input, reduced: a DICOM preamble whose data set stops at
    // once. GDCM asserted `is.good()` and aborted.
    const fs::path path = scratch("scan.dcm");
    write(path, std::string(128, '\0') + "DICM");
    try {
        (void)readGrayImageFile(path);
        FAIL() << "a DICOM file was read";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("scan.dcm: is not an image this studio reads"),
                  std::string::npos)
            << e.what();
    }
}
