// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "core/gray_image.h"
#include "evaluation/stroke_evaluator.h"
#include "evaluation/stroke_type_classifier.h"
#include "learning/de_problem.h"
#include "learning/median_table.h"
#include "learning/stroke_priors.h"
#include "learning/style_archive.h"
#include "learning/trajectory_model.h"
#include "robot/stroke_writer.h"

namespace calligraphy {

/// Thrown by StrokeFitness::fitness when its interrupt flag is raised while it writes: the batch
/// is abandoned unscored and nothing of the caller's state has changed.
class GenerationInterrupted : public std::runtime_error {
  public:
    GenerationInterrupted() : std::runtime_error("the generation was interrupted") {}
};

/// What a learned stroke is rewarded for (LearnSettings::fitness).
enum class FitnessKind {
    /// The paper's Eq. 14: the mean Eq. 10 score of the class's auto-encoder. It sees only the
    /// normalised ink, so it pays for loops that reconstruct well, for any size and for any
    /// pen path, scrubbing back and forth included.
    Paper,
    /// The default: each sample's Eq. 10 score times what the auto-encoder cannot see
    /// — the stroke-type classifier's probability that it is this class (not another type, not a
    /// loop or two strokes), its true-scale size against the class's real strokes, a pen path
    /// that lays its ink once, written in the class's direction — and the model's samples
    /// rewarded for differing from each other as real strokes do. See classSampleQuality.
    Class,
};
const char* fitnessKindName(FitnessKind kind);  ///< "paper" / "class"
/// The coordinates each fitness learns its model in: the paper's free points for Paper, the pen
/// path (learning/path_genome.h) for Class.
TrajectoryEncoding trajectoryEncodingFor(FitnessKind kind);
/// InputError for an unknown name.
FitnessKind fitnessKindFromName(const std::string& name);

/// What the class fitness needs besides the evaluator: the stroke-type classifier (not
/// thread-safe: one fitness at a time) and the class's real-stroke priors.
struct FitnessGuide {
    StrokeTypeClassifier* classifier = nullptr;
    const StrokePriors* priors = nullptr;
};

/// One written sample, measured.
struct SampleMeasure {
    double score = 0;             ///< Eq. 10, 0 when blank or unwritable
    double classProbability = 0;  ///< the classifier's probability of the class (class fitness)
    bool readAsClass = false;  ///< the classifier accepts it as the class (its reading, rejection
                               ///< threshold included: what "recognised" counts)
    double inkWidthMm = 0, inkHeightMm = 0;
    double strokeWidthMm = 0;         ///< the brush's mean width along the path (StrokeMotion)
    double peakWidthMm = 0;           ///< the brush's largest width (StrokeMotion)
    double centreLineMm = 0;          ///< the path that lays new ink (StrokeMotion)
    WidthProfileMm widthProfileMm{};  ///< the brush's width along the path (StrokeMotion)
    /// Its scored image's overlap with the nearest real training stroke (ShapeSet), 1 when the
    /// priors hold no shapes.
    double shapeFidelity = 1;
    double retrace = 1;    ///< path / centre line (StrokeMotion)
    double direction = 1;  ///< directionAgreement of its path
    double turning = 0;    ///< totalTurning of its path's shape
    double slant = 0;      ///< chordHeading of its path's shape (StrokeStyle)
    double quality = 0;    ///< the class fitness of this one sample (classSampleQuality)
};

/// The share of `samples` the classifier reads as the class (SampleMeasure::readAsClass; 0 for
/// none).
double shareReadAsClass(const std::vector<SampleMeasure>& samples);

/// The share of `samples` within the class's real true-scale size: length, aspect and mean
/// width inside the 5–95 % ranges (extentExcess 0) and no wider anywhere than the widest real
/// place (peakWidthExcess 0).
double shareInTrueSize(const std::vector<SampleMeasure>& samples, const StrokePriors& priors);

/// The brushwork of written samples against the class's real strokes (StrokePriors::brushwork):
/// how many are blobs (isInkBlob), their mean widthAgreement with the real width band, and the
/// mean shapeFidelity of their images (0 when there are none, or no real shapes).
int countInkBlobs(const std::vector<SampleMeasure>& samples, const StrokePriors& priors);
double meanWidthAgreement(const std::vector<SampleMeasure>& samples, const StrokePriors& priors);
double meanShapeFidelity(const std::vector<GrayImage>& images, const StrokePriors& priors);

/// The class fitness of one sample: score · (0.02 + 0.98·P(class)) · e^(−6·extent excess, aimed
/// 8 % inside the real range) · e^(−6·peak-width excess, 8 % inside) · e^(−3·turning excess)
/// · e^(−3·max(0, retrace − 1.1)) · (0.2 + 0.8·direction) · e^(−kWidthProfileWeight·width
/// profile excess) · shape fidelity^kShapeFidelityWeight. The width term asks for the brushwork
/// of real strokes — the width along the stroke within the class's real band (the entry press,
/// the body, the ending), which neither the normalised image nor the mean width sees. The
/// shape term asks for a shape a real stroke has: the overlap with the nearest of the class's
/// training strokes (ShapeSet), which the auto-encoder, reconstructing any smooth ink well,
/// does not ask for (measured at the quick preset: five of nine classes above the round pen's
/// fidelity with it, two without). Each factor is softened (none reaches 0 on its own) so that
/// early generations, where most samples are poor, still rank.
inline constexpr double kWidthProfileWeight = 2.0;
inline constexpr double kShapeFidelityWeight = 1.0;
double classSampleQuality(const SampleMeasure& sample, const StrokePriors& priors);
/// The model's class fitness from its samples' qualities and their images' diversity D: mean
/// quality · (0.7 + 0.3·v), v = min(1, D / (0.6·real diversity)), falling as e^(1 − D/(1.5·real))
/// beyond 1.5 × the real diversity.
double classModelFitness(const std::vector<double>& qualities, double diversity,
                         const StrokePriors& priors);

/// The class fitness's search space: the path genome in the class's box (strokeBoxScale), each
/// segment's heading within the range real strokes of the class take there
/// (segmentHeadingRanges), each mean pressure no deeper than makes the set-up's brush as wide
/// as the class's widest real place (peakWidthHighMm), and within the width the class's real
/// band (StrokePriors::brushwork) gives at that point's fraction of the stroke: from 1/1.2 of
/// its 10 % width to 1.2 × its 90 % (at the two ends from 0.4 × the 10 % width, so a taper may
/// lift). A range per point, never a profile: where in it the pressure lies the learner finds;
/// it starts with the entry press, the body and the ending a brush has rather than any width.
DeBounds classPathBounds(int points, const StrokePriors& priors, const WritingSetup& setup);
/// A random path model (randomPathGenome) within classPathBounds, of the class's size: its length
/// drawn from the class's real 5–95 % range up to the class's box. Only a prior of "a stroke of
/// this size", never a real stroke's median: it knows nothing of the class's shape, which the
/// learner must find.
std::vector<double> strokeShapedMember(int points, const StrokePriors& priors,
                                       const WritingSetup& setup, Random& random);

/// Eq. 14 as a DE problem: the fitness of a trajectory model ω is the mean score of l strokes
/// sampled from it (Eq. 13), written by the robot W(·) and scored by the class's evaluator.
///
/// One fitness batch of n models writes n·l strokes in parallel (parallelFor over strokes; the
/// writer is stateless and shared) and scores them in ONE evaluator call, so the evaluator sees
/// big batches. Stroke k of model i is sampled from Random(mix64(seed) ^ mix64(i·l + k)): the
/// result depends on the batch seed only, never on the thread count.
/// A sample the robot cannot write (all points at one place after clamping) scores 0, as does a
/// blank one (no ink): nothing written is not the stroke.
///
/// Holds references: the writer and the evaluator must outlive it; the evaluator is not
/// thread-safe, so one StrokeFitness per evaluator at a time.
class StrokeFitness : public DeProblem {
  public:
    /// std::invalid_argument for T < 2 or l < 1.
    /// The class fitness also needs setGuide() before the first fitness().
    StrokeFitness(const StrokeWriter& writer, StrokeEvaluator& evaluator, int points, int samples,
                  PointOrder order, FitnessKind kind = FitnessKind::Paper);
    void setGuide(const FitnessGuide& guide);
    FitnessKind kind() const { return kind_; }

