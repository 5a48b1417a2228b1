// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QImage>
#include <QWidget>

#include "core/gray_image.h"

namespace calligraphy::ui {

/// A square practice sheet as a calligraphy class uses it: the red frame with the 田字格
/// (centre lines) or 米字格 (centre lines and diagonals) guides, and on it the ink the robot has
/// laid down so far inside its stroke box.
class PracticeGridView : public QWidget {
    Q_OBJECT

  public:
    enum class Grid { Tian, Mi };  ///< 田字格, 米字格

    explicit PracticeGridView(QWidget* parent = nullptr);

    void setGrid(Grid grid);
    Grid grid() const { return grid_; }
    /// The ink over the stroke box (1 = ink; row 0 at the top of the box).
    void setInk(const GrayImage& ink);
    bool hasInk() const { return !ink_.isNull(); }

    QSize sizeHint() const override { return {520, 520}; }
    QSize minimumSizeHint() const override { return {240, 240}; }
    bool hasHeightForWidth() const override { return true; }
    int heightForWidth(int width) const override { return width; }

  protected:
    void paintEvent(QPaintEvent* event) override;

  private:
    Grid grid_ = Grid::Mi;
    QImage ink_;
};

}  // namespace calligraphy::ui
