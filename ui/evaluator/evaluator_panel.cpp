// SPDX-License-Identifier: Apache-2.0
#include "evaluator/evaluator_panel.h"

#include <QAction>
#include <QComboBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMimeData>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>
#include <QtCharts/QBarCategoryAxis>
#include <QtCharts/QBoxPlotSeries>
#include <QtCharts/QBoxSet>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <algorithm>
#include <cmath>

#include "core/settings_table.h"
#include "core/statistics.h"
#include "dataset/display_names.h"
#include "dataset/gray_image_conversion.h"
#include "session/studio_session.h"
#include "strokes/training_sets.h"
#include "widgets/empty_state.h"
#include "widgets/image_grid.h"
#include "widgets/setting_spin_box.h"

namespace calligraphy::ui {

using namespace QtCharts;

namespace {

constexpr int kInspected = 6;  // test strokes shown beside their reconstructions

QToolButton* buttonFor(QAction* action) {
    auto* button = new QToolButton;
    button->setDefaultAction(action);
    button->setToolButtonStyle(Qt::ToolButtonTextOnly);
    return button;
}

// |x − x̂| per pixel: where the auto-encoder fails to reproduce the stroke.
QImage differenceImage(const GrayImage& a, const GrayImage& b) {
    GrayImage difference(a.width, a.height);
    for (std::size_t i = 0; i < a.pixels.size() && i < b.pixels.size(); ++i) {
        difference.pixels[i] = std::abs(a.pixels[i] - b.pixels[i]);
    }
    return toQImage(difference);
}

QString gradeLabel(Grade grade) {
    switch (grade) {
        case Grade::Poor:
            return EvaluatorPanel::tr("poor");
        case Grade::Acceptable:
            return EvaluatorPanel::tr("acceptable");
        case Grade::Good:
            return EvaluatorPanel::tr("good");
    }
    return {};
}

}  // namespace

EvaluatorPanel::EvaluatorPanel(StudioSession& session, QWidget* parent)
    : QWidget(parent), session_(session) {
    train_ = new QAction(tr("&Train evaluators"), this);
    train_->setShortcut(QKeySequence(Qt::CTRL + Qt::Key_T));
    train_->setToolTip(tr("Train the auto-encoder of each checked class (Ctrl+T)"));
    stop_ = new QAction(tr("Stop &training"), this);
    stop_->setToolTip(tr("Stop training; a class stopped mid-way keeps its best epoch so far"));
    verify_ = new QAction(tr("&Verify on graded strokes"), this);
    verify_->setShortcut(QKeySequence(Qt::CTRL + Qt::SHIFT + Qt::Key_V));
    verify_->setToolTip(
        tr("Score good, acceptable and poor test strokes with every trained "
           "evaluator: the paper's Fig. 6 (Ctrl+Shift+V)"));
    scoreFile_ = new QAction(tr("Score an &image…"), this);
    scoreFile_->setShortcut(QKeySequence(Qt::CTRL + Qt::Key_I));
    scoreFile_->setToolTip(
        tr("Score a photo or scan of a stroke against the chosen class; you "
           "can also drop an image file on this panel (Ctrl+I)"));
    connect(train_, &QAction::triggered, this, &EvaluatorPanel::startTraining);
    connect(stop_, &QAction::triggered, &session_, &StudioSession::stopTraining);
    connect(verify_, &QAction::triggered, this, [this] {
        for (const StrokeClass stroke : session_.evaluatorClasses()) {
            session_.verifyEvaluator(stroke);
        }
    });
    connect(scoreFile_, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Score an image"), QString(),
            tr("Images (*.png *.jpg *.jpeg *.bmp *.tif *.tiff *.pbm *.pgm *.ppm)"));
        if (!path.isEmpty()) {
            scoreFile(path);
        }
    });

    auto* top = new QHBoxLayout;
    top->addWidget(createTrainingBox(), 1);
    top->addWidget(createInspectionBox(), 1);

    boxPlot_ = new QChartView;
    boxPlot_->setObjectName(QStringLiteral("scoreBoxPlot"));
    boxPlot_->setMinimumSize(320, 220);
    boxPlot_->setRenderHint(QPainter::Antialiasing);
    rebuildBoxPlot();
    auto* bottom = new QHBoxLayout;
    auto* boxPlotBox = new QGroupBox(tr("Scores by grade (Fig. 6)"));
    auto* boxPlotLayout = new QVBoxLayout(boxPlotBox);
    boxPlotLayout->addWidget(buttonFor(verify_), 0, Qt::AlignLeft);
    boxPlotLayout->addWidget(boxPlot_, 1);
    bottom->addWidget(boxPlotBox, 2);
    bottom->addWidget(createScoringBox(), 1);

    auto* empty =
        new EmptyState(tr("No evaluator trained yet — tick the classes and Train evaluators, or "
                          "File ▸ Open run folder… "
                          "to load the evaluators a --batch run trained."));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(empty);
    layout->addLayout(top, 1);
    layout->addLayout(bottom, 1);
    setAcceptDrops(true);
    setMinimumSize(720, 480);

    connect(&session_, &StudioSession::trainingStarted, this, [this] {
        train_->setEnabled(false);
        stop_->setEnabled(true);
        trainLoss_->clear();
        validationLoss_->clear();
        maxLoss_ = 0;
    });
    connect(&session_, &StudioSession::trainingProgress, this,
            [this](StrokeClass stroke, int epoch, int batch, int batches) {
                //: %1 class, %2 epoch (1-based), %3/%4 batch of batches.
                progress_->setText(tr("Training %1: epoch %2, batch %3 of %4")
                                       .arg(strokeClassHanzi(stroke))
                                       .arg(epoch)
                                       .arg(batch + 1)
                                       .arg(batches));
            });
    connect(&session_, &StudioSession::trainingEpoch, this, &EvaluatorPanel::onEpoch);
    connect(&session_, &StudioSession::trainingFinished, this, [this](bool cancelled) {
        train_->setEnabled(true);
        stop_->setEnabled(false);
        progress_->setText(cancelled ? tr("Training stopped.") : tr("Training finished."));
    });
    connect(&session_, &StudioSession::evaluatorsChanged, this,
            &EvaluatorPanel::refreshClassChoices);
    const auto showEmpty = [this, empty] { empty->showWhile(session_.evaluatorClasses().empty()); };
    showEmpty();
    connect(&session_, &StudioSession::evaluatorsChanged, this, showEmpty);
    connect(&session_, &StudioSession::evaluatorInspected, this, &EvaluatorPanel::showInspection);
    connect(&session_, &StudioSession::evaluatorVerified, this, &EvaluatorPanel::showVerification);
    connect(&session_, &StudioSession::imageScored, this, &EvaluatorPanel::showScore);
    connect(&session_, &StudioSession::projectOpened, this, [this] {
        verified_.clear();
        rebuildBoxPlot();
        const TrainingOptions& options = session_.trainingOptions();
        epochs_->setValue(options.maxEpochs);
    });
    stop_->setEnabled(false);
    refreshClassChoices();
}

