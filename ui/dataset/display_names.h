// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QString>

#include "strokes/stroke_class.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy::ui {

/// How the studio names stroke classes, splits and strokes to people. The engine's table is the
/// source (ids, 笔画, pinyin, the paper's English); the description is that English name
/// translated (context "StrokeClass"), so a Chinese studio can describe the shape in Chinese.

QString strokeClassHanzi(StrokeClass stroke);        ///< e.g. 横折钩
QString strokeClassPinyin(StrokeClass stroke);       ///< e.g. héng zhé gōu
QString strokeClassEnglish(StrokeClass stroke);      ///< the paper's name, never translated
QString strokeClassDescription(StrokeClass stroke);  ///< the paper's name, translated
/// For lists and filters: 笔画 and description, e.g. "横折钩  horizontal, fold and hook".
QString strokeClassLabel(StrokeClass stroke);

/// "Train" / "Test", translated (context "Split").
QString splitDisplayName(Split split);

/// Where a stroke sits in its character, e.g. "永 · stroke 2 of 5" (`strokeIndex` from 0).
QString strokePositionLabel(const CharacterRecord& character, int strokeIndex);

/// The English class names as lupdate sees them, in the engine table's order; a test checks
/// that they still match the engine's names.
const char* strokeClassEnglishSource(StrokeClass stroke);

}  // namespace calligraphy::ui
