// SPDX-License-Identifier: Apache-2.0
#include "practice/practice_board.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QVBoxLayout>

#include "core/settings_table.h"
#include "dataset/display_names.h"
#include "dataset/outline_painter_path.h"
#include "practice/grade_words.h"
#include "practice/practice_canvas.h"
#include "session/studio_session.h"

namespace calligraphy::ui {

namespace {

// Grade ids are shared by every board of the session: each takes only its own.
int nextRequestId() {
    static int id = 0;
    return ++id;
}

QLabel* wrappedLabel(int pixelSize, bool bold) {
    auto* label = new QLabel;
    label->setWordWrap(true);
    if (pixelSize > 0) {
        QFont font = label->font();
        font.setPixelSize(pixelSize);
        font.setBold(bold);
        label->setFont(font);
    } else if (bold) {
        QFont font = label->font();
        font.setBold(true);
        label->setFont(font);
    }
    return label;
}

QString number(const std::optional<double>& value, int decimals) {
    return value ? QLocale().toString(*value, 'f', decimals) : QStringLiteral("–");
}

}  // namespace

PracticeBoard::PracticeBoard(StudioSession& session, bool large, QWidget* parent)
    : QWidget(parent),
      session_(session),
      missesBeforeHint_(static_cast<int>(settings::kPracticeMissesBeforeHint.integerDefault)) {
    canvas_ = new PracticeCanvas;
    const int text = large ? 22 : 0, big = large ? 34 : 18;
    prompt_ = wrappedLabel(big, false);
    prompt_->setObjectName(QStringLiteral("practicePrompt"));
    headline_ = wrappedLabel(big, true);
    headline_->setObjectName(QStringLiteral("practiceHeadline"));
    reading_ = wrappedLabel(text, false);
    figures_ = wrappedLabel(text, false);
    hint_ = wrappedLabel(text, true);
    hint_->setObjectName(QStringLiteral("practiceHint"));
    card_ = wrappedLabel(text, false);
    card_->setObjectName(QStringLiteral("practiceResultCard"));
    card_->setTextFormat(Qt::RichText);
    card_->hide();
    skip_ = new QPushButton(tr("S&kip this stroke"));
    skip_->setToolTip(tr("Give this stroke up and go on to the next"));
    again_ = new QPushButton(tr("Start &again"));
    again_->setToolTip(tr("The same character from its first stroke, on a clean sheet"));
    for (QPushButton* button : {skip_, again_}) {
        if (large) {
            QFont font = button->font();
            font.setPixelSize(text);
            button->setFont(font);
        }
    }
    connect(skip_, &QPushButton::clicked, this, &PracticeBoard::skipStroke);
    connect(again_, &QPushButton::clicked, this, &PracticeBoard::restart);

    auto* buttons = new QHBoxLayout;
    buttons->addWidget(skip_);
    buttons->addWidget(again_);
    buttons->addStretch();
    // The sheet takes the room; the verdict column keeps to a reading width, so a long hint or
    // the result card wraps instead of widening the window.
    auto* sideWidget = new QWidget;
    sideWidget->setMaximumWidth(large ? 620 : 420);
    sideWidget->setMinimumWidth(large ? 420 : 300);
    canvas_->setMinimumSize(large ? 480 : 360, large ? 480 : 360);
    auto* side = new QVBoxLayout(sideWidget);
    side->setContentsMargins(0, 0, 0, 0);
    side->addWidget(prompt_);
    side->addSpacing(8);
    side->addWidget(headline_);
    side->addWidget(reading_);
    side->addWidget(figures_);
    side->addWidget(hint_);
    side->addLayout(buttons);
    side->addWidget(card_);
    side->addStretch();
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(canvas_, 1);
    layout->addWidget(sideWidget);

    connect(canvas_, &PracticeCanvas::strokeWritten, this, &PracticeBoard::strokeWritten);
    connect(&session_, &StudioSession::practiceGraded, this, &PracticeBoard::takeGrade);
    connect(&session_, &StudioSession::workFailed, this, [this] {
        if (pending_ != 0) {  // the grade failed (named in the message box): write again
            pending_ = 0;
            canvas_->setAcceptingInput(true);
            canvas_->dropLastStroke();
            headline_->clear();
        }
    });
    prompt_->setText(tr("Choose a character or a stroke type, then write on the sheet."));
    skip_->setEnabled(false);
    again_->setEnabled(false);
}

void PracticeBoard::setMissesBeforeHint(int misses) {
    missesBeforeHint_ = std::max(1, misses);
}

void PracticeBoard::setTrace(bool trace) {
    trace_ = trace;
    showGuide();
}

void PracticeBoard::startCharacter(std::uint32_t character) {
    begin(character, std::nullopt);
}

void PracticeBoard::startStroke(std::uint32_t character, int stroke) {
    begin(character, stroke);
}

void PracticeBoard::restart() {
    if (character_) {
        begin(characterIndex_, only_);
    }
}

void PracticeBoard::begin(std::uint32_t character, std::optional<int> stroke) {
    const auto& characters = session_.dataset().characters();
    if (character >= characters.size()) {
        return;
    }
    characterIndex_ = character;
    character_ = characters[character];
    const int strokes = static_cast<int>(character_->strokes.size());
    only_ = stroke && *stroke >= 0 && *stroke < strokes ? stroke : std::nullopt;
    quiz_.start(strokes, only_, missesBeforeHint_);
    pending_ = 0;
    canvas_->setAcceptingInput(true);
    canvas_->clearSheet();
    headline_->clear();
    reading_->clear();
    figures_->clear();
    hint_->clear();
    card_->hide();
    skip_->setEnabled(true);
    again_->setEnabled(true);
    showGuide();
    showPrompt();
}

double PracticeBoard::targetHalfWidth() const {
    const int stroke = quiz_.currentStroke();
    if (!character_ || stroke < 0) {
        return grading::BrushworkSettings{}.fallbackHalfWidth;
    }
    return grading::meanHalfWidth(character_->strokes[static_cast<std::size_t>(stroke)],
                                  grading::BrushworkSettings{}.fallbackHalfWidth);
}

void PracticeBoard::showGuide() {
    std::vector<QPainterPath> paths;
    if (trace_ && character_) {
        for (const StrokeRecord& stroke : character_->strokes) {
            paths.push_back(toPainterPath(stroke.outline));
        }
    }
    canvas_->setGuide(std::move(paths), only_ ? *only_ : -1);
}

void PracticeBoard::showPrompt() {
    if (!character_) {
        return;
    }
    const int stroke = quiz_.currentStroke();
    canvas_->setHalfWidth(targetHalfWidth());
    if (stroke < 0) {
        prompt_->setText(tr("Done: %1").arg(QString::fromStdString(character_->utf8())));
        return;
    }
    const auto& type = character_->strokes[static_cast<std::size_t>(stroke)].type;
    const QString name = type ? tr("%1 (%2)").arg(strokeClassHanzi(*type), strokeClassPinyin(*type))
                              : tr("the next stroke");
    if (only_) {
        //: Practising one stroke type: %1 its name ("横 (héng)"), %2 the character it is from.
        prompt_->setText(
            tr("Write %1 as in %2").arg(name, QString::fromStdString(character_->utf8())));
    } else {
        //: The character quiz: %1 the stroke's number, %2 the count, %3 the character, %4 name.
        prompt_->setText(tr("Stroke %1 of %2 of %3: write %4")
                             .arg(stroke + 1)
                             .arg(character_->strokes.size())
                             .arg(QString::fromStdString(character_->utf8()), name));
    }
}

void PracticeBoard::strokeWritten(const grading::PenStroke& stroke) {
    if (!character_ || quiz_.finished() || pending_ != 0) {
        canvas_->dropLastStroke();
        return;
    }
    double most = 0;
    for (const grading::PenPoint& point : stroke) {
        most = std::max(most, point.pressure);
    }
    if (most <= 0) {
        canvas_->dropLastStroke();
        hint_->setText(tr("No ink: press the pen down as you write."));
        return;
    }
    PracticeRequest request;
    request.character = characterIndex_;
    request.stroke = quiz_.currentStroke();
    request.written = stroke;
    request.checkOrder = !only_;
    request.id = nextRequestId();
    pending_ = request.id;
    pendingStart_ = session_.practiceSeconds() - grading::strokeDuration(stroke).value_or(0);
    canvas_->setAcceptingInput(false);
    headline_->setText(tr("Grading…"));
    session_.gradePractice(request);
}

void PracticeBoard::takeGrade(const PracticeGrade& result) {
    if (result.request.id != pending_ || !character_) {
        return;  // another board's, or a quiz since restarted
    }
    pending_ = 0;
    canvas_->setAcceptingInput(true);
    const grading::StrokeGrade& grade = result.grade;
    const double seconds = grading::strokeDuration(result.request.written).value_or(0);
    const bool hinted = quiz_.currentHinted();
    const PracticeQuiz::Outcome outcome =
        quiz_.record(grade, pendingStart_, pendingStart_ + seconds);

    // Written down as it was written: points on the session's practice clock.
    PracticeAttempt attempt;
    attempt.character = character_->utf8();
    attempt.stroke = result.request.stroke;
    attempt.type = grade.targetType ? strokeClassId(*grade.targetType) : std::string();
    attempt.accepted = grade.accepted;
    attempt.problem = grade.problem;
    attempt.readsAs = grade.brushwork.readingLabel;
    attempt.score = grade.brushwork.score;
    attempt.percentile = grade.brushwork.percentile;
    attempt.brushPercentile = grade.brushwork.brushPercentile;
    attempt.robotScore = result.robotScore;
    attempt.hinted = hinted;
    attempt.startSeconds = pendingStart_;
    attempt.seconds = seconds;
    const double first = result.request.written.front().time.value_or(0);
    for (const grading::PenPoint& p : result.request.written) {
        attempt.points.push_back(
            {p.x, p.y, p.pressure, pendingStart_ + (p.time.value_or(first) - first)});
    }
    session_.recordPracticeAttempt(std::move(attempt));

    headline_->setText(GradeWords::headline(grade));
    headline_->setStyleSheet(grade.accepted ? QStringLiteral("color: #2e7d32;")
                                            : QStringLiteral("color: #c62828;"));
    reading_->setText(GradeWords::reading(grade, *character_));
    figures_->setText(GradeWords::figures(result));
    QString hint = GradeWords::hint(grade, *character_);
    if (outcome == PracticeQuiz::Outcome::Accepted) {
        canvas_->keepLastStroke();
        canvas_->clearHint();
    } else if (outcome == PracticeQuiz::Outcome::HintDue) {
        canvas_->dropLastStroke();  // the robot's stroke, unhidden
        showRobotHint();
        //: A hint, then what the quiz does next (Chinese joins sentences without a space).
        hint = tr("%1 %2").arg(hint, tr("The robot shows the stroke in red: now write it."));
    } else if (quiz_.misses() > 0 && !quiz_.currentHinted()) {
        //: %1 misses so far of %2 before the robot shows the stroke.
        const QString misses = tr("(missed %1 of %2 before the robot shows it)")
                                   .arg(quiz_.misses())
                                   .arg(quiz_.missesBeforeHint());
        hint = tr("%1 %2").arg(hint, misses);
    }
    hint_->setText(hint);
    emit graded(result);
    showPrompt();
    if (quiz_.finished()) {
        showResultCard();
        emit finished();
    }
}

void PracticeBoard::showRobotHint() {
    const int stroke = quiz_.currentStroke();
    if (!character_ || stroke < 0) {
        return;
    }
    canvas_->showHint(
        grading::medianPenStroke(character_->strokes[static_cast<std::size_t>(stroke)].median),
        targetHalfWidth());
    quiz_.markHinted();
}

void PracticeBoard::skipStroke() {
    if (!character_ || quiz_.finished() || pending_ != 0) {
        return;
    }
    quiz_.skip();
    canvas_->dropLastStroke();
    canvas_->clearHint();
    headline_->clear();
    reading_->clear();
    figures_->clear();
    hint_->clear();
    showPrompt();
    if (quiz_.finished()) {
        showResultCard();
        emit finished();
    }
}

void PracticeBoard::showResultCard() {
    skip_->setEnabled(false);
    const PracticeQuiz::Summary summary = quiz_.summary();
    QString rows;
    for (const PracticeQuiz::StrokeResult& result : quiz_.results()) {
        const auto& type = character_->strokes[static_cast<std::size_t>(result.stroke)].type;
        const std::optional<double> score =
            result.grade ? result.grade->brushwork.score : std::nullopt;
        const std::optional<double> percentile =
            result.grade ? studentPercentile(result.grade->brushwork) : std::nullopt;
        const QString outcome = result.accepted  ? tr("✓")
                                : result.skipped ? tr("skipped")
                                                 : tr("✗");
        rows += QStringLiteral(
                    "<tr><td>%1</td><td>%2</td><td align=center>%3</td>"
                    "<td align=right>%4</td><td align=right>%5</td><td>%6</td></tr>")
                    .arg(result.stroke + 1)
                    .arg(type ? strokeClassHanzi(*type) : QString())
                    .arg(outcome)
                    .arg(number(score, 2), number(percentile, 0))
                    .arg(result.hinted ? tr("robot's hint") : QString());
    }
    const int seconds = static_cast<int>(summary.seconds + 0.5);
    //: The time a quiz took: %1 minutes, %2 seconds (under a minute: "%1 s" alone).
    const QString time = seconds < 60 ? tr("%1 s").arg(seconds)
                                      : tr("%1 min %2 s").arg(seconds / 60).arg(seconds % 60);
    QString card = QStringLiteral("<h3>%1</h3>")
                       .arg(tr("Result: %1").arg(QString::fromStdString(character_->utf8()))) +
                   QStringLiteral(
                       "<table cellspacing=0 cellpadding=3><tr><th>%1</th><th>%2</th><th>%3</th>"
                       "<th>%4</th><th>%5</th><th></th></tr>")
                       .arg(tr("stroke"), tr("type"), tr("result"), tr("score"), tr("percentile")) +
                   rows + QStringLiteral("</table>");
    //: The result card's total: %1 accepted strokes of %2, %3 attempts, %4 mean score, %5 the
    //: mean percentile, %6 the time taken.
    card +=
        QStringLiteral("<p><b>%1</b></p>")
            .arg(tr("accepted %1/%2 · attempts %3 · mean score %4 · mean percentile %5 · "
                    "time %6")
                     .arg(summary.accepted)
                     .arg(summary.strokes)
                     .arg(summary.attempts)
                     .arg(number(summary.meanScore, 2), number(summary.meanPercentile, 0), time));
    card_->setText(card);
    card_->show();
}

}  // namespace calligraphy::ui
