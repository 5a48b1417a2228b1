// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <vector>

#include "learning/stroke_style.h"

namespace calligraphy {

/// The best model met in one cell of the style grid, or a chosen style variant.
struct StyleElite {
    int cell = 0;               ///< StyleArchive's cell index (variants: the cell it came from)
    double fitness = 0;         ///< the class fitness it was kept for
    StrokeStyle style;          ///< the mean style of the samples that fitness came from
    std::vector<double> model;  ///< ω, in the class fitness's coordinates
};

/// A passive MAP-Elites archive (Mouret & Clune 2015, "Illuminating search spaces by mapping
/// elites") over the style grid: every model the class fitness scores during a run is offered,
/// and each cell of kStyleBins³ (length × width × slant, each over the class's real range from
/// StyleSpread, values beyond it in the edge bins) keeps the best one. It changes nothing of
/// the search; at the end it holds the best stroke of each style DE met on its way, from which
/// the run's style variants are chosen (pickStyleVariants). Deterministic: offers are taken in
/// the order they come, ties keep the earlier model.
inline constexpr int kStyleBins = 4;
inline constexpr int kStyleCells = kStyleBins * kStyleBins * kStyleBins;

class StyleArchive {
  public:
    StyleArchive() = default;
    explicit StyleArchive(const StyleSpread& spread) : spread_(spread) {}

    /// The cell a style falls in, 0 … kStyleCells − 1.
    int cellOf(const StrokeStyle& style) const;
    void offer(const std::vector<double>& model, double fitness, const StrokeStyle& style);
    /// The elites, by cell index (what a checkpoint stores).
    const std::vector<StyleElite>& elites() const { return elites_; }
    void restore(std::vector<StyleElite> elites) { elites_ = std::move(elites); }
    const StyleSpread& spread() const { return spread_; }

  private:
    StyleSpread spread_;
    std::vector<StyleElite> elites_;
};

/// A style variant must score at least this share of the learned model's class fitness (both
/// from the final selection's kFinalSelectionSamples samples) …
inline constexpr double kStyleVariantQuality = 0.85;
/// … and lie at least this far (styleDistance) from the model and from every variant chosen
/// before it: a third of the real strokes' range, say 10 mm longer for a 横.
inline constexpr double kMinStyleDistance = 0.35;
/// … and have at least this share of those samples read as the class (shareReadAsClass;
/// StrokeLearner's final selection).
inline constexpr double kStyleVariantRecognised = 0.9;
/// At most this many variants besides the model (the report's gallery.styles ≤ 5).
inline constexpr std::size_t kMaxStyleVariants = 4;

/// Chooses the style variants among re-scored `candidates`: those that reach
/// kStyleVariantQuality of `modelFitness`, greedily the one farthest (in styleDistance) from the
/// model's style and the variants chosen so far, as long as it is kMinStyleDistance away; at
/// most kMaxStyleVariants. Returns indices into `candidates`, in the order chosen (may be empty:
/// DE met no second style as good).
std::vector<std::size_t> pickStyleVariants(const std::vector<StyleElite>& candidates,
                                           const StrokeStyle& modelStyle, double modelFitness,
                                           const StyleSpread& spread);

}  // namespace calligraphy
