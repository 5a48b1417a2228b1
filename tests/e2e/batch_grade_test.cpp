// SPDX-License-Identifier: Apache-2.0
// `--batch grade` and `--batch grade-text` through the real binary: the shipped example of 永
// graded with tiny real models (a one-epoch 捺 evaluator and a tiny classifier), one stroke by
// image and by trajectory, and every kind of bad input refused with exit status 2 and a reason.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "support/run_studio.h"
#include "support/test_files.h"

using calligraphy::testing::quoted;
using calligraphy::testing::runStudio;
namespace fs = std::filesystem;

namespace {

const fs::path& workFolder() {
    static const fs::path folder = calligraphy::testing::freshFolder("grade");
    return folder;
}

const fs::path kExample = fs::path(CALLIGRAPHY_SOURCE_DIR) / "resources/examples/yong_strokes.json";

const fs::path& models() {
    static const fs::path folder = [] {
        const fs::path path = workFolder() / "models";
        const auto trained =
            runStudio("--batch train-evaluator --class na --epochs 1 --out " + quoted(path));
        EXPECT_EQ(trained.status, 0) << trained.err;
        const auto classifier = runStudio(
            "--batch train-classifier --per-type 10 --fakes 60 --epochs 1 --out " + quoted(path));
        EXPECT_EQ(classifier.status, 0) << classifier.err;
        return path;
    }();
    return folder;
}

fs::path writeFile(const std::string& name, const std::string& text) {
    const fs::path path = workFolder() / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

// A strokes file for 永 whose stroke `index` has the given points (the others a short line).
fs::path yongWith(const std::string& name, int index, const std::string& points,
                  const std::string& character = "永", int count = 5) {
    std::string strokes;
    for (int i = 0; i < count; ++i) {
        strokes += std::string(i ? ", " : "") +
                   "{\"points\": " + (i == index ? points : "[[100, 100], [200, 100]]") + "}";
    }
    return writeFile(name, R"({"format": "calligraphy-strokes", "version": 1, "character": ")" +
                               character + R"(", "strokes": [)" + strokes + "]}");
}

// Exit status 2 and the reason on stderr's last line.
void expectRefused(const std::string& arguments, const std::string& reason) {
    const auto result = runStudio(arguments);
    EXPECT_EQ(result.status, 2) << arguments << "\n" << result.err;
    EXPECT_NE(result.err.find("calligraphy-studio: error: "), std::string::npos) << result.err;
    EXPECT_NE(result.err.find(reason), std::string::npos) << result.err;
    EXPECT_TRUE(result.out.empty()) << result.out;
}

TEST(BatchGrade, TheYongExampleIsGradedStrokeByStroke) {
    const auto result = runStudio("--batch grade-text --models " + quoted(models()) +
                                  " --text 永 --strokes " + quoted(kExample));
    ASSERT_EQ(result.status, 0) << result.err;
    const nlohmann::json json = nlohmann::json::parse(result.out);
    EXPECT_EQ(json["text"], "永");
    ASSERT_EQ(json["characters"].size(), 1u);
    const auto& yong = json["characters"][0];
    EXPECT_EQ(yong["character"], "永");
    EXPECT_EQ(yong["stroke_count"], 5);
    ASSERT_EQ(yong["strokes"].size(), 5u);
    EXPECT_GT(yong["seconds"].get<double>(), 1.0);
    const char* types[] = {"dian", "hengzhegou", "hengpie", "pie", "na"};
    for (int i = 0; i < 5; ++i) {
        const auto& stroke = yong["strokes"][static_cast<std::size_t>(i)];
        EXPECT_EQ(stroke["stroke"], i + 1);
        EXPECT_EQ(stroke["type"], types[i]);
        // Written along the real medians: right stroke, right way, right order.
        EXPECT_TRUE(stroke["median"]["accepted"].get<bool>()) << stroke.dump();
        EXPECT_TRUE(stroke["brushwork"].contains("reading")) << stroke.dump();
        EXPECT_TRUE(stroke.contains("hint"));
    }
    // Only 捺 has an evaluator here.
    EXPECT_TRUE(yong["strokes"][4]["brushwork"].contains("score"));
    EXPECT_TRUE(yong["strokes"][4]["brushwork"].contains("percentile"));
    EXPECT_FALSE(yong["strokes"][0]["brushwork"].contains("score"));

    // Strokes in the wrong order: 捺 first is a later stroke.
    const auto order =
        runStudio("--batch grade-text --models " + quoted(models()) + " --text 永 --strokes " +
                  quoted(yongWith("na-first.json", 0,
                                  "[[532, 441], [551, 399], [568, 378], [678, 259], [750, 194], "
                                  "[801, 163], [954, 145]]")));
    ASSERT_EQ(order.status, 0) << order.err;
    const auto first = nlohmann::json::parse(order.out)["characters"][0]["strokes"][0];
    EXPECT_FALSE(first["accepted"].get<bool>());
    EXPECT_EQ(first["problem"], "wrong-order");
    EXPECT_EQ(first["median"]["matches_stroke"], 5);
}

