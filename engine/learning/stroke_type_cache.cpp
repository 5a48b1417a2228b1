// SPDX-License-Identifier: Apache-2.0
#include "learning/stroke_type_cache.h"

#include <iomanip>
#include <sstream>

#include "core/atomic_file.h"
#include "core/errors.h"

namespace calligraphy {

namespace fs = std::filesystem;

namespace {

// Everything that makes two trainings differ (the dataset is the embedded one or the run's own,
// which the caller's folder already names).
std::string keyOf(const StrokeTypeTrainingOptions& options) {
    return "epochs=" + std::to_string(options.epochs) +
           "\nper_type=" + std::to_string(options.perLabel) +
           "\nfakes=" + std::to_string(options.fakes) + "\nseed=" + std::to_string(options.seed) +
           "\n";
}

std::string threeDigits(double value) {
    std::ostringstream text;
    text << std::fixed << std::setprecision(3) << value;
    return text.str();
}

// The note, or one that says nothing.
StrokeTypeCacheNote tellOf(const StrokeTypeCacheNote& note) {
    return note ? note : [](const std::string&) {};
}

}  // namespace

std::optional<StrokeTypeClassifier> findCachedStrokeTypeClassifier(
    const fs::path& folder, const StrokeTypeTrainingOptions& options,
    const StrokeTypeCacheNote& note) {
    const fs::path path = strokeTypeClassifierPath(folder);
    const fs::path keyPath = folder / "stroke-types.key";
    if (!fs::exists(path) || !fs::exists(keyPath)) {
        return std::nullopt;
    }
    const std::vector<std::uint8_t> bytes = readFileBytes(keyPath);
    if (std::string(bytes.begin(), bytes.end()) != keyOf(options)) {
        tellOf(note)(
            "stroke-type classifier: the cached one was trained with other settings; "
            "training it again");
        return std::nullopt;
    }
    try {
        return loadStrokeTypeClassifier(path);
    } catch (const InputError& error) {
        tellOf(note)(std::string("stroke-type classifier: ") + error.what() +
                     "; training it again");
        return std::nullopt;
    }
}

StrokeTypeClassifier cachedStrokeTypeClassifier(const fs::path& folder,
                                                const StrokeDataset& dataset,
                                                const StrokeTypeTrainingOptions& options,
                                                const StrokeTypeCacheNote& note,
                                                const std::atomic<bool>* stop) {
    if (std::optional<StrokeTypeClassifier> cached =
            findCachedStrokeTypeClassifier(folder, options, note)) {
        return std::move(*cached);
    }
    const auto tell = tellOf(note);
    tell("stroke-type classifier: training on every stroke type and generated fakes");
    StrokeTypeClassifier classifier = trainStrokeTypeClassifier(
        dataset, options,
        [&](int epoch, int epochs, double accuracy) {
            tell("stroke-type classifier: epoch " + std::to_string(epoch) + "/" +
                 std::to_string(epochs) + ", held-out accuracy " + threeDigits(accuracy));
        },
        stop);
    if (stop == nullptr || !stop->load()) {
        fs::create_directories(folder);
        saveStrokeTypeClassifier(classifier, strokeTypeClassifierPath(folder));
        writeFileAtomically(folder / "stroke-types.key", keyOf(options));
    }
    return classifier;
}

}  // namespace calligraphy
