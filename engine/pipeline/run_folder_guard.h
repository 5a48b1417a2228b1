// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>

namespace calligraphy {

/// The writers' guards: a folder is one of the project's run folders only by the mark the
/// project writes into it (core/folder_lock.h, FOLDER/.calligraphy-run: a format line with its
/// version, and the kind of run). Call before anything is deleted or written, then take the
/// folder's lock and call markRunFolder.
///
/// What a writer may take:
///  - a path that does not exist, or an empty folder (its lock, the run-folder mark and the
///    project's own temporaries do not count);
///  - a folder with the mark of the same kind;
///  - a folder made before the mark existed, recognised by what only this project writes
///    there (see below) — the mark is written into it when it is taken.
/// Anything else is the user's: InputError (exit status 2) naming the folder and the first
/// thing in it, with nothing touched: a file ("exists and is not a folder"), a folder of
/// another kind of run, or a non-empty folder without the mark.

/// `run --out DIR` (the main job, which replaces run/, figures/, verification/, renders/,
/// characters/ and the report). Besides the above it takes a folder holding only an evaluator
/// cache (evaluators/). A folder of an earlier version is recognised by its config.json being
/// exactly the configuration file a run writes (byte for byte what the configuration it holds
/// writes back); a user's own config.json, however named, is not.
void checkMainJobFolder(const std::filesystem::path& out);

/// `learn --out RUN` (which writes RUN/<class>/ and replaces a class's styles/, gallery/ and
/// results). A folder of an earlier version is recognised by each thing in it being a folder
/// named by a stroke class that holds a learning checkpoint of this project (its file begins
/// with the checkpoint magic) or nothing but the project's temporaries.
void checkLearnFolder(const std::filesystem::path& run);

/// Writes `kind`'s mark into `folder` (which the caller holds the lock of) when it has none.
void markRunFolder(const std::filesystem::path& folder, const char* kind);

inline constexpr const char* kMainJobFolderKind = "run";
inline constexpr const char* kLearnFolderKind = "learn";

}  // namespace calligraphy
