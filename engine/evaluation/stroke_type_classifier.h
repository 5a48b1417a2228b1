// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/gray_image.h"
#include "nn/sequential.h"
#include "strokes/stroke_class.h"

namespace calligraphy {

/// The label the classifier gives an image that is not one stroke (a loop, two strokes, a
/// scribble, a blob).
inline constexpr const char* kNotAStrokeLabel = "not-a-stroke";

/// How the classifier read one image.
struct StrokeTypeReading {
    int label = -1;          ///< the most probable label (index into labels())
    double probability = 0;  ///< its softmax probability
    bool accepted = false;   ///< a stroke type, at least as probable as the rejection threshold
    std::optional<StrokeClass> stroke;  ///< the class of the nine, when accepted and one of them
};

/// The project's measure of "which stroke is this?" (docs/learner.md): a small convolutional
/// classifier over every stroke type of the dataset — the nine classes by their ids, every other
/// cnchar name
/// ("竖", "点", "横折", …) — and a `not-a-stroke` label trained on generated fakes, with a
/// calibrated rejection threshold on the winning probability.
///
///   input                                  1×28×28 (normalised, white ink on black)
///   conv 16, 5×5, stride 2, pad 2, ReLU    16×14×14
///   conv 32, 3×3, stride 2, pad 1, ReLU    32×7×7
///   dense 128, ReLU
///   dense K (logits; softmax)
///
/// Not thread-safe (the network keeps its activations): one classifier per thread.
class StrokeTypeClassifier {
  public:
    /// std::invalid_argument for fewer than two labels or without kNotAStrokeLabel.
    explicit StrokeTypeClassifier(std::vector<std::string> labels);

    const std::vector<std::string>& labels() const { return labels_; }
    int labelCount() const { return static_cast<int>(labels_.size()); }
    /// The label index of a class or type (a type beyond the nine by its cnchar name), or of a
    /// name; -1 when absent.
    int labelOf(StrokeClass stroke) const;
    int labelOf(const std::string& name) const;
    /// The labels a stroke of a class or type is read as: its own (labelOf), or for the medium
    /// 撇, which has none (its strokes train no label), the short and the long 撇's. Empty when
    /// the classifier has none of them.
    std::vector<int> labelsOf(StrokeClass stroke) const;
    /// Whether a reading is of a class or type: accepted, with one of its labels (labelsOf).
    static bool readsAs(const StrokeTypeReading& reading, const std::vector<int>& labels);
    /// The probability of a class or type: the sum of its labels' probabilities.
    static double probabilityOf(const std::vector<double>& probabilities,
                                const std::vector<int>& labels);
    int rejectLabel() const { return rejectLabel_; }

    /// He-initialised weights from `seed`.
    void initialize(std::uint64_t seed);
    nn::Sequential& network() { return network_; }

    /// Softmax probabilities, one row of labelCount() per image (InputError naming an image that
    /// is not 28×28 or not finite).
    std::vector<std::vector<double>> probabilities(const std::vector<GrayImage>& images);
    std::vector<StrokeTypeReading> read(const std::vector<GrayImage>& images);
    StrokeTypeReading reading(const std::vector<double>& probabilities) const;

    /// An image is accepted as its winning type only when that type's probability reaches this
    /// (calibrated on held-out real strokes when trained).
    double rejectThreshold() const { return rejectThreshold_; }
    void setRejectThreshold(double threshold) { rejectThreshold_ = threshold; }

    /// Free text stored with the weights (how it was trained, its held-out figures).
    std::string trainingRecord;

  private:
    std::vector<std::string> labels_;
    int rejectLabel_ = -1;
    double rejectThreshold_ = 0.5;
    nn::Sequential network_;
    nn::Tensor batch_;  ///< probabilities()'s input batch, kept between calls
};

/// The classifier file (.cls): the sealed envelope of core/sealed_file.h ("CSTYPE\r\n", version 1)
/// around: varint n, n × string labels; f64 threshold; string training record; the network's
/// architecture and tensors (nn/network_codec.h). Written atomically.
std::vector<std::uint8_t> encodeStrokeTypeClassifier(StrokeTypeClassifier& classifier);
void saveStrokeTypeClassifier(StrokeTypeClassifier& classifier, const std::filesystem::path& path);
/// InputError naming `source` for anything malformed (envelope, labels, threshold outside (0, 1),
/// architecture, weights).
StrokeTypeClassifier decodeStrokeTypeClassifier(const std::vector<std::uint8_t>& bytes,
                                                const std::string& source);
StrokeTypeClassifier loadStrokeTypeClassifier(const std::filesystem::path& path);

/// MODELS/stroke-types.cls: beside the evaluators, where train-evaluator writes it.
std::filesystem::path strokeTypeClassifierPath(const std::filesystem::path& folder);

}  // namespace calligraphy