QWidget* EvaluatorPanel::createTrainingBox() {
    auto* box = new QGroupBox(tr("Training"));
    classes_ = new QListWidget;
    classes_->setObjectName(QStringLiteral("trainClasses"));
    classes_->setToolTip(
        tr("The classes and stroke types to train an evaluator for (every type with enough "
           "real strokes to learn from)"));
    for (const StrokeClass stroke : learnableStrokeTypes(session_.dataset())) {
        auto* item = new QListWidgetItem(strokeClassLabel(stroke), classes_);
        item->setData(Qt::UserRole, static_cast<int>(stroke));
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(Qt::Unchecked);
    }
    classes_->setMinimumWidth(200);
    epochs_ = settingSpinBox(settings::kEvaluatorEpochs,
                             tr("At most this many epochs; training stops earlier when the "
                                "held-out loss stops improving"));
    epochs_->setValue(session_.trainingOptions().maxEpochs);
    images_ = new QSpinBox;
    images_->setRange(10, 500);
    images_->setValue(500);
    images_->setToolTip(tr("Training images per class (the paper: 500)"));
    progress_ = new QLabel;
    progress_->setObjectName(QStringLiteral("trainingProgress"));

    trainLoss_ = new QLineSeries;
    trainLoss_->setName(tr("training loss"));
    validationLoss_ = new QLineSeries;
    validationLoss_->setName(tr("held-out loss"));
    auto* chart = new QChart;
    chart->setAnimationOptions(QChart::NoAnimation);
    chart->addSeries(trainLoss_);
    chart->addSeries(validationLoss_);
    epochAxis_ = new QValueAxis;
    epochAxis_->setTitleText(tr("epoch"));
    epochAxis_->setLabelFormat(QStringLiteral("%d"));
    epochAxis_->setTickCount(5);
    epochAxis_->setRange(0, std::max(4, epochs_->value()));
    lossAxis_ = new QValueAxis;
    lossAxis_->setTitleText(tr("loss (Eq. 3)"));
    lossAxis_->setRange(0, 1);
    chart->addAxis(epochAxis_, Qt::AlignBottom);
    chart->addAxis(lossAxis_, Qt::AlignLeft);
    for (QLineSeries* series : {trainLoss_, validationLoss_}) {
        series->attachAxis(epochAxis_);
        series->attachAxis(lossAxis_);
    }
    chart->legend()->setAlignment(Qt::AlignBottom);
    QFont legendFont = chart->legend()->font();
    legendFont.setPointSizeF(legendFont.pointSizeF() * 0.85);
    chart->legend()->setFont(legendFont);
    lossChart_ = new QChartView(chart);
    lossChart_->setObjectName(QStringLiteral("lossChart"));
    lossChart_->setRenderHint(QPainter::Antialiasing);
    lossChart_->setMinimumSize(260, 200);

    auto* form = new QFormLayout;
    form->addRow(tr("Epochs"), epochs_);
    form->addRow(tr("Images per class"), images_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(buttonFor(train_));
    buttons->addWidget(buttonFor(stop_));
    buttons->addStretch();
    auto* left = new QVBoxLayout;
    left->addWidget(classes_, 1);
    left->addLayout(form);
    left->addLayout(buttons);
    auto* layout = new QHBoxLayout(box);
    layout->addLayout(left);
    auto* right = new QVBoxLayout;
    right->addWidget(lossChart_, 1);
    right->addWidget(progress_);
    layout->addLayout(right, 1);
    return box;
}

QWidget* EvaluatorPanel::createInspectionBox() {
    auto* box = new QGroupBox(tr("Test strokes and their reconstructions"));
    inspectClass_ = new QComboBox;
    inspectClass_->setObjectName(QStringLiteral("inspectClass"));
    inspectClass_->setToolTip(tr("A class with a trained evaluator"));
    connect(inspectClass_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] {
        if (inspectClass_->currentIndex() < 0) {
            return;
        }
        const auto stroke = static_cast<StrokeClass>(inspectClass_->currentData().toInt());
        showTrainingHistory(stroke);
        session_.inspectEvaluator(stroke, kInspected);
    });
    inspection_ = new ImageGrid(6, 3 * kInspected);  // two strokes a row
    inspection_->setObjectName(QStringLiteral("inspectionGrid"));
    inspection_->setMinimumCellSide(42);
    inspection_->setToolTip(
        tr("Each test stroke, its reconstruction by the auto-encoder, and "
           "their difference with the Eq. 10 score under it"));
    inspection_->setPlaceholderText(tr("no evaluator"));
    auto* layout = new QVBoxLayout(box);
    layout->addWidget(inspectClass_);
    layout->addWidget(inspection_, 1);
    return box;
}