    TrajectoryEncoding encoding() const { return trajectoryEncodingFor(kind_); }
    std::size_t dimension() const override { return trajectoryModelDimension(points_, encoding()); }
    /// The class fitness sizes the box to the class (strokeBoxScale); the paper's is the whole
    /// stroke frame.
    DeBounds bounds() const override;
    /// The class fitness starts from written-looking strokes instead of Eq. 6's uniform points
    /// (strokeShapedMember); the paper's from Eq. 6.
    bool drawsInitialMembers() const override {
        return kind_ == FitnessKind::Class && guide_.priors != nullptr;
    }
    std::vector<double> initialMember(Random& random) const override;
    std::vector<double> fitness(const std::vector<std::vector<double>>& candidates,
                                std::uint64_t seed) override;
    /// The same fitness from `perCandidate` samples of each model instead of l (the learner's
    /// final selection); afterwards onNewBest's images are those samples.
    std::vector<double> fitnessFrom(const std::vector<std::vector<double>>& candidates,
                                    int perCandidate, std::uint64_t seed);
    /// The images of candidate `index` in the last batch scored.
    std::vector<GrayImage> lastSamplesOf(std::size_t index) const;
    /// Their measures.
    std::vector<SampleMeasure> lastMeasuresOf(std::size_t index) const;
    /// Every model fitness() scores from now on is offered to `archive` with its samples' style
    /// (the run's style variants); nullptr: none. fitnessFrom() offers nothing.
    void setStyleArchive(StyleArchive* archive) { styleArchive_ = archive; }
    /// Keeps the l images of the new best model (Algorithm 1, line 18).
    void onNewBest(std::size_t index) override;

