// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QWidget>

#include "session/gallery_export.h"
#include "session/session_results.h"

class QAction;
class QCheckBox;
class QComboBox;
class QLabel;
class QToolButton;

namespace calligraphy::ui {

class EnvelopeView;
class ImageGrid;
class SeedSpinBox;
class StudioSession;

/// A run's result (the paper's Fig. 10–11): 25 samples of the best model written by the robot,
/// with their scores; resampled with a new seed; the style variants among them (k-means, k = 2,
/// on the written images); the model's spread drawn as an envelope over the strokes; and a
/// second run's gallery beside it to compare.
class GalleryPanel : public QWidget {
    Q_OBJECT

  public:
    explicit GalleryPanel(StudioSession& session, QWidget* parent = nullptr);

    QAction* resampleAction() const { return resample_; }
    /// Writes an export of what is shown (what the Export menu's entries do after asking
    /// for a file).
    void exportTo(GalleryExportKind kind, const QString& path);
    bool hasSample() const { return shown_.run >= 0; }
    /// Shows run `run` (an index of session.runs()) and samples it.
    void showRun(int run);
    void setCompareRun(int run);  ///< −1: no comparison

    ImageGrid* gallery() const { return gallery_; }
    ImageGrid* compareGallery() const { return compare_; }
    ImageGrid* variants() const { return variants_; }
    EnvelopeView* envelope() const { return envelope_; }
    /// The line above the gallery: run, mean score, the classifier's reading, the brushwork.
    QString summaryText() const;

  private:
    void refreshRuns();
    void resample();
    void onSample(const GallerySample& sample);
    QString runLabel(int run) const;
    QString kMeansToolTip() const;

    StudioSession& session_;
    QComboBox* run_ = nullptr;
    QComboBox* compareRun_ = nullptr;
    QCheckBox* compareEnabled_ = nullptr;
    SeedSpinBox* seed_ = nullptr;
    QAction* resample_ = nullptr;
    ImageGrid* gallery_ = nullptr;
    ImageGrid* compare_ = nullptr;
    ImageGrid* variants_ = nullptr;
    EnvelopeView* envelope_ = nullptr;
    QLabel* summary_ = nullptr;
    QLabel* compareSummary_ = nullptr;
    QToolButton* export_ = nullptr;
    GallerySample shown_;  ///< the main grid's sample (run −1: none yet)
};

}  // namespace calligraphy::ui
