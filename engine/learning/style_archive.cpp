// SPDX-License-Identifier: Apache-2.0
#include "learning/style_archive.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace calligraphy {

int StyleArchive::cellOf(const StrokeStyle& style) const {
    const auto coordinates = styleCoordinates(style, spread_);
    int cell = 0;
    for (const double u : coordinates) {
        const double bin = std::isfinite(u) ? std::floor(u * kStyleBins) : 0.0;
        cell = cell * kStyleBins + static_cast<int>(std::clamp(bin, 0.0, kStyleBins - 1.0));
    }
    return cell;
}

void StyleArchive::offer(const std::vector<double>& model, double fitness,
                         const StrokeStyle& style) {
    if (!std::isfinite(fitness)) {
        return;
    }
    const int cell = cellOf(style);
    const auto at = std::lower_bound(elites_.begin(), elites_.end(), cell,
                                     [](const StyleElite& e, int c) { return e.cell < c; });
    if (at != elites_.end() && at->cell == cell) {
        if (fitness > at->fitness) {
            *at = {cell, fitness, style, model};
        }
        return;
    }
    elites_.insert(at, {cell, fitness, style, model});
}

std::vector<std::size_t> pickStyleVariants(const std::vector<StyleElite>& candidates,
                                           const StrokeStyle& modelStyle, double modelFitness,
                                           const StyleSpread& spread) {
    std::vector<StrokeStyle> chosenStyles{modelStyle};
    std::vector<std::size_t> chosen;
    while (chosen.size() < kMaxStyleVariants) {
        std::size_t best = candidates.size();
        double bestDistance = kMinStyleDistance;
        for (std::size_t i = 0; i < candidates.size(); ++i) {
            if (candidates[i].fitness < kStyleVariantQuality * modelFitness ||
                std::find(chosen.begin(), chosen.end(), i) != chosen.end()) {
                continue;
            }
            double nearest = std::numeric_limits<double>::infinity();
            for (const StrokeStyle& style : chosenStyles) {
                nearest = std::min(nearest, styleDistance(candidates[i].style, style, spread));
            }
            if (nearest > bestDistance || (best == candidates.size() && nearest >= bestDistance)) {
                bestDistance = nearest;
                best = i;
            }
        }
        if (best == candidates.size()) {
            break;
        }
        chosen.push_back(best);
        chosenStyles.push_back(candidates[best].style);
    }
    return chosen;
}

}  // namespace calligraphy
