// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "evaluation/evaluator_training.h"
#include "evaluation/stroke_evaluator.h"
#include "strokes/stroke_class.h"

namespace calligraphy {

/// What identifies the data an evaluator learnt from: the dataset file's bytes (the embedded
/// file's for "embedded"), so the same data reached through another path still hits the cache
/// and any change to the data misses it.
struct DatasetIdentity {
    std::string setting;      ///< "embedded" or the file's path (for people; not in the key)
    std::uint32_t crc32 = 0;  ///< zlib CRC-32 of the whole file
    std::uint64_t size = 0;   ///< bytes
};

/// Reads the dataset file (or the embedded bytes) and checksums it; InputError naming the file
/// when it cannot be read.
DatasetIdentity identifyDataset(const std::string& setting);

/// The key of a set of trained evaluators: the dataset's checksum and size, every training
/// setting that changes the weights (epochs, batch, patience, learning rate, validation
/// fraction, seed) and the model file's format version. `description` is that text, one
/// `name=value` per line; `hash` is its FNV-1a 64-bit hash in 16 hex digits, the cache's
/// folder name.
struct EvaluatorCacheKey {
    std::string description;
    std::string hash;
};

EvaluatorCacheKey evaluatorCacheKey(const DatasetIdentity& dataset, const TrainingOptions& options);

/// Trained evaluators kept between runs: ROOT/<hash>/<class>.cae (the layout
/// `train-evaluator --out` writes, so `score --models ROOT/<hash>` works on it) and
/// ROOT/<hash>/key.txt (the key's description). ROOT is DIR/evaluators by default, or a shared
/// folder (config evaluator.cache, `run --cache DIR`) that several runs reuse.
class EvaluatorCache {
  public:
    EvaluatorCache(std::filesystem::path root, EvaluatorCacheKey key);

    const EvaluatorCacheKey& key() const { return key_; }
    std::filesystem::path folder() const { return root_ / key_.hash; }
    std::filesystem::path modelPath(StrokeClass stroke) const;

    /// The cached evaluator of a class, or nothing when there is none. A cached file that no
    /// longer loads (damaged, or written by an incompatible build) counts as absent, so it is
    /// trained again rather than failing the run.
    std::optional<StrokeEvaluator> find(StrokeClass stroke) const;
    /// Saves a trained evaluator (atomically) with the key's description beside it.
    void store(StrokeEvaluator& evaluator) const;

  private:
    std::filesystem::path root_;
    EvaluatorCacheKey key_;
};

}  // namespace calligraphy
