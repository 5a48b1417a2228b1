// SPDX-License-Identifier: Apache-2.0
#include "teaching/teaching_window.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QStackedWidget>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <exception>

#include "characters/stroke_types.h"
#include "dataset/character_view.h"
#include "dataset/display_names.h"
#include "dataset/gray_image_conversion.h"
#include "learning/trajectory_model.h"
#include "practice/practice_board.h"
#include "session/studio_session.h"
#include "teaching/practice_grid_view.h"
#include "widgets/image_grid.h"
#include "widgets/run_selector.h"

namespace calligraphy::ui {

namespace {
constexpr int kFrameMs = 16;
constexpr int kVariants = 10;
constexpr int kSingleSteps = 20;  // one press of "step" moves a twentieth of the motion

QLabel* bigLabel(int pixelSize, bool bold) {
    auto* label = new QLabel;
    QFont font = label->font();
    font.setPixelSize(pixelSize);
    font.setBold(bold);
    label->setFont(font);
    label->setAlignment(Qt::AlignCenter);
    return label;
}

QToolButton* buttonFor(QAction* action) {
    auto* button = new QToolButton;
    button->setDefaultAction(action);
    button->setToolButtonStyle(Qt::ToolButtonTextOnly);
    QFont font = button->font();
    font.setPixelSize(22);
    button->setFont(font);
    return button;
}
}  // namespace

TeachingWindow::TeachingWindow(StudioSession& session, QWidget* parent)
    : QWidget(parent, Qt::Window), session_(session) {
    setWindowTitle(tr("Teaching mode"));
    play_ = new QAction(tr("&Play"), this);
    play_->setCheckable(true);
    play_->setShortcut(Qt::Key_Space);
    play_->setToolTip(tr("Write the stroke (Space)"));
    connect(play_, &QAction::toggled, this, &TeachingWindow::setPlaying);
    step_ = new QAction(tr("S&tep"), this);
    step_->setShortcut(Qt::Key_Right);
    step_->setToolTip(tr("Move the brush one twentieth of the stroke on (→)"));
    connect(step_, &QAction::triggered, this, [this] {
        play_->setChecked(false);
        if (!lessonStrokes_.empty()) {  // character mode: to the end of this stroke, or the next
            for (const auto& [begin, end] : lessonStrokes_) {
                if (static_cast<int>(end) - 1 > current_) {
                    showStep(static_cast<int>(end) - 1);
                    return;
                }
            }
            showStep(steps() - 1);
            return;
        }
        showStep(current_ + std::max(1, steps() / kSingleSteps));
    });
    yourTurn_ = new QAction(tr("&Your turn"), this);
    yourTurn_->setCheckable(true);
    yourTurn_->setShortcut(Qt::Key_Y);
    yourTurn_->setToolTip(
        tr("A student writes it on the sheet, and the studio grades each "
           "stroke (Y; again to watch the robot)"));
    connect(yourTurn_, &QAction::toggled, this, &TeachingWindow::setYourTurn);
    addAction(play_);
    addAction(step_);
    addAction(yourTurn_);

    run_ = new QComboBox;
    run_->setObjectName(QStringLiteral("teachingRun"));
    connect(run_, QOverload<int>::of(&QComboBox::activated), this,
            [this] { showRun(run_->currentData().toInt()); });
    grid_ = new QComboBox;
    grid_->addItem(tr("米字格 grid"), static_cast<int>(PracticeGridView::Grid::Mi));
    grid_->addItem(tr("田字格 grid"), static_cast<int>(PracticeGridView::Grid::Tian));
    grid_->setToolTip(tr("The practice grid"));
    speed_ = new QComboBox;
    for (const double speed : {0.05, 0.1, 0.25, 0.5, 1.0}) {
        speed_->addItem(tr("%1×").arg(speed), speed);
    }
    speed_->setCurrentIndex(1);
    speed_->setToolTip(tr("Writing speed (1× is the arm's real speed)"));
    loop_ = new QCheckBox(tr("Loop"));
    loop_->setToolTip(tr("Write the stroke again and again"));
    auto* close = new QAction(tr("Close"), this);
    close->setShortcut(Qt::Key_Escape);
    connect(close, &QAction::triggered, this, &QWidget::close);
    addAction(close);

    hanzi_ = bigLabel(120, true);
    hanzi_->setObjectName(QStringLiteral("teachingHanzi"));
    pinyin_ = bigLabel(44, false);
    english_ = bigLabel(32, false);
    sheet_ = new PracticeGridView;
    sheet_->setObjectName(QStringLiteral("teachingSheet"));
    connect(grid_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] {
        sheet_->setGrid(static_cast<PracticeGridView::Grid>(grid_->currentData().toInt()));
    });
    character_ = new CharacterView;
    characterCaption_ = bigLabel(24, false);
    variants_ = new ImageGrid(kVariants, kVariants);
    variants_->setObjectName(QStringLiteral("teachingVariants"));
    variants_->setMinimumCellSide(84);
    variants_->setPlaceholderText(tr("…"));

