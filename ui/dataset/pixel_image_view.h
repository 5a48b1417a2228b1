// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QImage>
#include <QString>
#include <QWidget>

namespace calligraphy::ui {

/// Shows a small image (the 28×28 evaluator image) as large as the widget allows, enlarged
/// by a whole factor with nearest-neighbour sampling so every pixel is an equal, sharp square:
/// the point is to see exactly what is scored, not a prettier version of it.
class PixelImageView : public QWidget {
    Q_OBJECT

  public:
    explicit PixelImageView(QWidget* parent = nullptr);

    /// A null image shows `placeholder` instead.
    void setImage(const QImage& image);
    const QImage& image() const { return image_; }
    void setPlaceholderText(const QString& text);

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;
    /// Square: the layout gives the view as much height as it has width.
    bool hasHeightForWidth() const override { return true; }
    int heightForWidth(int width) const override { return width; }

  protected:
    void paintEvent(QPaintEvent* event) override;

  private:
    QImage image_;
    QString placeholder_;
};

}  // namespace calligraphy::ui
