// SPDX-License-Identifier: Apache-2.0
#include "learning/learn_checkpoint.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "core/byte_stream.h"
#include "core/errors.h"
#include "core/sealed_file.h"
#include "core/settings_table.h"
#include "evaluation/autoencoder.h"
#include "learning/stroke_style.h"
#include "learning/trajectory_model.h"

namespace calligraphy {

namespace {

const SealedFormat kCheckpointFormat{{'C', 'S', 'L', 'E', 'A', 'R', 'N', '\x1a'},
                                     kCheckpointFormatVersion,
                                     "learning checkpoint",
                                     "checkpoint"};
// Versions 2 (before the style archive) and 3 (before the islands) are still read.
constexpr std::uint32_t kVersionWithoutStyles = 2;
constexpr std::uint32_t kVersionWithoutIslands = 3;
// Version 1's bare magic, recognised to say what it is.
constexpr char kVersion1Magic[8] = {'C', 'S', 'L', 'E', 'A', 'R', 'N', '\n'};

constexpr double kPi = 3.14159265358979323846;

// A generation count or number within one (the population's, a history line's) is bounded
// by G's range.
constexpr auto kMaxGenerations = static_cast<std::uint64_t>(settings::kGenerations.integerMaximum);
constexpr int kImageSide = AutoEncoder::kImageSize;

// An Integer setting of core/settings_table.h as the checkpoint stores it, held to the table's
// range (what `learn` and run.json accept): "has bad settings: the trajectory points T must be
// at most 32 (got 1000)", worded as checkLearnSettings words it.
std::uint64_t getSetting(ByteReader& in, const Setting& setting, const std::string& what) {
    const std::uint64_t value = in.varint();
    const auto minimum = static_cast<std::uint64_t>(setting.integerMinimum);
    const auto maximum = static_cast<std::uint64_t>(setting.integerMaximum);
    if (value < minimum || value > maximum) {
        in.fail("has bad settings: " + what + " must be " +
                (value < minimum ? "at least " + std::to_string(minimum)
                                 : "at most " + std::to_string(maximum)) +
                " (got " + std::to_string(value) + ")");
    }
    return value;
}
int getIntSetting(ByteReader& in, const Setting& setting, const std::string& what) {
    static_assert(settings::kGenerations.integerMaximum <= std::numeric_limits<int>::max());
    return static_cast<int>(getSetting(in, setting, what));
}

double getFinite(ByteReader& in, const std::string& what) {
    const double value = in.f64();
    if (!std::isfinite(value)) {
        in.fail("has a non-finite " + what);
    }
    return value;
}
// A value within what it means (learning/stroke_style.h): a style of 1e308 mm is no style.
double getWithin(ByteReader& in, double low, double high, const std::string& what) {
    const double value = getFinite(in, what);
    if (value < low || value > high) {
        std::ostringstream range;
        range << "[" << low << ", " << high << "]";
        in.fail("has a " + what + " of " + std::to_string(value) + ", outside " + range.str());
    }
    return value;
}
void putVector(ByteWriter& out, const std::vector<double>& values) {
    out.varint(values.size());
    for (const double v : values) {
        out.f64(v);
    }
}
// A vector of exactly `size` finite values (its count is checked before it is allocated).
std::vector<double> getVector(ByteReader& in, std::size_t size, const std::string& what) {
    if (in.bounded(size, (what + " size").c_str()) != size) {
        in.fail("has a " + what + " of the wrong size (want " + std::to_string(size) + ")");
    }
    std::vector<double> values(size);
    for (double& v : values) {
        v = getFinite(in, what + " value");
    }
    return values;
}
void checkInBounds(ByteReader& in, const std::vector<double>& x, const DeBounds& bounds,
                   const std::string& what) {
    for (std::size_t j = 0; j < x.size(); ++j) {
        if (x[j] < bounds.lower[j] || x[j] > bounds.upper[j]) {
            in.fail("has " + what + " outside the trajectory model's bounds (dimension " +
                    std::to_string(j + 1) + ")");
        }
    }
}
void putImages(ByteWriter& out, const std::vector<GrayImage>& images) {
    out.varint(images.size());
    for (const GrayImage& image : images) {
        out.varint(static_cast<std::uint64_t>(image.width));
        out.varint(static_cast<std::uint64_t>(image.height));
        out.raw(image.pixels.data(), image.pixels.size() * sizeof(float));
    }
}
std::vector<GrayImage> getImages(ByteReader& in, std::size_t limit, const char* what) {
    const std::size_t count = in.bounded(limit, what);
    constexpr std::size_t kImageBytes = sizeof(float) * kImageSide * kImageSide;
    if (count > in.remaining() / kImageBytes) {
        in.fail("is truncated (" + std::to_string(count) + " " + what + ")");
    }
    std::vector<GrayImage> images;
    images.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        const auto w = in.varint();
        const auto h = in.varint();
        if (w != kImageSide || h != kImageSide) {
            in.fail("holds an image of " + std::to_string(w) + "×" + std::to_string(h) +
                    ", not the evaluator's " + std::to_string(kImageSide) + "×" +
                    std::to_string(kImageSide));
        }
        const std::uint8_t* pixels = in.take(kImageBytes);
        GrayImage image(kImageSide, kImageSide);
        std::memcpy(image.pixels.data(), pixels, kImageBytes);
        for (const float v : image.pixels) {
            if (!std::isfinite(v)) {
                in.fail("holds an image with a non-finite pixel");
            }
        }
        images.push_back(std::move(image));
    }
    return images;
}

void putElites(ByteWriter& out, const std::vector<StyleElite>& elites) {
    out.varint(elites.size());
    for (const StyleElite& elite : elites) {
        out.varint(static_cast<std::uint64_t>(elite.cell));
        for (const double v :
             {elite.fitness, elite.style.lengthMm, elite.style.widthMm, elite.style.slant}) {
            out.f64(v);
        }
        putVector(out, elite.model);
    }
}
// At most `limit` elites of models in `bounds`; the archive's (ascending = true) with distinct
// cells in order.
std::vector<StyleElite> getElites(ByteReader& in, std::size_t limit, const DeBounds& bounds,
                                  bool ascending, const char* what) {
    const std::size_t count = in.bounded(limit, what);
    const std::size_t d = bounds.lower.size();
    if (count > in.remaining() / (d * sizeof(double) + 4 * sizeof(double) + 2)) {
        in.fail(std::string("is truncated (") + what + ")");
    }
    std::vector<StyleElite> elites(count);
    for (std::size_t i = 0; i < count; ++i) {
        StyleElite& elite = elites[i];
        elite.cell = static_cast<int>(in.bounded(kStyleCells - 1, "style cell"));
        if (ascending && i > 0 && elite.cell <= elites[i - 1].cell) {
            in.fail(std::string("has ") + what + " out of order (cell " +
                    std::to_string(elite.cell) + ")");
        }
        elite.fitness = getFinite(in, "style fitness");
        elite.style.lengthMm = getWithin(in, 0, kMaxStyleLengthMm, "style length (mm)");
        elite.style.widthMm = getWithin(in, 0, kMaxStyleWidthMm, "style width (mm)");
        elite.style.slant = getWithin(in, -kPi, kPi, "style slant (rad)");
        elite.model = getVector(in, d, "style model");
        checkInBounds(in, elite.model, bounds, std::string(what) + " " + std::to_string(i + 1));
    }
    return elites;
}

int stagesPassed(int generation, int generations) {
    int count = 0;
    while (count < kLearningStages && stageGeneration(count + 1, generations) <= generation) {
        ++count;
    }
    return count;
}

}  // namespace

