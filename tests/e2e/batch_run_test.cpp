// SPDX-License-Identifier: Apache-2.0
// `--batch run`, the main job, through the real binary on a tiny configuration of all nine
// classes: the report, every figure and summary.json; bad configurations; and an interrupted
// run, reusing the cached evaluators, that --resume finishes with nothing lost.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "evaluation/model_file.h"
#include "support/run_studio.h"
#include "support/test_files.h"

using calligraphy::testing::contains;
using calligraphy::testing::quoted;
using calligraphy::testing::runStudio;
namespace fs = std::filesystem;

namespace {

const char* const kClasses[] = {"heng",      "duanpie",    "changpie",     "na",        "hengpie",
                                "shuwangou", "hengzhegou", "shuzhezhegou", "hengxiegou"};

const fs::path& workFolder() {
    static const fs::path folder = calligraphy::testing::freshFolder("run");
    return folder;
}

std::string contents(const fs::path& file) {
    std::ifstream stream(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
}

int count(const std::string& text, const std::string& part) {
    int n = 0;
    for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) {
        ++n;
    }
    return n;
}

// Tiny but the whole pipeline: one training epoch per evaluator, 5 graded strokes per grade,
// six generations of six models with two samples each; a two-character showcase (refining
// the default eight costs the sanitizer build half a minute).
const fs::path& tinyConfig() {
    static const fs::path file = [] {
        const fs::path path = workFolder() / "tiny.json";
        std::ofstream(path) << R"({
          "description": "e2e test",
          "evaluator": {"epochs": 1},
          "classifier": {"epochs": 1, "per_type": 10, "fakes": 60},
          "verification": {"strokes_per_grade": 5},
          "learning": {"population": 6, "generations": 6, "samples": 2, "checkpoint_every": 2},
          "render": {"width": 192, "height": 108},
          "characters": {"text": "永九"}
        })";
        return path;
    }();
    return file;
}

// The same settings for two classes only: a class's results do not depend on which others run
// beside it, so they must equal the nine-class run's.
const fs::path& twoClassConfig() {
    static const fs::path file = [] {
        const fs::path path = workFolder() / "two.json";
        std::ofstream(path) << R"({
          "description": "e2e test",
          "classes": ["heng", "duanpie"],
          "evaluator": {"epochs": 1},
          "classifier": {"epochs": 1, "per_type": 10, "fakes": 60},
          "verification": {"strokes_per_grade": 5},
          "learning": {"population": 6, "generations": 6, "samples": 2, "checkpoint_every": 2},
          "render": {"width": 192, "height": 108}
        })";
        return path;
    }();
    return file;
}

// The evaluators are shared by every run of the suite (--cache), trained by the first.
std::string tinyRun(const fs::path& out, const std::string& extra = "",
                    const fs::path& config = tinyConfig()) {
    return "--batch run --config " + quoted(config) + " --cache " + quoted(workFolder() / "cache") +
           " --out " + quoted(out) + extra;
}

// The uninterrupted run the other tests compare with.
const fs::path& wholeRun() {
    static const fs::path out = [] {
        const fs::path path = workFolder() / "whole";
        const auto result = runStudio(tinyRun(path));
        EXPECT_EQ(result.status, 0) << result.err;
        return path;
    }();
    return out;
}

nlohmann::json summary(const fs::path& out) {
    return nlohmann::json::parse(contents(out / "summary.json"));
}

}  // namespace

