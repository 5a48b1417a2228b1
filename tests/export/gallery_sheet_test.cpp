// SPDX-License-Identifier: Apache-2.0
// The gallery contact sheet in its three formats: the PNG is a real image of the expected
// size, the SVG is well-formed XML (parsed with expat, a test-only dependency), the PDF has
// one page per class; unknown formats and missing runs are refused.

#include <gtest/gtest.h>

#include <expat.h>

#include <fstream>
#include <iterator>

#include "core/errors.h"
#include "export/gallery_sheet.h"
#include "export/learned_run_fixture.h"
#include "io/image_file.h"
#include "support/test_files.h"

using namespace calligraphy;
using calligraphy::testing::contains;
using calligraphy::testing::errorMessage;
namespace fs = std::filesystem;

namespace {

std::string contents(const fs::path& file) {
    std::ifstream stream(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
}

struct SvgCount {
    int elements = 0;
    int images = 0;
};

// Parses the whole document with expat; returns false with the parser's message otherwise.
bool parseXml(const std::string& text, SvgCount& count, std::string& error) {
    XML_Parser parser = XML_ParserCreate(nullptr);
    XML_SetUserData(parser, &count);
    XML_SetStartElementHandler(parser, [](void* data, const XML_Char* name, const XML_Char**) {
        auto* c = static_cast<SvgCount*>(data);
        ++c->elements;
        if (std::string(name) == "image") {
            ++c->images;
        }
    });
    const bool ok =
        XML_Parse(parser, text.data(), static_cast<int>(text.size()), 1) == XML_STATUS_OK;
    if (!ok) {
        error = XML_ErrorString(XML_GetErrorCode(parser));
    }
    XML_ParserFree(parser);
    return ok;
}

// Page objects of a PDF ("/Type /Page", not "/Type /Pages").
int pdfPages(const std::string& pdf) {
    int pages = 0;
    for (std::size_t at = pdf.find("/Type /Page"); at != std::string::npos;
         at = pdf.find("/Type /Page", at + 1)) {
        pages += pdf.compare(at, 12, "/Type /Pages") != 0;
    }
    return pages;
}

fs::path testRun() {
    static const fs::path run = [] {
        const fs::path folder = calligraphy::testing::freshFolder("gallery-sheet");
        calligraphy::testing::writeTestRun(folder / "run");
        return folder / "run";
    }();
    return run;
}

}  // namespace

TEST(GallerySheet, PngSvgAndPdfFromOneDrawing) {
    const fs::path folder = testRun().parent_path();
    const std::vector<StrokeClass> classes{StrokeClass::Heng, StrokeClass::Na};
    GallerySheetOptions options;
    options.samples = 10;  // smaller than the learner's 25: quick under the sanitiser
    options.pixelsPerMm = 2;
    writeGallerySheet(testRun(), classes, folder / "sheet.png", options);
    writeGallerySheet(testRun(), classes, folder / "sheet.svg", options);
    writeGallerySheet(testRun(), classes, folder / "sheet.pdf", options);

    const GrayImage png = readGrayImageFile(folder / "sheet.png");
    EXPECT_GT(png.width, 600);
    EXPECT_GT(png.height, 2 * png.width / 2);  // two sections stacked
    // Ink is drawn: some pixels are near black, most are paper.
    int dark = 0;
    for (float v : png.pixels) {
        dark += v < 0.2f;
    }
    EXPECT_GT(dark, 1000);
    EXPECT_LT(dark, static_cast<int>(png.pixels.size()) / 4);

    SvgCount count;
    std::string error;
    EXPECT_TRUE(parseXml(contents(folder / "sheet.svg"), count, error)) << error;
    EXPECT_EQ(count.images, 20);  // ten samples per class

    const std::string pdf = contents(folder / "sheet.pdf");
    EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
    EXPECT_NE(pdf.find("%%EOF"), std::string::npos);
    EXPECT_EQ(pdfPages(pdf), 2);  // one page per class
}

TEST(GallerySheet, RefusesUnknownFormatsAndMissingModels) {
    const fs::path folder = testRun().parent_path();
    EXPECT_TRUE(contains(errorMessage<InputError>([&] {
                             writeGallerySheet(testRun(), {StrokeClass::Heng}, folder / "s.jpg");
                         }),
                         ".png, .svg or .pdf"));
    const std::string missing = errorMessage<InputError>(
        [&] { writeGallerySheet(testRun(), {StrokeClass::HengXieGou}, folder / "s.png"); });
    EXPECT_TRUE(contains(missing, "hengxiegou")) << missing;
    EXPECT_FALSE(fs::exists(folder / "s.png"));
    EXPECT_TRUE(contains(errorMessage<InputError>([&] {
                             writeGallerySheet(folder / "nope", {StrokeClass::Heng},
                                               folder / "s.png");
                         }),
                         "does not exist"));
}
