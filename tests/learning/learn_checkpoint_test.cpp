// The checkpoint codec (learning/learn_checkpoint.h): sealed like the model and dataset files,
// and every value a run cannot have made refused on reading, with the reason.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/errors.h"
#include "core/sealed_file.h"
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

    // Version 2: the same payload without the two archive lists, sealed as version 2.
    const LearnState plain = realState();
    std::vector<std::uint8_t> bytes = encodeCheckpoint(plain);
    ASSERT_EQ(bytes[bytes.size() - 1], 0);  // no variants
    ASSERT_EQ(bytes[bytes.size() - 2], 0);  // no elites (the paper's fitness)
    std::vector<std::uint8_t> payload(bytes.begin() + 20, bytes.end() - 2);
    const SealedFormat version2{
        {'C', 'S', 'L', 'E', 'A', 'R', 'N', '\x1a'}, 2, "checkpoint", "checkpoint"};
    const LearnState old = decodeCheckpoint(sealPayload(version2, payload), "old");
    EXPECT_TRUE(old.styleElites.empty());
    EXPECT_EQ(old.population.members, plain.population.members);
}
