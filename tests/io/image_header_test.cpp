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

#include <zlib.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/errors.h"
#include "io/image_file.h"
#include "io/image_format.h"
#include "io/image_header.h"
#include "support/test_files.h"

namespace fs = std::filesystem;
using namespace calligraphy;
using calligraphy::testing::contains;
using calligraphy::testing::errorMessage;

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

// ------------------------------------------------------------------------------------------
// What a hostile probe found: a 16-bit RGBA PNG under the pixel limit took 25 s and 2.5 GB; a
// valid 1 × 40,000,000 PNG was called damaged; a 134-byte TIFF claiming 40 megapixels had
// 630 MB allocated before it read as "no ink". Each is now refused from its header.

namespace {

std::string be32(std::uint32_t v) {
    return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
            static_cast<char>(v)};
}

// A PNG chunk with its CRC (over type and data), as libpng checks it.
std::string pngChunk(const std::string& type, const std::string& data) {
    const std::string covered = type + data;
    const auto crc = static_cast<std::uint32_t>(
        ::crc32(::crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(covered.data()),
                static_cast<uInt>(covered.size())));
    return be32(static_cast<std::uint32_t>(data.size())) + covered + be32(crc);
}

// A well-formed PNG claiming WIDTH×HEIGHT of `depth`-bit samples of colour type `colour`, with
// `idat` bytes of image data: what a small file says before a decoder allocates its image.
std::string pngClaiming(std::uint32_t width, std::uint32_t height, int depth, int colour,
                        std::size_t idat) {
    const std::string ihdr = be32(width) + be32(height) + static_cast<char>(depth) +
                             static_cast<char>(colour) + std::string(3, '\0');
    return "\x89PNG\r\n\x1a\n" + pngChunk("IHDR", ihdr) + pngChunk("IDAT", std::string(idat, 'x')) +
           pngChunk("IEND", "");
}

// A little-endian classic TIFF of one 8-bit grey strip: WIDTH×HEIGHT claimed, `strip` bytes
// of data (uncompressed, or LZW), as a 134-byte file can claim 40 megapixels.
std::string tiffClaiming(std::uint32_t width, std::uint32_t height, std::uint32_t strip,
                         int compression = 1, bool withStrips = true) {
    const auto le = [](std::uint64_t v, int n) {
        std::string s;
        for (int i = 0; i < n; ++i) {
            s += static_cast<char>(v >> (8 * i));
        }
        return s;
    };
    std::vector<std::pair<int, std::uint32_t>> tags{
        {256, width}, {257, height}, {258, 8},     {259, static_cast<std::uint32_t>(compression)},
        {262, 1},     {277, 1},      {278, height}};
    const std::size_t entries = tags.size() + (withStrips ? 2 : 0);
    const std::uint32_t data = static_cast<std::uint32_t>(8 + 2 + 12 * entries + 4);
    if (withStrips) {
        tags.insert(tags.begin() + 5, {273, data});
        tags.push_back({279, strip});
    }
    std::string tiff = std::string("II*\0", 4) + le(8, 4) + le(entries, 2);
    for (const auto& [tag, value] : tags) {
        tiff += le(static_cast<std::uint64_t>(tag), 2) + le(4, 2) + le(1, 4) + le(value, 4);
    }
    return tiff + le(0, 4) + std::string(strip, '\0');
}

// A valid 8-bit grey PNG of white, its rows (filter byte 0, then 255s) deflated a megabyte at
// a time.
std::string validWhitePng(std::uint32_t width, std::uint32_t height) {
    z_stream zip{};
    EXPECT_EQ(deflateInit(&zip, 9), Z_OK);
    std::string row(1, '\0');
    row += std::string(width, '\xff');
    std::string rows;
    while (rows.size() < (1u << 20)) {
        rows += row;
    }
    const std::uint64_t rowsPerChunk = rows.size() / row.size();
    std::string deflated;
    std::vector<unsigned char> out(1 << 16);
    for (std::uint64_t done = 0; done < height;) {
        const std::uint64_t count = std::min<std::uint64_t>(rowsPerChunk, height - done);
        done += count;
        zip.next_in = reinterpret_cast<Bytef*>(rows.data());
        zip.avail_in = static_cast<uInt>(count * row.size());
        const int flush = done == height ? Z_FINISH : Z_NO_FLUSH;
        do {
            zip.next_out = out.data();
            zip.avail_out = static_cast<uInt>(out.size());
            deflate(&zip, flush);
            deflated.append(reinterpret_cast<char*>(out.data()), out.size() - zip.avail_out);
        } while (zip.avail_out == 0);
    }
    deflateEnd(&zip);
    const std::string ihdr = be32(width) + be32(height) + std::string("\x08\0\0\0\0", 5);
    return "\x89PNG\r\n\x1a\n" + pngChunk("IHDR", ihdr) + pngChunk("IDAT", deflated) +
           pngChunk("IEND", "");
}

std::string readRefusal(const std::string& name, const std::string& content) {
    const fs::path path = scratch(name);
    write(path, content);
    return errorMessage<InputError>([&] { (void)readGrayImageFile(path); });
}

}  // namespace