TEST(BatchRun, WritesTheReportEveryFigureAndASaneSummary) {
    const fs::path out = wholeRun();
    const std::string html = contents(out / "report.html");
    ASSERT_FALSE(html.empty());
    // Self-contained: every image embedded, nothing fetched from anywhere.
    EXPECT_FALSE(contains(html, "http://"));
    EXPECT_FALSE(contains(html, "https://"));
    int sources = 0, embedded = 0;
    for (std::size_t at = html.find("src=\""); at != std::string::npos;
         at = html.find("src=\"", at + 1)) {
        ++sources;
        embedded += html.compare(at + 5, 22, "data:image/png;base64,") == 0 ? 1 : 0;
    }
    EXPECT_EQ(sources, embedded);
    // Fig. 6, 7, 8 overviews + eight figures per class (Fig. 6, 7, 8, 10, 11, the width along
    // the stroke, the mean path, the render) + the three sheets of whole characters.
    EXPECT_EQ(embedded, 3 + 8 * 9 + 3);
    EXPECT_TRUE(contains(html, "横折钩"));
    EXPECT_TRUE(contains(html, "horizontal, fold and hook"));

    for (const char* name :
         {"fig6_verification.png", "fig7_stages.png", "fig8_fitness.png", "width_heng.png"}) {
        EXPECT_GT(fs::file_size(out / "figures" / name), 1000u) << name;
    }
    const nlohmann::json json = summary(out);
    // bf16 wherever the CPU has it (CALLIGRAPHY_PRECISION unset), and the report says which.
    const std::string precision = json["scoring_precision"];
    EXPECT_TRUE(precision == "bf16" || precision == "fp32") << precision;
    EXPECT_TRUE(contains(html, "scoring in " + precision));
    ASSERT_EQ(json["classes"].size(), 9u);
    int classesWithVariants = 0;
    for (std::size_t i = 0; i < 9; ++i) {
        const std::string id = kClasses[i];
        const nlohmann::json& c = json["classes"][i];
        EXPECT_EQ(c["class"], id);
        for (const std::string figure :
             {"fig6_", "fig7_", "fig8_", "fig10_", "fig11_", "path_", "render_"}) {
            EXPECT_TRUE(fs::exists(out / "figures" / (figure + id + ".png"))) << figure << id;
        }
        const double auc = c["evaluator"]["auc_good_vs_poor"];
        EXPECT_GE(auc, 0.0);
        EXPECT_LE(auc, 1.0);
        const nlohmann::json& learning = c["learning"];
        EXPECT_EQ(learning["generations"], 6);
        EXPECT_GT(learning["best_fitness"].get<double>(),
                  learning["first_generation_mean"].get<double>())
            << id;
        EXPECT_GE(learning["seconds"].get<double>(), 0.0);
        EXPECT_EQ(c["gallery"]["count"], 25);
        const double recognised = c["gallery"]["recognised_as_class"];
        EXPECT_GE(recognised, 0.0);
        EXPECT_LE(recognised, 1.0);
        // The brushwork beside the round pen's: fractions, a count of the 25 samples.
        for (const char* fraction :
             {"shape_fidelity", "width_profile_agreement", "real_width_profile_agreement"}) {
            EXPECT_GE(c["gallery"][fraction].get<double>(), 0.0) << id << " " << fraction;
            EXPECT_LE(c["gallery"][fraction].get<double>(), 1.0) << id << " " << fraction;
        }
        EXPECT_GT(c["gallery"]["round_pen_fidelity"].get<double>(), 0.3) << id;
        EXPECT_GE(c["gallery"]["blob_samples"].get<int>(), 0) << id;
        EXPECT_LE(c["gallery"]["blob_samples"].get<int>(), 25) << id;
        EXPECT_EQ(
            c["gallery"]["style_sizes"][0].get<int>() + c["gallery"]["style_sizes"][1].get<int>(),
            25);
        // Each class's folder is exactly what `learn` writes.
        const fs::path folder = out / "run" / id;
        for (const char* file : {"history.csv", "model.json", "checkpoint", "quality.json",
                                 "gallery.png", "stages.png", "gallery/024.png", "stages/15.png"}) {
            EXPECT_TRUE(fs::exists(folder / file)) << id << "/" << file;
        }
        EXPECT_FALSE(fs::exists(folder / "gallery" / "025.png"));
        // The learnt styles (class fitness): the model first, then the variants the learner
        // chose, each with its samples; summary.json says what styles.json says.
        ASSERT_TRUE(fs::exists(folder / "styles.json")) << id;
        const nlohmann::json styles = nlohmann::json::parse(contents(folder / "styles.json"));
        ASSERT_GE(styles["styles"].size(), 1u) << id;
        EXPECT_EQ(styles["styles"][0]["source"], "model");
        EXPECT_EQ(c["styles"].size(), styles["styles"].size()) << id;
        for (std::size_t k = 0; k < styles["styles"].size(); ++k) {
            EXPECT_TRUE(fs::exists(folder / "styles" / std::to_string(k + 1) / "09.png"))
                << id << " style " << k + 1;
            EXPECT_GT(styles["styles"][k]["length_mm"].get<double>(), 0.0) << id;
        }
        if (styles["styles"].size() >= 2) {
            ++classesWithVariants;
        }
    }
    // Fig. 11 shows the learnt styles where the learner found a variant, the k-means split of
    // the gallery elsewhere, and says which.
    EXPECT_EQ(count(html, "One row per style, each its own trajectory model"), classesWithVariants);
    EXPECT_EQ(json["classes"][0]["hanzi"], "横");
    EXPECT_EQ(json["config"]["learning"]["population"], 6);
    EXPECT_TRUE(json["renders"]["available"].get<bool>()) << json["renders"]["note"];

    // Whole characters from the nine models: the showcase placed and refined, the benchmark.
    const nlohmann::json& characters = json["characters"];
    ASSERT_TRUE(characters.is_object()) << json.value("characters_note", "");
    EXPECT_EQ(characters["text"], "永九");
    EXPECT_EQ(characters["showcase"]["placed"]["count"], 2);
    EXPECT_GT(characters["showcase"]["refined"]["iou"].get<double>(),
              characters["showcase"]["placed"]["iou"].get<double>());
    EXPECT_EQ(characters["benchmark"]["written"]["count"], 201);
    EXPECT_FALSE(characters["benchmark"]["refined"].get<bool>());
    for (const char* file :
         {"showcase-placed/sheet.png", "showcase-refined/sheet.png", "showcase-refined/U+6C38.png",
          "benchmark/metrics.csv", "benchmark/types.csv", "benchmark/sheet.png"}) {
        EXPECT_TRUE(fs::exists(out / "characters" / file)) << file;
    }
    EXPECT_FALSE(fs::exists(out / "characters" / "benchmark" / "U+6C38.png"));
    EXPECT_TRUE(contains(html, "<h2>Whole characters</h2>"));
    EXPECT_TRUE(contains(html, "showcase, refined"));
}

