// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <vector>

#include "core/gray_image.h"
#include "evaluation/stroke_type_classifier.h"
#include "learning/stroke_learner.h"
#include "learning/stroke_style.h"

namespace calligraphy {

/// One style of a learnt stroke (the paper's Fig. 11) as a run folder keeps it: the learnt
/// model itself is style 1, each style variant the class fitness chose (LearnState::
/// styleVariants) one more.
struct LearnedStyle {
    StrokeStyle style;      ///< the mean style of its samples
    double fitness = 0;     ///< its class fitness from kFinalSelectionSamples samples
    double recognised = 0;  ///< share of `samples` the stroke-type classifier reads as the class
    std::vector<GrayImage> samples;  ///< kStyleSamples fresh samples, 28×28 as scored
};
inline constexpr int kStyleSamples = 10;

/// The model's style from its gallery (the first kStyleSamples of `gallery` and `measures`)
/// and each style variant's from kStyleSamples fresh samples (seeded by the run's seed and the
/// variant's number), all read by `classifier`.
std::vector<LearnedStyle> judgeLearnedStyles(StrokeLearner& learner,
                                             StrokeTypeClassifier& classifier,
                                             const std::vector<GrayImage>& gallery,
                                             const std::vector<SampleMeasure>& measures);

/// RUN/<class>/styles.json (each style's length, width, slant, fitness, recognised share) and
/// styles/<k>/NN.png (k = 1 the model, 2 … the variants).
/// An earlier run's style images are removed first (clearLearnedStyles), nothing else.
void writeLearnedStyles(const std::filesystem::path& folder,
                        const std::vector<LearnedStyle>& styles);
/// Removes the style images this module wrote in `folder`/styles/ (files <k>/<NN>.png, numbers
/// only, not links), then the folders they leave empty; anything else — a user's notes, a link,
/// a file of another name — stays, and is returned, sorted.
std::vector<std::filesystem::path> clearLearnedStyles(const std::filesystem::path& folder);
/// What clearLearnedStyles would leave: the files in `folder`/styles/ this module did not write.
std::vector<std::filesystem::path> foreignStyleFiles(const std::filesystem::path& folder);
/// Reads them back; empty when the folder has no styles.json (a run of the paper's fitness, or
/// one made before style variants). InputError naming the file when it is malformed.
std::vector<LearnedStyle> readLearnedStyles(const std::filesystem::path& folder);

/// "52 mm long, 4.8 mm wide, slanting 31°" (slant: the chord's heading, anticlockwise from
/// rightwards, y up).
std::string describeStyle(const StrokeStyle& style);

}  // namespace calligraphy
