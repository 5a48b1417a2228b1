// SPDX-License-Identifier: Apache-2.0
#include "dataset/stroke_filter_model.h"

#include <utility>

#include "dataset/stroke_list_model.h"

namespace calligraphy::ui {

StrokeFilterModel::StrokeFilterModel(QObject* parent) : QSortFilterProxyModel(parent) {
    // Rows keep the source order (character, then stroke); the proxy only filters.
    setDynamicSortFilter(false);
}

void StrokeFilterModel::refilter() {
    // invalidate() rather than invalidateFilter(): a new criterion can drop thousands of
    // scattered rows, which invalidateFilter reports as one removal per contiguous run (each
    // relaid out by the view); invalidate() reports one layout change.
    invalidate();
}

void StrokeFilterModel::setStrokeClass(std::optional<StrokeClass> stroke) {
    if (stroke != strokeClass_) {
        strokeClass_ = stroke;
        refilter();
    }
}

void StrokeFilterModel::setSplit(std::optional<Split> split) {
    if (split != split_) {
        split_ = split;
        refilter();
    }
}

void StrokeFilterModel::setCharacters(const QString& text) {
    QSet<uint> codepoints;
    // toUcs4 so that characters outside the BMP (CJK extension B…) are one code point.
    for (const uint codepoint : text.toUcs4()) {
        if (!QChar::isSpace(codepoint)) {
            codepoints.insert(codepoint);
        }
    }
    if (codepoints != codepoints_) {
        codepoints_ = std::move(codepoints);
        refilter();
    }
}

bool StrokeFilterModel::filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const {
    const QModelIndex index = sourceModel()->index(sourceRow, 0, sourceParent);
    if (strokeClass_ &&
        index.data(StrokeListModel::StrokeClassRole).toInt() != static_cast<int>(*strokeClass_)) {
        return false;
    }
    if (split_ && index.data(StrokeListModel::SplitRole).toInt() != static_cast<int>(*split_)) {
        return false;
    }
    return codepoints_.isEmpty() ||
           codepoints_.contains(index.data(StrokeListModel::CodepointRole).toUInt());
}

}  // namespace calligraphy::ui
