// SPDX-License-Identifier: Apache-2.0
#include "dataset/stroke_detail_panel.h"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

#include "dataset/character_view.h"
#include "dataset/display_names.h"
#include "dataset/gray_image_conversion.h"
#include "dataset/pixel_image_view.h"
#include "strokes/stroke_rendering.h"

namespace calligraphy::ui {

namespace {

void addCaptioned(QWidget* view, const QString& caption, QVBoxLayout* column) {
    auto* label = new QLabel(caption);
    label->setAlignment(Qt::AlignHCenter);
    label->setWordWrap(true);
    column->addWidget(view);
    column->addWidget(label);
    column->addStretch(1);
}

}  // namespace

StrokeDetailPanel::StrokeDetailPanel(const StrokeDataset& dataset, QWidget* parent)
    : QWidget(parent), dataset_(dataset) {
    image_ = new PixelImageView;
    image_->setObjectName(QStringLiteral("strokeImage"));
    image_->setPlaceholderText(tr("Select a stroke in the dataset browser."));
    character_ = new CharacterView;
    character_->setObjectName(QStringLiteral("characterView"));

    auto* imageColumn = new QVBoxLayout;
    addCaptioned(image_, tr("As the evaluator sees it (28 × 28)"), imageColumn);
    auto* characterColumn = new QVBoxLayout;
    addCaptioned(character_, tr("In its source character"), characterColumn);
    auto* views = new QHBoxLayout;
    views->addLayout(imageColumn, 1);
    views->addLayout(characterColumn, 1);

    auto* form = new QFormLayout;
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    className_ = addField(form, tr("Class:"), "className");
    QFont large = className_->font();
    large.setPointSizeF(large.pointSizeF() * 1.8);
    className_->setFont(large);
    pinyin_ = addField(form, tr("Pinyin:"), "pinyin");
    english_ = addField(form, tr("English:"), "englishName");
    position_ = addField(form, tr("Character:"), "strokePosition");
    cncharName_ = addField(form, tr("cnchar name:"), "cncharName");
    split_ = addField(form, tr("Split:"), "split");

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(views);
    layout->addSpacing(8);
    layout->addLayout(form);
    layout->addStretch(1);  // spare height goes below the text, not between image and caption
    clear();
}

QLabel* StrokeDetailPanel::addField(QFormLayout* form, const QString& label,
                                    const char* objectName) {
    auto* field = new QLabel;
    field->setObjectName(QString::fromLatin1(objectName));
    field->setTextInteractionFlags(Qt::TextSelectableByMouse);
    field->setWordWrap(true);
    form->addRow(label, field);
    return field;
}

void StrokeDetailPanel::showStroke(StrokeRef ref) {
    const CharacterRecord& character = dataset_.character(ref);
    const StrokeRecord& record = dataset_.stroke(ref);
    stroke_ = ref;
    image_->setImage(toQImage(renderStrokeImage(record.outline)));
    character_->setCharacter(character, ref.stroke);
    if (record.type) {
        className_->setText(strokeClassHanzi(*record.type));
        pinyin_->setText(strokeClassPinyin(*record.type));
        english_->setText(strokeClassEnglish(*record.type));
    } else {
        //: The stroke's cnchar name is none the studio knows (a dataset built from other data).
        className_->setText(tr("(unclassified)"));
        pinyin_->clear();
        english_->clear();
    }
    position_->setText(strokePositionLabel(character, ref.stroke));
    cncharName_->setText(QString::fromStdString(dataset_.strokeName(ref)));
    split_->setText(splitDisplayName(character.split));
}

void StrokeDetailPanel::clear() {
    stroke_.reset();
    image_->setImage({});
    character_->clear();
    for (QLabel* field : {className_, pinyin_, english_, position_, cncharName_, split_}) {
        field->setText(QStringLiteral("–"));
    }
}

}  // namespace calligraphy::ui
