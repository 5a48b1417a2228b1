// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QImage>
#include <QString>
#include <QStringList>
#include <QWidget>
#include <vector>

namespace calligraphy::ui {

/// A grid of small images (28×28 strokes) with a caption under each, painted in one widget:
/// cheap to refresh many times a second, which a grid of labels in a layout is not. Each image
/// is enlarged by a whole factor with nearest-neighbour sampling, as PixelImageView does, so
/// what is shown is exactly what was scored. Empty cells show `placeholder`.
class ImageGrid : public QWidget {
    Q_OBJECT

  public:
    /// `columns` cells a row; `cells` cells in all (the grid keeps its shape while it fills).
    ImageGrid(int columns, int cells, QWidget* parent = nullptr);

    void setImages(const std::vector<QImage>& images, const QStringList& captions = {});
    /// One cell (0 ≤ index < cells).
    void setCell(int index, const QImage& image, const QString& caption = {});
    void clear();
    void setPlaceholderText(const QString& text);
    /// The side of one image in pixels when the widget is small (default 56 = 2 × 28).
    void setMinimumCellSide(int side);

    int cellCount() const { return static_cast<int>(images_.size()); }
    const QImage& image(int index) const { return images_[static_cast<std::size_t>(index)]; }
    QString caption(int index) const { return captions_.value(index); }
    int filledCells() const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;
    bool hasHeightForWidth() const override { return true; }
    int heightForWidth(int width) const override;

  protected:
    void paintEvent(QPaintEvent* event) override;

  private:
    int rows() const;
    int captionHeight() const;

    int columns_;
    int minimumSide_ = 56;
    std::vector<QImage> images_;
    QStringList captions_;
    QString placeholder_;
};

}  // namespace calligraphy::ui
