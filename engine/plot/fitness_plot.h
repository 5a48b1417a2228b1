// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace calligraphy {

/// One panel of a fitness-curve figure (the paper's Fig. 8): per generation the population's
/// mean fitness, its min–max range and the best fitness found so far. All vectors have the
/// same length, one entry per generation (generation 1 first).
struct FitnessCurvePanel {
    std::string title;  ///< ASCII (drawn with OpenCV's Hershey font)
    std::vector<double> mean, min, max, best;
};

/// Draws panels in a grid, `columns` wide: per panel the min–max band (pale blue), the mean
/// (blue) and the best so far (vermilion), x = generation with nice ticks,
/// y = fitness from the lowest value shown (rounded down to a tenth) to 1, a legend, axis labels.
/// Returns the PNG bytes. InputError when a panel's vectors differ in length or are empty.
std::vector<std::uint8_t> renderFitnessPlots(const std::vector<FitnessCurvePanel>& panels,
                                             int columns, const std::string& title);

/// renderFitnessPlots, written atomically to `path`.
void writeFitnessPlotPng(const std::vector<FitnessCurvePanel>& panels, int columns,
                         const std::string& title, const std::filesystem::path& path);

}  // namespace calligraphy
