// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QString>

#include "learning/stroke_learner.h"
#include "session/session_results.h"

namespace calligraphy::ui {

/// What the Gallery panel exports, through the headless exports of engine/export (the same
/// files `--batch export` writes).
enum class GalleryExportKind {
    Sheet,             ///< the Fig. 10 contact sheet; .png, .svg or .pdf by the file's extension
    TrajectoriesCsv,   ///< the shown samples' trajectories in every frame, and their motion
    TrajectoriesJson,  ///< the same as JSON
    JointAngles,       ///< the arm's joint angles per time step of each sample's motion (CSV)
    GrblProgram,       ///< G-code (GRBL, board frame) writing the model's mean trajectory
    UArmProgram,       ///< the same for a uArm Swift Pro (its G-code dialect, base frame)
    DobotProgram,      ///< the same as a Dobot Magician continuous-path point list (CSV)
    WritingVideo,      ///< the arm writing the mean trajectory, rendered (.mp4, else .avi)
};

/// Writes one export of run `state` (atomically) with the code `--batch export` runs
/// (engine/export/run_exports.h, gallery_sheet.h; render/writing_video.h). The sheet is the
/// learner's gallery (sampled with the run's own seed, as RUN/<class>/gallery holds it); the
/// trajectory and joint exports are the shown `sample`'s strokes (same seed, same draws); the
/// program and the video write the model's mean trajectory. Call from a worker
/// thread (the video renders through OSMesa, tens of seconds). InputError with the reason.
void writeGalleryExport(GalleryExportKind kind, const LearnState& state,
                        const GallerySample& sample, const QString& path);

}  // namespace calligraphy::ui
