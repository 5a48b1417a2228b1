// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QWidget>
#include <optional>

#include "practice/practice_quiz.h"
#include "session/session_results.h"
#include "strokes/stroke_dataset.h"

class QLabel;
class QPushButton;

namespace calligraphy::ui {

class PracticeCanvas;
class StudioSession;

/// "Your turn": the student writes on the practice sheet and the studio grades each stroke at
/// pen up with the engine's grader (StudioSession::gradePractice): which stroke it reads as,
/// the right way or backwards, its score and percentile among real strokes beside the robot's,
/// and one hint. A character quiz asks for the strokes in order; a rejected stroke is written
/// again, and after missesBeforeHint misses the robot writes it on the sheet in vermilion. At
/// the end a result card: every stroke's grade, the character's total and the time taken.
/// Every attempt is written down in the session's practice log. The Practice panel and
/// teaching mode both hold one (`large`: teaching mode's large type).
class PracticeBoard : public QWidget {
    Q_OBJECT

  public:
    explicit PracticeBoard(StudioSession& session, bool large = false, QWidget* parent = nullptr);

    /// A quiz on dataset character `character`: all its strokes in order.
    void startCharacter(std::uint32_t character);
    /// One stroke of it on its own (a stroke type practised; no order to keep).
    void startStroke(std::uint32_t character, int stroke);
    /// The same quiz again from the start.
    void restart();
    void setMissesBeforeHint(int misses);
    /// A faint outline of the character under the ink (on by default).
    void setTrace(bool trace);
    void skipStroke();

    PracticeCanvas* canvas() const { return canvas_; }
    QLabel* prompt() const { return prompt_; }
    QLabel* headline() const { return headline_; }
    QLabel* reading() const { return reading_; }
    QLabel* figures() const { return figures_; }
    QLabel* hint() const { return hint_; }
    QLabel* resultCard() const { return card_; }
    QPushButton* skipButton() const { return skip_; }
    QPushButton* againButton() const { return again_; }
    const PracticeQuiz& quiz() const { return quiz_; }
    const std::optional<CharacterRecord>& character() const { return character_; }
    bool isGrading() const { return pending_ != 0; }

  signals:
    /// An attempt was graded (and written down).
    void graded(const calligraphy::ui::PracticeGrade& grade);
    void finished();

  private:
    void begin(std::uint32_t character, std::optional<int> stroke);
    void strokeWritten(const grading::PenStroke& stroke);
    void takeGrade(const PracticeGrade& grade);
    void showRobotHint();
    void showPrompt();
    void showGuide();
    void showResultCard();
    double targetHalfWidth() const;

    StudioSession& session_;
    PracticeCanvas* canvas_ = nullptr;
    QLabel* prompt_ = nullptr;
    QLabel* headline_ = nullptr;
    QLabel* reading_ = nullptr;
    QLabel* figures_ = nullptr;
    QLabel* hint_ = nullptr;
    QLabel* card_ = nullptr;
    QPushButton* skip_ = nullptr;
    QPushButton* again_ = nullptr;
    PracticeQuiz quiz_;
    std::optional<CharacterRecord> character_;
    std::uint32_t characterIndex_ = 0;
    std::optional<int> only_;
    int missesBeforeHint_ = 3;
    bool trace_ = true;
    int pending_ = 0;  ///< the id of the grade awaited, 0 when none
    double pendingStart_ = 0;
};

}  // namespace calligraphy::ui
