// SPDX-License-Identifier: Apache-2.0
#include "gallery/gallery_panel.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QToolButton>
#include <QVBoxLayout>
#include <numeric>

#include "core/settings_table.h"
#include "dataset/display_names.h"
#include "dataset/gray_image_conversion.h"
#include "gallery/envelope_view.h"
#include "session/studio_session.h"
#include "widgets/empty_state.h"
#include "widgets/image_grid.h"
#include "widgets/setting_spin_box.h"
#include "widgets/stroke_readout_text.h"

namespace calligraphy::ui {

namespace {

constexpr int kGallerySize = 25;  // the paper's Fig. 10

QString variantName(int variant) {
    return QString(QChar('A' + variant));
}

// The mean image of each variant: what that style looks like.
std::vector<GrayImage> variantMeans(const GallerySample& sample, std::vector<int>& counts) {
    std::vector<GrayImage> means(static_cast<std::size_t>(sample.variants), GrayImage(28, 28));
    counts.assign(static_cast<std::size_t>(sample.variants), 0);
    for (std::size_t i = 0; i < sample.images.size(); ++i) {
        const auto v = static_cast<std::size_t>(sample.variant[i]);
        GrayImage& mean = means[v];
        if (mean.pixels.size() != sample.images[i].pixels.size()) {
            mean = GrayImage(sample.images[i].width, sample.images[i].height);
        }
        for (std::size_t p = 0; p < mean.pixels.size(); ++p) {
            mean.pixels[p] += sample.images[i].pixels[p];
        }
        ++counts[v];
    }
    for (std::size_t v = 0; v < means.size(); ++v) {
        for (float& value : means[v].pixels) {
            value /= static_cast<float>(std::max(1, counts[v]));
        }
    }
    return means;
}

}  // namespace

GalleryPanel::GalleryPanel(StudioSession& session, QWidget* parent)
    : QWidget(parent), session_(session) {
    resample_ = new QAction(tr("&Resample gallery"), this);
    resample_->setShortcut(QKeySequence(Qt::CTRL + Qt::Key_R));
    resample_->setToolTip(
        tr("Write 25 fresh samples of the best model with the next seed (Ctrl+R)"));
    // The seed box's valueChanged resamples.
    connect(resample_, &QAction::triggered, this, [this] { seed_->setValue(seed_->value() + 1); });

    run_ = new QComboBox;
    run_->setObjectName(QStringLiteral("galleryRun"));
    run_->setToolTip(tr("The learning run whose best model is shown"));
    compareRun_ = new QComboBox;
    compareRun_->setObjectName(QStringLiteral("compareRun"));
    compareRun_->setToolTip(tr("A second run to show beside the first"));
    compareEnabled_ = new QCheckBox(tr("Compare with"));
    compareEnabled_->setObjectName(QStringLiteral("compareEnabled"));
    seed_ = new SeedSpinBox(settings::kSeed, tr("The seed the samples are drawn with"));
    seed_->setObjectName(QStringLiteral("gallerySeed"));
    connect(run_, QOverload<int>::of(&QComboBox::activated), this,
            [this] { showRun(run_->currentData().toInt()); });
    connect(compareRun_, QOverload<int>::of(&QComboBox::activated), this, [this] { resample(); });
    connect(compareEnabled_, &QCheckBox::toggled, this, [this] { resample(); });
    connect(seed_, &SeedSpinBox::valueChanged, this, [this] { resample(); });

    auto* resampleButton = new QToolButton;
    resampleButton->setDefaultAction(resample_);
    auto* controls = new QHBoxLayout;
    controls->addWidget(new QLabel(tr("Run")));
    controls->addWidget(run_, 1);
    controls->addWidget(new QLabel(tr("Seed")));
    controls->addWidget(seed_);
    controls->addWidget(resampleButton);
    export_ = new QToolButton;
    export_->setObjectName(QStringLiteral("galleryExport"));
    export_->setText(tr("&Export"));
    export_->setToolTip(tr("Save the gallery as a sheet, or its trajectories and joint angles"));
    export_->setPopupMode(QToolButton::InstantPopup);
    auto* exportMenu = new QMenu(export_);
    const auto addExport = [this, exportMenu](const QString& label, GalleryExportKind kind,
                                              const QString& filter) {
        exportMenu->addAction(label, this, [this, label, kind, filter] {
            const QString path = QFileDialog::getSaveFileName(this, label, QString(), filter);
            if (!path.isEmpty()) {
                exportTo(kind, path);
            }
        });
    };
    addExport(tr("Gallery sheet (PNG, SVG or PDF)…"), GalleryExportKind::Sheet,
              tr("Sheets (*.png *.svg *.pdf)"));
    addExport(tr("Trajectories (CSV)…"), GalleryExportKind::TrajectoriesCsv, tr("CSV (*.csv)"));
    addExport(tr("Trajectories (JSON)…"), GalleryExportKind::TrajectoriesJson, tr("JSON (*.json)"));
    addExport(tr("Joint angles (CSV)…"), GalleryExportKind::JointAngles, tr("CSV (*.csv)"));
    addExport(tr("Machine program of the mean stroke (GRBL G-code)…"),
              GalleryExportKind::GrblProgram, tr("G-code (*.gcode *.nc)"));
    addExport(tr("Machine program of the mean stroke (uArm Swift Pro G-code)…"),
              GalleryExportKind::UArmProgram, tr("G-code (*.gcode *.nc)"));
    addExport(tr("Machine program of the mean stroke (Dobot Magician point list)…"),
              GalleryExportKind::DobotProgram, tr("CSV (*.csv)"));
    addExport(tr("Video of the arm writing the mean stroke (MP4)…"),
              GalleryExportKind::WritingVideo, tr("Videos (*.mp4 *.avi)"));
    export_->setMenu(exportMenu);
    export_->setEnabled(false);
    controls->addWidget(export_);
    controls->addSpacing(16);
    controls->addWidget(compareEnabled_);
    controls->addWidget(compareRun_, 1);

    gallery_ = new ImageGrid(5, kGallerySize);
    gallery_->setObjectName(QStringLiteral("galleryGrid"));
    gallery_->setPlaceholderText(tr("no run"));
    compare_ = new ImageGrid(5, kGallerySize);
    compare_->setObjectName(QStringLiteral("compareGrid"));
    compare_->setPlaceholderText(tr("—"));
    variants_ = new ImageGrid(2, static_cast<int>(kStudioStylesShown));
    variants_->setObjectName(QStringLiteral("styleVariants"));
    variants_->setMinimumCellSide(84);
    variants_->setToolTip(kMeansToolTip());
    envelope_ = new EnvelopeView;
    envelope_->setObjectName(QStringLiteral("envelope"));
    envelope_->setToolTip(
        tr("The model's mean path (width: pressure), the 2σ spread of each "
           "point, and the paths of the samples"));
    summary_ = new QLabel;
    summary_->setWordWrap(true);
    summary_->setObjectName(QStringLiteral("gallerySummary"));
    compareSummary_ = new QLabel;
    compareSummary_->setWordWrap(true);

    auto* galleryBox = new QGroupBox(tr("25 samples of the best model"));
    auto* galleryLayout = new QVBoxLayout(galleryBox);
    galleryLayout->addWidget(gallery_, 1);
    galleryLayout->addWidget(summary_);
    auto* compareBox = new QGroupBox(tr("Compared run"));
    auto* compareLayout = new QVBoxLayout(compareBox);
    compareLayout->addWidget(compare_, 1);
    compareLayout->addWidget(compareSummary_);
    auto* side = new QVBoxLayout;
    auto* envelopeBox = new QGroupBox(tr("Spread"));
    (new QVBoxLayout(envelopeBox))->addWidget(envelope_);
    auto* variantsBox = new QGroupBox(tr("Style variants"));
    (new QVBoxLayout(variantsBox))->addWidget(variants_);
    side->addWidget(envelopeBox);
    side->addWidget(variantsBox);
    side->addStretch();

    auto* body = new QHBoxLayout;
    body->addWidget(galleryBox, 2);
    body->addLayout(side, 1);
    body->addWidget(compareBox, 2);
    auto* empty = new EmptyState(
        tr("No learnt model yet — learn a stroke in the Evolution panel, or File ▸ Open run "
           "folder… to see a --batch run's galleries."));
    const auto showEmpty = [this, empty] { empty->showWhile(session_.runs().empty()); };
    showEmpty();
    connect(&session_, &StudioSession::runsChanged, this, showEmpty);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(empty);
    layout->addLayout(controls);
    layout->addLayout(body, 1);
    setMinimumSize(640, 360);

    connect(&session_, &StudioSession::galleryReady, this, &GalleryPanel::onSample);
    connect(&session_, &StudioSession::runsChanged, this, &GalleryPanel::refreshRuns);
    connect(&session_, &StudioSession::learningEnded, this, [this](int run) { showRun(run); });
    connect(&session_, &StudioSession::projectOpened, this, [this] {
        refreshRuns();
        showRun(static_cast<int>(session_.runs().size()) - 1);
    });
    refreshRuns();
}

QString GalleryPanel::kMeansToolTip() const {
    return tr(
        "The samples split into two style variants (k-means on the "
        "written images); each shown as the mean of its samples");
}

QString GalleryPanel::runLabel(int run) const {
    const LearnState& state = session_.runs()[static_cast<std::size_t>(run)].state;
    //: A learning run in a list: %1 its number, %2 class, %3/%4 generations run of G, %5 best.
    return tr("Run %1 · %2 · %3/%4 generations · best %5")
        .arg(run + 1)
        .arg(strokeClassLabel(state.settings.stroke))
        .arg(state.population.generation)
        .arg(state.settings.generations)
        .arg(state.population.bestEverFitness, 0, 'f', 3);
}

void GalleryPanel::refreshRuns() {
    for (QComboBox* combo : {run_, compareRun_}) {
        const int previous = combo->currentData().isValid() ? combo->currentData().toInt() : -1;
        const QSignalBlocker blocker(combo);
        combo->clear();
        for (int run = 0; run < static_cast<int>(session_.runs().size()); ++run) {
            if (!session_.runs()[static_cast<std::size_t>(run)].state.population.bestEver.empty()) {
                combo->addItem(runLabel(run), run);
            }
        }
        const int index = combo->findData(previous);
        combo->setCurrentIndex(index >= 0 ? index : combo->count() - 1);
    }
    resample_->setEnabled(run_->count() > 0);
}

void GalleryPanel::showRun(int run) {
    refreshRuns();
    const int index = run_->findData(run);
    if (index < 0) {
        return;
    }
    run_->setCurrentIndex(index);
    {
        // The run's own seed first: the learner's gallery, stroke for stroke.
        const QSignalBlocker blocker(seed_);
        seed_->setValue(session_.runs()[static_cast<std::size_t>(run)].state.settings.seed);
    }
    resample();
}

void GalleryPanel::setCompareRun(int run) {
    refreshRuns();
    const int index = compareRun_->findData(run);
    compareEnabled_->setChecked(index >= 0);
    if (index >= 0) {
        compareRun_->setCurrentIndex(index);
    }
    resample();
}

void GalleryPanel::resample() {
    if (run_->currentIndex() < 0) {
        return;
    }
    const std::uint64_t seed = seed_->value();
    session_.sampleGallery(run_->currentData().toInt(), seed, kGallerySize);
    if (compareEnabled_->isChecked() && compareRun_->currentIndex() >= 0) {
        session_.sampleGallery(compareRun_->currentData().toInt(), seed, kGallerySize);
    } else {
        compare_->clear();
        compareSummary_->clear();
    }
}

QString GalleryPanel::summaryText() const {
    return summary_->text();
}

void GalleryPanel::exportTo(GalleryExportKind kind, const QString& path) {
    if (hasSample()) {
        session_.exportGallery(kind, shown_, path);
    }
}

void GalleryPanel::onSample(const GallerySample& sample) {
    if (sample.seed != seed_->value() || static_cast<int>(sample.images.size()) != kGallerySize) {
        return;  // an older request, or another panel's
    }
    const bool main = run_->currentIndex() >= 0 && sample.run == run_->currentData().toInt();
    const bool compared = compareEnabled_->isChecked() && compareRun_->currentIndex() >= 0 &&
                          sample.run == compareRun_->currentData().toInt();
    std::vector<QImage> images;
    QStringList captions;
    for (std::size_t i = 0; i < sample.images.size(); ++i) {
        images.push_back(toQImage(sample.images[i]));
        //: Under a gallery stroke: %1 its style variant (A or B), %2 its score.
        captions
            << tr("%1 · %2").arg(variantName(sample.variant[i])).arg(sample.scores[i], 0, 'f', 2);
    }
    const double mean = sample.scores.empty()
                            ? 0.0
                            : std::accumulate(sample.scores.begin(), sample.scores.end(), 0.0) /
                                  sample.scores.size();
    //: %1 run label, %2 mean score of the samples.
    QString summary = tr("%1 · mean score %2").arg(runLabel(sample.run)).arg(mean, 0, 'f', 3);
    summary += strokeReadoutText(sample.readout);
    if (compared) {
        compare_->setImages(images, captions);
        compareSummary_->setText(summary);
    }
    if (!main) {
        return;
    }
    gallery_->setImages(images, captions);
    summary_->setText(summary);
    shown_ = sample;
    export_->setEnabled(true);
    std::vector<QImage> styleImages;
    QStringList styleCaptions;
    if (sample.styleImages.size() >= 2) {
        // The learnt styles: the model and the variants the learner chose, each its own model.
        for (std::size_t v = 0; v < sample.styleImages.size(); ++v) {
            styleImages.push_back(toQImage(sample.styleImages[v]));
            const StrokeStyle& style = sample.styles[v];
            //: A learnt style: %1 its number (1 = the learnt model), %2 its length (mm), %3 its
            //: mean brush width (mm), %4 the heading of its chord (degrees).
            styleCaptions << tr("%1 · %2 mm · %3 mm · %4°")
                                 .arg(v + 1)
                                 .arg(style.lengthMm, 0, 'f', 0)
                                 .arg(style.widthMm, 0, 'f', 1)
                                 .arg(style.slant * 180 / 3.14159265358979323846, 0, 'f', 0);
        }
        variants_->setToolTip(
            tr("The learnt model (1) and the style variants the learner found: the best models "
               "of other lengths, widths and slants it met, within 15 % of the model's fitness; "
               "one sample of each, with its length and mean brush width at true scale and the "
               "heading of its chord"));
    } else {
        std::vector<int> counts;
        const std::vector<GrayImage> means = variantMeans(sample, counts);
        for (std::size_t v = 0; v < means.size(); ++v) {
            styleImages.push_back(toQImage(means[v]));
            //: A style variant: %1 its letter (A, B), %2 how many of the samples are in it.
            styleCaptions
                << tr("%1 · %2 samples").arg(variantName(static_cast<int>(v))).arg(counts[v]);
        }
        variants_->setToolTip(kMeansToolTip());
    }
    variants_->setImages(styleImages, styleCaptions);
    const LearnState& state = session_.runs()[static_cast<std::size_t>(sample.run)].state;
    envelope_->setModel(sample.model, state.settings.order, sample.trajectories);
}

}  // namespace calligraphy::ui
