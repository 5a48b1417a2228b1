// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/errors.h"
#include "core/json_reading.h"
#include "support/test_files.h"

using calligraphy::InputError;
using calligraphy::kMaxJsonDepth;
using calligraphy::parseOutsideJson;
using calligraphy::readOutsideJson;
namespace fs = std::filesystem;

namespace {

std::string errorOf(const std::string& text) {
    try {
        parseOutsideJson(text, "thing.json");
    } catch (const InputError& error) {
        return error.what();
    }
    return "(no error)";
}

std::string nested(int depth) {
    return std::string(static_cast<std::size_t>(depth), '[') +
           std::string(static_cast<std::size_t>(depth), ']');
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

}  // namespace

TEST(JsonReading, ParsesOrdinaryJson) {
    const auto json = parseOutsideJson(R"({"a": [1, 2.5, "x"], "b": {"c": null}})", "t");
    EXPECT_EQ(json["a"][1].get<double>(), 2.5);
    EXPECT_TRUE(json["b"]["c"].is_null());
}

TEST(JsonReading, EveryNlohmannErrorIsAnInputErrorNamingTheThing) {
    const std::string overflow = errorOf(R"({"k": 1e999})");
    EXPECT_TRUE(contains(overflow, "thing.json: not valid JSON")) << overflow;
    EXPECT_TRUE(contains(overflow, "1e999")) << overflow;
    EXPECT_FALSE(contains(overflow, "[json.exception")) << overflow;
    EXPECT_TRUE(contains(errorOf("{"), "thing.json: not valid JSON"));
    EXPECT_TRUE(contains(errorOf("\"\xff\""), "thing.json: not valid JSON"));
    EXPECT_TRUE(contains(errorOf(""), "thing.json: not valid JSON"));
}

TEST(JsonReading, DepthIsLimitedWhileParsing) {
    EXPECT_NO_THROW(parseOutsideJson(nested(kMaxJsonDepth), "t"));
    EXPECT_TRUE(contains(errorOf(nested(kMaxJsonDepth + 1)), "nested more than 64 levels"));
    // Deep enough that building it and dump()ing it recursively would exhaust the stack.
    const std::string deep = errorOf("{\"a\":" + nested(100000) + "}");
    EXPECT_TRUE(contains(deep, "thing.json: not valid JSON (nested more than 64")) << deep;
}

TEST(JsonReading, SizeIsLimited) {
    const std::string big(calligraphy::kMaxJsonBytes + 1, ' ');
    EXPECT_TRUE(contains(errorOf(big), "more than the"));
}

TEST(JsonReading, FilesAreNamedWithTheirFault) {
    const fs::path folder = calligraphy::testing::freshFolder("json-reading");
    auto errorOfFile = [](const fs::path& path) {
        try {
            readOutsideJson(path, "config " + path.string());
        } catch (const InputError& error) {
            return std::string(error.what());
        }
        return std::string("(no error)");
    };
    EXPECT_TRUE(contains(errorOfFile(folder), ": is a folder, not a file"));
    EXPECT_TRUE(contains(errorOfFile(folder / "missing.json"), "missing.json: no such file"));
    std::ofstream(folder / "ok.json") << R"({"x": 1})";
    EXPECT_EQ(readOutsideJson(folder / "ok.json", "ok")["x"].get<int>(), 1);
    EXPECT_TRUE(contains(errorOfFile("/dev/null"), "is not a regular file"));
}

// Found by fuzz_trajectory_json, fuzz_learned_model and fuzz_brush_profile
// (tests/fuzz/regressions/*/format-is-a-number): json::value("format", "") throws on a number.
TEST(JsonReading, AFormatTagOfAnotherTypeIsNotAMatchNotAThrow) {
    EXPECT_FALSE(
        calligraphy::hasStringKey(parseOutsideJson(R"({"format": 1})", "t"), "format", "x"));
    EXPECT_FALSE(calligraphy::hasStringKey(parseOutsideJson(R"([1])", "t"), "format", "x"));
    EXPECT_FALSE(
        calligraphy::hasStringKey(parseOutsideJson(R"({"format": "y"})", "t"), "format", "x"));
    EXPECT_TRUE(
        calligraphy::hasStringKey(parseOutsideJson(R"({"format": "x"})", "t"), "format", "x"));
}
