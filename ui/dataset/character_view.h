// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QPainterPath>
#include <QWidget>
#include <vector>

#include "strokes/stroke_dataset.h"

namespace calligraphy::ui {

/// A source character drawn from its vector outlines on a 米字格 practice grid, with one
/// stroke highlighted (vermilion, as a teacher's red brush) and the others in grey. The
/// highlighted stroke also shows its median with a dot where the brush starts, since the
/// writing direction is what the robot has to learn.
class CharacterView : public QWidget {
    Q_OBJECT

  public:
    explicit CharacterView(QWidget* parent = nullptr);

    /// Shows `character` (copied) with stroke `highlighted` (from 0; -1 for none).
    void setCharacter(const CharacterRecord& character, int highlighted);
    void clear();

    int highlightedStroke() const { return highlighted_; }

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;
    /// Square: the layout gives the view as much height as it has width.
    bool hasHeightForWidth() const override { return true; }
    int heightForWidth(int width) const override { return width; }

  protected:
    void paintEvent(QPaintEvent* event) override;

  private:
    void paintGrid(QPainter& painter) const;

    std::vector<QPainterPath> strokes_;  // in character-box coordinates (outline_painter_path.h)
    QPainterPath median_;                // of the highlighted stroke
    int highlighted_ = -1;
};

}  // namespace calligraphy::ui
