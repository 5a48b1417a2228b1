// SPDX-License-Identifier: Apache-2.0
#include "character_writing/characters_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "characters/character_sheet.h"
#include "characters/stroke_types.h"
#include "dataset/display_names.h"
#include "dataset/gray_image_conversion.h"
#include "session/studio_session.h"

namespace calligraphy::ui {

namespace {

constexpr int kImageHeight = 300;  // the written character beside the glyph, px on screen

QString typeLabel(std::size_t type) {
    const StrokeTypeInfo& info = strokeTypeTable()[type];
    //: A stroke type: %1 its Chinese name (笔画), %2 its pinyin.
    return CharactersPanel::tr("%1  %2").arg(
        QString::fromUtf8(info.hanzi.data(), static_cast<int>(info.hanzi.size())),
        QString::fromUtf8(info.pinyin.data(), static_cast<int>(info.pinyin.size())));
}

QString fromView(std::string_view text) {
    return QString::fromUtf8(text.data(), static_cast<int>(text.size()));
}

}  // namespace

CharactersPanel::CharactersPanel(StudioSession& session, QWidget* parent)
    : QWidget(parent), session_(session) {
    text_ = new QLineEdit(QStringLiteral("永"));
    text_->setObjectName(QStringLiteral("charactersText"));
    text_->setPlaceholderText(tr("Characters to write, e.g. 永和九年"));
    text_->setToolTip(tr("Any of the dataset's characters; spaces are skipped"));
    connect(text_, &QLineEdit::returnPressed, this, &CharactersPanel::writeText);
    style_ = new QComboBox;
    style_->setObjectName(QStringLiteral("charactersStyle"));
    style_->addItem(tr("Neat (each model's mean)"), static_cast<int>(CompositionStyle::Neat));
    style_->addItem(tr("Varied (a sample of each model)"),
                    static_cast<int>(CompositionStyle::Varied));
    refine_ = new QCheckBox(tr("Refine against the glyph"));
    refine_->setObjectName(QStringLiteral("charactersRefine"));
    refine_->setToolTip(
        tr("Bend each placed stroke towards the font's own stroke (differential evolution over "
           "its points and pressures; a second or two a character)"));
    source_ = new QComboBox;
    source_->setObjectName(QStringLiteral("charactersModels"));
    source_->addItem(tr("This session's runs"));
    source_->addItem(tr("A run folder…"));
    source_->setToolTip(tr("Whose learnt stroke models write the characters"));
    connect(source_, QOverload<int>::of(&QComboBox::activated), this, [this](int index) {
        if (index == 1) {
            chooseModelsFolder();
        } else {
            setModelsFolder({});
        }
    });
    write_ = new QPushButton(tr("&Write"));
    write_->setObjectName(QStringLiteral("charactersWrite"));
    connect(write_, &QPushButton::clicked, this, &CharactersPanel::writeText);
    watch_ = new QPushButton(tr("Watch the arm write it"));
    watch_->setObjectName(QStringLiteral("charactersWatch"));
    watch_->setEnabled(false);
    watch_->setToolTip(tr("Play the arm's whole movement for this character in the 3D arm panel"));
    connect(watch_, &QPushButton::clicked, this, [this] {
        const int index = characters_->currentRow();
        if (!written_ || index < 0) {
            return;
        }
        const EvaluatedCharacter& character = written_->characters[static_cast<std::size_t>(index)];
        emit watchRequested(written_->setup, character.written.motion.motion,
                            characters_->currentItem()->text());
    });

    teach_ = new QPushButton(tr("Teach it stroke by stroke"));
    teach_->setObjectName(QStringLiteral("charactersTeach"));
    teach_->setEnabled(false);
    teach_->setToolTip(
        tr("Teaching mode: the arm writes this character stroke after stroke, each stroke named"));
    connect(teach_, &QPushButton::clicked, this, [this] {
        if (written_ && characters_->currentRow() >= 0) {
            emit teachRequested(characters_->currentRow());
        }
    });

    status_ = new QLabel(tr("Type characters and press Write."));
    status_->setObjectName(QStringLiteral("charactersStatus"));
    status_->setWordWrap(true);
    characters_ = new QListWidget;
    characters_->setObjectName(QStringLiteral("charactersList"));
    characters_->setMaximumWidth(200);
    connect(characters_, &QListWidget::currentRowChanged, this, &CharactersPanel::showCharacter);
    image_ = new QLabel;
    image_->setObjectName(QStringLiteral("charactersImage"));
    image_->setAlignment(Qt::AlignCenter);
    image_->setMinimumHeight(kImageHeight);
    figures_ = new QLabel;
    figures_->setObjectName(QStringLiteral("charactersFigures"));
    figures_->setWordWrap(true);
    strokes_ = new QTableWidget(0, 4);
    strokes_->setObjectName(QStringLiteral("charactersStrokes"));
    strokes_->setHorizontalHeaderLabels(
        {tr("#"), tr("Stroke type"), tr("Written by"), tr("IoU with its outline")});
    strokes_->verticalHeader()->hide();
    strokes_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    strokes_->horizontalHeader()->setStretchLastSection(true);
    strokes_->setEditTriggers(QAbstractItemView::NoEditTriggers);

    auto* controls = new QHBoxLayout;
    controls->addWidget(text_, 2);
    controls->addWidget(style_);
    controls->addWidget(refine_);
    controls->addWidget(new QLabel(tr("Models")));
    controls->addWidget(source_);
    controls->addWidget(write_);
    auto* result = new QVBoxLayout;
    result->addWidget(image_, 1);
    result->addWidget(figures_);
    auto* actions = new QHBoxLayout;
    actions->addWidget(watch_);
    actions->addWidget(teach_);
    actions->addStretch();
    result->addLayout(actions);
    result->addWidget(strokes_, 1);
    auto* body = new QHBoxLayout;
    body->addWidget(characters_);
    body->addLayout(result, 1);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(controls);
    layout->addWidget(status_);
    layout->addLayout(body, 1);

    connect(&session_, &StudioSession::charactersWritten, this, &CharactersPanel::showWritten);
    connect(&session_, &StudioSession::workFailed, this,
            [this](const QString& what, const QString& reason) {
                if (writing_ && what == StudioSession::tr("Writing characters")) {
                    writing_ = false;
                    write_->setEnabled(true);
                    status_->setText(reason);
                }
            });
}

void CharactersPanel::setModelsFolder(const QString& folder) {
    modelsFolder_ = folder;
    const QSignalBlocker blocker(source_);
    if (folder.isEmpty()) {
        source_->setCurrentIndex(0);
        source_->setItemText(1, tr("A run folder…"));
    } else {
        source_->setCurrentIndex(1);
        source_->setItemText(1, folder);
    }
}

void CharactersPanel::chooseModelsFolder() {
    const QString folder = QFileDialog::getExistingDirectory(
        this, tr("A run folder with learnt models (learn --out RUN, or DIR/run of run --out DIR)"),
        modelsFolder_);
    setModelsFolder(folder);
}

void CharactersPanel::writeText() {
    if (writing_) {
        return;
    }
    CharacterRequest request;
    request.text = text_->text();
    request.style = static_cast<CompositionStyle>(style_->currentData().toInt());
    request.refine = refine_->isChecked();
    request.modelsFolder = modelsFolder_;
    writing_ = true;
    write_->setEnabled(false);
    status_->setText(request.refine ? tr("Writing and refining…") : tr("Writing…"));
    session_.writeCharacters(request);
}

void CharactersPanel::showWritten(const WrittenText& text) {
    writing_ = false;
    write_->setEnabled(true);
    written_ = text;
    {
        const QSignalBlocker blocker(characters_);
        characters_->clear();
        for (const EvaluatedCharacter& character : text.characters) {
            //: A written character in the list: %1 the character, %2 its IoU with the glyph.
            characters_->addItem(tr("%1  IoU %2")
                                     .arg(QString::fromUcs4(&character.composed.codepoint, 1))
                                     .arg(character.measure.written.iou, 0, 'f', 2));
        }
    }
    double iou = 0;
    for (const EvaluatedCharacter& character : text.characters) {
        iou += character.measure.written.iou;
    }
    const int count = static_cast<int>(text.characters.size());
    //: %1 how many characters were written, %2 ", refined" or nothing, %3 their mean IoU.
    status_->setText(tr("Characters written: %1%2; mean IoU with the glyphs %3.")
                         .arg(count)
                         .arg(text.request.refine ? tr(", refined") : QString())
                         .arg(count > 0 ? iou / count : 0.0, 0, 'f', 3));
    characters_->setCurrentRow(count > 0 ? 0 : -1);
    showCharacter(characters_->currentRow());
}

void CharactersPanel::showCharacter(int index) {
    strokes_->setRowCount(0);
    watch_->setEnabled(written_ && index >= 0);
    teach_->setEnabled(written_ && index >= 0);
    if (!written_ || index < 0 || index >= static_cast<int>(written_->characters.size())) {
        image_->clear();
        figures_->clear();
        return;
    }
    const EvaluatedCharacter& character = written_->characters[static_cast<std::size_t>(index)];
    const QImage image = toQImage(characterBesideGlyph(character.written.ink, character.glyph));
    image_->setPixmap(
        QPixmap::fromImage(image.scaledToHeight(kImageHeight, Qt::SmoothTransformation)));
    const CharacterMeasure& m = character.measure;
    figures_->setText(
        tr("Left the arm's ink, right the font's glyph. IoU %1 with the glyph, Chamfer %2 font "
           "units, XOR %3 px (a round pen along the medians: IoU %4).")
            .arg(m.written.iou, 0, 'f', 3)
            .arg(m.written.chamferUnits, 0, 'f', 1)
            .arg(m.written.xorPixels)
            .arg(m.roundPen.iou, 0, 'f', 3));
    strokes_->setRowCount(static_cast<int>(m.strokes.size()));
    for (std::size_t s = 0; s < m.strokes.size(); ++s) {
        const StrokeMeasure& stroke = m.strokes[s];
        const StrokeTypeInfo& info = strokeTypeTable()[stroke.type];
        const int row = static_cast<int>(s);
        strokes_->setItem(row, 0, new QTableWidgetItem(QString::number(row + 1)));
        auto* type = new QTableWidgetItem(typeLabel(stroke.type));
        type->setToolTip(fromView(info.english));
        strokes_->setItem(row, 1, type);
        strokes_->setItem(
            row, 2,
            new QTableWidgetItem(static_cast<std::size_t>(stroke.writtenBy) == stroke.type
                                     ? tr("its own model")
                                     : strokeClassLabel(stroke.writtenBy)));
        strokes_->setItem(row, 3, new QTableWidgetItem(QString::number(stroke.ink.iou, 'f', 2)));
    }
}

}  // namespace calligraphy::ui
