// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>

#include "core/gray_image.h"
#include "strokes/normalization.h"

namespace calligraphy {

/// A user's own picture of a stroke (PNG/JPEG, any size, black-on-white or white-on-black,
/// e.g. a photo of brushwork on paper) in the same normalised form as the dataset's images.
/// Throws InputError naming the file for a missing file, a file that is not an image, and a
/// blank (uniform) picture.
GrayImage importStrokeImage(const std::filesystem::path& path, const NormalizationSpec& spec = {});

/// The same for a picture already in memory (1 = white).
GrayImage importStrokePicture(const GrayImage& picture, const NormalizationSpec& spec = {});

}  // namespace calligraphy
