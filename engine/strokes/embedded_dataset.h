// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>

namespace calligraphy {

/// The bytes of resources/dataset/strokes.csds, linked into the engine at build time (see
/// embedded_dataset.cpp), so the studio needs no data files beside it. Empty when the build
/// had no dataset file.
const std::uint8_t* embeddedDatasetBegin();
const std::uint8_t* embeddedDatasetEnd();

}  // namespace calligraphy
