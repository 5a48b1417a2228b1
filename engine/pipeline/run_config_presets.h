// SPDX-License-Identifier: Apache-2.0
#pragma once

namespace calligraphy {

/// The text of resources/config/quick.json, paper.json and characters.json, compiled in at build
/// time (engine/pipeline/CMakeLists.txt generates the definitions), so the presets need no files
/// beside the binary.
extern const char* const kQuickPresetText;
extern const char* const kPaperPresetText;
extern const char* const kCharactersPresetText;

}  // namespace calligraphy