TEST(BatchGrade, OneStrokeByImageAndByTrajectory) {
    const fs::path trajectory = writeFile(
        "na.json", R"({"format": "calligraphy-trajectory", "version": 1, "order": "as-given",
        "points": [[0.2, 0.8, 0.5], [0.35, 0.6, 1.5], [0.55, 0.4, 2.2], [0.8, 0.25, 1.0]]})");
    const auto byTrajectory = runStudio("--batch grade --models " + quoted(models()) +
                                        " --class na --trajectory " + quoted(trajectory));
    ASSERT_EQ(byTrajectory.status, 0) << byTrajectory.err;
    const nlohmann::json graded = nlohmann::json::parse(byTrajectory.out);
    EXPECT_EQ(graded["type"], "na");
    EXPECT_TRUE(graded.contains("accepted"));
    const double score = graded["brushwork"]["score"].get<double>();
    EXPECT_GE(score, 0.0);
    EXPECT_LE(score, 1.0);
    EXPECT_GT(graded["brushwork"]["reference_strokes"].get<int>(), 0);

    const fs::path image = workFolder() / "na.png";
    const auto written =
        runStudio("--batch write --trajectory " + quoted(trajectory) + " --out " + quoted(image));
    ASSERT_EQ(written.status, 0) << written.err;
    const auto byImage = runStudio("--batch grade --models " + quoted(models()) +
                                   " --class na --image " + quoted(image));
    ASSERT_EQ(byImage.status, 0) << byImage.err;
    // The same ink, read back from the PNG: the same score within the PNG's rounding.
    EXPECT_NEAR(nlohmann::json::parse(byImage.out)["brushwork"]["score"].get<double>(), score,
                0.02);
}

TEST(BatchGrade, BadInputIsRefusedWithAReason) {
    const std::string text = "--batch grade-text --models " + quoted(models()) + " --text 永 ";
    expectRefused(text + "--strokes " + quoted(yongWith("empty.json", 1, "[]")),
                  "stroke 2: 0 point(s); a stroke needs at least 2");
    expectRefused(text + "--strokes " + quoted(yongWith("one.json", 2, "[[300, 400]]")),
                  "stroke 3: 1 point(s)");
    expectRefused(text + "--strokes " + quoted(yongWith("nan.json", 0, "[[300, 400], [NaN, 1]]")),
                  "not valid JSON");
    expectRefused(text + "--strokes " + quoted(yongWith("null.json", 0, "[[300, 400], [null, 1]]")),
                  "point 2 is not [x, y]");
    std::string many = "[";
    for (int i = 0; i < 1000000; ++i) {
        many += std::string(i ? "," : "") + "[" + std::to_string(i % 1000) + ",1]";
    }
    many += "]";
    expectRefused(text + "--strokes " + quoted(yongWith("million.json", 4, many)),
                  "at most 100000");
    expectRefused(text + "--strokes " + quoted(yongWith("other.json", -1, "", "一")),
                  "is 一, not 永");
    expectRefused(text + "--strokes " + quoted(yongWith("four.json", -1, "", "永", 4)),
                  "4 strokes written; 永 has 5");
    expectRefused("--batch grade-text --models " + quoted(models()) + " --text 永永 --strokes " +
                      quoted(kExample),
                  "holds 1 character(s); --text has 2");
    expectRefused(text + "--strokes " + quoted(workFolder() / "missing.json"), "missing.json");
    expectRefused("--batch grade-text --models " + quoted(workFolder() / "nothing") +
                      " --text 永 --strokes " + quoted(kExample),
                  "not a folder");

    const std::string grade = "--batch grade --models " + quoted(models()) + " ";
    expectRefused(grade + "--class na", "give one of --trajectory FILE.json and --image");
    expectRefused(grade + "--class hengzhezhezhe --image " + quoted(kExample),
                  "no evaluator and no classifier label");
    expectRefused(grade + "--class nosuch --image " + quoted(kExample), "nosuch");
    expectRefused(grade + "--class na --image " + quoted(kExample), "yong_strokes.json");
}

}  // namespace