QWidget* EvaluatorPanel::createScoringBox() {
    auto* box = new QGroupBox(tr("Score your own stroke"));
    scoreClass_ = new QComboBox;
    scoreClass_->setObjectName(QStringLiteral("scoreClass"));
    scoreClass_->setToolTip(tr("The class whose evaluator scores the picture"));
    dropped_ = new ImageGrid(3, 3);
    dropped_->setObjectName(QStringLiteral("droppedScore"));
    dropped_->setPlaceholderText(tr("drop an image here"));
    droppedLabel_ =
        new QLabel(tr("Drop a PNG or JPEG of a stroke (any size, dark on light or "
                      "light on dark) onto this panel."));
    droppedLabel_->setObjectName(QStringLiteral("droppedScoreLabel"));
    droppedLabel_->setWordWrap(true);
    auto* form = new QFormLayout;
    form->addRow(tr("Score against"), scoreClass_);
    auto* layout = new QVBoxLayout(box);
    layout->addLayout(form);
    layout->addWidget(buttonFor(scoreFile_), 0, Qt::AlignLeft);
    layout->addWidget(dropped_, 1);
    layout->addWidget(droppedLabel_);
    return box;
}

void EvaluatorPanel::checkClasses(const std::vector<StrokeClass>& classes) {
    for (int row = 0; row < classes_->count(); ++row) {
        QListWidgetItem* item = classes_->item(row);
        const auto stroke = static_cast<StrokeClass>(item->data(Qt::UserRole).toInt());
        const bool wanted = std::find(classes.begin(), classes.end(), stroke) != classes.end();
        item->setCheckState(wanted ? Qt::Checked : Qt::Unchecked);
    }
}

