// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "evaluation/stroke_type_classifier.h"
#include "learning/stroke_type_training.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy {

/// What the cache tells its caller while it works ("training on every stroke type…", "epoch 3/8,
/// held-out accuracy 0.912", why a cached file was not used).
using StrokeTypeCacheNote = std::function<void(const std::string&)>;

/// The stroke-type classifier kept in a folder between runs (the main job's evaluator cache, the
/// studio's cache folder): FOLDER/stroke-types.cls, and beside it stroke-types.key naming the
/// options it was trained with. Loads it when the key matches `options`; otherwise — absent,
/// trained with other options, or damaged (`note` says which) — trains it on `dataset` (≈ 17 s
/// on two cores) and saves both atomically, so that an interrupted save never leaves a file
/// that loads. A training stopped by `stop` is returned as it stands and not saved.
/// The classifier cached in `folder` for these options, or nothing (absent, trained with other
/// options, or damaged: `note` says which of the last two).
std::optional<StrokeTypeClassifier> findCachedStrokeTypeClassifier(
    const std::filesystem::path& folder, const StrokeTypeTrainingOptions& options,
    const StrokeTypeCacheNote& note = {});

StrokeTypeClassifier cachedStrokeTypeClassifier(const std::filesystem::path& folder,
                                                const StrokeDataset& dataset,
                                                const StrokeTypeTrainingOptions& options,
                                                const StrokeTypeCacheNote& note = {},
                                                const std::atomic<bool>* stop = nullptr);

}  // namespace calligraphy
