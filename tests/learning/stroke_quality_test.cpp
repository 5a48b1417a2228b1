// SPDX-License-Identifier: Apache-2.0
// What the class fitness and the quality report measure of a stroke: the pen path
// against the ink it lays, the direction of writing against real strokes, true-scale size, the
// stroke-type classifier, and the class fitness as Algorithm 1 learns with it.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "core/errors.h"
#include "core/seed_salts.h"
#include "evaluation/evaluator_training.h"
#include "evaluation/stroke_type_classifier.h"
#include "learning/learn_checkpoint.h"
#include "learning/learning_run_folder.h"
#include "learning/stroke_learner.h"
#include "learning/stroke_priors.h"
#include "learning/stroke_type_training.h"
#include "robot/brush.h"
#include "strokes/dataset_file.h"
#include "strokes/training_sets.h"

using namespace calligraphy;

namespace {

StrokeTrajectory line(std::vector<std::pair<double, double>> xy, double pressure = 1.5) {
    StrokeTrajectory t;
    t.order = PointOrder::AsGiven;
    for (const auto& [x, y] : xy) {
        t.points.push_back({x, y, pressure});
    }
    return t;
}

const StrokePriors& hengPriors() {
    static const StrokePriors priors = measureStrokePriors(defaultDataset(), StrokeClass::Heng);
    return priors;
}

// A small classifier: enough labels and weights to exercise training, files and the fitness,
// small enough for the sanitiser build.
StrokeTypeClassifier& tinyClassifier() {
    static StrokeTypeClassifier classifier = [] {
        StrokeTypeTrainingOptions options;
        options.perLabel = 12;
        options.fakes = 60;
        options.epochs = 1;
        return trainStrokeTypeClassifier(defaultDataset(), options);
    }();
    return classifier;
}

StrokeEvaluator& hengEvaluator() {
    static StrokeEvaluator trained = [] {
        StrokeEvaluator e(StrokeClass::Heng);
        std::vector<SampleSpec> specs =
            selectClassSamples(defaultDataset(), StrokeClass::Heng).train;
        specs.resize(60);
        TrainingOptions options;
        options.maxEpochs = 1;
        trainEvaluator(e, renderSamples(defaultDataset(), specs), options, {});
        return e;
    }();
    return trained;
}

}  // namespace

TEST(StrokeMotion, AStrokeWrittenOnceHasNoRetraceAndScrubbingIsMeasured) {
    const WritingSetup setup = defaultWritingSetup();
    const StrokeMotion once =
        measureStrokeMotion(line({{0.1, 0.5}, {0.5, 0.5}, {0.9, 0.5}}), setup);
    EXPECT_NEAR(once.pathMm, 0.8 * setup.mapping.gamma, 0.5);
    EXPECT_NEAR(once.retrace(), 1.0, 0.02);
    // Left to right, then back to the middle with the brush down (a scrubbed 横): the way back
    // lays no new ink.
    const StrokeMotion scrub =
        measureStrokeMotion(line({{0.1, 0.5}, {0.5, 0.5}, {0.9, 0.5}, {0.5, 0.5}}), setup);
    EXPECT_GT(scrub.retrace(), 1.35);
    EXPECT_GT(once.strokeWidthMm, 0.0);
}

TEST(StrokePriors, DirectionOfWritingIsJudgedAgainstRealStrokes) {
    const StrokePriors& priors = hengPriors();
    ASSERT_FALSE(priors.medians.empty());
    const WritingSetup setup = defaultWritingSetup();
    const StrokeMotion forward = measureStrokeMotion(line({{0.2, 0.5}, {0.8, 0.52}}), setup);
    const StrokeMotion backward = measureStrokeMotion(line({{0.8, 0.52}, {0.2, 0.5}}), setup);
    EXPECT_GT(directionAgreement(forward.shape, priors), 0.9);
    EXPECT_LT(directionAgreement(backward.shape, priors), 0.1);
}