void EvaluatorPanel::setEpochs(int epochs) {
    epochs_->setValue(epochs);
}

void EvaluatorPanel::setImagesPerClass(int images) {
    images_->setValue(images);
}

void EvaluatorPanel::startTraining() {
    std::vector<StrokeClass> chosen;
    for (int row = 0; row < classes_->count(); ++row) {
        if (classes_->item(row)->checkState() == Qt::Checked) {
            chosen.push_back(
                static_cast<StrokeClass>(classes_->item(row)->data(Qt::UserRole).toInt()));
        }
    }
    TrainingOptions options = session_.trainingOptions();
    options.maxEpochs = epochs_->value();
    epochAxis_->setRange(0, std::max(4, options.maxEpochs));
    session_.trainEvaluators(chosen, options, static_cast<std::size_t>(images_->value()));
}

void EvaluatorPanel::onEpoch(StrokeClass stroke, const EpochRecord& record) {
    if (record.epoch == 1 || stroke != chartClass_) {
        trainLoss_->clear();
        validationLoss_->clear();
        maxLoss_ = 0;
        chartClass_ = stroke;
        lossChart_->chart()->setTitle(strokeClassLabel(stroke));
    }
    trainLoss_->append(record.epoch, record.trainLoss);
    validationLoss_->append(record.epoch, record.validationLoss);
    maxLoss_ = std::max({maxLoss_, record.trainLoss, record.validationLoss});
    lossAxis_->setRange(0, maxLoss_ * 1.1);
}

void EvaluatorPanel::showTrainingHistory(StrokeClass stroke) {
    const TrainingRecord* record = session_.evaluatorTraining(stroke);
    if (record == nullptr || session_.isTraining()) {
        return;
    }
    trainLoss_->clear();
    validationLoss_->clear();
    maxLoss_ = 0;
    chartClass_ = stroke;
    lossChart_->chart()->setTitle(strokeClassLabel(stroke));
    for (const EpochRecord& epoch : record->history) {
        trainLoss_->append(epoch.epoch, epoch.trainLoss);
        validationLoss_->append(epoch.epoch, epoch.validationLoss);
        maxLoss_ = std::max({maxLoss_, epoch.trainLoss, epoch.validationLoss});
    }
    epochAxis_->setRange(0, std::max(4, record->epochsRun));
    lossAxis_->setRange(0, maxLoss_ > 0 ? maxLoss_ * 1.1 : 1.0);
}

void EvaluatorPanel::refreshClassChoices() {
    for (QComboBox* combo : {inspectClass_, scoreClass_}) {
        const QVariant previous = combo->currentData();
        const QSignalBlocker blocker(combo);
        combo->clear();
        for (const StrokeClass stroke : session_.evaluatorClasses()) {
            combo->addItem(strokeClassLabel(stroke), static_cast<int>(stroke));
        }
        const int index = combo->findData(previous);
        combo->setCurrentIndex(index >= 0 ? index : combo->count() - 1);
    }
    verify_->setEnabled(inspectClass_->count() > 0);
    scoreFile_->setEnabled(scoreClass_->count() > 0);
    if (inspectClass_->count() > 0) {
        const auto stroke = static_cast<StrokeClass>(inspectClass_->currentData().toInt());
        showTrainingHistory(stroke);
        session_.inspectEvaluator(stroke, kInspected);
    } else {
        inspection_->clear();
    }
}

