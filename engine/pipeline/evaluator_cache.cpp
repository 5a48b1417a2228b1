// SPDX-License-Identifier: Apache-2.0
#include "pipeline/evaluator_cache.h"

#include <cstdio>
#include <sstream>
#include <vector>

#include <zlib.h>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/run_folder_layout.h"
#include "evaluation/model_file.h"
#include "strokes/embedded_dataset.h"

namespace calligraphy {

namespace fs = std::filesystem;

namespace {

std::uint32_t crc32Of(const std::uint8_t* data, std::size_t size) {
    uLong crc = ::crc32(0L, Z_NULL, 0);
    // zlib takes uInt lengths: feed large buffers in pieces.
    while (size > 0) {
        const auto piece = static_cast<uInt>(std::min<std::size_t>(size, 1u << 30));
        crc = ::crc32(crc, data, piece);
        data += piece;
        size -= piece;
    }
    return static_cast<std::uint32_t>(crc);
}

std::uint64_t fnv1a64(const std::string& text) {
    std::uint64_t hash = 0xcbf29ce484222325ull;
    for (const char c : text) {
        hash ^= static_cast<unsigned char>(c);
        hash *= 0x100000001b3ull;
    }
    return hash;
}

}  // namespace

DatasetIdentity identifyDataset(const std::string& setting) {
    DatasetIdentity identity;
    identity.setting = setting;
    if (setting == "embedded") {
        const std::uint8_t* begin = embeddedDatasetBegin();
        const auto size = static_cast<std::size_t>(embeddedDatasetEnd() - begin);
        identity.crc32 = crc32Of(begin, size);
        identity.size = size;
    } else {
        const std::vector<std::uint8_t> bytes = readFileBytes(setting);
        identity.crc32 = crc32Of(bytes.data(), bytes.size());
        identity.size = bytes.size();
    }
    return identity;
}

EvaluatorCacheKey evaluatorCacheKey(const DatasetIdentity& dataset,
                                    const TrainingOptions& options) {
    std::ostringstream text;
    char crc[16];
    std::snprintf(crc, sizeof crc, "%08x", static_cast<unsigned>(dataset.crc32));
    text.precision(17);
    text << "dataset_crc32=" << crc << "\n"
         << "dataset_size=" << dataset.size << "\n"
         << "epochs=" << options.maxEpochs << "\n"
         << "batch=" << options.batchSize << "\n"
         << "patience=" << options.patience << "\n"
         << "learning_rate=" << static_cast<double>(options.learningRate) << "\n"
         << "validation_fraction=" << options.validationFraction << "\n"
         << "seed=" << options.seed << "\n"
         << "model_format=" << kModelFormatVersion << "\n";
    EvaluatorCacheKey key;
    key.description = text.str();
    char hash[24];
    std::snprintf(hash, sizeof hash, "%016llx",
                  static_cast<unsigned long long>(fnv1a64(key.description)));
    key.hash = hash;
    return key;
}

EvaluatorCache::EvaluatorCache(fs::path root, EvaluatorCacheKey key)
    : root_(std::move(root)), key_(std::move(key)) {}

fs::path EvaluatorCache::modelPath(StrokeClass stroke) const {
    return evaluatorPath(folder(), stroke);
}

std::optional<StrokeEvaluator> EvaluatorCache::find(StrokeClass stroke) const {
    const fs::path path = modelPath(stroke);
    if (!fs::exists(path)) {
        return std::nullopt;
    }
    try {
        return loadEvaluator(path);
    } catch (const InputError&) {
        return std::nullopt;
    }
}

void EvaluatorCache::store(StrokeEvaluator& evaluator) const {
    writeFileAtomically(evaluatorCacheKeyFile(folder()), key_.description);
    saveEvaluator(evaluator, modelPath(evaluator.strokeClass()));
}

}  // namespace calligraphy
