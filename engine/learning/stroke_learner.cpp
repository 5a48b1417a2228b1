#include "learning/stroke_learner.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/byte_stream.h"
#include "core/errors.h"

namespace calligraphy {

namespace {

constexpr char kCheckpointMagic[8] = {'C', 'S', 'L', 'E', 'A', 'R', 'N', '\n'};
constexpr std::uint32_t kCheckpointVersion = 2;

void putDouble(ByteWriter& out, double value) {
    out.raw(&value, sizeof value);  // IEEE 754 little-endian (x86-64, AArch64)
}
double getDouble(ByteReader& in) {
    double value = 0;
    std::memcpy(&value, in.take(sizeof value), sizeof value);
    return value;
}
void putVector(ByteWriter& out, const std::vector<double>& values) {
    out.varint(values.size());
    for (const double v : values) {
        putDouble(out, v);
    }
}
std::vector<double> getVector(ByteReader& in, std::size_t limit) {
    std::vector<double> values(in.bounded(limit, "vector size"));
    for (double& v : values) {
        v = getDouble(in);
    }
    return values;
}
void putImages(ByteWriter& out, const std::vector<GrayImage>& images) {
    out.varint(images.size());
    for (const GrayImage& image : images) {
        out.varint(static_cast<std::uint64_t>(image.width));
        out.varint(static_cast<std::uint64_t>(image.height));
        out.raw(image.pixels.data(), image.pixels.size() * sizeof(float));
    }
}
std::vector<GrayImage> getImages(ByteReader& in) {
    std::vector<GrayImage> images(in.bounded(100000, "image count"));
    for (GrayImage& image : images) {
        const int w = static_cast<int>(in.bounded(4096, "image width"));
        const int h = static_cast<int>(in.bounded(4096, "image height"));
        image = GrayImage(w, h);
        std::memcpy(image.pixels.data(), in.take(image.pixels.size() * sizeof(float)),
                    image.pixels.size() * sizeof(float));
    }
    return images;
}

// The settings are checked before the fitness member is built from them.
const StrokeWriter& checkedWriter(const LearnSettings& settings, const StrokeWriter& writer);

std::string withValue(const char* what, long value) {
    std::string text = std::to_string(value);
    return std::string(what) + " (got " + text + ")";
}

}  // namespace

void checkLearnSettings(const LearnSettings& s) {
    if (s.generations < 1) {
        throw InputError(
            withValue("the number of generations G must be at least 1", s.generations));
    }
    if (s.populationSize < 4) {
        throw InputError(
            withValue("the population size Np must be at least 4 for DE/rand/1", s.populationSize));
    }
    if (s.samples < 1) {
        throw InputError(withValue("the samples per model l must be at least 1", s.samples));
    }
    if (s.points < 2) {
        throw InputError(withValue("the trajectory points T must be at least 2", s.points));
    }
    try {
        checkDeSettings(learnerDeSettings(s));
    } catch (const std::invalid_argument& error) {
        throw InputError(error.what());
    }
}

DeSettings learnerDeSettings(const LearnSettings& settings) {
    DeSettings de;
    de.F = settings.F;
    de.Cr = settings.Cr;
    de.populationSize = settings.populationSize;
    de.seed = settings.seed;
    de.repair = BoundRepair::BounceBack;
    de.reevaluateTargets = true;
    return de;
}

int stageGeneration(int stage, int generations) {
    const long value = std::lround(static_cast<double>(stage) * generations / kLearningStages);
    return static_cast<int>(std::max(1L, value));
}

std::vector<std::uint8_t> encodeCheckpoint(const LearnState& state) {
    ByteWriter out;
    out.raw(kCheckpointMagic, sizeof kCheckpointMagic);
    out.u32(kCheckpointVersion);
    const LearnSettings& s = state.settings;
    out.string(strokeClassInfo(s.stroke).id);
    out.varint(static_cast<std::uint64_t>(s.generations));
    out.varint(static_cast<std::uint64_t>(s.populationSize));
    out.varint(static_cast<std::uint64_t>(s.samples));
    out.varint(static_cast<std::uint64_t>(s.points));
    putDouble(out, s.F);
    putDouble(out, s.Cr);
    out.varint(s.seed);
    out.string(pointOrderName(s.order));
    out.string(writerKindName(s.writer));
    out.string(fitnessKindName(s.fitness));

    const DePopulation& p = state.population;
    out.varint(static_cast<std::uint64_t>(p.generation));
    out.varint(p.evaluations);
    out.varint(p.members.size());
    for (const auto& member : p.members) {
        putVector(out, member);
    }
    putVector(out, p.fitness);
    putVector(out, p.bestEver);
    putDouble(out, p.bestEverFitness);
    out.varint(static_cast<std::uint64_t>(p.bestEverGeneration));

    out.varint(state.history.size());
    for (const DeLogLine& line : state.history) {
        out.varint(static_cast<std::uint64_t>(line.generation));
        out.varint(line.evaluations);
        for (const double v : {line.best, line.mean, line.min, line.max, line.spread}) {
            putDouble(out, v);
        }
    }
    putImages(out, state.bestSamples);
    putImages(out, state.stages);
    return out.take();
}

LearnState decodeCheckpoint(const std::vector<std::uint8_t>& bytes, const std::string& source) {
    ByteReader in(bytes.data(), bytes.size(), source);
    if (std::memcmp(in.take(sizeof kCheckpointMagic), kCheckpointMagic, sizeof kCheckpointMagic) !=
        0) {
        in.fail("is not a learning checkpoint (bad magic)");
    }
    if (const std::uint32_t version = in.u32(); version != kCheckpointVersion) {
        in.fail("has checkpoint format version " + std::to_string(version) + ", this build reads " +
                std::to_string(kCheckpointVersion));
    }
    LearnState state;
    LearnSettings& s = state.settings;
    const std::string id = in.string();
    const auto stroke = strokeClassFromId(id);
    if (!stroke) {
        in.fail("names an unknown stroke class '" + id + "'");
    }
    s.stroke = *stroke;
    s.generations = static_cast<int>(in.bounded(100000000, "generations"));
    s.populationSize = static_cast<int>(in.bounded(1000000, "population size"));
    s.samples = static_cast<int>(in.bounded(1000000, "samples"));
    s.points = static_cast<int>(in.bounded(100000, "points"));
    s.F = getDouble(in);
    s.Cr = getDouble(in);
    s.seed = in.varint();
    s.order = pointOrderFromName(in.string());
    s.writer = writerKindFromName(in.string());
    s.fitness = fitnessKindFromName(in.string());

    DePopulation& p = state.population;
    p.generation = static_cast<int>(in.bounded(100000000, "generation"));
    p.evaluations = in.varint();
    const std::size_t d = 6u * static_cast<std::size_t>(s.points);
    p.members.resize(in.bounded(1000000, "population size"));
    for (auto& member : p.members) {
        member = getVector(in, d);
    }
    p.fitness = getVector(in, p.members.size());
    p.bestEver = getVector(in, d);
    p.bestEverFitness = getDouble(in);
    p.bestEverGeneration = static_cast<int>(in.bounded(100000000, "best generation"));

    state.history.resize(in.bounded(100000000, "history length"));
    for (DeLogLine& line : state.history) {
        line.generation = static_cast<int>(in.bounded(100000000, "generation"));
        line.evaluations = in.varint();
        for (double* v : {&line.best, &line.mean, &line.min, &line.max, &line.spread}) {
            *v = getDouble(in);
        }
    }
    state.bestSamples = getImages(in);
    state.stages = getImages(in);
    if (in.remaining() != 0) {
        in.fail("has " + std::to_string(in.remaining()) + " unexpected bytes at its end");
    }
    bool consistent = p.members.size() == static_cast<std::size_t>(s.populationSize) &&
                      p.fitness.size() == p.members.size() && p.bestEver.size() == d &&
                      state.history.size() == static_cast<std::size_t>(p.generation);
    for (const auto& member : p.members) {
        consistent = consistent && member.size() == d;
    }
    if (!consistent) {
        in.fail("holds a population inconsistent with its settings");
    }
    return state;
}

namespace {
const StrokeWriter& checkedWriter(const LearnSettings& settings, const StrokeWriter& writer) {
    checkLearnSettings(settings);
    return writer;
}
}  // namespace

StrokeLearner::StrokeLearner(const LearnSettings& settings, const StrokeWriter& writer,
                             StrokeEvaluator& evaluator)
    : fitness_(checkedWriter(settings, writer), evaluator, settings.points, settings.samples,
               settings.order, settings.fitness) {
    if (evaluator.strokeClass() != settings.stroke) {
        throw InputError(std::string("the evaluator is for class '") +
                         std::string(strokeClassInfo(evaluator.strokeClass()).id) +
                         "', the run learns '" + std::string(strokeClassInfo(settings.stroke).id) +
                         "'");
    }
    state_.settings = settings;
}

void StrokeLearner::start() {
    const auto begin = std::chrono::steady_clock::now();
    state_.population = initialiseDe(fitness_, learnerDeSettings(state_.settings));
    state_.history.clear();
    state_.stages.clear();
    state_.bestSamples = fitness_.bestSamples();
    totalSeconds_ +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
}

void StrokeLearner::resume(LearnState state) {
    const LearnSettings& a = state.settings;
    const LearnSettings& b = state_.settings;
    if (a.stroke != b.stroke || a.populationSize != b.populationSize || a.samples != b.samples ||
        a.points != b.points || a.F != b.F || a.Cr != b.Cr || a.seed != b.seed ||
        a.order != b.order || a.writer != b.writer || a.generations != b.generations ||
        a.fitness != b.fitness) {
        // G too: the 15 stages are placed at fractions of G, so a run cannot be stretched.
        throw InputError(
            "the checkpoint was made with other settings (class, G, Np, l, T, F, Cr, seed, order, "
            "writer or fitness); give the same ones, or start afresh without --resume");
    }
    state_ = std::move(state);
    fitness_.setBestSamples(state_.bestSamples);
}

DeLogLine StrokeLearner::step() {
    const auto begin = std::chrono::steady_clock::now();
    // The population changes only after the whole batch is scored, so an interruption
    // (GenerationInterrupted from the fitness) leaves the state untouched.
    fitness_.setInterrupt(interrupt_);
    DeLogLine line;
    try {
        line = evolveDeGeneration(fitness_, learnerDeSettings(state_.settings), state_.population);
    } catch (...) {
        fitness_.setInterrupt(nullptr);
        throw;
    }
    fitness_.setInterrupt(nullptr);
    state_.history.push_back(line);
    state_.bestSamples = fitness_.bestSamples();
    recordStages();
    totalSeconds_ +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    return line;
}

void StrokeLearner::recordStages() {
    const int g = state_.population.generation;
    while (static_cast<int>(state_.stages.size()) < kLearningStages &&
           stageGeneration(static_cast<int>(state_.stages.size()) + 1,
                           state_.settings.generations) <= g) {
        state_.stages.push_back(state_.bestSamples.front());
    }
}

std::vector<GrayImage> StrokeLearner::gallery(int count, std::vector<double>* scores,
                                              std::vector<SampleMeasure>* measures) {
    return fitness_.writeSamples(state_.population.bestEver, count,
                                 mix64(state_.settings.seed ^ 0x67616c6c657279ull), scores,
                                 measures);
}

std::string trajectoryModelJson(const LearnState& state) {
    const TrajectoryModel model = decodeTrajectoryModel(state.population.bestEver);
    nlohmann::json mean = nlohmann::json::array(), spread = nlohmann::json::array();
    for (std::size_t t = 0; t < model.mean.size(); ++t) {
        mean.push_back({model.mean[t].x, model.mean[t].y, model.mean[t].pressure});
        spread.push_back({model.spread[t].x, model.spread[t].y, model.spread[t].pressure});
    }
    const LearnSettings& s = state.settings;
    nlohmann::json json = {
        {"format", "calligraphy-trajectory-model"},
        {"version", 1},
        {"class", std::string(strokeClassInfo(s.stroke).id)},
        {"order", pointOrderName(s.order)},
        {"writer", writerKindName(s.writer)},
        {"fitness_kind", fitnessKindName(s.fitness)},
        {"points", s.points},
        {"mean", mean},
        {"spread", spread},
        {"fitness", state.population.bestEverFitness},
        {"found_at_generation", state.population.bestEverGeneration},
        {"generations", state.population.generation},
        {"population", s.populationSize},
        {"samples", s.samples},
        {"F", s.F},
        {"Cr", s.Cr},
        {"seed", s.seed},
    };
    return json.dump(2) + "\n";
}

}  // namespace calligraphy
