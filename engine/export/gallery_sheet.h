// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <vector>

#include "strokes/stroke_class.h"

namespace calligraphy {

struct GallerySheetOptions {
    int samples = 25;  ///< per class (the learner's gallery has 25)
    int columns = 5;
    double pixelsPerMm = 3.5;  ///< resolution at which each sample's ink is stamped
};

/// A contact sheet of the run's galleries (the paper's Fig. 10), one section per class: the
/// class's Chinese and English names, the run's seed and settings (from model.json), and the
/// gallery's samples — re-sampled from the learned model with the run's seed (the very
/// trajectories behind RUN/<class>/gallery/NNN.png) and stamped with the writers' brush at
/// full resolution, every sample at the same scale over its stroke box.
///
/// The format follows `out`'s extension: .png (all sections stacked), .svg (likewise) or .pdf
/// (one page per class); one drawing code through cairo, CJK text through fontconfig (Noto
/// Sans CJK). Written atomically. InputError for another extension, a missing run or model.
void writeGallerySheet(const std::filesystem::path& run, const std::vector<StrokeClass>& classes,
                       const std::filesystem::path& out, const GallerySheetOptions& options = {});

}  // namespace calligraphy