std::vector<std::uint8_t> encodeCheckpoint(const LearnState& state) {
    ByteWriter out;
    const LearnSettings& s = state.settings;
    out.string(strokeClassInfo(s.stroke).id);
    out.varint(static_cast<std::uint64_t>(s.generations));
    out.varint(static_cast<std::uint64_t>(s.populationSize));
    out.varint(static_cast<std::uint64_t>(s.samples));
    out.varint(static_cast<std::uint64_t>(s.points));
    out.f64(s.F);
    out.f64(s.Cr);
    out.varint(s.seed);
    out.string(pointOrderName(s.order));
    out.string(writerKindName(s.writer));
    out.string(fitnessKindName(s.fitness));
    out.varint(static_cast<std::uint64_t>(s.islands));
    out.varint(static_cast<std::uint64_t>(s.migrationInterval));

    const DePopulation& p = state.population;
    out.varint(static_cast<std::uint64_t>(p.generation));
    out.varint(p.evaluations);
    out.varint(p.members.size());
    for (const auto& member : p.members) {
        putVector(out, member);
    }
    putVector(out, p.fitness);
    putVector(out, p.bestEver);
    out.f64(p.bestEverFitness);
    out.varint(static_cast<std::uint64_t>(p.bestEverGeneration));

    out.varint(state.history.size());
    for (const DeLogLine& line : state.history) {
        out.varint(static_cast<std::uint64_t>(line.generation));
        out.varint(line.evaluations);
        for (const double v : {line.best, line.mean, line.min, line.max, line.spread}) {
            out.f64(v);
        }
    }
    putImages(out, state.bestSamples);
    putImages(out, state.stages);
    putElites(out, state.styleElites);
    putElites(out, state.styleVariants);
    if (out.bytes().size() > std::numeric_limits<std::uint32_t>::max()) {
        throw InputError("the learning state (" + std::to_string(out.bytes().size()) +
                         " bytes) is too large for a checkpoint");
    }
    return sealPayload(kCheckpointFormat, out.take());
}