TEST(StrokePriors, TrueScaleRangesComeFromRealStrokes) {
    const StrokePriors& heng = hengPriors();
    const StrokePriors duanpie = measureStrokePriors(defaultDataset(), StrokeClass::DuanPie);
    EXPECT_GT(heng.lengthHighMm, duanpie.lengthHighMm);  // 短撇 is short: the class rule
    EXPECT_LT(duanpie.lengthHighMm, 250 * 60.0 / 1024 + 6);
    EXPECT_GT(heng.aspectLow, 1.0);  // 横 is wider than tall
    EXPECT_GT(heng.widthLowMm, 1.0);
    EXPECT_GT(heng.realDiversity, 0.0);
    const double inside = 0.5 * (heng.lengthLowMm + heng.lengthHighMm);
    const double width = 0.5 * (heng.widthLowMm + heng.widthHighMm);
    const double aspect = 0.5 * (heng.aspectLow + heng.aspectHigh);
    EXPECT_EQ(extentExcess(inside, inside / aspect, width, heng), 0.0);
    EXPECT_GT(extentExcess(3 * heng.lengthHighMm, 3 * heng.lengthHighMm / aspect, width, heng),
              1.0);
    EXPECT_GT(extentExcess(inside, inside, width, heng), 0.0);  // a blob: too square
    EXPECT_LT(strokeBoxScale(duanpie, 60), strokeBoxScale(heng, 60));
}

TEST(StrokePriors, RealStrokesSayHowWideAndHowCurvedTheClassIs) {
    const StrokePriors& heng = hengPriors();
    EXPECT_GT(heng.peakWidthHighMm, heng.widthHighMm);  // the widest place beats the mean width
    EXPECT_LT(heng.peakWidthHighMm, 20.0);
    EXPECT_LT(heng.turningHigh, 3.0);  // a 横 hardly turns
    EXPECT_EQ(peakWidthExcess(0.5 * heng.peakWidthHighMm, heng), 0.0);
    EXPECT_GT(peakWidthExcess(2 * heng.peakWidthHighMm, heng), 0.5);
    PathShape bar, zigzag;
    for (int i = 0; i < kShapePoints; ++i) {
        bar.x.push_back(i);
        bar.y.push_back(0);
        zigzag.x.push_back(i);
        zigzag.y.push_back(i % 2);
    }
    EXPECT_NEAR(totalTurning(bar), 0.0, 1e-12);
    EXPECT_GT(totalTurning(zigzag), 10.0);
    EXPECT_EQ(turningExcess(totalTurning(bar), heng), 0.0);
    EXPECT_GT(turningExcess(totalTurning(zigzag), heng), 1.0);
}

// Where the class's real strokes run, segment by segment, bounds where DE may search: 横
// rightwards all along, 横折钩 rightwards first and down at its fold, its hook last.
TEST(StrokePriors, EachSegmentHeadsWhereTheClassRealStrokesRun) {
    constexpr double kPi = 3.14159265358979323846;
    const auto contains = [](const HeadingRange& range, double heading) {
        const double h = range.low + std::fmod(std::fmod(heading - range.low, 2 * kPi) + 2 * kPi,
                                               2 * kPi);  // the turn of `heading` ≥ low
        return h <= range.high;
    };
    const std::vector<HeadingRange> heng = segmentHeadingRanges(hengPriors(), 6);
    ASSERT_EQ(heng.size(), 5u);
    for (const HeadingRange& range : heng) {
        EXPECT_TRUE(contains(range, 0.0));       // left to right
        EXPECT_FALSE(contains(range, kPi));      // never right to left
        EXPECT_LT(range.high - range.low, 2.0);  // a range, not "anywhere"
    }
    const StrokePriors hengzhegou = measureStrokePriors(defaultDataset(), StrokeClass::HengZheGou);
    const std::vector<HeadingRange> fold = segmentHeadingRanges(hengzhegou, 6);
    EXPECT_TRUE(contains(fold.front(), 0.0));
    EXPECT_FALSE(contains(fold.front(), -kPi / 2));
    EXPECT_TRUE(contains(fold[3], -kPi / 2));  // the fold runs down
    EXPECT_FALSE(contains(fold[3], 0.0));
    // The bounds DE searches are those ranges (ω's heading entries), inside the generic ones
    // that model.json and checkpoints are validated against.
    const DeBounds bounds = classPathBounds(6, hengzhegou, defaultWritingSetup());
    const DeBounds generic = pathGenomeBounds(6);
    const PathGenomeLayout layout{6};
    for (std::size_t s = 0; s < 5; ++s) {
        EXPECT_DOUBLE_EQ(bounds.lower[layout.heading(s)], fold[s].low);
        EXPECT_DOUBLE_EQ(bounds.upper[layout.heading(s)], fold[s].high);
        EXPECT_GE(fold[s].low, generic.lower[layout.heading(s)]);
        EXPECT_LE(fold[s].high, generic.upper[layout.heading(s)]);
    }
    EXPECT_TRUE(segmentHeadingRanges(StrokePriors{}, 6).empty());
    EXPECT_THROW(pathGenomeBounds(6, 1.0, std::vector<HeadingRange>(4)), std::invalid_argument);
    EXPECT_THROW(pathGenomeBounds(5, 1.0, std::vector<HeadingRange>(4, HeadingRange{1, 0})),
                 std::invalid_argument);
}

