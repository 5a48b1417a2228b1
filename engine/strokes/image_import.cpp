// SPDX-License-Identifier: Apache-2.0
#include "strokes/image_import.h"

#include "core/errors.h"
#include "io/image_file.h"

namespace calligraphy {

GrayImage importStrokePicture(const GrayImage& picture, const NormalizationSpec& spec) {
    return normalizeInkImage(inkFromPicture(picture), spec);
}

GrayImage importStrokeImage(const std::filesystem::path& path, const NormalizationSpec& spec) {
    const GrayImage picture = readGrayImageFile(path);
    try {
        return importStrokePicture(picture, spec);
    } catch (const InputError& error) {
        throw InputError(path.string() + ": " + error.what());
    }
}

}  // namespace calligraphy
