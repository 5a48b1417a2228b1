// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "core/errors.h"
#include "learning/learned_model.h"
#include "learning/learned_styles.h"
#include "learning/path_genome.h"
#include "learning/stroke_learner.h"
#include "support/test_files.h"

using namespace calligraphy;
using namespace calligraphy::testing;
namespace fs = std::filesystem;

namespace {

LearnState finishedState() {
    LearnState state;
    state.settings.stroke = StrokeClass::Na;
    state.settings.generations = 40;
    state.settings.seed = 77;
    state.settings.fitness = FitnessKind::Paper;  // the paper's free points (Eq. 11)
    TrajectoryModel model;
    for (int t = 0; t < 6; ++t) {
        model.mean.push_back({0.1 + 0.15 * t, 0.8 - 0.12 * t, 0.5 + 0.4 * t});
        model.spread.push_back({0.01, 0.02, 0.1});
    }
    state.population.bestEver = encodeTrajectoryModel(model);
    state.population.bestEverFitness = 0.91;
    state.population.bestEverGeneration = 33;
    state.population.generation = 40;
    return state;
}

}  // namespace

TEST(LearnedModel, ReadsBackWhatLearnWrites) {
    const LearnState state = finishedState();
    const LearnedModel learned = parseLearnedModelJson(trajectoryModelJson(state), "test");
    EXPECT_EQ(learned.stroke, StrokeClass::Na);
    EXPECT_EQ(learned.order, state.settings.order);
    EXPECT_EQ(learned.writer, WriterKind::Kinematic);
    EXPECT_DOUBLE_EQ(learned.fitness, 0.91);
    EXPECT_EQ(learned.foundAtGeneration, 33);
    EXPECT_EQ(learned.generations, 40);
    EXPECT_EQ(learned.populationSize, 60);
    EXPECT_EQ(learned.seed, 77u);
    const TrajectoryModel expected = decodeTrajectoryModel(state.population.bestEver);
    ASSERT_EQ(learned.model.mean.size(), 6u);
    for (std::size_t t = 0; t < 6; ++t) {
        EXPECT_DOUBLE_EQ(learned.model.mean[t].x, expected.mean[t].x);
        EXPECT_DOUBLE_EQ(learned.model.spread[t].pressure, expected.spread[t].pressure);
    }
    const StrokeTrajectory mean = meanTrajectory(learned);
    EXPECT_EQ(mean.order, learned.order);
    EXPECT_DOUBLE_EQ(mean.points[2].y, expected.mean[2].y);
}

TEST(LearnedModel, APathModelReadsBackAsTheSameDistribution) {
    LearnState state = finishedState();
    state.settings.fitness = FitnessKind::Class;  // learns in the path's coordinates
    Random random(5);
    state.population.bestEver = randomPathGenome(6, 0.7, 0.3, random);
    const LearnedModel learned = parseLearnedModelJson(trajectoryModelJson(state), "test");
    EXPECT_EQ(learned.model.encoding, TrajectoryEncoding::Path);
    ASSERT_EQ(learned.model.genome.size(), state.population.bestEver.size());
    for (std::size_t i = 0; i < learned.model.genome.size(); ++i) {
        EXPECT_DOUBLE_EQ(learned.model.genome[i], state.population.bestEver[i]);
    }
    // Samples are drawn from the genome: the model read back samples exactly what learn's does.
    Random a(9), b(9);
    const StrokeTrajectory fromFile = sampleTrajectory(learned.model, PointOrder::AsGiven, a);
    const StrokeTrajectory fromRun = sampleTrajectory(bestModel(state), PointOrder::AsGiven, b);
    for (std::size_t t = 0; t < fromRun.points.size(); ++t) {
        EXPECT_DOUBLE_EQ(fromFile.points[t].x, fromRun.points[t].x);
        EXPECT_DOUBLE_EQ(fromFile.points[t].pressure, fromRun.points[t].pressure);
    }
}

TEST(LearnedModel, APathGenomeOutsideItsBoundsIsRefused) {
    LearnState state = finishedState();
    state.settings.fitness = FitnessKind::Class;
    Random random(5);
    state.population.bestEver = randomPathGenome(6, 0.7, 0.3, random);
    std::string text = trajectoryModelJson(state);
    const std::size_t genome = text.find("\"genome\"");
    ASSERT_NE(genome, std::string::npos);
    const std::size_t first = text.find_first_of("-0123456789", genome);
    const std::size_t end = text.find_first_of(",\n", first);
    text.replace(first, end - first, "7.5");  // x₀ beyond the stroke box
    EXPECT_TRUE(contains(errorMessage<InputError>([&] { parseLearnedModelJson(text, "m"); }),
                         "\"genome\" entry 1"));
}