void EvaluatorPanel::showInspection(const EvaluatorInspection& inspection) {
    if (inspectClass_->currentData().toInt() != static_cast<int>(inspection.stroke)) {
        return;  // an answer for a class no longer chosen
    }
    std::vector<QImage> images;
    QStringList captions;
    for (std::size_t i = 0; i < inspection.inputs.size(); ++i) {
        images.push_back(toQImage(inspection.inputs[i]));
        images.push_back(toQImage(inspection.reconstructions[i]));
        images.push_back(differenceImage(inspection.inputs[i], inspection.reconstructions[i]));
        //: Under the difference map: the Eq. 10 score of the input.
        captions << tr("input") << tr("output")
                 << tr("score %1").arg(inspection.scores[i], 0, 'f', 3);
    }
    inspection_->setImages(images, captions);
}

void EvaluatorPanel::showVerification(const ClassVerification& verification) {
    verified_[verification.stroke] = verification;
    rebuildBoxPlot();
}

void EvaluatorPanel::rebuildBoxPlot() {
    auto* chart = new QChart;
    chart->setAnimationOptions(QChart::NoAnimation);
    chart->setTitle(verified_.empty() ? tr("Verify to see how the scores follow the grade")
                                      : tr("Eq. 10 score of graded test strokes"));
    QStringList categories;
    for (const auto& entry : verified_) {
        categories << strokeClassHanzi(entry.first);
    }
    const QColor colours[3] = {QColor(200, 70, 60), QColor(230, 170, 50), QColor(60, 150, 80)};
    for (const Grade grade : {Grade::Poor, Grade::Acceptable, Grade::Good}) {
        auto* series = new QBoxPlotSeries;
        series->setName(gradeLabel(grade));
        series->setBrush(colours[static_cast<int>(grade)]);
        for (const auto& entry : verified_) {
            const std::vector<double>& scores =
                entry.second.byGrade[static_cast<std::size_t>(grade)];
            // A grade without strokes draws a flat box at 0 (keeps the classes aligned).
            const auto at = [&scores](double q) {
                return scores.empty() ? 0.0 : quantile(scores, q);
            };
            // Whiskers at the extremes (the paper's Fig. 6 draws no outliers).
            series->append(new QBoxSet(at(0), at(0.25), at(0.5), at(0.75), at(1),
                                       strokeClassHanzi(entry.first)));
        }
        chart->addSeries(series);
    }
    auto* classAxis = new QBarCategoryAxis;
    classAxis->append(categories);
    auto* scoreAxis = new QValueAxis;
    scoreAxis->setRange(0, 1);
    scoreAxis->setTitleText(tr("score"));
    chart->addAxis(classAxis, Qt::AlignBottom);
    chart->addAxis(scoreAxis, Qt::AlignLeft);
    for (QAbstractSeries* series : chart->series()) {
        series->attachAxis(classAxis);
        series->attachAxis(scoreAxis);
    }
    chart->legend()->setAlignment(Qt::AlignBottom);
    QChart* old = boxPlot_->chart();
    boxPlot_->setChart(chart);
    delete old;
}

void EvaluatorPanel::scoreFile(const QString& path) {
    if (scoreClass_->currentIndex() < 0) {
        droppedLabel_->setText(tr("Train an evaluator first: there is no class to score against."));
        return;
    }
    droppedLabel_->setText(tr("Scoring %1…").arg(path));
    session_.scoreImageFile(path, static_cast<StrokeClass>(scoreClass_->currentData().toInt()));
}

void EvaluatorPanel::showScore(const ImageScore& score) {
    dropped_->setImages({toQImage(score.normalized), toQImage(score.reconstruction),
                         differenceImage(score.normalized, score.reconstruction)},
                        {tr("as scored"), tr("reconstruction"), tr("difference")});
    //: %1 file name, %2 class, %3 score.
    droppedLabel_->setText(
        tr("%1 against %2: score %3")
            .arg(QFileInfo(score.path).fileName(), strokeClassLabel(score.stroke))
            .arg(score.score, 0, 'f', 3));
}

void EvaluatorPanel::dragEnterEvent(QDragEnterEvent* event) {
    if (event->mimeData()->hasUrls() && !event->mimeData()->urls().isEmpty() &&
        event->mimeData()->urls().front().isLocalFile()) {
        event->acceptProposedAction();
    }
}

void EvaluatorPanel::dropEvent(QDropEvent* event) {
    const QList<QUrl> urls = event->mimeData()->urls();
    if (!urls.isEmpty() && urls.front().isLocalFile()) {
        scoreFile(urls.front().toLocalFile());
        event->acceptProposedAction();
    }
}

}  // namespace calligraphy::ui
