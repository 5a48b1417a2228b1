// SPDX-License-Identifier: Apache-2.0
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
           fitness == o.fitness && islands == o.islands &&
           (islands == 1 || migrationInterval == o.migrationInterval);  // no migration with one
}

void checkLearnSettings(const LearnSettings& s) {
    checkBound(s.generations, settings::kGenerations, "the number of generations G");
    checkBound(s.populationSize, settings::kPopulation, "the population size Np");
    checkBound(s.samples, settings::kSamples, "the samples per model l");
    checkBound(s.points, settings::kPoints, "the trajectory points T");
    checkNumber(s.F, settings::kF, "the scale factor F");
    checkNumber(s.Cr, settings::kCr, "the crossover rate Cr");
    checkBound(s.islands, settings::kIslands, "the number of islands");
    checkBound(s.migrationInterval, settings::kMigrationInterval, "the migration interval");
}

DeSettings learnerDeSettings(const LearnSettings& settings) {
    DeSettings de;
    de.F = settings.F;
    de.Cr = settings.Cr;
    de.populationSize = settings.populationSize;
    de.seed = settings.seed;
    de.repair = BoundRepair::BounceBack;
    de.reevaluateTargets = true;
    de.islands = settings.islands;
    de.migrationInterval = settings.migrationInterval;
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

void StrokeLearner::setGuide(const FitnessGuide& guide) {
    fitness_.setGuide(guide);
    priors_ = guide.priors;
    if (state_.settings.fitness == FitnessKind::Class && guide.priors != nullptr) {
        styleArchive_ = StyleArchive(styleSpread(*guide.priors));
        fitness_.setStyleArchive(&styleArchive_);
    }
}

void StrokeLearner::start() {
    const auto begin = std::chrono::steady_clock::now();
    styleArchive_.restore({});
    state_.population = initialiseDe(fitness_, learnerDeSettings(state_.settings));
    state_.styleElites = styleArchive_.elites();
    state_.styleVariants.clear();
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
            "writer, fitness, islands or migration interval); give the same ones, or start afresh "
            "without --resume");
    }
    state_ = std::move(state);
    fitness_.setBestSamples(state_.bestSamples);
    styleArchive_.restore(state_.styleElites);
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
        styleArchive_.restore(state_.styleElites);
        throw;
    }
    fitness_.setInterrupt(nullptr);
    state_.styleElites = styleArchive_.elites();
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
    // Of the candidates within kFinalFitnessShare of the fittest, the most often read as the
    // class, then the fittest: the class fitness weighs the classifier's probability with
    // everything else, so a model whose strokes are mostly excellent and now and then not the
    // class can outscore one that is always the class. Where no candidate is read as the class
    // in half its samples (a run far from done), the reading says little: the fittest is kept.
    // A candidate with a blob among its samples comes after every one without (where one is
    // without): the auto-encoder's normalised image and the classifier forgive a blob a reader
    // does not.
    const double fittest = *std::max_element(fitness.begin(), fitness.end());
    std::vector<double> share(candidates.size());
    std::vector<int> blobs(candidates.size(), 0);
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        const std::vector<SampleMeasure> measures = fitness_.lastMeasuresOf(i);
        share[i] = fitness[i] >= kFinalFitnessShare * fittest ? shareReadAsClass(measures)
                                                              : -1.0;  // not eligible
        blobs[i] = priors_ != nullptr && share[i] >= 0 ? countInkBlobs(measures, *priors_) : 0;
    }
    const bool byReading = *std::max_element(share.begin(), share.end()) >= 0.5;
    std::size_t best = 0;
    for (std::size_t i = 1; i < candidates.size(); ++i) {
        const bool cleaner =
            byReading && share[i] >= 0 && share[best] >= 0 && (blobs[i] == 0) != (blobs[best] == 0);
        const bool better = cleaner     ? blobs[i] == 0
                            : byReading ? share[i] > share[best] || (share[i] == share[best] &&
                                                                     fitness[i] > fitness[best])
                                        : fitness[i] > fitness[best];
        if (better) {
            best = i;
        }
    }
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
    selectStyleVariants(styleOfSamples(fitness_.lastMeasuresOf(best)), fitness[best],
                        priors_ != nullptr ? meanShapeFidelity(samples, *priors_) : 0.0);
}