// A short stroke pressed hard is a blob the normalised image forgives: 短撇's mean pressure is
// bounded where the brush grows as wide as the widest real 短撇, and no deeper. Within that,
// each point's pressure lies where the class's real width band runs: a pressed head, a taper
// that may lift at the tip.
TEST(ClassFitness, EachMeanPressureLiesWithinTheClassRealWidthBand) {
    const StrokePriors duanpie = measureStrokePriors(defaultDataset(), StrokeClass::DuanPie);
    const WidthBand& band = duanpie.brushwork.widthBand;
    ASSERT_TRUE(band.measured);
    const WritingSetup setup = defaultWritingSetup();
    constexpr int kPoints = 6;
    const DeBounds bounds = classPathBounds(kPoints, duanpie, setup);
    const DeBounds generic = pathGenomeBounds(kPoints, strokeBoxScale(duanpie, 60));
    const PathGenomeLayout layout{kPoints};
    const auto diameter = [&](double pressure) {
        return 2 * footprintRadius(setup.brush, setup.mapping.depthPerPressure * pressure);
    };
    const double widestBand = *std::max_element(band.high.begin(), band.high.end());
    const double narrowestBand = *std::min_element(band.low.begin(), band.low.end());
    for (std::size_t t = 0; t < kPoints; ++t) {
        const double lower = bounds.lower[layout.pressure(t)];
        const double upper = bounds.upper[layout.pressure(t)];
        EXPECT_GT(upper, lower);
        EXPECT_LT(upper, kMaxPressure);
        EXPECT_LE(diameter(upper), duanpie.peakWidthHighMm + 1e-6) << "point " << t;
        EXPECT_LE(diameter(upper), 1.2 * widestBand + 1e-6) << "point " << t;
        EXPECT_GE(lower, generic.lower[layout.pressure(t)]);
        if (t > 0 && t + 1 < kPoints) {
            EXPECT_GE(diameter(lower), narrowestBand / 1.2 - 1e-6) << "point " << t;
        }
    }
    // The head is pressed, the tail tapers: the band's head is wider than its tail, and so is
    // the least pressure the head may have.
    ASSERT_GT(band.low.front(), band.low.back());
    EXPECT_GT(bounds.lower[layout.pressure(0)], bounds.lower[layout.pressure(kPoints - 1)]);
}

