// SPDX-License-Identifier: Apache-2.0
#include "session/gallery_export.h"

#include <QTemporaryDir>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "export/gallery_sheet.h"
#include "export/run_exports.h"
#include "export/trajectory_export.h"
#include "learning/learned_model.h"
#include "learning/trajectory_model.h"
#include "render/writing_video.h"
#include "robot/writing_setup.h"

namespace calligraphy::ui {

void writeGalleryExport(GalleryExportKind kind, const LearnState& state,
                        const GallerySample& sample, const QString& path) {
    const std::filesystem::path out(path.toStdString());
    const StrokeClass stroke = state.settings.stroke;
    if (kind == GalleryExportKind::WritingVideo) {
        const StrokeTrajectory mean{bestModel(state).mean, state.settings.order};
        render::writeWritingVideo(defaultWritingSetup(), mean, out);
        return;
    }
    // The run exports read a run folder, as `--batch export` does: give them one with this
    // run's model.json, exactly what `--batch learn` would have written.
    QTemporaryDir run;
    if (!run.isValid()) {
        throw InputError("cannot make a temporary folder for the export");
    }
    const std::filesystem::path folder(run.path().toStdString());
    writeFileAtomically(learnedModelPath(folder, stroke), trajectoryModelJson(state));
    switch (kind) {
        case GalleryExportKind::Sheet:
            writeGallerySheet(folder, {stroke}, out);
            return;
        case GalleryExportKind::GrblProgram:
        case GalleryExportKind::UArmProgram:
        case GalleryExportKind::DobotProgram: {
            RunProgramOptions options;
            options.dialect = kind == GalleryExportKind::UArmProgram    ? ProgramDialect::UArm
                              : kind == GalleryExportKind::DobotProgram ? ProgramDialect::Dobot
                                                                        : ProgramDialect::Grbl;
            writeFileAtomically(out, exportRunProgram(folder, {stroke}, options));
            return;
        }
        default:
            break;
    }
    // The shown samples: the same seed draws the same trajectories (galleryTrajectories).
    TrajectoryChoice choice;
    choice.samples = static_cast<int>(sample.trajectories.size());
    choice.seed = sample.seed;
    const TrajectoryExport exported = exportRunTrajectories(folder, stroke, choice);
    if (kind == GalleryExportKind::TrajectoriesCsv) {
        writeFileAtomically(out, trajectoryExportCsv(exported));
    } else if (kind == GalleryExportKind::TrajectoriesJson) {
        writeFileAtomically(out, trajectoryExportJson(exported));
    } else {
        writeFileAtomically(out, jointAnglesCsv(exported));
    }
}

}  // namespace calligraphy::ui