TEST(BatchRun, BadConfigurationExitsTwoNamingTheKey) {
    const fs::path bad = workFolder() / "bad.json";
    std::ofstream(bad) << R"({"learning": {"population": 2}})";
    const fs::path out = workFolder() / "bad-out";
    auto result = runStudio("--batch run --config " + quoted(bad) + " --out " + quoted(out));
    EXPECT_EQ(result.status, 2);
    EXPECT_TRUE(
        contains(result.err, "\"learning.population\" must be an integer in 4 … 100000, got 2"))
        << result.err;
    EXPECT_FALSE(fs::exists(out / "report.html"));

    std::ofstream(bad) << R"({"learning": {"generation": 20}})";
    result = runStudio("--batch run --config " + quoted(bad) + " --out " + quoted(out));
    EXPECT_EQ(result.status, 2);
    EXPECT_TRUE(contains(result.err, "\"learning.generation\" is not a known key")) << result.err;

    // A showcase text the data cannot write is refused before any training.
    std::ofstream(bad) << R"({"characters": {"text": "永a"}})";
    result = runStudio("--batch run --config " + quoted(bad) + " --out " + quoted(out));
    EXPECT_EQ(result.status, 2);
    EXPECT_TRUE(contains(result.err, "config characters.text")) << result.err;
    EXPECT_TRUE(contains(result.err, "\"a\" (U+0061)")) << result.err;
    EXPECT_FALSE(fs::exists(out / "evaluators"));

    result = runStudio("--batch run --preset slow --out " + quoted(out));
    EXPECT_EQ(result.status, 2);
    EXPECT_TRUE(contains(result.err, "slow")) << result.err;
    result =
        runStudio("--batch run --preset quick --config " + quoted(bad) + " --out " + quoted(out));
    EXPECT_EQ(result.status, 2);
    result = runStudio("--batch run --preset quick");
    EXPECT_EQ(result.status, 2);
    EXPECT_TRUE(contains(result.err, "--out")) << result.err;
    // A precision the engine does not know stops the run before it trains anything.
    ::setenv("CALLIGRAPHY_PRECISION", "half", 1);
    result = runStudio(tinyRun(workFolder() / "bad-precision"));
    ::unsetenv("CALLIGRAPHY_PRECISION");
    EXPECT_EQ(result.status, 2);
    EXPECT_TRUE(contains(result.err, "CALLIGRAPHY_PRECISION=half: not a precision")) << result.err;
    EXPECT_FALSE(fs::exists(workFolder() / "bad-precision" / "run"));
    result = runStudio(tinyRun(workFolder() / "nothing-to-resume", " --resume"));
    EXPECT_EQ(result.status, 2);
    EXPECT_TRUE(contains(result.err, "no run to resume")) << result.err;
    EXPECT_EQ(runStudio("--batch run --help").status, 0);
    const auto printed = runStudio("--batch run --preset paper --print-config");
    EXPECT_EQ(printed.status, 0);
    EXPECT_EQ(nlohmann::json::parse(printed.out)["learning"]["generations"], 2000);
    EXPECT_EQ(nlohmann::json::parse(printed.out)["characters"]["text"], "永和九年岁在癸丑");
}

