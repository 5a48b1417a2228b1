// SPDX-License-Identifier: Apache-2.0
#include "dataset/pixel_image_view.h"

#include <QPainter>
#include <algorithm>

namespace calligraphy::ui {

namespace {

constexpr int kPreferredFactor = 8;
constexpr int kMinimumFactor = 3;
constexpr int kNominalSide = 28;

}  // namespace

PixelImageView::PixelImageView(QWidget* parent) : QWidget(parent) {
    QSizePolicy policy(QSizePolicy::Expanding, QSizePolicy::Preferred);
    policy.setHeightForWidth(true);
    setSizePolicy(policy);
}

void PixelImageView::setImage(const QImage& image) {
    image_ = image;
    update();
}

void PixelImageView::setPlaceholderText(const QString& text) {
    placeholder_ = text;
    update();
}

QSize PixelImageView::sizeHint() const {
    const QSize side = image_.isNull() ? QSize(kNominalSide, kNominalSide) : image_.size();
    return side * kPreferredFactor;
}

QSize PixelImageView::minimumSizeHint() const {
    const QSize side = image_.isNull() ? QSize(kNominalSide, kNominalSide) : image_.size();
    return side * kMinimumFactor;
}

void PixelImageView::paintEvent(QPaintEvent* /*event*/) {
    QPainter painter(this);
    if (image_.isNull()) {
        painter.setPen(palette().color(QPalette::PlaceholderText));
        painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, placeholder_);
        return;
    }
    // The largest whole factor that fits, so the pixel grid stays regular.
    const int factor = std::max(1, std::min(width() / image_.width(), height() / image_.height()));
    QRect target(QPoint(0, 0), image_.size() * factor);
    target.moveCenter(rect().center());
    painter.setRenderHint(QPainter::SmoothPixmapTransform, false);
    painter.drawImage(target, image_);
    painter.setPen(palette().color(QPalette::Mid));
    painter.drawRect(target.adjusted(-1, -1, 0, 0));
}

}  // namespace calligraphy::ui
