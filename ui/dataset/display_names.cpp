// SPDX-License-Identifier: Apache-2.0
#include "dataset/display_names.h"

#include <QCoreApplication>
#include <array>
#include <cstddef>

namespace calligraphy::ui {

namespace {

// The engine has no Qt and so no tr(): its English names are repeated here, marked for
// lupdate, and looked up by class (stroke_class_names_test checks they match the engine).
constexpr std::array<const char*, kStrokeTypeCount> kEnglishNames{{
    QT_TRANSLATE_NOOP("StrokeClass", "horizontal"),
    QT_TRANSLATE_NOOP("StrokeClass", "short left-falling"),
    QT_TRANSLATE_NOOP("StrokeClass", "long left-falling"),
    QT_TRANSLATE_NOOP("StrokeClass", "right-falling"),
    QT_TRANSLATE_NOOP("StrokeClass", "horizontal and left-falling"),
    QT_TRANSLATE_NOOP("StrokeClass", "vertical and turn-right hook"),
    QT_TRANSLATE_NOOP("StrokeClass", "horizontal, fold and hook"),
    QT_TRANSLATE_NOOP("StrokeClass", "vertical, fold and curved hook"),
    QT_TRANSLATE_NOOP("StrokeClass", "horizontal and curved hook"),
    QT_TRANSLATE_NOOP("StrokeClass", "vertical"),
    QT_TRANSLATE_NOOP("StrokeClass", "left-falling, medium (250–450 units)"),
    QT_TRANSLATE_NOOP("StrokeClass", "dot"),
    QT_TRANSLATE_NOOP("StrokeClass", "horizontal and fold"),
    QT_TRANSLATE_NOOP("StrokeClass", "rising"),
    QT_TRANSLATE_NOOP("StrokeClass", "horizontal and hook"),
    QT_TRANSLATE_NOOP("StrokeClass", "vertical and hook"),
    QT_TRANSLATE_NOOP("StrokeClass", "left dot"),
    QT_TRANSLATE_NOOP("StrokeClass", "left-falling and fold"),
    QT_TRANSLATE_NOOP("StrokeClass", "vertical and rising"),
    QT_TRANSLATE_NOOP("StrokeClass", "vertical and bend"),
    QT_TRANSLATE_NOOP("StrokeClass", "slanting hook"),
    QT_TRANSLATE_NOOP("StrokeClass", "lying hook"),
    QT_TRANSLATE_NOOP("StrokeClass", "left-falling and dot"),
    QT_TRANSLATE_NOOP("StrokeClass", "horizontal, three folds and hook"),
    QT_TRANSLATE_NOOP("StrokeClass", "horizontal, left-falling, bend and hook"),
    QT_TRANSLATE_NOOP("StrokeClass", "horizontal, two folds and left-falling"),
    QT_TRANSLATE_NOOP("StrokeClass", "horizontal, fold and rising"),
    QT_TRANSLATE_NOOP("StrokeClass", "curved hook"),
    QT_TRANSLATE_NOOP("StrokeClass", "horizontal and two folds, or fold and bend"),
    QT_TRANSLATE_NOOP("StrokeClass", "vertical, fold and left-falling, or two folds"),
    QT_TRANSLATE_NOOP("StrokeClass", "horizontal and three folds"),
}};

QString fromView(std::string_view text) {
    return QString::fromUtf8(text.data(), static_cast<int>(text.size()));
}

}  // namespace

const char* strokeClassEnglishSource(StrokeClass stroke) {
    return kEnglishNames[static_cast<std::size_t>(stroke)];
}

QString strokeClassHanzi(StrokeClass stroke) {
    return fromView(strokeClassInfo(stroke).hanzi);
}

QString strokeClassPinyin(StrokeClass stroke) {
    return fromView(strokeClassInfo(stroke).pinyin);
}

QString strokeClassEnglish(StrokeClass stroke) {
    return fromView(strokeClassInfo(stroke).english);
}

QString strokeClassDescription(StrokeClass stroke) {
    return QCoreApplication::translate("StrokeClass", strokeClassEnglishSource(stroke));
}

QString strokeClassLabel(StrokeClass stroke) {
    //: A stroke class in a list: %1 its Chinese name (笔画), %2 its description.
    return QCoreApplication::translate("StrokeClass", "%1  %2")
        .arg(strokeClassHanzi(stroke), strokeClassDescription(stroke));
}

QString splitDisplayName(Split split) {
    switch (split) {
        case Split::Train:
            //: The training split of the dataset.
            return QCoreApplication::translate("Split", "Train");
        case Split::Test:
            //: The held-out test split of the dataset (by character).
            return QCoreApplication::translate("Split", "Test");
    }
    return {};
}

QString strokePositionLabel(const CharacterRecord& character, int strokeIndex) {
    //: %1 the source character, %2 the stroke's number in writing order, %3 its stroke count.
    return QCoreApplication::translate("Stroke", "%1 · stroke %2 of %3")
        .arg(QString::fromStdString(character.utf8()))
        .arg(strokeIndex + 1)
        .arg(character.strokes.size());
}

}  // namespace calligraphy::ui