TEST(BatchRun, AnInterruptedRunResumesWithNothingLost) {
    const fs::path whole = wholeRun();
    const fs::path out = workFolder() / "interrupted";
    // Two classes, SIGINT (raised through the real handler) after 9 generations: heng (6) is
    // finished, duanpie stops after its generation 3 with a checkpoint.
    const auto stopped =
        runStudio(tinyRun(out, " --interrupt-after-generations 9", twoClassConfig()));
    ASSERT_EQ(stopped.status, 130) << stopped.err;
    // The evaluators the first run trained are reused, not trained again.
    EXPECT_TRUE(contains(stopped.err, "2 of 2 cached")) << stopped.err;
    EXPECT_TRUE(contains(stopped.err, "duanpie: stopped after generation 3")) << stopped.err;
    EXPECT_TRUE(fs::exists(out / "run" / "heng" / "quality.json"));
    EXPECT_TRUE(fs::exists(out / "run" / "duanpie" / "checkpoint"));
    EXPECT_FALSE(fs::exists(out / "run" / "duanpie" / "quality.json"));
    EXPECT_FALSE(fs::exists(out / "report.html"));
    const auto hengWritten = fs::last_write_time(out / "run" / "heng" / "quality.json");

    // Another configuration cannot resume it.
    const fs::path other = workFolder() / "other.json";
    std::ofstream(other) << R"({"description": "e2e test", "classes": ["heng", "duanpie"],
        "evaluator": {"epochs": 1},
        "classifier": {"epochs": 1, "per_type": 10, "fakes": 60},
        "verification": {"strokes_per_grade": 5},
        "learning": {"population": 6, "generations": 7, "samples": 2},
        "render": {"width": 192, "height": 108}})";
    auto refused =
        runStudio("--batch run --config " + quoted(other) + " --cache " +
                  quoted(workFolder() / "cache") + " --out " + quoted(out) + " --resume");
    EXPECT_EQ(refused.status, 2);
    EXPECT_TRUE(contains(refused.err, "at \"learning.generations\"")) << refused.err;

    const auto resumed = runStudio(tinyRun(out, " --resume", twoClassConfig()));
    ASSERT_EQ(resumed.status, 0) << resumed.err;
    EXPECT_TRUE(contains(resumed.err, "heng: already finished, kept")) << resumed.err;
    EXPECT_TRUE(contains(resumed.err, "duanpie: resuming after generation 3")) << resumed.err;
    EXPECT_EQ(fs::last_write_time(out / "run" / "heng" / "quality.json"), hengWritten);
    for (const char* id : {"heng", "duanpie"}) {
        for (const char* file : {"history.csv", "model.json", "checkpoint", "quality.json",
                                 "gallery/000.png", "gallery/024.png", "stages/15.png"}) {
            EXPECT_EQ(contents(out / "run" / id / file), contents(whole / "run" / id / file))
                << id << "/" << file;
        }
    }
    const nlohmann::json a = summary(whole), b = summary(out);
    ASSERT_EQ(b["classes"].size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        for (const char* key : {"final_mean", "best_fitness", "first_generation_mean"}) {
            EXPECT_EQ(a["classes"][i]["learning"][key], b["classes"][i]["learning"][key]) << key;
        }
        EXPECT_EQ(a["classes"][i]["gallery"]["style_sizes"],
                  b["classes"][i]["gallery"]["style_sizes"]);
    }
    EXPECT_TRUE(fs::exists(out / "report.html"));
}

