// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/gray_image.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy {

/// The quality grades of the paper's §4.1 test set (Fig. 6), worst first.
enum class Grade : std::uint8_t { Poor = 0, Acceptable = 1, Good = 2 };

const char* gradeName(Grade grade);  ///< "poor", "acceptable", "good"

/// One graded test image, with how it was made.
struct GradedStroke {
    Grade grade = Grade::Good;
    std::string kind;  ///< "real", "warp", "thickness", "bend", "strong-warp", "truncated",
                       ///< "broken", "blob", "scribble", "other-class"
    StrokeRef source;  ///< the real stroke it started from (unused for blob and scribble)
    GrayImage image;   ///< normalised 28×28, as scored
};

/// The paper graded 100 test strokes per class by hand (§4.1, steps 1–3). We build the
/// equivalent from the class's test split, which no evaluator trains on, seeded:
///  - good: the real test strokes (the class's test set, up to 100);
///  - acceptable: each of them moderately distorted, cycling through three kinds —
///    "warp" (rotation 10–18°, shear 0.2–0.35, anisotropic scale 0.8–1.25), "thickness"
///    (edge moved out by 10–16 font units, or in by 4–7) and "bend" (a sideways arc of 6–10 % of
///    the stroke's length);
///  - poor, as many again, cycling through six kinds — "strong-warp" (rotation 35–80°, shear
///    0.6–1.0, scale 0.5–1.6 per axis), "truncated" (only 35–55 % of the stroke, cut across
///    its length), "broken" (a gap of 20–30 % of its length cut out),
///    "blob" (random ellipses), "scribble" (a random thick polyline) and "other-class" (a
///    real test stroke of another class).
/// Graded sets are never used for training.
std::vector<GradedStroke> makeGradedStrokes(const StrokeDataset& dataset, StrokeClass stroke,
                                            std::uint64_t seed = 20190610);

}  // namespace calligraphy
