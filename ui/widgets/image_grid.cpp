// SPDX-License-Identifier: Apache-2.0
#include "widgets/image_grid.h"

#include <QPainter>
#include <algorithm>

namespace calligraphy::ui {

namespace {
constexpr int kGap = 6;
}

ImageGrid::ImageGrid(int columns, int cells, QWidget* parent)
    : QWidget(parent), columns_(std::max(1, columns)), images_(static_cast<std::size_t>(cells)) {
    for (int i = 0; i < cells; ++i) {
        captions_ << QString();
    }
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
}

void ImageGrid::setImages(const std::vector<QImage>& images, const QStringList& captions) {
    for (std::size_t i = 0; i < images_.size(); ++i) {
        images_[i] = i < images.size() ? images[i] : QImage();
        captions_[static_cast<int>(i)] = captions.value(static_cast<int>(i));
    }
    update();
}

void ImageGrid::setCell(int index, const QImage& image, const QString& caption) {
    if (index < 0 || index >= cellCount()) {
        return;
    }
    images_[static_cast<std::size_t>(index)] = image;
    captions_[index] = caption;
    update();
}

void ImageGrid::clear() {
    setImages({});
}

void ImageGrid::setPlaceholderText(const QString& text) {
    placeholder_ = text;
    update();
}

void ImageGrid::setMinimumCellSide(int side) {
    minimumSide_ = side;
    updateGeometry();
}

int ImageGrid::filledCells() const {
    return static_cast<int>(
        std::count_if(images_.begin(), images_.end(), [](const QImage& i) { return !i.isNull(); }));
}

int ImageGrid::rows() const {
    return (cellCount() + columns_ - 1) / columns_;
}

int ImageGrid::captionHeight() const {
    return fontMetrics().height() + 2;
}

QSize ImageGrid::sizeHint() const {
    const int side = minimumSide_ * 3 / 2;
    return {columns_ * (side + kGap), rows() * (side + captionHeight() + kGap)};
}

QSize ImageGrid::minimumSizeHint() const {
    return {columns_ * (minimumSide_ + kGap), rows() * (minimumSide_ + captionHeight() + kGap)};
}

int ImageGrid::heightForWidth(int width) const {
    const int side = std::max(minimumSide_, width / columns_ - kGap);
    return rows() * (side + captionHeight() + kGap);
}

void ImageGrid::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    const int side = std::max(8, std::min(width() / columns_ - kGap,
                                          height() / std::max(1, rows()) - captionHeight() - kGap));
    const int cellWidth = side + kGap;
    const int cellHeight = side + captionHeight() + kGap;
    for (int i = 0; i < cellCount(); ++i) {
        const int x = (i % columns_) * cellWidth + kGap / 2;
        const int y = (i / columns_) * cellHeight + kGap / 2;
        const QRect box(x, y, side, side);
        const QImage& image = images_[static_cast<std::size_t>(i)];
        if (image.isNull()) {
            painter.fillRect(box, palette().window().color().darker(110));
            if (!placeholder_.isEmpty()) {
                painter.setPen(palette().placeholderText().color());
                painter.drawText(box, Qt::AlignCenter | Qt::TextWordWrap, placeholder_);
            }
        } else {
            // Whole-factor nearest-neighbour enlargement: each scored pixel an equal square.
            const int factor =
                std::max(1, side / std::max(1, std::max(image.width(), image.height())));
            const QImage scaled = image.scaled(image.width() * factor, image.height() * factor,
                                               Qt::IgnoreAspectRatio, Qt::FastTransformation);
            painter.fillRect(box, Qt::black);
            painter.drawImage(box.x() + (side - scaled.width()) / 2,
                              box.y() + (side - scaled.height()) / 2, scaled);
        }
        const QString& caption = captions_[i];
        if (!caption.isEmpty()) {
            painter.setPen(palette().windowText().color());
            painter.drawText(QRect(x - kGap / 2, y + side, cellWidth, captionHeight()),
                             Qt::AlignHCenter | Qt::AlignTop, caption);
        }
    }
}

}  // namespace calligraphy::ui