// The main job trains the classes' evaluators side by side, one per thread. Trained one after
// another (one thread) they must come out the same: the same weights, the same epochs.
TEST(BatchRun, EvaluatorsTrainedSideBySideEqualThoseTrainedOneAfterAnother) {
    const fs::path whole = wholeRun();  // nine classes, side by side on the default threads
    const fs::path out = workFolder() / "one-thread";
    // The cache key is a function of the data and the training settings, not of the classes.
    const std::string key = summary(whole)["evaluator_cache"]["key"];
    // The classifier is not what this compares: taken from the whole run's cache, so that the
    // run trains only the two evaluators (single-threaded under the sanitizers, this is slow).
    const fs::path cache = workFolder() / "one-thread-cache" / key;
    fs::create_directories(cache);
    for (const char* file : {"stroke-types.cls", "stroke-types.key"}) {
        fs::copy_file(workFolder() / "cache" / key / file, cache / file,
                      fs::copy_options::overwrite_existing);
    }
    ::setenv("CALLIGRAPHY_THREADS", "1", 1);
    const auto result = runStudio("--batch run --config " + quoted(twoClassConfig()) + " --cache " +
                                  quoted(workFolder() / "one-thread-cache") + " --out " +
                                  quoted(out) + " --interrupt-after-generations 1");
    ::unsetenv("CALLIGRAPHY_THREADS");
    ASSERT_EQ(result.status, 130) << result.err;
    EXPECT_TRUE(contains(result.err, "0 of 2 cached")) << result.err;
    EXPECT_FALSE(contains(result.err, "stroke-type classifier: training")) << result.err;
    for (const calligraphy::StrokeClass stroke :
         {calligraphy::StrokeClass::Heng, calligraphy::StrokeClass::DuanPie}) {
        calligraphy::StrokeEvaluator alone =
            calligraphy::loadEvaluatorFor(calligraphy::evaluatorPath(cache, stroke), stroke);
        calligraphy::StrokeEvaluator beside = calligraphy::loadEvaluatorFor(
            calligraphy::evaluatorPath(workFolder() / "cache" / key, stroke), stroke);
        EXPECT_EQ(alone.training().epochsRun, beside.training().epochsRun);
        const auto a = alone.autoEncoder().network().parameters();
        const auto b = beside.autoEncoder().network().parameters();
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
            EXPECT_TRUE(*a[i].value == *b[i].value)
                << calligraphy::strokeClassId(stroke) << " parameter " << i << " differs";
        }
    }
}
