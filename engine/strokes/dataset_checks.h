// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <vector>

#include "strokes/stroke_class.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy {

/// InputError naming `source` and the class when `dataset` has no real training stroke or no
/// test stroke of one of `classes`: nothing can be trained, exported or verified for it (a
/// dataset file is only checked to be well formed when read; it may lack a class).
void requireClassStrokes(const StrokeDataset& dataset, const std::vector<StrokeClass>& classes,
                         const std::string& source);

/// The version of hanzi-writer-data the outlines came from ("2.0.1"), or "provenance unknown"
/// when the dataset file does not say.
std::string outlineProvenance(const StrokeDataset& dataset);

}  // namespace calligraphy
