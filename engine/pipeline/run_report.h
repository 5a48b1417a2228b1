// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>

#include "pipeline/run_results.h"

namespace calligraphy {

/// Writes the main job's report from its results, into DIR:
///   figures/fig6_verification.png     box plots of scores by grade, all classes (Fig. 6)
///   figures/fig6_<class>.png          the same, one class
///   figures/fig7_stages.png           the 15 learning stages of every class, one row each
///   figures/fig7_<class>.png          one class's strip (Fig. 7)
///   figures/fig8_fitness.png          fitness per generation: mean, min–max, best (Fig. 8)
///   figures/fig8_<class>.png          one class
///   figures/fig10_<class>.png         the final gallery, 5 per row (Fig. 10)
///   figures/fig11_<class>.png         the styles: per row a style's mean image, then its most
///                                     typical samples (Fig. 11)
///   report.html                       everything above embedded (base64 data URIs), CSS
///                                     inline: readable offline, one file to pass around
///   summary.json                      the summary table's figures per class
/// Stroke images are shown as black ink on white when config.report.inkOnPaper (the scored
/// images are white on black).
void writeRunReport(const RunResults& results, const std::filesystem::path& out);

/// summary.json's text (also used by tests and the studio).
std::string runSummaryJson(const RunResults& results);

}  // namespace calligraphy
