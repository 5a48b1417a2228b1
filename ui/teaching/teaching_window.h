// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QElapsedTimer>
#include <QWidget>
#include <optional>
#include <utility>
#include <vector>

#include "session/session_results.h"
#include "session/writing_playback.h"
#include "strokes/stroke_dataset.h"

class QAction;
class QCheckBox;
class QComboBox;
class QLabel;
class QStackedWidget;
class QTimer;

namespace calligraphy::ui {

class CharacterView;
class ImageGrid;
class PracticeBoard;
class PracticeGridView;
class StudioSession;

/// Teaching mode, for projecting in class: one stroke in large type — its name in Chinese,
/// pinyin and English — written slowly by the robot on a 田字格 or 米字格 practice sheet (the
/// real ink of the writing motion, growing as the brush moves), the stroke in a character that
/// contains it, and when the writing is done, ten learned variants (samples of the run's best
/// model). Speed, single step (→), loop, play/pause (Space); Esc leaves.
///
/// Or a whole character (the Characters panel's): written stroke after stroke, each stroke's
/// type named in large type with its number ("stroke 2 of 5") and lit in the character beside
/// it; a single step (→) finishes the stroke being written, the next press the next one.
///
/// "Your turn" (Y) hands the sheet to the class: the stroke or the character shown, written
/// by a student and graded stroke by stroke (PracticeBoard, in large type); again to watch.
class TeachingWindow : public QWidget {
    Q_OBJECT

  public:
    TeachingWindow(StudioSession& session, QWidget* parent = nullptr);

    /// Shows run `run`'s stroke from the start (an index of session.runs()).
    void showRun(int run);
    /// Shows character `index` of a written text, stroke by stroke, from the start.
    void showCharacter(const WrittenText& text, int index);
    /// The stroke being written in character mode (0-based), −1 in stroke mode.
    int currentStroke() const { return lessonStroke_; }
    QLabel* english() const { return english_; }
    QAction* playAction() const { return play_; }
    QAction* stepAction() const { return step_; }
    QAction* yourTurnAction() const { return yourTurn_; }
    PracticeBoard* practiceBoard() const { return board_; }
    QCheckBox* loop() const { return loop_; }
    PracticeGridView* sheet() const { return sheet_; }
    ImageGrid* variants() const { return variants_; }
    QLabel* hanzi() const { return hanzi_; }
    int currentStep() const { return current_; }
    int steps() const { return static_cast<int>(playback_.steps()); }

  private:
    void refreshRuns();
    void advance();
    void showStep(int step);
    void finished();
    void showLessonStroke();
    void setPlaying(bool playing);
    void setYourTurn(bool yourTurn);

    StudioSession& session_;
    WritingPlayback playback_;
    QComboBox* run_ = nullptr;
    QComboBox* grid_ = nullptr;
    QComboBox* speed_ = nullptr;
    QCheckBox* loop_ = nullptr;
    QAction* play_ = nullptr;
    QAction* step_ = nullptr;
    QAction* yourTurn_ = nullptr;
    QStackedWidget* sheets_ = nullptr;
    PracticeBoard* board_ = nullptr;
    /// What "Your turn" asks for: the example stroke (stroke mode) or the character.
    std::optional<StrokeRef> example_;
    std::optional<std::uint32_t> lessonCharacterIndex_;
    QLabel* hanzi_ = nullptr;
    QLabel* pinyin_ = nullptr;
    QLabel* english_ = nullptr;
    PracticeGridView* sheet_ = nullptr;
    CharacterView* character_ = nullptr;
    QLabel* characterCaption_ = nullptr;
    ImageGrid* variants_ = nullptr;
    QTimer* timer_ = nullptr;
    QElapsedTimer clock_;
    int shownRun_ = -1;
    /// Character mode: the character, its strokes' types and their [begin, end) steps.
    std::optional<CharacterRecord> lessonCharacter_;
    std::vector<std::size_t> lessonTypes_;
    std::vector<std::pair<std::size_t, std::size_t>> lessonStrokes_;
    int lessonStroke_ = -1;
    QLabel* variantsTitle_ = nullptr;
    int current_ = 0;
    double position_ = 0;
};

}  // namespace calligraphy::ui