TEST(ClassFitness, EachIngredientLowersAPoorSample) {
    const StrokePriors& priors = hengPriors();
    SampleMeasure good;
    good.score = 0.9;
    good.classProbability = 1;
    good.inkHeightMm = 0.5 * (priors.lengthLowMm + priors.lengthHighMm) /
                       (0.5 * (priors.aspectLow + priors.aspectHigh));
    good.inkWidthMm = 0.5 * (priors.lengthLowMm + priors.lengthHighMm);
    good.strokeWidthMm = 0.5 * (priors.widthLowMm + priors.widthHighMm);
    good.widthProfileMm = priors.brushwork.widthBand.median;  // the real strokes' brushwork
    const double best = classSampleQuality(good, priors);
    EXPECT_NEAR(best, 0.9, 1e-9);
    good.peakWidthMm = 0.8 * priors.peakWidthHighMm;
    good.turning = 0.1;
    SampleMeasure rejected = good, scrubbed = good, backwards = good, huge = good, blob = good,
                  curled = good, lifted = good;
    blob.peakWidthMm = 2.5 * priors.peakWidthHighMm;         // a stroke ending in a blot
    curled.turning = 3 * std::max(priors.turningHigh, 1.6);  // a wavy bar, a curled end
    rejected.classProbability = 0;
    scrubbed.retrace = 2;
    backwards.direction = 0;
    huge.inkWidthMm *= 4;
    huge.inkHeightMm *= 4;
    for (double& w : lifted.widthProfileMm) {  // a hairline: the brush barely on the paper
        w *= 0.2;
    }
    SampleMeasure unlike = good;  // a shape no real 横 has
    unlike.shapeFidelity = 0.3;
    for (const SampleMeasure& poor :
         {rejected, scrubbed, backwards, huge, blob, curled, lifted, unlike}) {
        EXPECT_LT(classSampleQuality(poor, priors), 0.5 * best);
    }
    // Variety: samples that all look alike lose part of their fitness.
    EXPECT_LT(classModelFitness({0.8, 0.8}, 0.0, priors),
              classModelFitness({0.8, 0.8}, priors.realDiversity, priors));
    EXPECT_DOUBLE_EQ(classModelFitness({0.8, 0.8}, priors.realDiversity, priors), 0.8);
    // ... and so do samples that vary far more than real strokes of the class.
    EXPECT_LT(classModelFitness({0.8, 0.8}, 4 * priors.realDiversity, priors),
              classModelFitness({0.8, 0.8}, priors.realDiversity, priors));
}

TEST(ClassFitness, InitialModelsAreStrokesOfTheClassSizeInsideTheBox) {
    const StrokePriors& priors = hengPriors();
    const double box = strokeBoxScale(priors, 60);
    const DeBounds bounds = classPathBounds(6, priors, defaultWritingSetup());
    Random random(5);
    for (int k = 0; k < 20; ++k) {
        const std::vector<double> omega =
            strokeShapedMember(6, priors, defaultWritingSetup(), random);
        ASSERT_EQ(omega.size(), bounds.lower.size());
        for (std::size_t j = 0; j < omega.size(); ++j) {
            EXPECT_GE(omega[j], bounds.lower[j] - 1e-12);
            EXPECT_LE(omega[j], bounds.upper[j] + 1e-12);
        }
        // Its mean path lies in the box, at least as long as the class's short real strokes.
        const TrajectoryModel model = decodeTrajectoryModel(omega, TrajectoryEncoding::Path);
        double length = 0;
        for (std::size_t t = 0; t < model.mean.size(); ++t) {
            EXPECT_LE(std::max(model.mean[t].x, model.mean[t].y), box + 1e-9);
            if (t > 0) {
                length += std::hypot(model.mean[t].x - model.mean[t - 1].x,
                                     model.mean[t].y - model.mean[t - 1].y);
            }
        }
        EXPECT_GE(length * 60, std::min(priors.lengthLowMm, box * 60) - 1e-6);
    }
    EXPECT_THROW(trajectoryModelBounds(6, 0.0), std::invalid_argument);
}

