// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <vector>

namespace calligraphy {

/// Summary statistics of a sample, for box plots and reports. Empty samples give NaN.
double median(std::vector<double> values);
/// Linear-interpolation quantile (type 7 of Hyndman & Fan, R's default), q in [0, 1].
double quantile(std::vector<double> values, double q);
double mean(const std::vector<double>& values);

/// Ranks 1…n with ties given their average rank.
std::vector<double> averageRanks(const std::vector<double>& values);

/// Area under the ROC curve of `positive` above `negative`: the Mann–Whitney U statistic
/// divided by n₁·n₂, ties counting one half. 1 = every positive scores above every negative.
double rocAuc(const std::vector<double>& positive, const std::vector<double>& negative);

/// Spearman's rank correlation ρ (Pearson correlation of average ranks). Needs equal sizes.
double spearmanRho(const std::vector<double>& x, const std::vector<double>& y);

/// Two-sided Mann–Whitney U test p-value with the normal approximation (tie-corrected,
/// continuity-corrected); adequate from about 8 values per sample.
double mannWhitneyPValue(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace calligraphy
