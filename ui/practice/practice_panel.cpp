// SPDX-License-Identifier: Apache-2.0
#include "practice/practice_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QStackedWidget>
#include <QVBoxLayout>
#include <exception>

#include "core/atomic_file.h"
#include "core/settings_table.h"
#include "dataset/display_names.h"
#include "practice/practice_board.h"
#include "practice/practice_canvas.h"
#include "practice/practice_history_chart.h"
#include "session/studio_session.h"
#include "widgets/setting_spin_box.h"

namespace calligraphy::ui {

PracticePanel::PracticePanel(StudioSession& session, QWidget* parent)
    : QWidget(parent), session_(session) {
    board_ = new PracticeBoard(session_);

    student_ = new QLineEdit;
    student_->setObjectName(QStringLiteral("practiceStudent"));
    student_->setPlaceholderText(tr("Student's name"));
    connect(student_, &QLineEdit::editingFinished, this,
            [this] { session_.setPracticeStudent(student_->text().trimmed()); });

    mode_ = new QComboBox;
    mode_->addItem(tr("Character quiz"));
    mode_->addItem(tr("One stroke type"));
    character_ = new QLineEdit(QStringLiteral("永"));
    character_->setObjectName(QStringLiteral("practiceCharacter"));
    character_->setMaxLength(4);
    character_->setToolTip(tr("Any character of the dataset"));
    type_ = new QComboBox;
    type_->setObjectName(QStringLiteral("practiceType"));
    for (const StrokeClassInfo& info : strokeTypeTable()) {
        if (!session_.dataset().strokesOf(info.stroke, Split::Train).empty()) {
            type_->addItem(strokeClassLabel(info.stroke), static_cast<int>(info.stroke));
        }
    }
    auto* choice = new QStackedWidget;
    choice->addWidget(character_);
    choice->addWidget(type_);
    connect(mode_, QOverload<int>::of(&QComboBox::currentIndexChanged), choice,
            &QStackedWidget::setCurrentIndex);
    auto* start = new QPushButton(tr("&Write it"));
    start->setObjectName(QStringLiteral("practiceStart"));
    start->setToolTip(tr("A clean sheet: write the character stroke by stroke, or the stroke"));
    connect(start, &QPushButton::clicked, this, [this] {
        session_.setPracticeStudent(student_->text().trimmed());
        if (mode_->currentIndex() == 0) {
            practiseCharacter(character_->text());
        } else {
            practiseType(static_cast<StrokeClass>(type_->currentData().toInt()));
        }
    });
    connect(character_, &QLineEdit::returnPressed, start, &QPushButton::click);

    grid_ = new QComboBox;
    grid_->addItem(tr("米字格 grid"), static_cast<int>(PracticeGridView::Grid::Mi));
    grid_->addItem(tr("田字格 grid"), static_cast<int>(PracticeGridView::Grid::Tian));
    connect(grid_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] {
        board_->canvas()->setGrid(
            static_cast<PracticeGridView::Grid>(grid_->currentData().toInt()));
    });
    // A mouse or a finger has no pressure: the student sets the one it writes with (a pen
    // tablet's own pressure is used as it comes).
    pressure_ = new QSlider(Qt::Horizontal);
    pressure_->setObjectName(QStringLiteral("practicePressure"));
    pressure_->setRange(5, 100);
    pressure_->setValue(50);
    pressure_->setToolTip(
        tr("The pressure a mouse or a finger writes with (a pen tablet uses the pen's own): "
           "0.5 writes the stroke as wide as the font's"));
    pressureLabel_ = new QLabel;
    const auto showPressure = [this] {
        const double pressure = pressure_->value() / 100.0;
        board_->canvas()->setMousePressure(pressure);
        pressureLabel_->setText(QLocale().toString(pressure, 'f', 2));
    };
    connect(pressure_, &QSlider::valueChanged, this, showPressure);
    showPressure();
    trace_ = new QCheckBox(tr("Trace over the character"));
    trace_->setChecked(true);
    trace_->setToolTip(tr("A faint outline of the character under the sheet's ink"));
    connect(trace_, &QCheckBox::toggled, board_, &PracticeBoard::setTrace);
    misses_ = settingSpinBox(settings::kPracticeMissesBeforeHint,
                             tr("Misses of one stroke before the robot writes it as a hint"));
    connect(misses_, QOverload<int>::of(&QSpinBox::valueChanged), board_,
            &PracticeBoard::setMissesBeforeHint);
    board_->setMissesBeforeHint(misses_->value());