LearnState decodeCheckpoint(const std::vector<std::uint8_t>& bytes, const std::string& source) {
    if (bytes.size() >= sizeof kVersion1Magic &&
        std::memcmp(bytes.data(), kVersion1Magic, sizeof kVersion1Magic) == 0) {
        throw InputError(source +
                         ": is a checkpoint of format version 1 (before checksums), which this "
                         "build no longer reads; start the run afresh without --resume");
    }
    SealedFormat format = kCheckpointFormat;
    std::uint32_t version = 0;
    if (bytes.size() >= 12) {
        std::memcpy(&version, bytes.data() + 8, sizeof version);  // little-endian, as written
    }
    const bool withStyles = version != kVersionWithoutStyles;
    const bool withIslands = withStyles && version != kVersionWithoutIslands;
    if (version == kVersionWithoutStyles || version == kVersionWithoutIslands) {
        format.version = version;
    }
    const PayloadView payload = openSealedPayload(bytes, format, source);
    ByteReader in(payload.data, payload.size, source);

    LearnState state;
    LearnSettings& s = state.settings;
    const std::string id = in.string();
    const auto stroke = strokeClassFromId(id);
    if (!stroke) {
        in.fail("names an unknown stroke class '" + id + "'");
    }
    s.stroke = *stroke;
    // Every limited setting is checked as it is read (before it sizes anything), against the
    // rows `learn` reads its flags from, so a checkpoint holds nothing `learn` would refuse.
    s.generations = getIntSetting(in, settings::kGenerations, "the number of generations G");
    s.populationSize = getIntSetting(in, settings::kPopulation, "the population size Np");
    s.samples = getIntSetting(in, settings::kSamples, "the samples per model l");
    s.points = getIntSetting(in, settings::kPoints, "the trajectory points T");
    s.F = in.f64();
    s.Cr = in.f64();
    s.seed = getSetting(in, settings::kSeed, "the seed");
    const std::string order = in.string();
    const std::string writer = in.string();
    const std::string fitness = in.string();
    if (withIslands) {
        s.islands = getIntSetting(in, settings::kIslands, "the number of islands");
        s.migrationInterval =
            getIntSetting(in, settings::kMigrationInterval, "the migration interval");
    } else {
        s.islands = 1;  // what the interval is then does not matter: there is no migration
    }
    try {
        s.order = pointOrderFromName(order);
        s.writer = writerKindFromName(writer);
        s.fitness = fitnessKindFromName(fitness);
        checkLearnSettings(s);  // F, Cr (NaN included), and the integers once more
    } catch (const InputError& error) {
        in.fail(std::string("has bad settings: ") + error.what());
    }
    const DeBounds bounds = trajectoryModelBounds(s.points, 1.0, trajectoryEncodingFor(s.fitness));
    const std::size_t d = bounds.lower.size();
    const auto np =
        static_cast<std::size_t>(s.populationSize) * static_cast<std::size_t>(s.islands);

    DePopulation& p = state.population;
    p.generation = static_cast<int>(in.bounded(kMaxGenerations, "generation"));
    if (p.generation > s.generations) {
        in.fail("is at generation " + std::to_string(p.generation) +
                ", beyond its G = " + std::to_string(s.generations));
    }
    p.evaluations = in.varint();
    if (in.bounded(np, "population size") != np) {
        in.fail(
            "holds a population of another size than its Np = " + std::to_string(s.populationSize) +
            (s.islands > 1 ? " on " + std::to_string(s.islands) + " islands" : ""));
    }
    if (np > in.remaining() / (d * sizeof(double))) {
        in.fail("is truncated (population of " + std::to_string(np) + ")");
    }
    p.members.reserve(np);
    for (std::size_t i = 0; i < np; ++i) {
        p.members.push_back(getVector(in, d, "member"));
        checkInBounds(in, p.members.back(), bounds, "member " + std::to_string(i + 1));
    }
    p.fitness = getVector(in, np, "fitness");
    p.bestEver = getVector(in, d, "best model");
    checkInBounds(in, p.bestEver, bounds, "the best model");
    p.bestEverFitness = getFinite(in, "best fitness");
    p.bestEverGeneration = static_cast<int>(in.bounded(kMaxGenerations, "best generation"));
    if (p.bestEverGeneration > p.generation) {
        in.fail("found its best model at generation " + std::to_string(p.bestEverGeneration) +
                ", after its generation " + std::to_string(p.generation));
    }

    const std::size_t lines = in.bounded(static_cast<std::uint64_t>(p.generation), "history");
    constexpr std::size_t kMinLineBytes = 2 + 5 * sizeof(double);
    if (lines != static_cast<std::size_t>(p.generation) || lines > in.remaining() / kMinLineBytes) {
        in.fail("has a history of " + std::to_string(lines) + " lines for generation " +
                std::to_string(p.generation));
    }
    state.history.resize(lines);
    for (std::size_t i = 0; i < lines; ++i) {
        DeLogLine& line = state.history[i];
        line.generation = static_cast<int>(in.bounded(kMaxGenerations, "generation"));
        if (line.generation != static_cast<int>(i + 1)) {
            in.fail("has history line " + std::to_string(i + 1) + " for generation " +
                    std::to_string(line.generation));
        }
        line.evaluations = in.varint();
        for (double* v : {&line.best, &line.mean, &line.min, &line.max, &line.spread}) {
            *v = getFinite(in, "history value");
        }
    }
    state.bestSamples = getImages(in, static_cast<std::size_t>(s.samples), "best samples");
    state.stages = getImages(in, kLearningStages, "stages");
    if (withStyles) {
        state.styleElites = getElites(in, kStyleCells, bounds, true, "style elites");
        state.styleVariants = getElites(in, kMaxStyleVariants, bounds, false, "style variants");
    }
    if (in.remaining() != 0) {
        in.fail("has " + std::to_string(in.remaining()) + " unexpected bytes at its end");
    }
    if (state.bestSamples.size() != static_cast<std::size_t>(s.samples)) {
        in.fail("holds " + std::to_string(state.bestSamples.size()) +
                " samples of its best model, not l = " + std::to_string(s.samples));
    }
    if (static_cast<int>(state.stages.size()) != stagesPassed(p.generation, s.generations)) {
        in.fail("holds " + std::to_string(state.stages.size()) + " stage images at generation " +
                std::to_string(p.generation) + " of " + std::to_string(s.generations));
    }
    return state;
}

}  // namespace calligraphy