// The archive's elites are scored from l noisy samples at whatever generation met them, the
// model from 25: the candidates (other styles, their recorded fitness within reach of the
// model's) are re-scored from 25 fresh samples before any is chosen.
void StrokeLearner::selectStyleVariants(const StrokeStyle& modelStyle, double modelFitness,
                                        double modelFidelity) {
    constexpr std::size_t kCandidates = 16;
    constexpr double kRecordedShare = 0.7;
    if (priors_ == nullptr) {
        return;  // no archive without the class's priors
    }
    const StyleSpread& spread = styleArchive_.spread();
    std::vector<StyleElite> pool;
    for (const StyleElite& elite : styleArchive_.elites()) {
        if (elite.fitness >= kRecordedShare * modelFitness &&
            styleDistance(elite.style, modelStyle, spread) >= kMinStyleDistance) {
            pool.push_back(elite);
        }
    }
    std::stable_sort(pool.begin(), pool.end(), [](const StyleElite& a, const StyleElite& b) {
        return a.fitness > b.fitness;
    });
    pool.resize(std::min(pool.size(), kCandidates));
    std::vector<StyleElite> variants;
    if (!pool.empty()) {
        std::vector<std::vector<double>> models;
        for (const StyleElite& elite : pool) {
            models.push_back(elite.model);
        }
        const std::vector<double> fitness = fitness_.fitnessFrom(
            models, kFinalSelectionSamples, mix64(state_.settings.seed ^ seed_salts::kStyles));
        // A variant must still be the class sample by sample, not only on average: at least
        // kStyleVariantRecognised of its samples read as the class by the classifier and as
        // many inside the real strokes' true-scale size (a short stroke pressed into a blob is
        // read as 短撇 more often than a reader would), no blob among them, and its shapes as
        // close to real strokes' as the model's or the round pen's, whichever is lower: every
        // gate the model passes. Fewer variants rather than a bad one.
        const double fidelityGate = std::min(modelFidelity, priors_->brushwork.roundPenFidelity);
        std::vector<StyleElite> recognised;
        for (std::size_t i = 0; i < pool.size(); ++i) {
            const std::vector<SampleMeasure> measures = fitness_.lastMeasuresOf(i);
            if (shareReadAsClass(measures) >= kStyleVariantRecognised &&
                shareInTrueSize(measures, *priors_) >= kStyleVariantRecognised &&
                countInkBlobs(measures, *priors_) == 0 &&
                meanShapeFidelity(fitness_.lastSamplesOf(i), *priors_) >= fidelityGate) {
                recognised.push_back(
                    {pool[i].cell, fitness[i], styleOfSamples(measures), pool[i].model});
            }
        }
        state_.population.evaluations += pool.size();
        for (const std::size_t i :
             pickStyleVariants(recognised, modelStyle, modelFitness, spread)) {
            variants.push_back(recognised[i]);
        }
    }
    state_.styleVariants = std::move(variants);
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

std::vector<GrayImage> StrokeLearner::styleGallery(std::size_t variant, int count,
                                                   std::vector<SampleMeasure>* measures) {
    return writeModelGallery(fitness_, state_.styleVariants.at(variant).model, count,
                             styleGallerySeed(state_.settings.seed, variant), nullptr, measures);
}

TrajectoryModel bestModel(const LearnState& state) {
    return decodeTrajectoryModel(state.population.bestEver,
                                 trajectoryEncodingFor(state.settings.fitness));
}

}  // namespace calligraphy
