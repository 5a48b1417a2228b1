// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QWidget>
#include <optional>

#include "strokes/stroke_dataset.h"

class QFormLayout;
class QLabel;

namespace calligraphy::ui {

class CharacterView;
class PixelImageView;

/// Everything about one stroke of the dataset: the image the evaluator sees (large), its
/// source character with the stroke highlighted, and its names (class in 笔画, pinyin and
/// English, the character and the stroke's place in it, cnchar's name, the split).
class StrokeDetailPanel : public QWidget {
    Q_OBJECT

  public:
    /// `dataset` must outlive the panel.
    explicit StrokeDetailPanel(const StrokeDataset& dataset, QWidget* parent = nullptr);

    std::optional<StrokeRef> stroke() const { return stroke_; }

  public slots:
    void showStroke(calligraphy::StrokeRef ref);
    void clear();

  private:
    QLabel* addField(QFormLayout* form, const QString& label, const char* objectName);

    const StrokeDataset& dataset_;
    std::optional<StrokeRef> stroke_;
    PixelImageView* image_ = nullptr;
    CharacterView* character_ = nullptr;
    QLabel* className_ = nullptr;
    QLabel* pinyin_ = nullptr;
    QLabel* english_ = nullptr;
    QLabel* position_ = nullptr;
    QLabel* cncharName_ = nullptr;
    QLabel* split_ = nullptr;
};

}  // namespace calligraphy::ui