TEST(StrokeTypeClassifier, FileRoundTripGivesTheSameReadingsAndDamageIsNamed) {
    StrokeTypeClassifier& classifier = tinyClassifier();
    EXPECT_EQ(classifier.labels().front(), "heng");
    EXPECT_EQ(classifier.labels().back(), kNotAStrokeLabel);
    EXPECT_GE(classifier.labelOf(StrokeClass::HengXieGou), 0);
    EXPECT_GE(classifier.labelOf("竖"), 0);
    EXPECT_GT(classifier.rejectThreshold(), 0.0);
    EXPECT_LT(classifier.rejectThreshold(), 1.0);
    const std::vector<GrayImage> images =
        renderSamples(defaultDataset(), selectClassSamples(defaultDataset(), StrokeClass::Na).test);
    const std::vector<std::uint8_t> bytes = encodeStrokeTypeClassifier(classifier);
    StrokeTypeClassifier loaded = decodeStrokeTypeClassifier(bytes, "types.cls");
    EXPECT_EQ(loaded.labels(), classifier.labels());
    EXPECT_EQ(loaded.probabilities(images), classifier.probabilities(images));
    std::vector<std::uint8_t> damaged = bytes;
    damaged[damaged.size() / 2] ^= 0x40;
    try {
        decodeStrokeTypeClassifier(damaged, "types.cls");
        FAIL() << "a damaged classifier loaded";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("types.cls"), std::string::npos) << error.what();
    }
    EXPECT_THROW(decodeStrokeTypeClassifier({bytes.begin(), bytes.begin() + 20}, "types.cls"),
                 InputError);
}

TEST(StrokeTypeTraining, LabelsAndFakesAreDeterministic) {
    const StrokeDataset& dataset = defaultDataset();
    const std::vector<std::string> labels = strokeTypeLabels(dataset);
    EXPECT_GT(labels.size(), 20u);  // the nine, the other cnchar names, not-a-stroke
    const auto writer = makeStrokeWriter(WriterKind::Kinematic);
    const std::vector<GrayImage> a = generatedFakeStrokes(dataset, 14, 3, *writer);
    const std::vector<GrayImage> b = generatedFakeStrokes(dataset, 14, 3, *writer);
    ASSERT_EQ(a.size(), 14u);
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].pixels, b[i].pixels) << "fake " << i;
    }
    // Along a median, the trajectory keeps the median's writing direction: 横 left to right.
    const StrokeRecord& heng =
        dataset.stroke(dataset.strokesOf(StrokeClass::Heng, Split::Train)[0]);
    const StrokeTrajectory along = trajectoryAlongMedian(heng.median, 5, 1.0);
    EXPECT_LT(along.points.front().x, along.points.back().x);
}