TEST(ImageLimits, ASixteenBitRgbaImageOverTheDecodedLimitIsRefusedFromItsHeader) {
    // 6320² = 39.9 megapixels, under the pixel limit; 4 channels of 16 bits are 320 MB decoded.
    const std::string message = readRefusal("deep.png", pngClaiming(6320, 6320, 16, 6, 320000));
    EXPECT_TRUE(contains(message,
                         "deep.png: is a PNG of 6320×6320 pixels with 4 channels of 16 "
                         "bits, 319 MB decoded, more than the 160 MB"))
        << message;
    EXPECT_TRUE(contains(message, "40 megapixels of 8-bit colour with alpha")) << message;
    // The same size in 8-bit grey is 40 MB: past this check (then refused for its missing data).
    EXPECT_TRUE(contains(readRefusal("grey.png", pngClaiming(6320, 6320, 8, 0, 100)),
                         "cannot hold 6320×6320 pixels"));
}

TEST(ImageLimits, AValidButExtremelyThinImageIsTooThinNotDamaged) {
    // A real, valid PNG of 1 × 40,000,000 white pixels, written by zlib (libpng, and so
    // OpenCV, refuses more than 1,000,000 rows either way: it was "damaged").
    const std::string message = readRefusal("thin.png", validWhitePng(1, 40'000'000));
    EXPECT_TRUE(contains(message, "thin.png: is a PNG of 1×40000000 pixels, too long and thin"))
        << message;
    EXPECT_TRUE(contains(message, "at most 65535 pixels")) << message;
    EXPECT_FALSE(contains(message, "damaged")) << message;
}

TEST(ImageLimits, ATiffWhoseStripsCannotHoldItsSizeIsRefusedBeforeDecoding) {
    // 6324² = 39,992,976 pixels claimed by a 134-byte file.
    const std::string small = tiffClaiming(6324, 6324, 12);
    EXPECT_EQ(small.size(), 134u);
    const std::string message = readRefusal("forged.tiff", small);
    EXPECT_TRUE(contains(message,
                         "forged.tiff: is a truncated or corrupt TIFF (its strips hold 12 "
                         "bytes of the 39992976"))
        << message;
    EXPECT_TRUE(contains(readRefusal("lzw.tiff", tiffClaiming(6324, 6324, 8, 5)), "4096:1"));
    EXPECT_TRUE(contains(readRefusal("none.tiff", tiffClaiming(6324, 6324, 8, 1, false)),
                         "no strip offsets"));
    // A strip said to run past the end of the file.
    std::string past = tiffClaiming(4, 4, 16);
    past.resize(past.size() - 8);
    EXPECT_TRUE(contains(readRefusal("past.tiff", past), "strip 1 lies past the end of the file"));
    // The same forgery, honest: 4×4 pixels in their 16 bytes, read.
    const fs::path honest = scratch("honest.tiff");
    write(honest, tiffClaiming(4, 4, 16));
    EXPECT_EQ(readGrayImageFile(honest).width, 4);
}

TEST(ImageLimits, RealFilesPassTheChecks) {
    // What OpenCV writes (LZW TIFF, deflate PNG at its highest level, 16-bit samples), uniform
    // so that it compresses as far as it can.
    const cv::Mat white(3000, 3000, CV_16UC1, cv::Scalar(65535));
    for (const std::string extension : {".png", ".tiff"}) {
        std::vector<std::uint8_t> encoded;
        ASSERT_TRUE(cv::imencode(extension, white, encoded, {cv::IMWRITE_PNG_COMPRESSION, 9}));
        EXPECT_NO_THROW(checkImageBeforeDecoding(encoded, "white" + extension)) << extension;
    }
}

TEST(ImageLimits, SixteenBitSamplesAreReducedByTheirFullScale) {
    // Grey 32768 of 65535 is mid-grey; colour with alpha composited over white as at 8 bits.
    const fs::path grey = scratch("grey16.png");
    ASSERT_TRUE(cv::imwrite(grey.string(), cv::Mat(4, 5, CV_16UC1, cv::Scalar(32768))));
    EXPECT_NEAR(readGrayImageFile(grey).at(2, 2), 32768.0 / 65535.0, 1e-6);
    cv::Mat deep(4, 5, CV_16UC4, cv::Scalar(0, 0, 0, 32768));  // black, half transparent
    cv::Mat shallow;
    deep.convertTo(shallow, CV_8U, 1.0 / 257.0);
    const fs::path deepPath = scratch("rgba16.png"), shallowPath = scratch("rgba8.png");
    ASSERT_TRUE(cv::imwrite(deepPath.string(), deep));
    ASSERT_TRUE(cv::imwrite(shallowPath.string(), shallow));
    EXPECT_NEAR(readGrayImageFile(deepPath).at(1, 1), readGrayImageFile(shallowPath).at(1, 1),
                1.0 / 255.0);
    EXPECT_NEAR(readGrayImageFile(deepPath).at(1, 1), 0.5, 0.01);
    // 32-bit integer samples have no full scale: refused, not read as white.
    const fs::path integer = scratch("int32.tiff");
    ASSERT_TRUE(cv::imwrite(integer.string(), cv::Mat(4, 5, CV_32SC1, cv::Scalar(7))));
    EXPECT_TRUE(contains(errorMessage<InputError>([&] { (void)readGrayImageFile(integer); }),
                         "32-bit integer samples"));
}
