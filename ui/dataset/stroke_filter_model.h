// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QSet>
#include <QSortFilterProxyModel>
#include <optional>

#include "strokes/stroke_dataset.h"

namespace calligraphy::ui {

/// Narrows a StrokeListModel to one class, one split and/or some source characters. Each
/// criterion is optional (nullopt / empty = no restriction); all given ones must hold.
class StrokeFilterModel : public QSortFilterProxyModel {
    Q_OBJECT

  public:
    explicit StrokeFilterModel(QObject* parent = nullptr);

    void setStrokeClass(std::optional<StrokeClass> stroke);
    void setSplit(std::optional<Split> split);
    /// Keeps strokes whose source character is any character of `text` ("永" or "永和");
    /// white space is ignored, so an empty or blank text keeps every character.
    void setCharacters(const QString& text);

    std::optional<StrokeClass> strokeClass() const { return strokeClass_; }
    std::optional<Split> split() const { return split_; }

  protected:
    bool filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const override;

  private:
    void refilter();

    std::optional<StrokeClass> strokeClass_;
    std::optional<Split> split_;
    QSet<uint> codepoints_;
};

}  // namespace calligraphy::ui
