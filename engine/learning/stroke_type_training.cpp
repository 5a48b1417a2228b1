// SPDX-License-Identifier: Apache-2.0
#include "learning/stroke_type_training.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "core/errors.h"
#include "core/parallel.h"
#include "core/random.h"
#include "core/statistics.h"
#include "evaluation/stroke_evaluator.h"
#include "nn/adam.h"
#include "nn/loss.h"
#include "strokes/augmentation.h"
#include "strokes/normalization.h"
#include "strokes/stroke_rendering.h"
#include "strokes/training_sets.h"

namespace calligraphy {

namespace {

// The font box: x ∈ [0, 1024], y ∈ [−124, 900] (outline.h).
constexpr double kFontBox = 1024.0;
constexpr double kFontBottom = -124.0;

void shuffle(std::vector<std::size_t>& order, Random& random) {
    for (std::size_t i = order.size(); i > 1; --i) {
        std::swap(order[i - 1], order[random.below(i)]);
    }
}

// A written image, or nothing when the robot could not write it (e.g. every point in one place).
std::optional<GrayImage> writeImage(const StrokeWriter& writer,
                                    const StrokeTrajectory& trajectory) {
    try {
        WrittenStroke stroke = writer.write(trajectory, 1);
        if (!stroke.blank) {
            return std::move(stroke.scored);
        }
    } catch (const InputError&) {
    }
    return std::nullopt;
}

TrajectoryPoint clampedPoint(double x, double y, double pressure) {
    return {std::clamp(x, 0.0, 1.0), std::clamp(y, 0.0, 1.0), std::clamp(pressure, 0.0, 5.0)};
}

// Every stroke of the split with a label, grouped by label index.
std::vector<std::vector<StrokeRef>> strokesByLabel(const StrokeDataset& dataset,
                                                   const StrokeTypeClassifier& classifier,
                                                   Split split) {
    std::vector<std::vector<StrokeRef>> byLabel(static_cast<std::size_t>(classifier.labelCount()));
    const auto& characters = dataset.characters();
    for (std::uint32_t c = 0; c < characters.size(); ++c) {
        if (characters[c].split != split) {
            continue;
        }
        for (std::uint16_t s = 0; s < characters[c].strokes.size(); ++s) {
            const StrokeRef ref{c, s};
            if (const auto name = strokeTypeLabelOf(dataset, ref)) {
                const int label = classifier.labelOf(*name);
                if (label >= 0) {
                    byLabel[static_cast<std::size_t>(label)].push_back(ref);
                }
            }
        }
    }
    return byLabel;
}

GrayImage twoStrokesAsFont(const CharacterRecord& character, std::size_t a, std::size_t b) {
    std::vector<Polyline> polygons = flattenOutline(character.strokes[a].outline);
    for (Polyline& polygon : flattenOutline(character.strokes[b].outline)) {
        polygons.push_back(std::move(polygon));
    }
    return normalizeInkImage(rasterizeOutlines(polygons, 112));
}

// One fake of kind `kind` (see generatedFakeStrokes), or nothing when it came out unwritable.
std::optional<GrayImage> makeFake(const StrokeDataset& dataset, int kind, Random& random,
                                  const StrokeWriter& writer) {
    const auto& characters = dataset.characters();
    StrokeTrajectory trajectory;
    trajectory.order = PointOrder::AsGiven;
    auto& points = trajectory.points;
    switch (kind) {
        case 0: {  // a closed loop: an ellipse or a polygon back to its start
            const double cx = random.uniform(0.4, 0.6), cy = random.uniform(0.4, 0.6);
            const double rx = random.uniform(0.08, 0.35), ry = random.uniform(0.08, 0.35);
            const double turn = random.uniform(0, 6.283185307179586);
            const int corners = 3 + static_cast<int>(random.below(6));
            const double pressure = random.uniform(0.8, 3.0);
            for (int i = 0; i <= corners; ++i) {
                const double a = turn + 6.283185307179586 * i / corners;
                points.push_back(clampedPoint(cx + rx * std::cos(a), cy + ry * std::sin(a),
                                              pressure * random.uniform(0.8, 1.2)));
            }
            break;
        }
        case 1: {  // a real stroke that runs back to where it started (the 横折钩 triangle)
            const CharacterRecord& character = characters[random.below(characters.size())];
            const StrokeRecord& stroke = character.strokes[random.below(character.strokes.size())];
            trajectory = trajectoryAlongMedian(stroke.median, 6, random.uniform(0.8, 2.5));
            const TrajectoryPoint first = points.front(), last = points.back();
            const double bend = random.uniform(-0.25, 0.25);
            points.push_back(clampedPoint(0.5 * (first.x + last.x) + bend,
                                          0.5 * (first.y + last.y) - bend, last.pressure));
            points.push_back(first);
            break;
        }
        case 2: {  // two strokes of one character, as the font draws them
            const CharacterRecord& character = characters[random.below(characters.size())];
            if (character.strokes.size() < 2) {
                return std::nullopt;
            }
            const std::size_t a = random.below(character.strokes.size());
            std::size_t b = random.below(character.strokes.size() - 1);
            b += b >= a ? 1 : 0;
            return twoStrokesAsFont(character, a, b);
        }
        case 3: {  // two strokes of one character, robot-written with a dry move between them
            const CharacterRecord& character = characters[random.below(characters.size())];
            if (character.strokes.size() < 2) {
                return std::nullopt;
            }
            const std::size_t a = random.below(character.strokes.size());
            const std::size_t b =
                (a + 1 + random.below(character.strokes.size() - 1)) % character.strokes.size();
            const double pressure = random.uniform(0.8, 2.5);
            points = trajectoryAlongMedian(character.strokes[a].median, 5, pressure).points;
            const auto second = trajectoryAlongMedian(character.strokes[b].median, 5, pressure);
            TrajectoryPoint lift = points.back();
            lift.pressure = 0;
            TrajectoryPoint land = second.points.front();
            land.pressure = 0;
            points.push_back(lift);
            points.push_back(land);
            points.insert(points.end(), second.points.begin(), second.points.end());
            break;
        }
        case 4: {  // a scribble
            const int count = 7 + static_cast<int>(random.below(6));
            for (int i = 0; i < count; ++i) {
                points.push_back(clampedPoint(random.uniform(0.15, 0.85),
                                              random.uniform(0.15, 0.85),
                                              random.uniform(0.5, 3.0)));
            }
            break;
        }
        case 5: {  // a hook or fold run on far past its end: it closes on the stroke (a loop)
            const CharacterRecord& character = characters[random.below(characters.size())];
            const StrokeRecord& stroke = character.strokes[random.below(character.strokes.size())];
            trajectory = trajectoryAlongMedian(stroke.median, 6, random.uniform(0.8, 2.5));
            const TrajectoryPoint a = points[points.size() - 2], b = points.back();
            const double stretch = random.uniform(2.5, 6.0);
            points.back() =
                clampedPoint(a.x + stretch * (b.x - a.x), a.y + stretch * (b.y - a.y), b.pressure);
            break;
        }
        default: {  // a blob: the brush pressed into one spot
            const double cx = random.uniform(0.3, 0.7), cy = random.uniform(0.3, 0.7);
            const int count = 3 + static_cast<int>(random.below(4));
            for (int i = 0; i < count; ++i) {
                points.push_back(clampedPoint(cx + random.uniform(-0.04, 0.04),
                                              cy + random.uniform(-0.04, 0.04),
                                              random.uniform(2.5, 5.0)));
            }
            break;
        }
    }
    return writeImage(writer, trajectory);
}

constexpr int kFakeKinds = 7;

double heldOutAccuracy(StrokeTypeClassifier& classifier, const std::vector<LabelledImage>& data) {
    std::vector<GrayImage> images;
    for (const LabelledImage& item : data) {
        images.push_back(item.image);
    }
    const std::vector<std::vector<double>> rows = classifier.probabilities(images);
    int right = 0;
    for (std::size_t i = 0; i < data.size(); ++i) {
        const auto best = std::max_element(rows[i].begin(), rows[i].end()) - rows[i].begin();
        right += best == data[i].label ? 1 : 0;
    }
    return data.empty() ? 0.0 : static_cast<double>(right) / static_cast<double>(data.size());
}

}  // namespace

std::vector<std::string> strokeTypeLabels(const StrokeDataset& dataset,
                                          std::size_t minimumStrokes) {
    std::map<std::string, std::size_t> counts;
    const auto& characters = dataset.characters();
    for (std::uint32_t c = 0; c < characters.size(); ++c) {
        if (characters[c].split != Split::Train) {
            continue;
        }
        for (std::uint16_t s = 0; s < characters[c].strokes.size(); ++s) {
            if (const auto name = strokeTypeLabelOf(dataset, {c, s})) {
                ++counts[*name];
            }
        }
    }
    std::vector<std::string> labels;
    for (const StrokeClassInfo& info : strokeClassTable()) {
        labels.emplace_back(info.id);
    }
    std::vector<std::pair<std::size_t, std::string>> others;
    for (const auto& [name, count] : counts) {
        if (!strokeClassFromId(name) && count >= minimumStrokes) {
            others.emplace_back(count, name);
        }
    }
    std::stable_sort(others.begin(), others.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    for (const auto& other : others) {
        labels.push_back(other.second);
    }
    labels.emplace_back(kNotAStrokeLabel);
    return labels;
}

std::optional<std::string> strokeTypeLabelOf(const StrokeDataset& dataset, StrokeRef ref) {
    const StrokeRecord& stroke = dataset.stroke(ref);
    if (stroke.stroke) {
        return std::string(strokeClassInfo(*stroke.stroke).id);
    }
    const std::string& name = dataset.strokeName(ref);
    if (name == "撇") {
        return std::nullopt;  // between 短撇 and 长撇: neither
    }
    return name;
}

StrokeTrajectory trajectoryAlongMedian(const Polyline& median, int points, double pressure) {
    StrokeTrajectory trajectory;
    trajectory.order = PointOrder::AsGiven;
    const double total = polylineLength(median);
    std::size_t segment = 0;
    double walked = 0;
    for (int i = 0; i < points; ++i) {
        const double target = total * i / std::max(1, points - 1);
        while (segment + 2 < median.size()) {
            const double length = std::hypot(median[segment + 1].x - median[segment].x,
                                             median[segment + 1].y - median[segment].y);
            if (walked + length >= target) {
                break;
            }
            walked += length;
            ++segment;
        }
        const Point2& a = median[segment];
        const Point2& b = median[std::min(segment + 1, median.size() - 1)];
        const double length = std::hypot(b.x - a.x, b.y - a.y);
        const double t = length > 0 ? std::clamp((target - walked) / length, 0.0, 1.0) : 0.0;
        const double x = a.x + t * (b.x - a.x), y = a.y + t * (b.y - a.y);
        trajectory.points.push_back(
            clampedPoint(x / kFontBox, (y - kFontBottom) / kFontBox, pressure));
    }
    return trajectory;
}

std::vector<LabelledImage> realStrokeTypeImages(const StrokeDataset& dataset,
                                                const StrokeTypeClassifier& classifier, Split split,
                                                std::size_t perLabel, std::uint64_t seed,
                                                const StrokeWriter* robotToo) {
    struct Job {
        StrokeRef ref;
        std::optional<Augmentation> augmentation;
        bool robot = false;
        int label = 0;
        std::uint64_t seed = 0;
    };
    std::vector<Job> jobs;
    const std::vector<std::vector<StrokeRef>> byLabel = strokesByLabel(dataset, classifier, split);
    Random random(mix64(seed));
    for (std::size_t label = 0; label < byLabel.size(); ++label) {
        const std::vector<StrokeRef>& refs = byLabel[label];
        if (refs.empty()) {
            continue;
        }
        std::vector<std::size_t> order(refs.size());
        std::iota(order.begin(), order.end(), 0);
        shuffle(order, random);
        const std::size_t real = std::min(perLabel, refs.size());
        // Rare types are filled up on the training side only; test strokes stay as they are.
        const std::size_t total = split == Split::Train ? perLabel : real;
        for (std::size_t i = 0; i < total; ++i) {
            Job job{refs[order[i % real]], std::nullopt, false, static_cast<int>(label),
                    random.next()};
            if (i >= real) {
                job.augmentation = drawAugmentation(random);
            }
            jobs.push_back(job);
            if (robotToo != nullptr && i % 2 == 0) {
                job.robot = true;
                job.augmentation.reset();
                jobs.push_back(job);
            }
        }
    }
    std::vector<std::optional<GrayImage>> images(jobs.size());
    parallelFor(
        jobs.size(),
        [&](std::size_t j) {
            const Job& job = jobs[j];
            if (job.robot) {
                Random local(job.seed);
                // The brush pressed unevenly along the stroke, as the learner writes.
                StrokeTrajectory along = trajectoryAlongMedian(dataset.stroke(job.ref).median,
                                                               6 + static_cast<int>(local.below(5)),
                                                               local.uniform(0.7, 2.4));
                for (TrajectoryPoint& point : along.points) {
                    point.pressure *= local.uniform(0.6, 1.5);
                }
                images[j] = writeImage(*robotToo, along);
            } else {
                images[j] = renderSample(dataset, {job.ref, job.augmentation});
            }
        },
        1u << 16);
    std::vector<LabelledImage> result;
    for (std::size_t j = 0; j < jobs.size(); ++j) {
        if (images[j]) {
            result.push_back({std::move(*images[j]), jobs[j].label});
        }
    }
    return result;
}

std::vector<GrayImage> generatedFakeStrokes(const StrokeDataset& dataset, std::size_t count,
                                            std::uint64_t seed, const StrokeWriter& writer) {
    std::vector<std::optional<GrayImage>> images(count);
    const std::uint64_t base = mix64(seed ^ 0x66616b6573ull);
    parallelFor(
        count,
        [&](std::size_t i) {
            // A fake that comes out unwritable is drawn again from the next stream.
            for (std::uint64_t attempt = 0; attempt < 8 && !images[i]; ++attempt) {
                Random random(base ^ mix64(i * 8 + attempt));
                images[i] = makeFake(dataset, static_cast<int>(i % kFakeKinds), random, writer);
            }
        },
        1u << 16);
    std::vector<GrayImage> result;
    for (auto& image : images) {
        if (image) {
            result.push_back(std::move(*image));
        }
    }
    return result;
}

double StrokeTypeScorecard::accuracy(int label) const {
    const auto i = static_cast<std::size_t>(label);
    return tested[i] == 0 ? 0.0 : static_cast<double>(correct[i]) / tested[i];
}

double StrokeTypeScorecard::falseAcceptRate() const {
    return fakes == 0 ? 0.0 : static_cast<double>(fakesAccepted) / fakes;
}

StrokeTypeClassifier trainStrokeTypeClassifier(const StrokeDataset& dataset,
                                               const StrokeTypeTrainingOptions& options,
                                               const StrokeTypeProgress& progress,
                                               const std::atomic<bool>* stop) {
    StrokeTypeClassifier classifier(strokeTypeLabels(dataset));
    const std::unique_ptr<StrokeWriter> writer = makeStrokeWriter(WriterKind::Kinematic);
    std::vector<LabelledImage> data = realStrokeTypeImages(
        dataset, classifier, Split::Train, options.perLabel, options.seed, writer.get());
    if (data.empty()) {
        throw InputError("the stroke-type classifier has no real strokes to learn from");
    }
    const std::size_t realCount = data.size();
    for (GrayImage& fake : generatedFakeStrokes(dataset, options.fakes, options.seed, *writer)) {
        data.push_back({std::move(fake), classifier.rejectLabel()});
    }

    Random random(mix64(options.seed ^ 0x74797065ull));
    std::vector<std::size_t> order(data.size());
    std::iota(order.begin(), order.end(), 0);
    shuffle(order, random);
    const std::size_t heldOut = std::max<std::size_t>(1, data.size() / 10);
    std::vector<LabelledImage> validation;
    for (std::size_t i = 0; i < heldOut; ++i) {
        validation.push_back(data[order[i]]);
    }
    std::vector<std::size_t> train(order.begin() + static_cast<std::ptrdiff_t>(heldOut),
                                   order.end());

    classifier.initialize(mix64(options.seed));
    nn::Sequential& network = classifier.network();
    std::vector<nn::Parameter> parameters = network.parameters();
    nn::Adam adam(parameters, {options.learningRate});
    std::vector<std::vector<float>> bestWeights;
    double bestAccuracy = -1;
    nn::Tensor gradient;
    const auto batchSize = static_cast<std::size_t>(std::max(1, options.batchSize));
    for (int epoch = 1; epoch <= options.epochs; ++epoch) {
        if (stop != nullptr && stop->load()) {
            break;
        }
        shuffle(train, random);
        for (std::size_t first = 0; first < train.size(); first += batchSize) {
            const std::size_t count = std::min(batchSize, train.size() - first);
            std::vector<GrayImage> images;
            std::vector<int> labels;
            for (std::size_t i = 0; i < count; ++i) {
                images.push_back(data[train[first + i]].image);
                labels.push_back(data[train[first + i]].label);
            }
            network.zeroGradients();
            nn::softmaxCrossEntropyLoss(network.forward(imagesToBatch(images, 0, count)), labels,
                                        &gradient);
            network.backward(gradient);
            adam.step();
        }
        const double accuracy = heldOutAccuracy(classifier, validation);
        if (accuracy > bestAccuracy) {
            bestAccuracy = accuracy;
            bestWeights.clear();
            for (const nn::Parameter& parameter : parameters) {
                bestWeights.push_back(*parameter.value);
            }
        }
        if (progress) {
            progress(epoch, options.epochs, accuracy);
        }
    }
    for (std::size_t p = 0; p < bestWeights.size(); ++p) {
        *parameters[p].value = bestWeights[p];
    }
    network.zeroGradients();

    // Calibration: the winning probabilities of the held-out REAL strokes; the threshold lets
    // all but their lowest `acceptQuantile` through.
    std::vector<GrayImage> realHeldOut;
    for (const LabelledImage& item : validation) {
        if (item.label != classifier.rejectLabel()) {
            realHeldOut.push_back(item.image);
        }
    }
    std::vector<double> winning;
    for (const auto& row : classifier.probabilities(realHeldOut)) {
        winning.push_back(*std::max_element(row.begin(), row.end()));
    }
    const double threshold = winning.empty() ? 0.5 : quantile(winning, options.acceptQuantile);
    classifier.setRejectThreshold(std::clamp(threshold, 0.2, 0.9));
    classifier.trainingRecord =
        "seed " + std::to_string(options.seed) + ", " + std::to_string(options.epochs) +
        " epochs, " + std::to_string(realCount) + " real and " +
        std::to_string(data.size() - realCount) + " generated images, held-out accuracy " +
        std::to_string(bestAccuracy);
    return classifier;
}

StrokeTypeScorecard scoreStrokeTypeClassifier(StrokeTypeClassifier& classifier,
                                              const StrokeDataset& dataset, std::size_t perLabel,
                                              std::size_t fakes, std::uint64_t seed) {
    StrokeTypeScorecard card;
    card.labels = classifier.labels();
    card.tested.assign(card.labels.size(), 0);
    card.correct.assign(card.labels.size(), 0);
    const std::vector<LabelledImage> real =
        realStrokeTypeImages(dataset, classifier, Split::Test, perLabel, seed, nullptr);
    std::vector<GrayImage> images;
    for (const LabelledImage& item : real) {
        images.push_back(item.image);
    }
    const std::vector<StrokeTypeReading> readings = classifier.read(images);
    for (std::size_t i = 0; i < real.size(); ++i) {
        const auto label = static_cast<std::size_t>(real[i].label);
        ++card.tested[label];
        card.correct[label] += readings[i].accepted && readings[i].label == real[i].label ? 1 : 0;
    }
    const std::unique_ptr<StrokeWriter> writer = makeStrokeWriter(WriterKind::Kinematic);
    const std::vector<GrayImage> generated =
        generatedFakeStrokes(dataset, fakes, mix64(seed ^ 0x7465737466616b65ull), *writer);
    card.fakes = static_cast<int>(generated.size());
    for (const StrokeTypeReading& reading : classifier.read(generated)) {
        card.fakesAccepted += reading.accepted ? 1 : 0;
    }
    return card;
}

}  // namespace calligraphy
