// SPDX-License-Identifier: Apache-2.0
// The dataset browser: the whole dataset is shown, the three filters give exactly the rows
// the engine's index predicts, thumbnails are real evaluator images rendered on demand, and
// selecting a stroke fills the detail panel.

#include <gtest/gtest.h>

#include <QApplication>
#include <QComboBox>
#include <QInputMethodEvent>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QPixmap>
#include <QTest>
#include <optional>
#include <set>

#include "dataset/character_view.h"
#include "dataset/dataset_browser.h"
#include "dataset/display_names.h"
#include "dataset/pixel_image_view.h"
#include "dataset/stroke_list_model.h"
#include "main_window.h"
#include "strokes/dataset_file.h"
#include "ui_test_application.h"

namespace calligraphy::ui {
namespace {

const StrokeDataset& dataset() {
    return defaultDataset();
}

/// What the filters should keep, counted from the engine's own index and records.
std::size_t expectedCount(std::optional<StrokeClass> stroke, std::optional<Split> split,
                          const std::set<char32_t>& characters = {}) {
    std::size_t count = 0;
    for (const StrokeClassInfo& info : strokeTypeTable()) {
        for (const Split side : {Split::Train, Split::Test}) {
            if ((stroke && info.stroke != *stroke) || (split && side != *split)) {
                continue;
            }
            for (const StrokeRef ref : dataset().strokesOf(info.stroke, side)) {
                if (characters.empty() || characters.count(dataset().character(ref).codepoint)) {
                    ++count;
                }
            }
        }
    }
    return count;
}

/// Types `text` into `widget` the way a Chinese input method delivers it: as a committed
/// string (QTest::keyClicks only knows ASCII keys).
void typeText(QWidget* widget, const QString& text) {
    QInputMethodEvent event;
    event.setCommitString(text);
    QApplication::sendEvent(widget, &event);
}

class DatasetBrowserTest : public ::testing::Test {
  protected:
    void SetUp() override {
        test::uiTestApplication();
        browser_ = std::make_unique<DatasetBrowser>(dataset());
        view_ = browser_->findChild<QListView*>(QStringLiteral("strokeList"));
        classFilter_ = browser_->findChild<QComboBox*>(QStringLiteral("classFilter"));
        splitFilter_ = browser_->findChild<QComboBox*>(QStringLiteral("splitFilter"));
        search_ = browser_->findChild<QLineEdit*>(QStringLiteral("characterSearch"));
        ASSERT_NE(view_, nullptr);
        ASSERT_NE(classFilter_, nullptr);
        ASSERT_NE(splitFilter_, nullptr);
        ASSERT_NE(search_, nullptr);
    }

    std::size_t rows() const { return static_cast<std::size_t>(view_->model()->rowCount()); }

