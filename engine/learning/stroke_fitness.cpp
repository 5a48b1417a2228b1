// SPDX-License-Identifier: Apache-2.0
#include "learning/stroke_fitness.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/errors.h"
#include "core/parallel.h"
#include "core/random.h"
#include "learning/path_genome.h"
#include "learning/stroke_style.h"
#include "learning/stroke_type_check.h"
#include "robot/brush.h"

namespace calligraphy {

namespace {
double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

TrajectoryEncoding trajectoryEncodingFor(FitnessKind kind) {
    return kind == FitnessKind::Class ? TrajectoryEncoding::Path : TrajectoryEncoding::Points;
}

const char* fitnessKindName(FitnessKind kind) {
    return kind == FitnessKind::Paper ? "paper" : "class";
}

FitnessKind fitnessKindFromName(const std::string& name) {
    if (name == "paper") {
        return FitnessKind::Paper;
    }
    if (name == "class") {
        return FitnessKind::Class;
    }
    throw InputError("unknown fitness '" + name + "' (expected class or paper)");
}

double shareReadAsClass(const std::vector<SampleMeasure>& samples) {
    if (samples.empty()) {
        return 0;
    }
    const auto ofClass = std::count_if(samples.begin(), samples.end(),
                                       [](const SampleMeasure& m) { return m.readAsClass; });
    return static_cast<double>(ofClass) / static_cast<double>(samples.size());
}

double shareInTrueSize(const std::vector<SampleMeasure>& samples, const StrokePriors& priors) {
    if (samples.empty()) {
        return 0;
    }
    const auto inRange = std::count_if(samples.begin(), samples.end(), [&](const SampleMeasure& m) {
        return extentExcess(m.inkWidthMm, m.inkHeightMm, m.strokeWidthMm, priors) == 0.0 &&
               peakWidthExcess(m.peakWidthMm, priors) == 0.0;
    });
    return static_cast<double>(inRange) / static_cast<double>(samples.size());
}

int countInkBlobs(const std::vector<SampleMeasure>& samples, const StrokePriors& priors) {
    return static_cast<int>(
        std::count_if(samples.begin(), samples.end(), [&](const SampleMeasure& m) {
            return isInkBlob(m.peakWidthMm, m.centreLineMm, priors.brushwork.blob);
        }));
}

double meanWidthAgreement(const std::vector<SampleMeasure>& samples, const StrokePriors& priors) {
    double sum = 0;
    for (const SampleMeasure& m : samples) {
        sum += widthAgreement(m.widthProfileMm, priors.brushwork.widthBand);
    }
    return samples.empty() ? 0.0 : sum / static_cast<double>(samples.size());
}

double meanShapeFidelity(const std::vector<GrayImage>& images, const StrokePriors& priors) {
    double sum = 0;
    for (const GrayImage& image : images) {
        sum += shapeFidelity(image, priors.brushwork.realShapes);
    }
    return images.empty() ? 0.0 : sum / static_cast<double>(images.size());
}

double classSampleQuality(const SampleMeasure& sample, const StrokePriors& priors) {
    return sample.score * (0.02 + 0.98 * sample.classProbability) *
           std::exp(-6.0 * extentExcess(sample.inkWidthMm, sample.inkHeightMm, sample.strokeWidthMm,
                                        priors, 0.08)) *
           std::exp(-6.0 * peakWidthExcess(sample.peakWidthMm, priors, 0.08)) *
           std::exp(-3.0 * turningExcess(sample.turning, priors)) *
           std::exp(-3.0 * std::max(0.0, sample.retrace - 1.1)) * (0.2 + 0.8 * sample.direction) *
           std::exp(-kWidthProfileWeight *
                    widthProfileExcess(sample.widthProfileMm, priors.brushwork.widthBand)) *
           std::pow(sample.shapeFidelity, kShapeFidelityWeight);
}

double classModelFitness(const std::vector<double>& qualities, double diversity,
                         const StrokePriors& priors) {
    double sum = 0;
    for (const double q : qualities) {
        sum += q;
    }
    const double mean = qualities.empty() ? 0.0 : sum / static_cast<double>(qualities.size());
    // Vary as real strokes do: up to 60 % of their diversity is rewarded, beyond 150 % of it
    // the samples are no longer one class's strokes and the reward falls away again.
    const double wanted = 0.6 * priors.realDiversity, most = 1.5 * priors.realDiversity;
    double variety = wanted > 0 ? std::min(1.0, diversity / wanted) : 1.0;
    if (most > 0 && diversity > most) {
        variety *= std::exp(-(diversity / most - 1.0));
    }
    return mean * (0.7 + 0.3 * variety);
}

StrokeFitness::StrokeFitness(const StrokeWriter& writer, StrokeEvaluator& evaluator, int points,
                             int samples, PointOrder order, FitnessKind kind)
    : writer_(writer),
      evaluator_(evaluator),
      points_(points),
      samples_(samples),
      order_(order),
      kind_(kind) {
    trajectoryModelDimension(points, trajectoryEncodingFor(kind));  // checks T
    if (samples < 1) {
        throw std::invalid_argument("The number of samples per model l must be at least 1 (got " +
                                    std::to_string(samples) + ")");
    }
}

void StrokeFitness::setGuide(const FitnessGuide& guide) {
    guide_ = guide;
    medians_ = guide.priors != nullptr ? MedianTable(guide.priors->medians) : MedianTable();
}

namespace {
// The width station nearest to point t of T along the path (evenly spaced in arc fraction).
int pressureStation(std::size_t t, std::size_t points) {
    const double fraction = static_cast<double>(t) / static_cast<double>(points - 1);
    return std::clamp(static_cast<int>(std::floor(fraction * kWidthStations)), 0,
                      kWidthStations - 1);
}
// How far outside the real 10–90 % band a mean pressure may go, as a factor of width; at the
// stroke's two ends only an upper one: a brush may lift at the tip of a taper.
constexpr double kBandPressureMargin = 1.2;
constexpr double kBandEndFloor = 0.4;
}  // namespace

DeBounds classPathBounds(int points, const StrokePriors& priors, const WritingSetup& setup) {
    DeBounds bounds = pathGenomeBounds(points, strokeBoxScale(priors, setup.mapping.gamma),
                                       segmentHeadingRanges(priors, points));
    // No mean pressure deeper than makes the brush as wide as the class's widest real place:
    // a short stroke pressed harder ends in a blob, which the auto-encoder's normalised image
    // forgives. Never below the inner floor, so that the range stays an interval.
    if (setup.mapping.depthPerPressure <= 0) {
        return bounds;
    }
    const auto pressureFor = [&](double widthMm) {
        return depthForRadius(setup.brush, 0.5 * widthMm) / setup.mapping.depthPerPressure;
    };
    const PathGenomeLayout layout{static_cast<std::size_t>(points)};
    if (priors.peakWidthHighMm > 0) {
        const double widest = pressureFor(priors.peakWidthHighMm);
        for (std::size_t t = 0; t < layout.points; ++t) {
            double& upper = bounds.upper[layout.pressure(t)];
            upper = std::clamp(widest, kMinInnerPressure + 0.2, upper);
        }
    }
    const WidthBand& band = priors.brushwork.widthBand;
    if (band.measured) {
        for (std::size_t t = 0; t < layout.points; ++t) {
            const int station = pressureStation(t, layout.points);
            const bool end = t == 0 || t + 1 == layout.points;
            double& lower = bounds.lower[layout.pressure(t)];
            double& upper = bounds.upper[layout.pressure(t)];
            upper = std::clamp(pressureFor(kBandPressureMargin * band.high[station]), lower + 0.2,
                               upper);
            lower = std::clamp(
                pressureFor((end ? kBandEndFloor : 1.0 / kBandPressureMargin) * band.low[station]),
                lower, upper - 0.2);
        }
    }
    return bounds;
}

std::vector<double> strokeShapedMember(int points, const StrokePriors& priors,
                                       const WritingSetup& setup, Random& random) {
    return randomPathGenome(points, classPathBounds(points, priors, setup),
                            priors.lengthLowMm / setup.mapping.gamma, random);
}

std::vector<double> StrokeFitness::initialMember(Random& random) const {
    return strokeShapedMember(points_, *guide_.priors, writer_.setup(), random);
}

DeBounds StrokeFitness::bounds() const {
    if (kind_ == FitnessKind::Class && guide_.priors != nullptr) {
        return classPathBounds(points_, *guide_.priors, writer_.setup());
    }
    return trajectoryModelBounds(points_, 1.0, encoding());
}

std::vector<GrayImage> StrokeFitness::writeBatch(const std::vector<std::vector<double>>& candidates,
                                                 int perCandidate, std::uint64_t seed,
                                                 std::vector<SampleMeasure>& measures) {
    const bool guided = kind_ == FitnessKind::Class;
    if (guided && (guide_.classifier == nullptr || guide_.priors == nullptr)) {
        throw InputError(
            "the class fitness needs the stroke-type classifier and the class's "
            "priors (train them with train-classifier, or choose the paper fitness)");
    }
    const std::size_t l = static_cast<std::size_t>(perCandidate);
    const std::size_t total = candidates.size() * l;
    std::vector<TrajectoryModel> models;
    models.reserve(candidates.size());
    for (const auto& omega : candidates) {
        models.push_back(decodeTrajectoryModelForSampling(omega, encoding()));
    }
    std::vector<GrayImage> images(total);
    std::vector<char> written(total, 0);
    measures.assign(total, SampleMeasure{});
    const std::uint64_t base = mix64(seed);
    const auto writeStart = std::chrono::steady_clock::now();
    const auto interrupted = [this] {
        return interrupt_ != nullptr && interrupt_->load(std::memory_order_relaxed);
    };
    parallelFor(total, [&](std::size_t s) {
        if (interrupted()) {
            return;  // abandoned: nothing below is used
        }
        Random random(base ^ mix64(s));
        const StrokeTrajectory trajectory = sampleTrajectory(models[s / l], order_, random);
        try {
            // One spline for the writing and the motion measure.
            const SmoothPath path(orderedPoints(trajectory));
            WrittenStroke stroke = writer_.writeAlong(trajectory, path, random.next());
            written[s] = stroke.blank ? 0 : 1;
            images[s] = std::move(stroke.scored);
            measures[s].inkWidthMm = stroke.inkWidthMm;
            measures[s].inkHeightMm = stroke.inkHeightMm;
            if (guide_.priors != nullptr && written[s]) {
                const StrokeMotion motion = measureStrokeMotion(path, writer_.setup());
                measures[s].strokeWidthMm = motion.strokeWidthMm;
                measures[s].peakWidthMm = motion.peakWidthMm;
                measures[s].centreLineMm = motion.centreLineMm;
                measures[s].widthProfileMm = motion.widthProfileMm;
                measures[s].retrace = motion.retrace();
                measures[s].direction = medians_.directionAgreement(motion.shape);
                measures[s].turning = totalTurning(motion.shape);
                measures[s].slant = chordHeading(motion.shape);
                const ShapeSet& shapes = guide_.priors->brushwork.trainingShapes;
                if (!shapes.empty()) {
                    measures[s].shapeFidelity = shapes.nearestOverlap(images[s]);
                }
            }
        } catch (const InputError&) {
            written[s] = 0;  // unwritable sample (e.g. collapsed to one point): scores 0
        }
        if (!written[s]) {
            images[s] = GrayImage(28, 28, 0.0f);
        }
    });
    writingSeconds_ += secondsSince(writeStart);
    if (interrupted()) {
        throw GenerationInterrupted();
    }

    const auto scoreStart = std::chrono::steady_clock::now();
    const std::vector<double> scores = evaluator_.score(images);
    std::vector<std::vector<double>> probabilities;
    std::vector<int> labels;  // what the class reads as; none: a classifier of other data
    if (guided) {
        probabilities = guide_.classifier->probabilities(images);
        labels = guide_.classifier->labelsOf(guide_.priors->stroke);
    }
    scoringSeconds_ += secondsSince(scoreStart);
    for (std::size_t s = 0; s < total; ++s) {
        SampleMeasure& m = measures[s];
        m.score = written[s] ? scores[s] : 0.0;
        if (guided) {
            if (!labels.empty()) {
                m.classProbability =
                    written[s] ? StrokeTypeClassifier::probabilityOf(probabilities[s], labels) : 0;
                m.readAsClass =
                    written[s] && StrokeTypeClassifier::readsAs(
                                      guide_.classifier->reading(probabilities[s]), labels);
            } else {
                // The real strokes' size, direction and motion still shape it; the evaluator
                // says what it is.
                m.classProbability = written[s] ? 1.0 : 0.0;
            }
            m.quality = classSampleQuality(m, *guide_.priors);
        } else {
            m.quality = m.score;
        }
    }
    return images;
}

std::vector<double> StrokeFitness::fitness(const std::vector<std::vector<double>>& candidates,
                                           std::uint64_t seed) {
    std::vector<double> values = fitnessFrom(candidates, samples_, seed);
    if (styleArchive_ != nullptr) {
        for (std::size_t i = 0; i < candidates.size(); ++i) {
            styleArchive_->offer(candidates[i], values[i], styleOfSamples(lastMeasuresOf(i)));
        }
    }
    return values;
}

std::vector<double> StrokeFitness::fitnessFrom(const std::vector<std::vector<double>>& candidates,
                                               int perCandidate, std::uint64_t seed) {
    std::vector<SampleMeasure>& measures = lastMeasures_;
    lastImages_ = writeBatch(candidates, perCandidate, seed, measures);
    lastPerCandidate_ = perCandidate;
    const std::size_t l = static_cast<std::size_t>(perCandidate);
    std::vector<double> fitness(candidates.size(), 0.0);
    // Per candidate, on both cores: the class fitness compares its l images pairwise, which
    // on one thread left the other core idle for ~2 % of a generation.
    parallelFor(
        candidates.size(),
        [&](std::size_t i) {
            std::vector<double> qualities;
            for (std::size_t k = 0; k < l; ++k) {
                qualities.push_back(measures[i * l + k].quality);
            }
            if (kind_ == FitnessKind::Class) {
                const std::vector<GrayImage> own(
                    lastImages_.begin() + static_cast<std::ptrdiff_t>(i * l),
                    lastImages_.begin() + static_cast<std::ptrdiff_t>((i + 1) * l));
                fitness[i] =
                    classModelFitness(qualities, meanPairwiseDifference(own), *guide_.priors);
            } else {
                double sum = 0;
                for (const double q : qualities) {
                    sum += q;
                }
                fitness[i] = sum / static_cast<double>(l);  // Eq. 14's expectation, l samples
            }
        },
        kind_ == FitnessKind::Class ? l * l * 28 * 28 : l);  // the paper's: a mean of l
    return fitness;
}

std::vector<GrayImage> StrokeFitness::lastSamplesOf(std::size_t index) const {
    const std::size_t l = static_cast<std::size_t>(lastPerCandidate_);
    return {lastImages_.begin() + static_cast<std::ptrdiff_t>(index * l),
            lastImages_.begin() + static_cast<std::ptrdiff_t>((index + 1) * l)};
}

std::vector<SampleMeasure> StrokeFitness::lastMeasuresOf(std::size_t index) const {
    const std::size_t l = static_cast<std::size_t>(lastPerCandidate_);
    return {lastMeasures_.begin() + static_cast<std::ptrdiff_t>(index * l),
            lastMeasures_.begin() + static_cast<std::ptrdiff_t>((index + 1) * l)};
}

void StrokeFitness::onNewBest(std::size_t index) {
    bestSamples_ = lastSamplesOf(index);
}

std::vector<GrayImage> StrokeFitness::writeSamples(const std::vector<double>& omega, int count,
                                                   std::uint64_t seed, std::vector<double>* scores,
                                                   std::vector<SampleMeasure>* measures) {
    std::vector<SampleMeasure> local;
    std::vector<GrayImage> images = writeBatch({omega}, count, seed, local);
    if (scores) {
        scores->clear();
        for (const SampleMeasure& m : local) {
            scores->push_back(m.score);
        }
    }
    if (measures) {
        *measures = std::move(local);
    }
    return images;
}

}  // namespace calligraphy