TEST(ClassFitness, LearnsWithTheClassifierAndResumesBitIdentically) {
    const auto writer = makeStrokeWriter(WriterKind::Kinematic);
    LearnSettings s;
    s.stroke = StrokeClass::Heng;
    s.generations = 8;
    s.populationSize = 6;
    s.samples = 2;
    s.seed = 3;
    ASSERT_EQ(s.fitness, FitnessKind::Class);
    const StrokePriors& priors = hengPriors();

    StrokeLearner unguided(s, *writer, hengEvaluator());
    EXPECT_THROW(unguided.start(), InputError);  // no classifier: a clear error, not a guess

    StrokeLearner whole(s, *writer, hengEvaluator());
    whole.setGuide({&tinyClassifier(), &priors});
    whole.start();
    const double box = strokeBoxScale(priors, writer->setup().mapping.gamma);
    for (const auto& member : whole.state().population.members) {
        EXPECT_LE(member[0], box + 1e-12);  // learnt in the class's box
    }
    for (int g = 0; g < s.generations; ++g) {
        whole.step();
    }
    StrokeLearner first(s, *writer, hengEvaluator());
    first.setGuide({&tinyClassifier(), &priors});
    first.start();
    for (int g = 0; g < 3; ++g) {
        first.step();
    }
    StrokeLearner second(s, *writer, hengEvaluator());
    second.setGuide({&tinyClassifier(), &priors});
    second.resume(decodeCheckpoint(encodeCheckpoint(first.state()), "checkpoint"));
    while (!second.state().finished()) {
        second.step();
    }
    EXPECT_EQ(second.state().population.members, whole.state().population.members);
    EXPECT_EQ(second.state().population.bestEver, whole.state().population.bestEver);
    EXPECT_EQ(decodeCheckpoint(encodeCheckpoint(whole.state()), "c").settings.fitness,
              FitnessKind::Class);

    // The style archive rides along (learning/style_archive.h): every model scored was offered,
    // a resumed run holds the same elites, and the variants chosen at the end are as good as
    // the selection demands and different from each other.
    const std::vector<StyleElite>& elites = whole.state().styleElites;
    ASSERT_FALSE(elites.empty());
    ASSERT_EQ(second.state().styleElites.size(), elites.size());
    for (std::size_t i = 0; i < elites.size(); ++i) {
        EXPECT_EQ(second.state().styleElites[i].model, elites[i].model);
        EXPECT_EQ(second.state().styleElites[i].fitness, elites[i].fitness);
        if (i > 0) {
            EXPECT_LT(elites[i - 1].cell, elites[i].cell);
        }
    }
    const std::vector<StyleElite>& variants = whole.state().styleVariants;
    ASSERT_EQ(second.state().styleVariants.size(), variants.size());
    const StyleSpread spread = styleSpread(priors);
    for (std::size_t v = 0; v < variants.size(); ++v) {
        EXPECT_EQ(second.state().styleVariants[v].model, variants[v].model);
        EXPECT_GE(variants[v].fitness,
                  kStyleVariantQuality * whole.state().population.bestEverFitness - 1e-12);
        for (std::size_t w = 0; w < v; ++w) {
            EXPECT_GE(styleDistance(variants[v].style, variants[w].style, spread),
                      kMinStyleDistance);
        }
    }

    // The model kept is the final selection's: of the last members and the best-ever record,
    // of those within 85 % of the fittest, the one whose 25 fresh samples are most often read as
    // the class, the fittest of those, with that fitness as its own (the fittest outright when
    // none is read as the class in half its samples).
    {
        StrokeLearner shorter(s, *writer, hengEvaluator());
        shorter.setGuide({&tinyClassifier(), &priors});
        shorter.start();
        for (int g = 0; g + 1 < s.generations; ++g) {
            shorter.step();
        }
        // Interrupted in its last generation (the studio's pause), nothing changes; redone,
        // it ends as the uninterrupted run.
        const DePopulation atPause = shorter.state().population;
        std::atomic<bool> interrupt{true};
        shorter.setInterrupt(&interrupt);
        EXPECT_THROW(shorter.step(), GenerationInterrupted);
        EXPECT_EQ(shorter.state().population.members, atPause.members);
        EXPECT_EQ(shorter.state().population.bestEver, atPause.bestEver);
        EXPECT_EQ(shorter.state().population.generation, atPause.generation);
        interrupt = false;
        const DeLogLine last = shorter.step();  // generation G: evolves, then selects
        const DePopulation& p = shorter.state().population;
        StrokeFitness rescore(*writer, hengEvaluator(), s.points, s.samples, s.order,
                              FitnessKind::Class);
        rescore.setGuide({&tinyClassifier(), &priors});
        std::vector<std::vector<double>> candidates = p.members;
        candidates.push_back(p.bestEver);
        const std::vector<double> fitness = rescore.fitnessFrom(
            candidates, kFinalSelectionSamples, mix64(s.seed ^ seed_salts::kFinalSelection));
        // Each candidate's samples depend on its place in the batch: the one kept is the first
        // member equal to ω_Δ, or the record at the end when it stood.
        std::size_t kept = p.members.size();
        for (std::size_t i = 0; i < p.members.size() && kept == p.members.size(); ++i) {
            kept = p.members[i] == p.bestEver ? i : kept;
        }
        const double fittest = *std::max_element(fitness.begin(), fitness.end());
        const auto eligible = [&](std::size_t i) {
            return fitness[i] >= kFinalFitnessShare * fittest;
        };
        double mostShare = 0;
        for (std::size_t i = 0; i < candidates.size(); ++i) {
            if (eligible(i)) {
                mostShare = std::max(mostShare, shareReadAsClass(rescore.lastMeasuresOf(i)));
            }
        }
        const bool byReading = mostShare >= 0.5;  // else the fittest is kept
        const double keptShare = shareReadAsClass(rescore.lastMeasuresOf(kept));
        EXPECT_DOUBLE_EQ(fitness[kept], p.bestEverFitness);
        EXPECT_TRUE(eligible(kept));
        for (std::size_t i = 0; i < p.members.size(); ++i) {
            // No eligible final member is read as the class more often than the one kept, nor
            // as often and fitter.
            const double share = shareReadAsClass(rescore.lastMeasuresOf(i));
            if (byReading && eligible(i)) {
                EXPECT_LE(share, keptShare) << "member " << i;
            }
            if (!byReading || (eligible(i) && share == keptShare)) {
                EXPECT_LE(fitness[i], p.bestEverFitness + 1e-12) << "member " << i;
            }
        }
        EXPECT_DOUBLE_EQ(last.best, p.bestEverFitness);
        EXPECT_EQ(p.bestEver, whole.state().population.bestEver);
    }

    // The gallery's judgement: every figure of quality.json is measured.
    std::vector<SampleMeasure> measures;
    const std::vector<GrayImage> gallery = whole.gallery(6, nullptr, &measures);
    StrokeTrajectory meanPath;
    meanPath.points = decodeTrajectoryModel(whole.state().population.bestEver).mean;
    meanPath.order = s.order;
    const LearningQuality quality =
        judgeGallery(gallery, measures, meanPath, writer->setup(), StrokeClass::Heng,
                     {&tinyClassifier(), nullptr, &priors});
    int read = 0;
    for (const auto& [name, count] : quality.readAs) {
        read += count;
    }
    EXPECT_EQ(read, 6);
    EXPECT_GE(quality.meanPathRetrace, 1.0);
    EXPECT_GE(quality.meanPathDirection, 0.0);
    EXPECT_GE(quality.extentInRange, 0.0);
    EXPECT_GT(quality.meanLengthMm, 0.0);
}

