// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QWidget>
#include <optional>

#include "strokes/stroke_dataset.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QListView;

namespace calligraphy::ui {

class StrokeFilterModel;
class StrokeListModel;

/// The dataset browser: a filter bar (class, split, source character) above a grid of the
/// evaluator-sized thumbnails of every classified stroke. Selecting one emits strokeSelected,
/// which the main window hands to the stroke detail panel.
class DatasetBrowser : public QWidget {
    Q_OBJECT

  public:
    /// `dataset` must outlive the browser.
    explicit DatasetBrowser(const StrokeDataset& dataset, QWidget* parent = nullptr);

    /// Selects `ref` and scrolls to it, clearing filters that would hide it. Returns false
    /// (and changes nothing) if it is not a classified stroke of the dataset.
    bool selectStroke(StrokeRef ref);

  signals:
    void strokeSelected(calligraphy::StrokeRef ref);
    void selectionCleared();

  private:
    QWidget* createFilterBar();
    void applyFilters();
    void updateMatchCount();
    void onCurrentChanged(const QModelIndex& current);
    StrokeRef strokeOf(const QModelIndex& filteredIndex) const;

    StrokeListModel* strokes_ = nullptr;
    StrokeFilterModel* filter_ = nullptr;
    QComboBox* classFilter_ = nullptr;
    QComboBox* splitFilter_ = nullptr;
    QLineEdit* characterSearch_ = nullptr;
    QLabel* matchCount_ = nullptr;
    QListView* view_ = nullptr;
    bool filtering_ = false;
};

}  // namespace calligraphy::ui
