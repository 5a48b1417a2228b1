// SPDX-License-Identifier: Apache-2.0
#include "evaluation/stroke_type_classifier.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/byte_stream.h"
#include "core/errors.h"
#include "core/random.h"
#include "core/sealed_file.h"
#include "evaluation/stroke_evaluator.h"
#include "nn/activations.h"
#include "nn/conv2d.h"
#include "nn/dense.h"
#include "nn/initialization.h"
#include "nn/loss.h"
#include "nn/network_codec.h"

namespace calligraphy {

namespace {

const SealedFormat kClassifierFormat{
    {'C', 'S', 'T', 'Y', 'P', 'E', '\r', '\n'}, 1, "stroke-type classifier", "classifier"};

constexpr std::size_t kBatch = 256;

}  // namespace

StrokeTypeClassifier::StrokeTypeClassifier(std::vector<std::string> labels)
    : labels_(std::move(labels)) {
    const auto reject = std::find(labels_.begin(), labels_.end(), kNotAStrokeLabel);
    if (labels_.size() < 2 || reject == labels_.end()) {
        throw std::invalid_argument(
            "a stroke-type classifier needs at least two labels, one of "
            "them '" +
            std::string(kNotAStrokeLabel) + "'");
    }
    rejectLabel_ = static_cast<int>(reject - labels_.begin());
    using namespace nn;
    network_.add(std::make_unique<Conv2d>(1, 16, 5, 2, 2));
    network_.add(std::make_unique<ReLU>());
    network_.add(std::make_unique<Conv2d>(16, 32, 3, 2, 1));
    network_.add(std::make_unique<ReLU>());
    network_.add(std::make_unique<Dense>(32 * 7 * 7, 128));
    network_.add(std::make_unique<ReLU>());
    network_.add(std::make_unique<Dense>(128, labelCount()));
}

int StrokeTypeClassifier::labelOf(StrokeClass stroke) const {
    const StrokeClassInfo& info = strokeClassInfo(stroke);
    if (isPaperClass(stroke)) {
        return labelOf(std::string(info.id));
    }
    // The other types are labelled by their cnchar name (strokeTypeLabelOf), a compound name
    // for both its parts; the medium 撇 has no label of its own (-1).
    return stroke == StrokeClass::Pie ? -1 : labelOf(std::string(info.cncharName));
}

std::vector<int> StrokeTypeClassifier::labelsOf(StrokeClass stroke) const {
    std::vector<int> labels;
    const auto add = [&](int label) {
        if (label >= 0) {
            labels.push_back(label);
        }
    };
    if (stroke == StrokeClass::Pie) {
        add(labelOf(StrokeClass::DuanPie));
        add(labelOf(StrokeClass::ChangPie));
    } else {
        add(labelOf(stroke));
    }
    return labels;
}

bool StrokeTypeClassifier::readsAs(const StrokeTypeReading& reading,
                                   const std::vector<int>& labels) {
    return reading.accepted &&
           std::find(labels.begin(), labels.end(), reading.label) != labels.end();
}

double StrokeTypeClassifier::probabilityOf(const std::vector<double>& probabilities,
                                           const std::vector<int>& labels) {
    double sum = 0;
    for (const int label : labels) {
        sum += probabilities.at(static_cast<std::size_t>(label));
    }
    return sum;
}

int StrokeTypeClassifier::labelOf(const std::string& name) const {
    const auto it = std::find(labels_.begin(), labels_.end(), name);
    return it == labels_.end() ? -1 : static_cast<int>(it - labels_.begin());
}

void StrokeTypeClassifier::initialize(std::uint64_t seed) {
    Random random(seed);
    for (std::size_t layer = 0; layer < network_.size(); ++layer) {
        for (nn::Parameter& parameter : network_.layer(layer).parameters()) {
            if (parameter.name == "weight") {
                // F×C×K×K (conv) or O×I×1×1 (dense): one output sums C·K·K inputs.
                const nn::Shape& s = parameter.shape;
                const double fanIn = static_cast<double>(s.c) * s.h * s.w;
                initializeHe(parameter, fanIn, random);
            } else {
                std::fill(parameter.value->begin(), parameter.value->end(), 0.0f);
            }
        }
    }
}

std::vector<std::vector<double>> StrokeTypeClassifier::probabilities(
    const std::vector<GrayImage>& images) {
    std::vector<std::vector<double>> rows(images.size(), std::vector<double>(labels_.size(), 0.0));
    for (std::size_t first = 0; first < images.size(); first += kBatch) {
        const std::size_t count = std::min(kBatch, images.size() - first);
        imagesToBatch(images, first, count, batch_);
        const nn::Tensor& logits = network_.infer(batch_);
        for (std::size_t i = 0; i < count; ++i) {
            nn::softmax(logits.item(static_cast<int>(i)), labelCount(), rows[first + i].data());
        }
    }
    return rows;
}

StrokeTypeReading StrokeTypeClassifier::reading(const std::vector<double>& probabilities) const {
    StrokeTypeReading result;
    const auto best = std::max_element(probabilities.begin(), probabilities.end());
    result.label = static_cast<int>(best - probabilities.begin());
    result.probability = *best;
    result.accepted = result.label != rejectLabel_ && result.probability >= rejectThreshold_;
    if (result.accepted) {
        result.stroke = strokeClassFromId(labels_[static_cast<std::size_t>(result.label)]);
    }
    return result;
}

std::vector<StrokeTypeReading> StrokeTypeClassifier::read(const std::vector<GrayImage>& images) {
    std::vector<StrokeTypeReading> readings;
    for (const std::vector<double>& row : probabilities(images)) {
        readings.push_back(reading(row));
    }
    return readings;
}

std::vector<std::uint8_t> encodeStrokeTypeClassifier(StrokeTypeClassifier& classifier) {
    ByteWriter payload;
    payload.varint(classifier.labels().size());
    for (const std::string& label : classifier.labels()) {
        payload.string(label);
    }
    payload.f64(classifier.rejectThreshold());
    payload.string(classifier.trainingRecord);
    nn::writeArchitecture(payload, classifier.network());
    nn::writeTensors(payload, classifier.network());
    return sealPayload(kClassifierFormat, payload.bytes());
}

void saveStrokeTypeClassifier(StrokeTypeClassifier& classifier, const std::filesystem::path& path) {
    writeFileAtomically(path, encodeStrokeTypeClassifier(classifier));
}

StrokeTypeClassifier decodeStrokeTypeClassifier(const std::vector<std::uint8_t>& bytes,
                                                const std::string& source) {
    const PayloadView payload = openSealedPayload(bytes, kClassifierFormat, source);
    ByteReader in(payload.data, payload.size, source);
    std::vector<std::string> labels(in.bounded(10000, "label count"));
    for (std::string& label : labels) {
        label = in.string();
    }
    const double threshold = in.f64();
    if (!(threshold > 0 && threshold < 1)) {
        in.fail("has a rejection threshold outside (0, 1)");
    }
    std::optional<StrokeTypeClassifier> classifier;
    try {
        classifier.emplace(std::move(labels));
    } catch (const std::invalid_argument& error) {
        in.fail(error.what());
    }
    classifier->setRejectThreshold(threshold);
    classifier->trainingRecord = in.string();
    nn::readArchitecture(in, classifier->network());
    nn::readTensors(in, classifier->network());
    if (in.remaining() != 0) {
        in.fail("has unexpected bytes after the last tensor");
    }
    return std::move(*classifier);
}

StrokeTypeClassifier loadStrokeTypeClassifier(const std::filesystem::path& path) {
    return decodeStrokeTypeClassifier(readFileBytes(path), path.string());
}

std::filesystem::path strokeTypeClassifierPath(const std::filesystem::path& folder) {
    return folder / "stroke-types.cls";
}

}  // namespace calligraphy
