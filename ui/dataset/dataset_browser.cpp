// SPDX-License-Identifier: Apache-2.0
#include "dataset/dataset_browser.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QVBoxLayout>

#include "dataset/display_names.h"
#include "dataset/stroke_filter_model.h"
#include "dataset/stroke_list_model.h"

namespace calligraphy::ui {

namespace {

// Combo item data for "no restriction"; classes and splits store their enum value.
constexpr int kAny = -1;

// Room around a thumbnail for its caption ("永 2") and some air between cells.
constexpr int kCellPadding = 14;
constexpr int kCaptionHeight = 18;

template <typename Enum>
std::optional<Enum> selectedValue(const QComboBox* combo) {
    const int value = combo->currentData().toInt();
    return value == kAny ? std::nullopt : std::optional<Enum>(static_cast<Enum>(value));
}

}  // namespace

DatasetBrowser::DatasetBrowser(const StrokeDataset& dataset, QWidget* parent) : QWidget(parent) {
    strokes_ = new StrokeListModel(dataset, this);
    filter_ = new StrokeFilterModel(this);
    filter_->setSourceModel(strokes_);

    view_ = new QListView;
    view_->setObjectName(QStringLiteral("strokeList"));
    view_->setViewMode(QListView::IconMode);
    // Responsiveness with the whole dataset: a static uniform grid is laid out without asking
    // each row for its size, and batched layout keeps the GUI live while it is computed.
    view_->setMovement(QListView::Static);
    view_->setResizeMode(QListView::Adjust);
    view_->setUniformItemSizes(true);
    view_->setLayoutMode(QListView::Batched);
    view_->setBatchSize(2000);
    view_->setIconSize(StrokeListModel::thumbnailSize());
    view_->setGridSize(StrokeListModel::thumbnailSize() +
                       QSize(kCellPadding, kCellPadding + kCaptionHeight));
    view_->setSelectionMode(QAbstractItemView::SingleSelection);
    view_->setModel(filter_);
    connect(view_->selectionModel(), &QItemSelectionModel::currentChanged, this,
            [this](const QModelIndex& current) { onCurrentChanged(current); });

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(createFilterBar());
    layout->addWidget(view_, 1);
    updateMatchCount();
}

QWidget* DatasetBrowser::createFilterBar() {
    classFilter_ = new QComboBox;
    classFilter_->setObjectName(QStringLiteral("classFilter"));
    //: Every stroke type: the nine classes and the others (竖, 点, …).
    classFilter_->addItem(tr("All types"), kAny);
    for (const StrokeClassInfo& info : strokeTypeTable()) {
        classFilter_->addItem(strokeClassLabel(info.stroke), static_cast<int>(info.stroke));
    }

    splitFilter_ = new QComboBox;
    splitFilter_->setObjectName(QStringLiteral("splitFilter"));
    //: Both the training and the test split.
    splitFilter_->addItem(tr("All splits"), kAny);
    for (const Split split : {Split::Train, Split::Test}) {
        splitFilter_->addItem(splitDisplayName(split), static_cast<int>(split));
    }

    characterSearch_ = new QLineEdit;
    characterSearch_->setObjectName(QStringLiteral("characterSearch"));
    characterSearch_->setPlaceholderText(tr("Source character, e.g. 永"));
    characterSearch_->setClearButtonEnabled(true);
    characterSearch_->setToolTip(
        tr("Shows only the strokes of the characters typed here (one or several)."));

    matchCount_ = new QLabel;
    matchCount_->setObjectName(QStringLiteral("matchCount"));

    const auto filterChanged = [this] { applyFilters(); };
    connect(classFilter_, qOverload<int>(&QComboBox::currentIndexChanged), this, filterChanged);
    connect(splitFilter_, qOverload<int>(&QComboBox::currentIndexChanged), this, filterChanged);
    connect(characterSearch_, &QLineEdit::textChanged, this, filterChanged);

    auto* bar = new QWidget;
    auto* row = new QHBoxLayout(bar);
    row->setContentsMargins(0, 0, 0, 0);
    auto* classLabel = new QLabel(tr("&Type:"));
    classLabel->setBuddy(classFilter_);
    auto* splitLabel = new QLabel(tr("S&plit:"));
    splitLabel->setBuddy(splitFilter_);
    auto* searchLabel = new QLabel(tr("C&haracter:"));
    searchLabel->setBuddy(characterSearch_);
    row->addWidget(classLabel);
    row->addWidget(classFilter_);
    row->addWidget(splitLabel);
    row->addWidget(splitFilter_);
    row->addWidget(searchLabel);
    row->addWidget(characterSearch_, 1);
    row->addWidget(matchCount_);
    return bar;
}

void DatasetBrowser::applyFilters() {
    // A filter change moves the current index to a neighbour when it removes the current row;
    // a user would not expect another stroke to appear in the details, so the change is
    // handled here instead: the selected stroke stays if it is still shown, otherwise the
    // selection is cleared.
    const QModelIndex before = view_->currentIndex();
    const std::optional<StrokeRef> selected =
        before.isValid() ? std::optional<StrokeRef>(strokeOf(before)) : std::nullopt;
    filtering_ = true;
    filter_->setStrokeClass(selectedValue<StrokeClass>(classFilter_));
    filter_->setSplit(selectedValue<Split>(splitFilter_));
    filter_->setCharacters(characterSearch_->text());
    const QModelIndex kept =
        selected ? filter_->mapFromSource(strokes_->index(strokes_->rowOf(*selected)))
                 : QModelIndex();
    view_->selectionModel()->setCurrentIndex(kept, QItemSelectionModel::ClearAndSelect);
    filtering_ = false;
    updateMatchCount();
    if (kept.isValid()) {
        view_->scrollTo(kept);
    } else if (selected) {
        emit selectionCleared();
    }
}

void DatasetBrowser::updateMatchCount() {
    const QLocale locale;
    //: %1 strokes shown of %2 classified strokes in the dataset.
    matchCount_->setText(
        tr("%1 of %2 strokes")
            .arg(locale.toString(filter_->rowCount()), locale.toString(strokes_->rowCount())));
}

StrokeRef DatasetBrowser::strokeOf(const QModelIndex& index) const {
    return strokes_->strokeAt(filter_->mapToSource(index).row());
}

void DatasetBrowser::onCurrentChanged(const QModelIndex& current) {
    if (filtering_) {
        return;  // applyFilters decides what is selected afterwards
    }
    if (current.isValid()) {
        emit strokeSelected(strokeOf(current));
    } else {
        emit selectionCleared();
    }
}

bool DatasetBrowser::selectStroke(StrokeRef ref) {
    const int sourceRow = strokes_->rowOf(ref);
    if (sourceRow < 0) {
        return false;
    }
    QModelIndex index = filter_->mapFromSource(strokes_->index(sourceRow));
    if (!index.isValid()) {
        // Hidden by the filters: show everything rather than refuse what was asked for.
        const QSignalBlocker blockClass(classFilter_), blockSplit(splitFilter_),
            blockSearch(characterSearch_);
        classFilter_->setCurrentIndex(0);
        splitFilter_->setCurrentIndex(0);
        characterSearch_->clear();
        applyFilters();
        index = filter_->mapFromSource(strokes_->index(sourceRow));
    }
    view_->selectionModel()->setCurrentIndex(index, QItemSelectionModel::ClearAndSelect);
    view_->scrollTo(index, QAbstractItemView::PositionAtCenter);
    return true;
}

}  // namespace calligraphy::ui