    auto* controls = new QHBoxLayout;
    for (QWidget* widget : std::initializer_list<QWidget*>{run_, grid_, speed_, loop_}) {
        QFont font = widget->font();
        font.setPixelSize(20);
        widget->setFont(font);
        controls->addWidget(widget);
    }
    controls->addWidget(buttonFor(play_));
    controls->addWidget(buttonFor(step_));
    controls->addWidget(buttonFor(yourTurn_));
    controls->addStretch();
    controls->addWidget(buttonFor(close));

    auto* names = new QVBoxLayout;
    names->addStretch();
    names->addWidget(hanzi_);
    names->addWidget(pinyin_);
    names->addWidget(english_);
    names->addSpacing(24);
    names->addWidget(character_, 1);
    names->addWidget(characterCaption_);
    names->addStretch();
    board_ = new PracticeBoard(session_, true);
    board_->setObjectName(QStringLiteral("teachingPractice"));
    sheets_ = new QStackedWidget;
    sheets_->addWidget(sheet_);
    sheets_->addWidget(board_);
    auto* middle = new QHBoxLayout;
    middle->addLayout(names, 1);
    middle->addWidget(sheets_, 2);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(controls);
    layout->addLayout(middle, 1);
    variantsTitle_ = bigLabel(24, false);
    variantsTitle_->setText(tr("What the robot learned: ten strokes of its best model"));
    layout->addWidget(variantsTitle_);
    layout->addWidget(variants_);
    setMinimumSize(900, 640);

    timer_ = new QTimer(this);
    timer_->setInterval(kFrameMs);
    connect(timer_, &QTimer::timeout, this, &TeachingWindow::advance);
    connect(&session_, &StudioSession::galleryReady, this, [this](const GallerySample& sample) {
        if (sample.run == shownRun_ && static_cast<int>(sample.images.size()) == kVariants) {
            std::vector<QImage> images;
            QStringList captions;
            for (std::size_t i = 0; i < sample.images.size(); ++i) {
                images.push_back(toQImage(sample.images[i]));
                captions << QString::number(sample.scores[i], 'f', 2);
            }
            variants_->setImages(images, captions);
        }
    });
    connect(&session_, &StudioSession::runsChanged, this, &TeachingWindow::refreshRuns);
    refreshRuns();
}

void TeachingWindow::refreshRuns() {
    fillRunSelector(*run_, session_, strokeClassHanzi);
}

void TeachingWindow::showRun(int run) {
    refreshRuns();
    const int index = run_->findData(run);
    if (index < 0) {
        return;
    }
    run_->setCurrentIndex(index);
    shownRun_ = run;
    yourTurn_->setChecked(false);
    example_.reset();
    lessonCharacterIndex_.reset();
    lessonCharacter_.reset();
    lessonStrokes_.clear();
    lessonStroke_ = -1;
    variantsTitle_->show();
    variants_->show();
    const LearnState& state = session_.runs()[static_cast<std::size_t>(run)].state;
    const StrokeClass stroke = state.settings.stroke;
    // Names from the engine's class table.
    hanzi_->setText(strokeClassHanzi(stroke));
    pinyin_->setText(strokeClassPinyin(stroke));
    english_->setText(strokeClassEnglish(stroke));
    const std::vector<StrokeRef>& examples = session_.dataset().strokesOf(stroke, Split::Train);
    if (!examples.empty()) {
        const CharacterRecord& character = session_.dataset().character(examples.front());
        example_ = examples.front();
        character_->setCharacter(character, examples.front().stroke);
        //: Under the example character: %1 the character.
        characterCaption_->setText(tr("in %1").arg(QString::fromStdString(character.utf8())));
    }
    variants_->clear();
    try {
        const TrajectoryModel model = bestModel(state);
        playback_.setTrajectory({model.mean, state.settings.order});
    } catch (const std::exception& error) {
        playback_.clear();
        session_.reportFailure(tr("Planning the arm's motion"), QString::fromUtf8(error.what()));
    }
    showStep(0);
}

