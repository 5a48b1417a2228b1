// SPDX-License-Identifier: Apache-2.0
// The checkpoint codec (learning/learn_checkpoint.h): sealed like the model and dataset files,
// and every value a run cannot have made refused on reading, with the reason.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/sealed_file.h"
#include "core/settings_table.h"
#include "learning/learn_checkpoint.h"
#include "support/short_run.h"
#include "support/test_files.h"

using namespace calligraphy;
using calligraphy::testing::contains;
using calligraphy::testing::errorMessage;

namespace {

// A real state: a short run (an untrained evaluator is enough for the codec).
const LearnState& realState() {
    static const LearnState state = calligraphy::testing::shortPaperRun(6, 5, 2, 4);
    return state;
}

std::string refusal(const LearnState& state) {
    return errorMessage<InputError>(
        [&] { decodeCheckpoint(encodeCheckpoint(state), "RUN/na/checkpoint"); });
}

SealedFormat checkpointFormat(std::uint32_t version) {
    return {{'C', 'S', 'L', 'E', 'A', 'R', 'N', '\x1a'}, version, "checkpoint", "checkpoint"};
}

// The checkpoint's payload as version 3 wrote it, before the islands: without the two varints
// (islands, migration interval) that follow the fitness kind. They are found as the one byte
// that changes with the interval and the one before it (both below 128: one byte each).
std::vector<std::uint8_t> payloadWithoutIslands(const LearnState& state) {
    constexpr std::size_t kHeader = 20;  // magic, version, size, CRC-32
    const std::vector<std::uint8_t> bytes = encodeCheckpoint(state);
    LearnState other = state;
    other.settings.migrationInterval += 1;
    const std::vector<std::uint8_t> changed = encodeCheckpoint(other);
    std::size_t at = kHeader;
    while (bytes[at] == changed[at]) {
        ++at;
    }
    std::vector<std::uint8_t> payload(bytes.begin() + kHeader, bytes.end());
    payload.erase(payload.begin() + static_cast<std::ptrdiff_t>(at - kHeader - 1),
                  payload.begin() + static_cast<std::ptrdiff_t>(at - kHeader + 1));
    return payload;
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

TEST(LearnCheckpoint, RoundTripsARealState) {
    const std::vector<std::uint8_t> bytes = encodeCheckpoint(realState());
    EXPECT_EQ(std::memcmp(bytes.data(), "CSLEARN\x1a", 8), 0);
    EXPECT_EQ(encodeCheckpoint(decodeCheckpoint(bytes, "c")), bytes);
}

TEST(LearnCheckpoint, IsSealed) {
    std::vector<std::uint8_t> bytes = encodeCheckpoint(realState());
    bytes[bytes.size() / 2] ^= 0x10;
    EXPECT_TRUE(contains(errorMessage<InputError>([&] { decodeCheckpoint(bytes, "cp"); }),
                         "cp: checksum mismatch"));
    bytes = encodeCheckpoint(realState());
    bytes.pop_back();
    EXPECT_TRUE(
        contains(errorMessage<InputError>([&] { decodeCheckpoint(bytes, "cp"); }), "truncated"));
    bytes = encodeCheckpoint(realState());
    bytes[8] = 9;  // the format version
    EXPECT_TRUE(contains(errorMessage<InputError>([&] { decodeCheckpoint(bytes, "cp"); }),
                         "version 9 is not supported"));
}

TEST(LearnCheckpoint, AVersionOneCheckpointIsNamedAsSuch) {
    std::vector<std::uint8_t> old = {'C', 'S', 'L', 'E', 'A', 'R', 'N', '\n', 1, 0, 0, 0};
    const std::string message = errorMessage<InputError>([&] { decodeCheckpoint(old, "cp"); });
    EXPECT_TRUE(contains(message, "cp: is a checkpoint of format version 1")) << message;
    EXPECT_TRUE(contains(message, "without --resume")) << message;
}

TEST(LearnCheckpoint, RefusesNonFiniteAndOutOfBoundsValues) {
    LearnState state = realState();
    state.population.members[2][3] = kNaN;
    EXPECT_TRUE(contains(refusal(state), "non-finite member value")) << refusal(state);
    state = realState();
    state.population.members[0][0] = 1e308;
    EXPECT_TRUE(contains(refusal(state), "member 1 outside the trajectory model's bounds"));
    state = realState();
    state.population.members[4][20] = -0.5;  // a negative spread
    EXPECT_TRUE(contains(refusal(state), "member 5 outside"));
    state = realState();
    state.population.bestEverFitness = kInf;  // would write null into model.json
    EXPECT_TRUE(contains(refusal(state), "non-finite best fitness"));
    state = realState();
    state.population.fitness[1] = kNaN;
    EXPECT_TRUE(contains(refusal(state), "non-finite fitness value"));
    state = realState();
    state.population.bestEver[0] = -1e308;
    EXPECT_TRUE(contains(refusal(state), "the best model outside"));
    state = realState();
    state.history[1].mean = kNaN;
    EXPECT_TRUE(contains(refusal(state), "non-finite history value"));
    state = realState();
    state.bestSamples[0].pixels[5] = static_cast<float>(kInf);
    EXPECT_TRUE(contains(refusal(state), "non-finite pixel"));
    state = realState();
    state.settings.F = kNaN;
    EXPECT_TRUE(contains(refusal(state), "bad settings"));
    state = realState();
    state.settings.Cr = 2;
    EXPECT_TRUE(contains(refusal(state), "bad settings"));
}

// Every limited setting a checkpoint stores is held to core/settings_table.h's range, the one
// `learn` and run.json accept: just outside either end, and far outside (1,000 points, 100,000
// samples, a seed of 2^64 − 1), the checkpoint is refused naming the setting and the table's
// bound.
TEST(LearnCheckpoint, RefusesSettingsOutsideTheTable) {
    struct Row {
        const Setting& setting;
        const char* what;
        void (*set)(LearnSettings&, std::uint64_t);
    };
    const std::vector<Row> rows{
        {settings::kGenerations, "generations G",
         [](LearnSettings& s, std::uint64_t v) { s.generations = static_cast<int>(v); }},
        {settings::kPopulation, "population size Np",
         [](LearnSettings& s, std::uint64_t v) { s.populationSize = static_cast<int>(v); }},
        {settings::kSamples, "samples per model l",
         [](LearnSettings& s, std::uint64_t v) { s.samples = static_cast<int>(v); }},
        {settings::kPoints, "trajectory points T",
         [](LearnSettings& s, std::uint64_t v) { s.points = static_cast<int>(v); }},
        {settings::kIslands, "number of islands",
         [](LearnSettings& s, std::uint64_t v) { s.islands = static_cast<int>(v); }},
        {settings::kMigrationInterval, "migration interval",
         [](LearnSettings& s, std::uint64_t v) { s.migrationInterval = static_cast<int>(v); }},
        {settings::kSeed, "seed", [](LearnSettings& s, std::uint64_t v) { s.seed = v; }},
    };
    for (const Row& row : rows) {
        const auto maximum = static_cast<std::uint64_t>(row.setting.integerMaximum);
        std::vector<std::uint64_t> above{maximum + 1, maximum * 2 + 1};
        if (&row.setting == &settings::kSamples) {
            above.push_back(100000);  // what the checkpoint's own bound let through
        } else if (&row.setting == &settings::kPoints) {
            above.push_back(1000);
        } else if (&row.setting == &settings::kSeed) {
            above.push_back(std::numeric_limits<std::uint64_t>::max());
        }
        for (const std::uint64_t value : above) {
            LearnState state = realState();
            row.set(state.settings, value);
            const std::string message = refusal(state);
            EXPECT_TRUE(contains(message, "RUN/na/checkpoint: has bad settings: ")) << message;
            EXPECT_TRUE(contains(
                message, std::string(row.what) + " must be at most " + std::to_string(maximum)))
                << row.setting.key << " = " << value << " → " << message;
        }
        if (row.setting.integerMinimum > 0) {
            LearnState state = realState();
            row.set(state.settings, static_cast<std::uint64_t>(row.setting.integerMinimum - 1));
            const std::string message = refusal(state);
            EXPECT_TRUE(contains(message, std::string(row.what) + " must be at least " +
                                              std::to_string(row.setting.integerMinimum)))
                << row.setting.key << " → " << message;
        }
    }
    LearnState edge = realState();  // the table's largest seed is a seed a run can have
    edge.settings.seed = static_cast<std::uint64_t>(settings::kMaxSeed);
    EXPECT_EQ(decodeCheckpoint(encodeCheckpoint(edge), "c").settings.seed, edge.settings.seed);
}

TEST(LearnCheckpoint, RefusesInconsistentCounts) {
    LearnState state = realState();
    state.population.generation = 7;  // beyond G = 6
    for (int g = 5; g <= 7; ++g) {
        DeLogLine line = state.history.back();
        line.generation = g;
        state.history.push_back(line);
    }
    EXPECT_TRUE(contains(refusal(state), "at generation 7, beyond its G = 6")) << refusal(state);
    state = realState();
    state.history.pop_back();
    EXPECT_TRUE(contains(refusal(state), "history of 3 lines for generation 4"));
    state = realState();
    state.history[2].generation = 9;
    EXPECT_TRUE(contains(refusal(state), "history line 3 for generation 9"));
    state = realState();
    state.population.members.pop_back();
    EXPECT_TRUE(contains(refusal(state), "population of another size than its Np = 5"));
    state = realState();
    state.population.members[1].push_back(0.0);
    EXPECT_TRUE(contains(refusal(state), "impossible member size 37"));
    state = realState();
    state.population.bestEverGeneration = 5;
    EXPECT_TRUE(contains(refusal(state), "after its generation 4"));
    state = realState();
    state.bestSamples.pop_back();
    EXPECT_TRUE(contains(refusal(state), "samples of its best model, not l = 2"));
    state = realState();
    state.stages.push_back(state.stages.back());
    EXPECT_TRUE(contains(refusal(state), "stage images at generation 4"));
    state = realState();
    state.stages.back() = GrayImage(29, 28);
    EXPECT_TRUE(contains(refusal(state), "an image of 29×28"));
}

TEST(LearnCheckpoint, AHugeHistoryIsRefusedBeforeAllocating) {
    // G and the generation say 10^8 lines; the bytes hold four. The count is checked against
    // the bytes left, so this takes microseconds, not gigabytes.
    LearnState state = realState();
    state.settings.generations = 100000000;
    state.population.generation = 100000000;
    const auto begin = std::chrono::steady_clock::now();
    const std::string message = refusal(state);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    EXPECT_TRUE(contains(message, "history of")) << message;
    EXPECT_LT(seconds, 1.0);
}

// The style archive (learning/style_archive.h) travels in the checkpoint: its elites in cell
// order, each model inside the bounds; a version 2 checkpoint, made before it, still reads.
TEST(LearnCheckpoint, CarriesTheStyleArchiveAndReadsVersionTwo) {
    LearnState state = realState();
    const std::vector<double> model = state.population.members[0];
    state.styleElites = {{3, 0.4, {40, 4, 0.1}, model}, {17, 0.5, {55, 5, -0.2}, model}};
    state.styleVariants = {{17, 0.45, {54, 5.2, -0.25}, model}};
    const LearnState back = decodeCheckpoint(encodeCheckpoint(state), "c");
    ASSERT_EQ(back.styleElites.size(), 2u);
    EXPECT_EQ(back.styleElites[1].cell, 17);
    EXPECT_DOUBLE_EQ(back.styleElites[1].style.lengthMm, 55);
    EXPECT_EQ(back.styleElites[0].model, model);
    ASSERT_EQ(back.styleVariants.size(), 1u);
    EXPECT_DOUBLE_EQ(back.styleVariants[0].fitness, 0.45);

    LearnState disordered = state;
    std::swap(disordered.styleElites[0], disordered.styleElites[1]);
    EXPECT_TRUE(contains(refusal(disordered), "style elites out of order")) << refusal(disordered);
    LearnState outside = state;
    outside.styleVariants[0].model[0] = 1e9;
    EXPECT_TRUE(contains(refusal(outside), "outside the trajectory model's bounds"));
    LearnState badCell = state;
    badCell.styleElites[1].cell = kStyleCells;
    EXPECT_TRUE(contains(refusal(badCell), "style cell")) << refusal(badCell);

    // Version 2: the same payload without the islands and the two archive lists.
    const LearnState plain = realState();
    std::vector<std::uint8_t> payload = payloadWithoutIslands(plain);
    ASSERT_EQ(payload[payload.size() - 1], 0);  // no variants
    ASSERT_EQ(payload[payload.size() - 2], 0);  // no elites (the paper's fitness)
    payload.resize(payload.size() - 2);
    const LearnState old = decodeCheckpoint(sealPayload(checkpointFormat(2), payload), "old");
    EXPECT_TRUE(old.styleElites.empty());
    EXPECT_EQ(old.settings.islands, 1);
    EXPECT_EQ(old.population.members, plain.population.members);
}

// The islands (DeSettings::islands) travel in the checkpoint with their interval, and every
// island's members with them; a version 3 checkpoint, made before them, is one population.
TEST(LearnCheckpoint, CarriesTheIslandsAndReadsVersionThree) {
    LearnState state = realState();
    state.settings.islands = 3;
    state.settings.migrationInterval = 7;
    const std::vector<std::vector<double>> members = state.population.members;
    const std::vector<double> fitness = state.population.fitness;
    for (int k = 1; k < 3; ++k) {
        state.population.members.insert(state.population.members.end(), members.begin(),
                                        members.end());
        state.population.fitness.insert(state.population.fitness.end(), fitness.begin(),
                                        fitness.end());
    }
    const LearnState back = decodeCheckpoint(encodeCheckpoint(state), "c");
    EXPECT_EQ(back.settings, state.settings);
    EXPECT_EQ(back.settings.migrationInterval, 7);
    EXPECT_EQ(back.population.members.size(), 3 * members.size());
    EXPECT_EQ(encodeCheckpoint(back), encodeCheckpoint(state));

    LearnState oneIslandShort = state;  // the members of one island for three
    oneIslandShort.population.members = members;
    oneIslandShort.population.fitness = fitness;
    EXPECT_TRUE(contains(refusal(oneIslandShort), "on 3 islands")) << refusal(oneIslandShort);
    LearnState tooMany = realState();
    tooMany.settings.islands = static_cast<int>(settings::kIslands.integerMaximum) + 1;
    EXPECT_TRUE(contains(refusal(tooMany), "islands")) << refusal(tooMany);

    const LearnState plain = realState();
    const LearnState v3 =
        decodeCheckpoint(sealPayload(checkpointFormat(3), payloadWithoutIslands(plain)), "v3");
    EXPECT_EQ(v3.settings.islands, 1);
    EXPECT_EQ(v3.population.members, plain.population.members);
    EXPECT_EQ(encodeCheckpoint(v3), encodeCheckpoint(plain));
}

// A style is a length, a width and a heading a stroke can have (learning/stroke_style.h): a
// finite 1e308 is still no slant.
TEST(LearnCheckpoint, RefusesStylesOutsideWhatAStyleCanBe) {
    LearnState state = realState();
    const std::vector<double> model = state.population.members[0];
    state.styleElites = {{3, 0.4, {40, 4, 0.1}, model}};
    LearnState slant = state;
    slant.styleElites[0].style.slant = 1e308;
    EXPECT_TRUE(contains(refusal(slant), "style slant (rad)")) << refusal(slant);
    LearnState length = state;
    length.styleElites[0].style.lengthMm = -3;
    EXPECT_TRUE(contains(refusal(length), "style length (mm)")) << refusal(length);
    LearnState width = state;
    width.styleElites[0].style.widthMm = 1e9;
    EXPECT_TRUE(contains(refusal(width), "style width (mm)")) << refusal(width);
}