    std::unique_ptr<DatasetBrowser> browser_;
    QListView* view_ = nullptr;
    QComboBox* classFilter_ = nullptr;
    QComboBox* splitFilter_ = nullptr;
    QLineEdit* search_ = nullptr;
};

TEST_F(DatasetBrowserTest, ShowsEveryStrokeOfEveryType) {
    EXPECT_EQ(rows(), expectedCount(std::nullopt, std::nullopt));
    EXPECT_EQ(rows(), dataset().strokeCount());  // every stroke of the shipped data has a type
    EXPECT_EQ(view_->viewMode(), QListView::IconMode);
    EXPECT_TRUE(view_->uniformItemSizes());
}

TEST_F(DatasetBrowserTest, TypeComboListsAllThenTheNineClassesThenTheOtherTypes) {
    ASSERT_EQ(classFilter_->count(), 1 + kStrokeTypeCount);
    EXPECT_EQ(classFilter_->itemText(0), QStringLiteral("All types"));
    EXPECT_TRUE(classFilter_->itemText(1 + static_cast<int>(StrokeClass::Shu))
                    .startsWith(QStringLiteral("竖")));
    EXPECT_TRUE(classFilter_->itemText(7).startsWith(QStringLiteral("横折钩")));
    EXPECT_TRUE(classFilter_->itemText(7).contains(QStringLiteral("horizontal, fold and hook")));
    EXPECT_EQ(splitFilter_->count(), 3);
}

TEST_F(DatasetBrowserTest, ClassAndSplitFiltersKeepExactlyTheirStrokes) {
    for (const StrokeClassInfo& info : strokeTypeTable()) {
        classFilter_->setCurrentIndex(1 + static_cast<int>(info.stroke));
        splitFilter_->setCurrentIndex(0);
        EXPECT_EQ(rows(), expectedCount(info.stroke, std::nullopt)) << info.id;
        splitFilter_->setCurrentIndex(1);
        EXPECT_EQ(rows(), dataset().strokesOf(info.stroke, Split::Train).size()) << info.id;
        splitFilter_->setCurrentIndex(2);
        EXPECT_EQ(rows(), dataset().strokesOf(info.stroke, Split::Test).size()) << info.id;
    }
    classFilter_->setCurrentIndex(0);
    splitFilter_->setCurrentIndex(2);
    EXPECT_EQ(rows(), expectedCount(std::nullopt, Split::Test));
    splitFilter_->setCurrentIndex(0);
    EXPECT_EQ(rows(), expectedCount(std::nullopt, std::nullopt));
}

TEST_F(DatasetBrowserTest, TypingACharacterShowsOnlyItsStrokes) {
    ASSERT_TRUE(dataset().findCharacter("永"));
    typeText(search_, QStringLiteral("永"));
    EXPECT_EQ(rows(), expectedCount(std::nullopt, std::nullopt, {U'永'}));
    EXPECT_GT(rows(), 0u);
    for (int row = 0; row < view_->model()->rowCount(); ++row) {
        EXPECT_EQ(view_->model()->index(row, 0).data(StrokeListModel::CodepointRole).toUInt(),
                  static_cast<uint>(U'永'));
    }

    classFilter_->setCurrentIndex(1 + static_cast<int>(StrokeClass::HengZheGou));
    EXPECT_EQ(rows(), expectedCount(StrokeClass::HengZheGou, std::nullopt, {U'永'}));

    classFilter_->setCurrentIndex(0);
    search_->setText(QStringLiteral("永 和"));  // several characters, spaces ignored
    EXPECT_EQ(rows(), expectedCount(std::nullopt, std::nullopt, {U'永', U'和'}));

    search_->setText(QStringLiteral("x"));  // not in the dataset
    EXPECT_EQ(rows(), 0u);
    search_->clear();
    EXPECT_EQ(rows(), expectedCount(std::nullopt, std::nullopt));
}

TEST_F(DatasetBrowserTest, ThumbnailsAreEvaluatorImagesRenderedOnDemand) {
    const auto* model = browser_->findChild<StrokeListModel*>();
    ASSERT_NE(model, nullptr);
    EXPECT_EQ(model->cachedThumbnailCount(), 0);  // nothing rendered before it is asked for

    const QVariant decoration = view_->model()->index(42, 0).data(Qt::DecorationRole);
    ASSERT_TRUE(decoration.canConvert<QPixmap>());
    const QImage image =
        decoration.value<QPixmap>().toImage().convertToFormat(QImage::Format_Grayscale8);
    ASSERT_FALSE(image.isNull());
    EXPECT_EQ(image.size(), QSize(28, 28) * StrokeListModel::kThumbnailScale);
    EXPECT_EQ(model->cachedThumbnailCount(), 1);

    // White ink on black: some bright pixels, a mostly dark background.
    int ink = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            ink += qGray(image.pixel(x, y)) > 127 ? 1 : 0;
        }
    }
    EXPECT_GT(ink, 20);
    EXPECT_LT(ink, image.width() * image.height() / 2);
    EXPECT_EQ(qGray(image.pixel(0, 0)), 0);
}

