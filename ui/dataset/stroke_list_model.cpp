// SPDX-License-Identifier: Apache-2.0
#include "dataset/stroke_list_model.h"

#include <algorithm>

#include "dataset/display_names.h"
#include "dataset/gray_image_conversion.h"
#include "strokes/stroke_rendering.h"

namespace calligraphy::ui {

namespace {

// Enough for several screens of thumbnails, so scrolling back and forth stays instant.
constexpr int kCachedThumbnails = 4000;
constexpr int kEvaluatorImageSize = 28;

}  // namespace

StrokeListModel::StrokeListModel(const StrokeDataset& dataset, QObject* parent)
    : QAbstractListModel(parent), dataset_(dataset), thumbnails_(kCachedThumbnails) {
    const auto& characters = dataset_.characters();
    for (std::size_t c = 0; c < characters.size(); ++c) {
        const auto& strokes = characters[c].strokes;
        for (std::size_t s = 0; s < strokes.size(); ++s) {
            if (strokes[s].type.has_value()) {
                strokes_.push_back({static_cast<std::uint32_t>(c), static_cast<std::uint16_t>(s)});
            }
        }
    }
}

int StrokeListModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(strokes_.size());
}

int StrokeListModel::rowOf(StrokeRef ref) const {
    // strokes_ is sorted by (character, stroke), as the constructor walks them in order.
    const auto before = [](StrokeRef a, StrokeRef b) {
        return a.character != b.character ? a.character < b.character : a.stroke < b.stroke;
    };
    const auto found = std::lower_bound(strokes_.begin(), strokes_.end(), ref, before);
    return found != strokes_.end() && *found == ref ? static_cast<int>(found - strokes_.begin())
                                                    : -1;
}

QSize StrokeListModel::thumbnailSize() {
    return {kEvaluatorImageSize * kThumbnailScale, kEvaluatorImageSize * kThumbnailScale};
}

QVariant StrokeListModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) {
        return {};
    }
    const StrokeRef ref = strokeAt(index.row());
    const CharacterRecord& character = dataset_.character(ref);
    switch (role) {
        case Qt::DisplayRole:
            // Short enough to fit under a thumbnail: the character and the stroke's number.
            return QStringLiteral("%1 %2")
                .arg(QString::fromStdString(character.utf8()))
                .arg(ref.stroke + 1);
        case Qt::DecorationRole:
            return thumbnail(index.row());
        case Qt::ToolTipRole:
            return toolTip(ref);
        case StrokeClassRole:
            return static_cast<int>(*dataset_.stroke(ref).type);
        case SplitRole:
            return static_cast<int>(character.split);
        case CodepointRole:
            return static_cast<uint>(character.codepoint);
        case CharacterIndexRole:
            return static_cast<uint>(ref.character);
        case StrokeIndexRole:
            return static_cast<int>(ref.stroke);
        default:
            return {};
    }
}

QPixmap StrokeListModel::thumbnail(int row) const {
    if (const QPixmap* cached = thumbnails_.object(row)) {
        return *cached;
    }
    const GrayImage image = renderStrokeImage(dataset_.stroke(strokeAt(row)).outline);
    auto* pixmap =
        new QPixmap(QPixmap::fromImage(enlargedPixels(toQImage(image), kThumbnailScale)));
    const QPixmap result = *pixmap;
    thumbnails_.insert(row, pixmap);  // the cache owns it from here
    return result;
}

QString StrokeListModel::toolTip(StrokeRef ref) const {
    const CharacterRecord& character = dataset_.character(ref);
    const StrokeClass stroke = *dataset_.stroke(ref).stroke;
    //: Tooltip of a thumbnail: %1 "永 · stroke 2 of 5", %2 笔画, %3 description, %4 split.
    return tr("%1\n%2 (%3)\n%4")
        .arg(strokePositionLabel(character, ref.stroke), strokeClassHanzi(stroke),
             strokeClassDescription(stroke), splitDisplayName(character.split));
}

}  // namespace calligraphy::ui