void TeachingWindow::showCharacter(const WrittenText& text, int index) {
    if (index < 0 || index >= static_cast<int>(text.characters.size())) {
        return;
    }
    const EvaluatedCharacter& character = text.characters[static_cast<std::size_t>(index)];
    play_->setChecked(false);
    yourTurn_->setChecked(false);
    shownRun_ = -1;
    example_.reset();
    lessonCharacterIndex_ = character.composed.character;
    lessonCharacter_ = session_.dataset().characters().at(character.composed.character);
    lessonTypes_.clear();
    for (const ComposedStroke& stroke : character.composed.strokes) {
        lessonTypes_.push_back(stroke.type);
    }
    lessonStrokes_ = character.written.motion.strokes;
    lessonStroke_ = -1;
    {
        const QSignalBlocker blocker(run_);
        run_->setCurrentIndex(-1);
        run_->setPlaceholderText(QString::fromStdString(lessonCharacter_->utf8()));
    }
    variantsTitle_->hide();
    variants_->hide();
    variants_->clear();
    playback_.setMotion(text.setup, character.written.motion.motion);
    showStep(0);
}

void TeachingWindow::showLessonStroke() {
    // The stroke being written: the last one whose writing has begun (the first before any).
    int stroke = 0;
    for (std::size_t s = 0; s < lessonStrokes_.size(); ++s) {
        if (static_cast<int>(lessonStrokes_[s].first) <= current_) {
            stroke = static_cast<int>(s);
        }
    }
    if (stroke == lessonStroke_) {
        return;
    }
    lessonStroke_ = stroke;
    const StrokeTypeInfo& type = strokeTypeTable()[lessonTypes_[static_cast<std::size_t>(stroke)]];
    hanzi_->setText(QString::fromUtf8(type.hanzi.data(), static_cast<int>(type.hanzi.size())));
    pinyin_->setText(QString::fromUtf8(type.pinyin.data(), static_cast<int>(type.pinyin.size())));
    //: Teaching a character: %1 the stroke's number, %2 how many strokes, %3 its English name.
    english_->setText(
        tr("stroke %1 of %2 · %3")
            .arg(stroke + 1)
            .arg(lessonStrokes_.size())
            .arg(QString::fromUtf8(type.english.data(), static_cast<int>(type.english.size()))));
    character_->setCharacter(*lessonCharacter_, stroke);
    characterCaption_->setText(QString::fromStdString(lessonCharacter_->utf8()));
}

void TeachingWindow::setYourTurn(bool yourTurn) {
    if (yourTurn) {
        play_->setChecked(false);
        if (lessonCharacterIndex_) {
            board_->startCharacter(*lessonCharacterIndex_);
        } else if (example_) {
            board_->startStroke(example_->character, example_->stroke);
        } else {
            yourTurn_->setChecked(false);  // nothing shown yet to write
            return;
        }
    }
    sheets_->setCurrentWidget(yourTurn ? static_cast<QWidget*>(board_) : sheet_);
    yourTurn_->setText(yourTurn ? tr("&Watch the robot") : tr("&Your turn"));
    play_->setEnabled(!yourTurn);
    step_->setEnabled(!yourTurn);
}

void TeachingWindow::setPlaying(bool playing) {
    play_->setText(playing ? tr("&Pause") : tr("&Play"));
    if (playing && playback_.hasMotion()) {
        if (current_ >= steps() - 1) {
            showStep(0);
        }
        clock_.start();
        timer_->start();
    } else {
        timer_->stop();
    }
}

void TeachingWindow::advance() {
    position_ +=
        clock_.restart() / 1000.0 * speed_->currentData().toDouble() / playback_.timeStep();
    const int step = static_cast<int>(position_);
    if (step >= steps() - 1) {
        showStep(steps() - 1);
        if (loop_->isChecked()) {
            showStep(0);
        } else {
            play_->setChecked(false);
        }
        return;
    }
    showStep(step);
}

void TeachingWindow::showStep(int step) {
    current_ = std::clamp(step, 0, std::max(0, steps() - 1));
    position_ = current_;
    sheet_->setInk(playback_.strokeBoxInk(static_cast<std::size_t>(current_), kSheetMarginMm));
    if (!lessonStrokes_.empty()) {
        showLessonStroke();
        return;  // no learned variants of a character
    }
    if (playback_.hasMotion() && current_ == steps() - 1) {
        finished();
    }
}

void TeachingWindow::finished() {
    // The written stroke is complete: now show what else the robot can write.
    if (shownRun_ >= 0 && variants_->filledCells() == 0) {
        session_.sampleGallery(shownRun_, 1, kVariants);
    }
}

}  // namespace calligraphy::ui
