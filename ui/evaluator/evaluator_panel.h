// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QWidget>
#include <map>

#include "evaluation/verification.h"
#include "session/session_results.h"

class QAction;
class QComboBox;
class QLabel;
class QListWidget;
class QSpinBox;

namespace QtCharts {
class QChartView;
class QLineSeries;
class QValueAxis;
}  // namespace QtCharts

namespace calligraphy::ui {

class ImageGrid;
class StudioSession;

/// The stroke evaluators (§3.2, §4.2): pick classes and train their auto-encoders with a live
/// loss curve (training and held-out), see test strokes beside their reconstructions, the
/// difference and the Eq. 10 score, verify them on graded strokes (the paper's Fig. 6 box
/// plot, per class and grade), and score a picture of one's own brushwork dropped on the panel
/// (or opened) against any class.
class EvaluatorPanel : public QWidget {
    Q_OBJECT

  public:
    explicit EvaluatorPanel(StudioSession& session, QWidget* parent = nullptr);

    QAction* trainAction() const { return train_; }
    QAction* stopAction() const { return stop_; }
    QAction* verifyAction() const { return verify_; }
    QAction* scoreFileAction() const { return scoreFile_; }

    /// Checks exactly these classes in the list (what Train will train).
    void checkClasses(const std::vector<StrokeClass>& classes);
    void setEpochs(int epochs);
    void setImagesPerClass(int images);
    /// Scores a picture against the class chosen in "Score against" (what a drop does).
    void scoreFile(const QString& path);

    QtCharts::QLineSeries* trainLoss() const { return trainLoss_; }
    QtCharts::QLineSeries* validationLoss() const { return validationLoss_; }
    ImageGrid* inspection() const { return inspection_; }
    ImageGrid* droppedScore() const { return dropped_; }
    QtCharts::QChartView* boxPlot() const { return boxPlot_; }
    int verifiedClasses() const { return static_cast<int>(verified_.size()); }

  protected:
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

  private:
    QWidget* createTrainingBox();
    QWidget* createInspectionBox();
    QWidget* createScoringBox();
    void startTraining();
    void onEpoch(StrokeClass stroke, const EpochRecord& record);
    void refreshClassChoices();
    void showTrainingHistory(StrokeClass stroke);
    void showInspection(const EvaluatorInspection& inspection);
    void showVerification(const ClassVerification& verification);
    void rebuildBoxPlot();
    void showScore(const ImageScore& score);

    StudioSession& session_;
    QListWidget* classes_ = nullptr;
    QSpinBox* epochs_ = nullptr;
    QSpinBox* images_ = nullptr;
    QAction* train_ = nullptr;
    QAction* stop_ = nullptr;
    QAction* verify_ = nullptr;
    QAction* scoreFile_ = nullptr;
    QLabel* progress_ = nullptr;
    QtCharts::QChartView* lossChart_ = nullptr;
    QtCharts::QLineSeries* trainLoss_ = nullptr;
    QtCharts::QLineSeries* validationLoss_ = nullptr;
    QtCharts::QValueAxis* epochAxis_ = nullptr;
    QtCharts::QValueAxis* lossAxis_ = nullptr;
    QComboBox* inspectClass_ = nullptr;
    ImageGrid* inspection_ = nullptr;
    QtCharts::QChartView* boxPlot_ = nullptr;
    QComboBox* scoreClass_ = nullptr;
    ImageGrid* dropped_ = nullptr;
    QLabel* droppedLabel_ = nullptr;
    std::map<StrokeClass, ClassVerification> verified_;
    StrokeClass chartClass_ = StrokeClass::Heng;
    double maxLoss_ = 0;
};

}  // namespace calligraphy::ui
