// SPDX-License-Identifier: Apache-2.0
#pragma once

// The report's whole-characters part, private to engine/pipeline.

#include <string>

#include <nlohmann/json.hpp>

#include "pipeline/report_html.h"
#include "pipeline/run_results.h"

namespace calligraphy::report {

/// The section's figures: the sheets of DIR/characters/ as DIR/figures/characters_*.png.
void addCharacterFigures(const RunResults& results, Figures& figures);

/// The "Whole characters" section: the showcase text placed and refined beside the glyphs, the
/// figures against the glyphs (with the round pen's), the benchmark set's sheet and its
/// figures per stroke type. A note when the run wrote no characters.
std::string charactersSection(const RunResults& results, const Figures& figures);

/// summary.json's "characters" object: null when the run wrote none (with "note" beside it).
nlohmann::ordered_json charactersSummary(const RunResults& results);

}  // namespace calligraphy::report