TEST(LearnedModel, BadFilesNameTheProblem) {
    const std::string good = trajectoryModelJson(finishedState());
    EXPECT_TRUE(contains(errorMessage<InputError>([] { parseLearnedModelJson("{", "m"); }),
                         "not valid JSON"));
    std::string wrongClass = good;
    wrongClass.replace(wrongClass.find("\"na\""), 4, "\"xx\"");
    EXPECT_TRUE(contains(errorMessage<InputError>([&] { parseLearnedModelJson(wrongClass, "m"); }),
                         "'xx'"));
    std::string noFitness = good;
    noFitness.replace(noFitness.find("\"fitness\""), 9, "\"fitnesz\"");
    EXPECT_TRUE(contains(errorMessage<InputError>([&] { parseLearnedModelJson(noFitness, "m"); }),
                         "\"fitness\""));
}

TEST(LearnedModel, MissingRunOrClassIsAClearError) {
    const fs::path run = freshFolder("learned_model_test");
    EXPECT_TRUE(contains(
        errorMessage<InputError>([&] { readLearnedModel(run / "nope", StrokeClass::Heng); }),
        "does not exist"));
    EXPECT_TRUE(contains(
        errorMessage<InputError>([&] { readLearnedModel(run, StrokeClass::Heng); }), "'heng'"));
    fs::create_directories(run / "na");
    std::ofstream(run / "na" / "model.json") << trajectoryModelJson(finishedState());
    EXPECT_EQ(readLearnedModel(run, StrokeClass::Na).foundAtGeneration, 33);
}

// Values out of their meaning: read as 64 bits and held to the settings table's ranges (or the
// model's physical bounds) before anything narrows them, each refusal naming file and field.
TEST(LearnedModel, ValuesOutOfTheirMeaningAreRefusedNamingTheFieldAndTheRange) {
    const std::string good = trajectoryModelJson(finishedState());
    const auto with = [&](const std::string& key, const std::string& value) {
        std::string text = good;
        const std::size_t at = text.find("\"" + key + "\": ");
        EXPECT_NE(at, std::string::npos) << key;
        const std::size_t first = at + key.size() + 4;
        const std::size_t end = text.find_first_of(",\n", first);
        text.replace(first, end - first, value);
        return errorMessage<InputError>([&] { parseLearnedModelJson(text, "RUN/na/model.json"); });
    };
    // 2³² + 2 points would be 2 in an int.
    const std::string points = with("points", "4294967298");
    EXPECT_TRUE(contains(points, "RUN/na/model.json: \"points\" is 4294967298")) << points;
    EXPECT_TRUE(contains(points, "2 … 32")) << points;
    const std::string seed = with("seed", "-5");
    EXPECT_TRUE(contains(seed, "\"seed\" is -5, not a whole number in 0 … ")) << seed;
    EXPECT_TRUE(contains(with("seed", "18446744073709551615"), "\"seed\""));
    EXPECT_TRUE(contains(with("population", "4294967356"), "\"population\" is 4294967356"));
    EXPECT_TRUE(contains(with("samples", "0"), "\"samples\" is 0"));
    EXPECT_TRUE(contains(with("F", "1e308"), "\"F\" is 1e+308, not a number in (0, 2]"));
    EXPECT_TRUE(contains(with("Cr", "-0.5"), "\"Cr\""));
    EXPECT_TRUE(contains(with("generations", "-1"), "\"generations\""));
    EXPECT_TRUE(contains(with("found_at_generation", "41"), "0 … 40"));
    EXPECT_TRUE(contains(with("points", "6.0"), "\"points\" is 6.0"));
    // A spread no sample can be drawn from.
    std::string spread = good;
    spread.replace(spread.find("0.02"), 4, "1e308");
    EXPECT_TRUE(contains(errorMessage<InputError>([&] { parseLearnedModelJson(spread, "m"); }),
                         "\"spread\" entry 1 is outside the model's bounds"));
}

