// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QAbstractListModel>
#include <QCache>
#include <QPixmap>
#include <vector>

#include "strokes/stroke_dataset.h"

namespace calligraphy::ui {

/// Every classified stroke of a dataset, one row each, in character order then stroke order.
///
/// DecorationRole is the stroke's 28×28 evaluator image (renderStrokeImage), enlarged with
/// nearest-neighbour sampling. It is rendered only when a view asks for it, i.e. for the
/// rows on screen, and kept in a bounded cache: rendering all ≈33,600 strokes up front would
/// take seconds and tens of megabytes for rows nobody scrolls to.
class StrokeListModel : public QAbstractListModel {
    Q_OBJECT

  public:
    /// Extra roles, for filters and for whoever needs to know which stroke a row is.
    enum Role {
        StrokeClassRole = Qt::UserRole + 1,  ///< int: the StrokeClass value
        SplitRole,                           ///< int: the Split value
        CodepointRole,                       ///< uint: the source character's code point
        CharacterIndexRole,                  ///< uint: StrokeRef::character
        StrokeIndexRole,                     ///< int: StrokeRef::stroke
    };

    /// Thumbnails are the 28×28 image scaled by this factor.
    static constexpr int kThumbnailScale = 2;

    /// `dataset` must outlive the model.
    explicit StrokeListModel(const StrokeDataset& dataset, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = QModelIndex()) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;

    const StrokeDataset& dataset() const { return dataset_; }
    /// The stroke of a row; `row` must be in [0, rowCount()).
    StrokeRef strokeAt(int row) const { return strokes_[static_cast<std::size_t>(row)]; }
    /// The row of a stroke, or -1 if it is not a classified stroke of the dataset.
    int rowOf(StrokeRef ref) const;

    /// The size of every thumbnail (the view lays out a uniform grid from it).
    static QSize thumbnailSize();

    /// How many thumbnails are rendered and cached now (to check that rendering is lazy).
    int cachedThumbnailCount() const { return thumbnails_.count(); }

  private:
    QPixmap thumbnail(int row) const;
    QString toolTip(StrokeRef ref) const;

    const StrokeDataset& dataset_;
    std::vector<StrokeRef> strokes_;
    // Filled lazily from data(), which is const; a few thousand thumbnails, a few MB.
    mutable QCache<int, QPixmap> thumbnails_;
};

}  // namespace calligraphy::ui
