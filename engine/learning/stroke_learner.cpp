#include "learning/stroke_learner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/errors.h"
#include "core/seed_salts.h"
#include "learning/model_gallery.h"

namespace calligraphy {

namespace {

// The settings are checked before the fitness member is built from them.
const StrokeWriter& checkedWriter(const LearnSettings& settings, const StrokeWriter& writer);

// "the trajectory points T must be at least 2 (got 1)", naming the bound of the table's range
// that was crossed.
void checkBound(long value, const Setting& setting, const std::string& what) {
    const char* side = value < setting.integerMinimum ? "at least " : "at most ";
    const std::int64_t bound =
        value < setting.integerMinimum ? setting.integerMinimum : setting.integerMaximum;
    if (!setting.accepts(std::int64_t{value})) {
        throw InputError(what + " must be " + side + std::to_string(bound) + " (got " +
                         std::to_string(value) + ")");
    }
}

void checkNumber(double value, const Setting& setting, const std::string& what) {
    if (!setting.accepts(value)) {
        std::ostringstream got;
        got << value;
        throw InputError(what + " must be in " + setting.rangeText() + " (got " + got.str() + ")");
    }
}

}  // namespace

bool LearnSettings::operator==(const LearnSettings& o) const {
    return stroke == o.stroke && generations == o.generations &&
           populationSize == o.populationSize && samples == o.samples && points == o.points &&
           F == o.F && Cr == o.Cr && seed == o.seed && order == o.order && writer == o.writer &&
           fitness == o.fitness;
}

void checkLearnSettings(const LearnSettings& s) {
    checkBound(s.generations, settings::kGenerations, "the number of generations G");
    checkBound(s.populationSize, settings::kPopulation, "the population size Np");
    checkBound(s.samples, settings::kSamples, "the samples per model l");
    checkBound(s.points, settings::kPoints, "the trajectory points T");
    checkNumber(s.F, settings::kF, "the scale factor F");
    checkNumber(s.Cr, settings::kCr, "the crossover rate Cr");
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
    if (state.settings != state_.settings) {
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
    // (GenerationInterrupted from the fitness) leaves it untouched; one during the final
    // selection, after the last generation evolved, puts the generation back, to be redone.
    const DePopulation before = state_.population;
    fitness_.setInterrupt(interrupt_);
    DeLogLine line;
    try {
        line = evolveDeGeneration(fitness_, learnerDeSettings(state_.settings), state_.population);
        if (state_.settings.fitness == FitnessKind::Class &&
            state_.population.generation == state_.settings.generations) {
            selectFinalModel(line);
        }
    } catch (...) {
        fitness_.setInterrupt(nullptr);
        state_.population = before;
        fitness_.setBestSamples(state_.bestSamples);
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

// Algorithm 1 keeps the best model ever evaluated. From l noisy samples that record favours a
// lucky draw: at the quick preset 长撇's was found at generation 11 of 200 and stood, above every
// later member though the population had since improved. The class fitness therefore ends by
// re-scoring the last members and the record from gallery-sized draws, and keeps the best.
void StrokeLearner::selectFinalModel(DeLogLine& line) {
    DePopulation& p = state_.population;
    std::vector<std::vector<double>> candidates = p.members;
    candidates.push_back(p.bestEver);
    const std::vector<double> fitness =
        fitness_.fitnessFrom(candidates, kFinalSelectionSamples,
                             mix64(state_.settings.seed ^ seed_salts::kFinalSelection));
    const std::size_t best = static_cast<std::size_t>(
        std::max_element(fitness.begin(), fitness.end()) - fitness.begin());
    if (best + 1 < candidates.size()) {
        p.bestEver = candidates[best];
        p.bestEverGeneration = p.generation;
    }
    p.bestEverFitness = fitness[best];
    p.evaluations += candidates.size();
    line.best = p.bestEverFitness;
    line.evaluations = p.evaluations;
    const std::vector<GrayImage> samples = fitness_.lastSamplesOf(best);
    fitness_.setBestSamples({samples.begin(), samples.begin() + state_.settings.samples});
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
    return writeModelGallery(fitness_, state_.population.bestEver, count, state_.settings.seed,
                             scores, measures);
}

TrajectoryModel bestModel(const LearnState& state) {
    return decodeTrajectoryModel(state.population.bestEver,
                                 trajectoryEncodingFor(state.settings.fitness));
}

}  // namespace calligraphy