TEST(LearnedModel, APathGenomeWhoseStepsLeaveTheStrokeBoxIsRefused) {
    LearnState state = finishedState();
    state.settings.fitness = FitnessKind::Class;
    // Start at the box's right edge and step right: each entry is within its bounds, the path
    // runs to x = 5.9, which decoding would have clamped onto the edge.
    const PathGenomeLayout layout{6};
    std::vector<double> genome(pathGenomeDimension(6), 0.01);
    genome[layout.startX()] = 0.9;
    genome[layout.startY()] = 0.5;
    for (std::size_t s = 0; s < 5; ++s) {
        genome[layout.heading(s)] = 0;
        genome[layout.length(s)] = 1;
    }
    for (std::size_t t = 0; t < 6; ++t) {
        genome[layout.pressure(t)] = 1;
    }
    state.population.bestEver = genome;
    const std::string message = errorMessage<InputError>(
        [&] { parseLearnedModelJson(trajectoryModelJson(state), "RUN/na/model.json"); });
    EXPECT_TRUE(contains(message, "RUN/na/model.json: \"genome\": its mean path's point 3"))
        << message;
    EXPECT_TRUE(contains(message, "too far outside the stroke box")) << message;
    // A mean that strays past the edge, as learnt models' do, is read.
    genome[layout.startX()] = 0.5;
    genome[layout.length(0)] = 0.8;
    for (std::size_t s = 1; s < 5; ++s) {
        genome[layout.length(s)] = 0.0;
    }
    state.population.bestEver = genome;
    EXPECT_NO_THROW(parseLearnedModelJson(trajectoryModelJson(state), "RUN/na/model.json"));
}

// styles.json's values too: a slant is a heading, a sample count a few images.
TEST(LearnedStyles, ValuesOutOfTheirMeaningAreRefusedNamingTheStyleAndTheField) {
    const fs::path folder = freshFolder("learned_styles_values") / "heng";
    fs::create_directories(folder);
    const auto refusal = [&](const std::string& key, const std::string& value) {
        std::map<std::string, std::string> style{{"length_mm", "50"}, {"width_mm", "4"},
                                                 {"slant_deg", "3"},  {"fitness", "0.8"},
                                                 {"samples", "0"},    {"recognised_as_class", "1"}};
        style[key] = value;
        std::string entries;
        for (const auto& [name, text] : style) {
            entries += (entries.empty() ? "" : ", ") + ("\"" + name + "\": " + text);
        }
        std::ofstream(folder / "styles.json")
            << R"({"format": "calligraphy-styles", "styles": [{"source": "model", )" << entries
            << "}]}\n";
        return errorMessage<InputError>([&] { readLearnedStyles(folder); });
    };
    EXPECT_EQ(refusal("fitness", "0.8"), "");  // the good one is read
    const std::string slant = refusal("slant_deg", "1e308");
    EXPECT_TRUE(contains(slant, "styles.json: style 1: \"slant_deg\" is 1e+308")) << slant;
    EXPECT_TRUE(contains(slant, "[-180, 180]")) << slant;
    EXPECT_TRUE(contains(refusal("samples", "4294967298"), "\"samples\" is 4294967298"));
    EXPECT_TRUE(contains(refusal("width_mm", "-1"), "\"width_mm\""));
    EXPECT_TRUE(contains(refusal("recognised_as_class", "2"), "\"recognised_as_class\""));
}

// A new run's styles replace only the images an earlier run wrote (styles/<k>/<NN>.png): what
// a user put in the folder stays, and is named.
TEST(LearnedStyles, AnEarlierRunsImagesGoAndTheUsersFilesStay) {
    const fs::path folder = freshFolder("learned_styles_clear") / "heng";
    const auto put = [](const fs::path& file, const std::string& text) {
        fs::create_directories(file.parent_path());
        std::ofstream(file) << text;
    };
    put(folder / "styles" / "1" / "00.png", "an earlier run's");
    put(folder / "styles" / "5" / "03.png", "an earlier run's fifth style");
    put(folder / "styles" / "notes.txt", "my notes");
    put(folder / "styles" / "1" / "best.png", "my favourite, renamed");
    put(folder / "styles" / "mine" / "00.png", "my own folder");
    LearnedStyle style;
    style.style = {50, 4, 0.1};
    style.samples = {GrayImage(28, 28, 1.0f)};
    writeLearnedStyles(folder, {style});
    EXPECT_TRUE(fs::exists(folder / "styles" / "1" / "00.png"));
    EXPECT_FALSE(fs::exists(folder / "styles" / "5"));
    EXPECT_EQ(readLearnedStyles(folder).size(), 1u);
    const std::vector<fs::path> kept = foreignStyleFiles(folder);
    const std::vector<fs::path> expected{folder / "styles" / "1" / "best.png",
                                         folder / "styles" / "mine" / "00.png",
                                         folder / "styles" / "notes.txt"};
    EXPECT_EQ(kept, expected);
    std::ifstream notes(folder / "styles" / "notes.txt");
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(notes), {}), "my notes");
    EXPECT_TRUE(fs::exists(folder / "styles" / "mine" / "00.png"));
}
