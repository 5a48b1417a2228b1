#include "learning/stroke_learner.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/errors.h"

namespace calligraphy {

namespace {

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

TrajectoryModel bestModel(const LearnState& state) {
    return decodeTrajectoryModel(state.population.bestEver,
                                 trajectoryEncodingFor(state.settings.fitness));
}

std::string trajectoryModelJson(const LearnState& state) {
    const TrajectoryModel model = bestModel(state);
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
        {"encoding", trajectoryEncodingName(model.encoding)},
        {"fitness", state.population.bestEverFitness},
        {"found_at_generation", state.population.bestEverGeneration},
        {"generations", state.population.generation},
        {"population", s.populationSize},
        {"samples", s.samples},
        {"F", s.F},
        {"Cr", s.Cr},
        {"seed", s.seed},
    };
    if (model.encoding == TrajectoryEncoding::Path) {
        json["genome"] = model.genome;  // what samples are drawn from (learning/path_genome.h)
    }
    return json.dump(2) + "\n";
}

}  // namespace calligraphy
