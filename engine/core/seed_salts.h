// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>

#include "core/random.h"

/// The salts that derive one random stream of a run from its seed, so that two uses of one seed
/// (the generations' samples and the gallery's, say) never draw the same numbers. Each is a word
/// in ASCII; a salt is part of the files' contents (a gallery drawn with another salt is another
/// gallery), so changing one changes every run folder.
namespace calligraphy::seed_salts {

/// The final gallery of a learnt model (StrokeLearner::gallery, `--batch learn`'s
/// RUN/<class>/gallery, the studio's gallery, `--batch export`'s samples): "gallery".
inline constexpr std::uint64_t kGallery = 0x67616c6c657279ull;
/// The studio's "best so far" stroke, written afresh for the eye: "BE57".
inline constexpr std::uint64_t kBestSoFar = 0xBE57u;

/// The class fitness's final selection (StrokeLearner): every last member re-scored with fresh
/// samples: "final".
inline constexpr std::uint64_t kFinalSelection = 0x66696e616cull;

/// The class fitness's style variants: the archive's candidates re-scored, and each chosen
/// variant's gallery: "styles".
inline constexpr std::uint64_t kStyles = 0x7374796c6573ull;

/// The seed of a run's gallery: its samples are drawn from modelSamples(…, gallerySeed(seed)).
inline std::uint64_t gallerySeed(std::uint64_t runSeed) {
    return mix64(runSeed ^ kGallery);
}

}  // namespace calligraphy::seed_salts
