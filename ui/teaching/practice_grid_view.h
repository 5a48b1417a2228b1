// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QColor>
#include <QImage>
#include <QWidget>

#include "core/gray_image.h"

namespace calligraphy::ui {

/// The sheet shows the stroke box and this much paper round it (mm): a pressed brush's belly
/// reaches several millimetres past the box the trajectory's points stay in.
inline constexpr double kSheetMarginMm = 15;

/// A square practice sheet as a calligraphy class uses it: the red frame with the 田字格
/// (centre lines) or 米字格 (centre lines and diagonals) guides, and on it the ink the robot has
/// laid down so far inside its stroke box (widened by kSheetMarginMm).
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

    /// Where the sheet lies in the widget (the ink's square).
    QRectF sheetRect() const;
    /// Ink coverage as a layer of `colour` whose opacity is the coverage: the red guides show
    /// through thin ink as they do through real ink.
    static QImage inkLayer(const GrayImage& ink, QColor colour);

  protected:
    void paintEvent(QPaintEvent* event) override;
    /// The paper and its guides.
    void paintSheet(QPainter& painter) const;

  private:
    Grid grid_ = Grid::Mi;
    QImage ink_;
};

}  // namespace calligraphy::ui
