// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/gray_image.h"
#include "evaluation/stroke_type_classifier.h"
#include "robot/stroke_writer.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy {

/// The label set of the stroke-type classifier for a dataset: the nine class ids, then every
/// other cnchar name with at least `minimumStrokes` training-split strokes (the rest are too
/// rare to learn and are left out), then kNotAStrokeLabel.
std::vector<std::string> strokeTypeLabels(const StrokeDataset& dataset,
                                          std::size_t minimumStrokes = 20);

/// The label name of one real stroke: its class id when it is in one of the nine, otherwise its
/// cnchar name — except a 撇 between the short and the long length rules (250–450 font units),
/// which is neither 短撇 nor 长撇 and so has no label (nullopt).
std::optional<std::string> strokeTypeLabelOf(const StrokeDataset& dataset, StrokeRef ref);

/// A trajectory in the stroke frame that follows a real stroke's median (font units → the
/// stroke box: x / 1024, (y + 124) / 1024), resampled to `points` points by arc length, at
/// `pressure` (for the classifier's robot-written examples only: a learned model never starts
/// from a real median).
StrokeTrajectory trajectoryAlongMedian(const Polyline& median, int points, double pressure);

/// One labelled image of the classifier's training or test data.
struct LabelledImage {
    GrayImage image;
    int label = 0;
};

/// How the classifier is trained.
struct StrokeTypeTrainingOptions {
    std::size_t perLabel =
        240;  ///< real strokes per type (half as font outlines, half robot-written)
    std::size_t fakes = 2800;  ///< generated not-a-stroke images
    int epochs = 8;
    int batchSize = 64;
    float learningRate = 2e-3f;
    /// The rejection threshold accepts this fraction of held-out real strokes' winning
    /// probabilities (their lower quantile), so about 2 % of real strokes are turned away.
    double acceptQuantile = 0.02;
    std::uint64_t seed = 1;
};

/// Real strokes of every label on one side of the split: up to `perLabel` per label (drawn with
/// `seed`; a label with fewer is filled up with augmented copies on the training side), each as
/// its font outline (renderSample) and, when `robotToo`, every second one also as the kinematic
/// writer's ink along its median — so the classifier knows the robot's brush as well as the font.
std::vector<LabelledImage> realStrokeTypeImages(const StrokeDataset& dataset,
                                                const StrokeTypeClassifier& classifier, Split split,
                                                std::size_t perLabel, std::uint64_t seed,
                                                const StrokeWriter* robotToo);

/// `count` generated images that are not one stroke, in equal parts: closed loops (ellipses,
/// triangles and a stroke that returns to its start), two strokes of one character drawn
/// together (font outlines, and robot-written with a dry move between them), scribbles of 7–12
/// random points, strokes whose last segment runs on 2.5–6 times too far (over-long hooks close
/// on their stroke), and blobs (points pressed into one spot). Deterministic for a seed.
std::vector<GrayImage> generatedFakeStrokes(const StrokeDataset& dataset, std::size_t count,
                                            std::uint64_t seed, const StrokeWriter& writer);

/// What the trained classifier reaches on data it never saw (test-split real strokes, fakes of
/// another seed).
struct StrokeTypeScorecard {
    std::vector<std::string> labels;
    std::vector<int> tested, correct;  ///< per label: real test strokes, and how many read right
    int fakes = 0, fakesAccepted = 0;  ///< generated fakes, and how many passed as a stroke
    double accuracy(int label) const;
    double falseAcceptRate() const;
};

/// Progress: (epoch, epochs, held-out accuracy).
using StrokeTypeProgress = std::function<void(int, int, double)>;

/// Trains the classifier on the training split's real strokes and fakes, with a seeded tenth
/// held out for the rejection threshold; InputError when the dataset has no strokes.
StrokeTypeClassifier trainStrokeTypeClassifier(const StrokeDataset& dataset,
                                               const StrokeTypeTrainingOptions& options,
                                               const StrokeTypeProgress& progress = {},
                                               const std::atomic<bool>* stop = nullptr);

/// Reads the test split (up to `perLabel` per label) and `fakes` fresh fakes.
StrokeTypeScorecard scoreStrokeTypeClassifier(StrokeTypeClassifier& classifier,
                                              const StrokeDataset& dataset, std::size_t perLabel,
                                              std::size_t fakes, std::uint64_t seed);

}  // namespace calligraphy