TEST_F(DatasetBrowserTest, SelectStrokeClearsFiltersThatHideIt) {
    search_->setText(QStringLiteral("和"));
    const StrokeRef yong1{*dataset().findCharacter("永"), 1};
    QStringList shown;
    QObject::connect(browser_.get(), &DatasetBrowser::strokeSelected, browser_.get(),
                     [&](StrokeRef ref) { shown << QString::number(ref.stroke); });
    ASSERT_TRUE(browser_->selectStroke(yong1));
    EXPECT_TRUE(search_->text().isEmpty());
    EXPECT_EQ(rows(), expectedCount(std::nullopt, std::nullopt));
    EXPECT_EQ(shown.value(shown.size() - 1), QStringLiteral("1"));
    EXPECT_FALSE(browser_->selectStroke({0, 999}));
}

TEST(DisplayNamesTest, EnglishSourcesMatchTheEngine) {
    for (const StrokeClassInfo& info : strokeTypeTable()) {
        EXPECT_EQ(std::string(strokeClassEnglishSource(info.stroke)), std::string(info.english));
    }
}

TEST(StrokeDetailsTest, SelectingYongStrokeTwoShowsHengZheGou) {
    test::uiTestApplication();
    MainWindow window(dataset());
    auto* search = window.findChild<QLineEdit*>(QStringLiteral("characterSearch"));
    auto* view = window.findChild<QListView*>(QStringLiteral("strokeList"));
    ASSERT_NE(search, nullptr);
    ASSERT_NE(view, nullptr);
    typeText(search, QStringLiteral("永"));

    // Find 永's second stroke (index 1) among the rows, as a user would by looking.
    QModelIndex second;
    for (int row = 0; row < view->model()->rowCount(); ++row) {
        const QModelIndex index = view->model()->index(row, 0);
        if (index.data(StrokeListModel::StrokeIndexRole).toInt() == 1) {
            second = index;
        }
    }
    ASSERT_TRUE(second.isValid()) << "永's stroke 2 is not a classified stroke";
    view->setCurrentIndex(second);

    const auto text = [&](const char* name) {
        const auto* label = window.findChild<QLabel*>(QString::fromLatin1(name));
        return label ? label->text() : QStringLiteral("<no label %1>").arg(QLatin1String(name));
    };
    const std::uint32_t yong = *dataset().findCharacter("永");
    const StrokeRef ref{yong, 1};
    EXPECT_EQ(text("className"), QStringLiteral("横折钩"));
    EXPECT_EQ(text("pinyin"), QStringLiteral("héng zhé gōu"));
    EXPECT_EQ(text("englishName"), QStringLiteral("horizontal, fold and hook"));
    EXPECT_EQ(
        text("strokePosition"),
        QStringLiteral("永 · stroke 2 of %1").arg(dataset().characters()[yong].strokes.size()));
    EXPECT_EQ(text("cncharName"), QString::fromStdString(dataset().strokeName(ref)));
    EXPECT_EQ(text("cncharName"), QStringLiteral("横折钩"));
    EXPECT_EQ(text("split"), splitDisplayName(dataset().characters()[yong].split));

    const auto* character = window.findChild<CharacterView*>(QStringLiteral("characterView"));
    ASSERT_NE(character, nullptr);
    EXPECT_EQ(character->highlightedStroke(), 1);
    const auto* image = window.findChild<PixelImageView*>(QStringLiteral("strokeImage"));
    ASSERT_NE(image, nullptr);
    EXPECT_EQ(image->image().size(), QSize(28, 28));

    // Filtering the selected stroke away empties the panel rather than leaving stale text.
    search->setText(QStringLiteral("和"));
    EXPECT_EQ(text("className"), QStringLiteral("–"));
    EXPECT_EQ(character->highlightedStroke(), -1);
}

}  // namespace
}  // namespace calligraphy::ui