    /// Writes and scores `count` samples of one model with this seed (the gallery).
    std::vector<GrayImage> writeSamples(const std::vector<double>& omega, int count,
                                        std::uint64_t seed, std::vector<double>* scores = nullptr,
                                        std::vector<SampleMeasure>* measures = nullptr);

    const std::vector<GrayImage>& bestSamples() const { return bestSamples_; }
    void setBestSamples(std::vector<GrayImage> samples) { bestSamples_ = std::move(samples); }
    int samples() const { return samples_; }
    const StrokeWriter& writer() const { return writer_; }
    /// While *flag is true, fitness() stops writing (within about one stroke per thread) and
    /// throws GenerationInterrupted. nullptr: never interrupted.
    void setInterrupt(const std::atomic<bool>* flag) { interrupt_ = flag; }

    /// Cumulative wall-clock seconds spent writing and scoring (for the timing report).
    double writingSeconds() const { return writingSeconds_; }
    double scoringSeconds() const { return scoringSeconds_; }

  private:
    std::vector<GrayImage> writeBatch(const std::vector<std::vector<double>>& candidates,
                                      int perCandidate, std::uint64_t seed,
                                      std::vector<SampleMeasure>& measures);

    const StrokeWriter& writer_;
    StrokeEvaluator& evaluator_;
    int points_;
    int samples_;
    PointOrder order_;
    FitnessKind kind_;
    FitnessGuide guide_;
    MedianTable medians_;  ///< guide_.priors' medians, for every sample's direction
    std::vector<GrayImage> lastImages_;
    std::vector<SampleMeasure> lastMeasures_;
    int lastPerCandidate_ = 0;
    StyleArchive* styleArchive_ = nullptr;
    std::vector<GrayImage> bestSamples_;
    double writingSeconds_ = 0, scoringSeconds_ = 0;
    const std::atomic<bool>* interrupt_ = nullptr;
};

}  // namespace calligraphy
