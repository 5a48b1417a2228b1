// SPDX-License-Identifier: Apache-2.0
// Steps 5, 6 and 8 of the main job: style variants, renders of the arm writing, the report.

#include <algorithm>

#include "core/run_folder_layout.h"
#include "io/color_image_file.h"
#include "pipeline/main_job_steps.h"
#include "pipeline/run_report.h"
#include "render/gl_proc_loader.h"
#include "render/writing_render.h"

namespace calligraphy {

namespace fs = std::filesystem;

void findStylesStep(MainJobContext& job) {
    job.progress.beginStep(5, kMainJobSteps, "galleries",
                           "style variants: the learner's, else k-means (k = " +
                               std::to_string(job.config.gallery.styles) + ")",
                           0);
    for (ClassRunResult& result : job.results.classes) {
        if (result.failure.empty() &&
            result.gallery.size() >= static_cast<std::size_t>(job.config.gallery.styles)) {
            result.styles = findStyleVariants(result.gallery, job.config.gallery.styles);
        }
    }
}

// Renders of the arm writing each class's best stroke (the model's mean trajectory), headless
// through OSMesa. A renderer failure (no OpenGL 3.3 context on this machine) is reported in the
// report and does not fail the run: everything else is still worth having.
void renderClassesStep(MainJobContext& job) {
    const RenderConfig& render = job.config.render;
    RunResults& results = job.results;
    if (!render.enabled) {
        job.progress.beginStep(6, kMainJobSteps, "renders", "off (render.enabled is false)", 0);
        results.renderNote = "Renders of the arm writing were switched off (render.enabled).";
        return;
    }
    job.progress.beginStep(6, kMainJobSteps, "renders",
                           std::to_string(render.width) + "×" + std::to_string(render.height) +
                               " at t = " + fixedDigits(render.moment, 2),
                           static_cast<double>(results.classes.size()));
    render::WritingRenderOptions options;
    options.width = render.width;
    options.height = render.height;
    const RunFolderLayout layout(job.options.out);
    const fs::path runFolder = layout.learnFolders();
    for (std::size_t i = 0; i < results.classes.size(); ++i) {
        ClassRunResult& result = results.classes[i];
        if (!result.failure.empty()) {
            continue;
        }
        const std::string id = strokeClassId(result.stroke);
        const fs::path png = layout.render(id);
        const std::vector<StrokeClass>& elsewhere = job.options.rendersMadeElsewhere;
        if (std::find(elsewhere.begin(), elsewhere.end(), result.stroke) != elsewhere.end() &&
            fs::exists(png)) {
            result.render = png;
            job.progress.update(static_cast<double>(i + 1), id + " → " + png.string());
            continue;
        }
        try {
            writeColorPngFile(
                render::renderLearnedStroke(runFolder, result.stroke, render.moment, options), png);
            result.render = png;
            job.progress.update(static_cast<double>(i + 1), id + " → " + png.string());
        } catch (const render::GlError& error) {
            results.renderNote =
                std::string("No render of the arm writing: the 3D renderer could not run here (") +
                error.what() + ").";
            job.progress.note("renders: " + results.renderNote);
            break;
        } catch (const std::exception& error) {
            job.fail(result, "render", error.what());
        }
    }
}

void writeReportStep(MainJobContext& job) {
    const RunFolderLayout layout(job.options.out);
    job.progress.beginStep(8, kMainJobSteps, "report", layout.report().string(), 0);
    job.results.totalSeconds = job.progress.elapsedSeconds();
    writeRunReport(job.results, layout.folder());
    job.progress.note("report: " + layout.report().string() + ", " + layout.summary().string() +
                      ", " + layout.figures().string() + "/");
}

}  // namespace calligraphy