    auto* exportButton = new QPushButton(tr("&Export CSV…"));
    exportButton->setObjectName(QStringLiteral("practiceExport"));
    exportButton->setToolTip(tr("Every attempt of every sitting, with its grade, as a CSV file"));
    connect(exportButton, &QPushButton::clicked, this, &PracticePanel::chooseCsvFile);

    historyType_ = new QComboBox;
    for (int i = 0; i < type_->count(); ++i) {
        historyType_->addItem(type_->itemText(i), type_->itemData(i));
    }
    history_ = new PracticeHistoryChart;
    connect(historyType_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
            &PracticePanel::refreshHistory);
    connect(&session_, &StudioSession::practiceChanged, this, &PracticePanel::refreshHistory);
    // The history follows the type just written.
    connect(board_, &PracticeBoard::graded, this, [this](const PracticeGrade& grade) {
        if (grade.grade.targetType) {
            const int index = historyType_->findData(static_cast<int>(*grade.grade.targetType));
            if (index >= 0) {
                historyType_->setCurrentIndex(index);
            }
        }
    });
    status_ = new QLabel;
    status_->setWordWrap(true);

    auto* form = new QFormLayout;
    form->addRow(tr("Student"), student_);
    form->addRow(tr("Practise"), mode_);
    auto* what = new QHBoxLayout;
    what->addWidget(choice, 1);
    what->addWidget(start);
    form->addRow(QString(), what);
    auto* pressureRow = new QHBoxLayout;
    pressureRow->addWidget(pressure_, 1);
    pressureRow->addWidget(pressureLabel_);
    form->addRow(tr("Mouse pressure"), pressureRow);
    form->addRow(tr("Sheet"), grid_);
    form->addRow(QString(), trace_);
    form->addRow(tr("Misses before a hint"), misses_);
    // The controls keep to a column; the board gets the rest.
    auto* leftWidget = new QWidget;
    leftWidget->setMaximumWidth(420);
    auto* left = new QVBoxLayout(leftWidget);
    left->setContentsMargins(0, 0, 0, 0);
    left->addLayout(form);
    left->addWidget(new QLabel(tr("History of")));
    left->addWidget(historyType_);
    left->addWidget(history_, 1);
    left->addWidget(exportButton);
    left->addWidget(status_);
    auto* layout = new QHBoxLayout(this);
    layout->addWidget(leftWidget);
    layout->addWidget(board_, 1);
    refreshHistory();
}

bool PracticePanel::practiseCharacter(const QString& text) {
    const std::optional<std::uint32_t> found =
        session_.dataset().findCharacter(text.trimmed().toStdString());
    if (!found) {
        status_->setText(tr("“%1” is not one character of the dataset.").arg(text.trimmed()));
        return false;
    }
    status_->clear();
    character_->setText(text.trimmed());
    board_->startCharacter(*found);
    return true;
}

bool PracticePanel::practiseType(StrokeClass type) {
    const std::vector<StrokeRef>& examples = session_.dataset().strokesOf(type, Split::Train);
    if (examples.empty()) {
        status_->setText(tr("The dataset has no stroke of this type to practise."));
        return false;
    }
    status_->clear();
    board_->startStroke(examples.front().character, examples.front().stroke);
    return true;
}

void PracticePanel::refreshHistory() {
    const auto type = static_cast<StrokeClass>(historyType_->currentData().toInt());
    history_->showType(session_.practiceSessions(), strokeClassId(type));
}

bool PracticePanel::exportCsv(const QString& path) {
    try {
        writeFileAtomically(path.toStdString(), practiceCsv(session_.practiceSessions()));
        status_->setText(tr("Exported %1").arg(path));
        return true;
    } catch (const std::exception& error) {
        session_.reportFailure(tr("Exporting the practice"), QString::fromStdString(error.what()));
        return false;
    }
}

void PracticePanel::chooseCsvFile() {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export the practice as CSV"),
                                     QStringLiteral("practice.csv"), tr("CSV files (*.csv)"));
    if (!path.isEmpty()) {
        exportCsv(path);
    }
}

}  // namespace calligraphy::ui
