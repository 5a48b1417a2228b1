// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QWidget>

#include "strokes/stroke_class.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSlider;
class QSpinBox;

namespace calligraphy::ui {

class PracticeBoard;
class PracticeHistoryChart;
class StudioSession;

/// The Practice panel (docs/studio.md#practice): a student picks a character (any the dataset
/// has) or a stroke type and writes it on the practice sheet (PracticeBoard): each stroke graded
/// at pen up, a character quiz stroke by stroke with the robot's hint after a few misses and a
/// result card at the end. The student's name heads the attempts the project keeps; the
/// chart shows the chosen type's history; Export writes every attempt as CSV.
class PracticePanel : public QWidget {
    Q_OBJECT

  public:
    explicit PracticePanel(StudioSession& session, QWidget* parent = nullptr);

    /// A character quiz on `text` (one character of the dataset); false, saying why in the
    /// status line, when it is not one.
    bool practiseCharacter(const QString& text);
    /// One stroke of the type on its own, from the first training character that has it.
    bool practiseType(StrokeClass type);
    /// Every attempt as CSV (learning/practice_log.h) into `path`; false, saying why, if not.
    bool exportCsv(const QString& path);

    PracticeBoard* board() const { return board_; }
    PracticeHistoryChart* history() const { return history_; }
    QComboBox* historyType() const { return historyType_; }
    QLineEdit* studentEdit() const { return student_; }
    QLineEdit* characterEdit() const { return character_; }
    QComboBox* typeBox() const { return type_; }
    QSlider* pressureSlider() const { return pressure_; }
    QSpinBox* missesBox() const { return misses_; }
    QLabel* statusLabel() const { return status_; }

  private:
    void refreshHistory();
    void chooseCsvFile();

    StudioSession& session_;
    PracticeBoard* board_ = nullptr;
    PracticeHistoryChart* history_ = nullptr;
    QComboBox* historyType_ = nullptr;
    QLineEdit* student_ = nullptr;
    QComboBox* mode_ = nullptr;
    QLineEdit* character_ = nullptr;
    QComboBox* type_ = nullptr;
    QComboBox* grid_ = nullptr;
    QSlider* pressure_ = nullptr;
    QLabel* pressureLabel_ = nullptr;
    QCheckBox* trace_ = nullptr;
    QSpinBox* misses_ = nullptr;
    QLabel* status_ = nullptr;
};

}  // namespace calligraphy::ui