// The medium 撇 has no classifier label of its own — its strokes are neither short
// nor long, so they train none — and is read as a 撇 when read as the short or the long one:
// its class probability is theirs together, and the real strokes' size, direction and motion
// grade it as they grade a class.
TEST(ClassFitness, TheMediumPieIsReadAsTheShortOrTheLongOne) {
    const StrokeTypeClassifier& classifier = tinyClassifier();
    ASSERT_EQ(classifier.labelOf(StrokeClass::Pie), -1);
    const std::vector<int> labels = classifier.labelsOf(StrokeClass::Pie);
    ASSERT_EQ(labels, (std::vector<int>{classifier.labelOf(StrokeClass::DuanPie),
                                        classifier.labelOf(StrokeClass::ChangPie)}));
    EXPECT_EQ(classifier.labelsOf(StrokeClass::Heng),
              std::vector<int>{classifier.labelOf(StrokeClass::Heng)});

    const auto writer = makeStrokeWriter(WriterKind::Kinematic);
    const StrokePriors pie = measureStrokePriors(defaultDataset(), StrokeClass::Pie);
    StrokeFitness fitness(*writer, hengEvaluator(), 6, 6, PointOrder::AsGiven, FitnessKind::Class);
    fitness.setGuide({&tinyClassifier(), &pie});
    Random random(5);
    fitness.fitnessFrom({fitness.initialMember(random)}, 6, 9);
    const std::vector<SampleMeasure> measures = fitness.lastMeasuresOf(0);
    const std::vector<std::vector<double>> probabilities =
        tinyClassifier().probabilities(fitness.lastSamplesOf(0));
    int graded = 0;
    for (std::size_t i = 0; i < measures.size(); ++i) {
        const SampleMeasure& m = measures[i];
        if (m.score > 0) {
            ++graded;
            const double both = probabilities[i][static_cast<std::size_t>(labels[0])] +
                                probabilities[i][static_cast<std::size_t>(labels[1])];
            EXPECT_NEAR(m.classProbability, both, 1e-12);
            EXPECT_GT(m.classProbability, 0.0);
            EXPECT_NEAR(m.quality, classSampleQuality(m, pie), 1e-12);
        }
    }
    EXPECT_GT(graded, 0);
}
