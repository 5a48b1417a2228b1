// SPDX-License-Identifier: Apache-2.0
// The one owner of a run folder's and a learn folder's file names (core/run_folder_layout.h):
// every name as it has always been on disk, so that scripts and the runs of earlier versions
// keep working.

#include <gtest/gtest.h>

#include "core/run_folder_layout.h"

using namespace calligraphy;
namespace fs = std::filesystem;

TEST(RunFolderLayout, ALearnFolderKeepsItsNames) {
    const LearnFolderLayout learn("L");
    EXPECT_EQ(learn.history(), fs::path("L/history.csv"));
    EXPECT_EQ(learn.model(), fs::path("L/model.json"));
    EXPECT_EQ(learn.checkpoint(), fs::path("L/checkpoint"));
    EXPECT_EQ(learn.quality(), fs::path("L/quality.json"));
    EXPECT_EQ(learn.styles(), fs::path("L/styles.json"));
    EXPECT_EQ(learn.styleFolder(0), fs::path("L/styles/1"));
    EXPECT_EQ(learn.styleSample(1, 9), fs::path("L/styles/2/09.png"));
    EXPECT_EQ(learn.gallerySheet(), fs::path("L/gallery.png"));
    EXPECT_EQ(learn.gallerySample(24), fs::path("L/gallery/024.png"));
    EXPECT_EQ(learn.stagesSheet(), fs::path("L/stages.png"));
    EXPECT_EQ(learn.stage(15), fs::path("L/stages/15.png"));
    // Relative names, as the main job's tasks bundle them.
    EXPECT_EQ(LearnFolderLayout({}).quality(), fs::path("quality.json"));
}

TEST(RunFolderLayout, ARunFolderKeepsItsNames) {
    const RunFolderLayout run("R");
    EXPECT_EQ(run.config(), fs::path("R/config.json"));
    EXPECT_EQ(run.summary(), fs::path("R/summary.json"));
    EXPECT_EQ(run.timings(), fs::path("R/timings.json"));
    EXPECT_EQ(run.report(), fs::path("R/report.html"));
    EXPECT_EQ(run.figures(), fs::path("R/figures"));
    EXPECT_EQ(run.learnFolders(), fs::path("R/run"));
    EXPECT_EQ(run.learn("heng").model(), fs::path("R/run/heng/model.json"));
    EXPECT_EQ(run.evaluators(), fs::path("R/evaluators"));
    EXPECT_EQ(run.verification(), fs::path("R/verification"));
    EXPECT_EQ(run.render("na"), fs::path("R/renders/na.png"));
    EXPECT_EQ(run.characters(), fs::path("R/characters"));
    EXPECT_EQ(evaluatorCacheKeyFile("C"), fs::path("C/key.txt"));
    // A fresh run replaces what the job owns, and only that (never the evaluator cache).
    EXPECT_EQ(run.ownedFolders(), (std::vector<fs::path>{"R/run", "R/figures", "R/verification",
                                                         "R/renders", "R/characters"}));
    EXPECT_EQ(run.ownedFiles(),
              (std::vector<fs::path>{"R/report.html", "R/summary.json", "R/timings.json"}));
}

TEST(RunFolderLayout, TheFiguresKeepTheirNames) {
    const std::pair<ClassFigure, const char*> figures[] = {
        {ClassFigure::Verification, "fig6_na.png"}, {ClassFigure::Stages, "fig7_na.png"},
        {ClassFigure::Fitness, "fig8_na.png"},      {ClassFigure::Gallery, "fig10_na.png"},
        {ClassFigure::Styles, "fig11_na.png"},      {ClassFigure::WidthProfile, "width_na.png"},
        {ClassFigure::MeanPath, "path_na.png"},     {ClassFigure::Render, "render_na.png"},
    };
    for (const auto& [figure, name] : figures) {
        EXPECT_EQ(figureName(figure, "na"), name);
    }
    EXPECT_EQ(figureName(OverviewFigure::Verification), "fig6_verification.png");
    EXPECT_EQ(figureName(OverviewFigure::Stages), "fig7_stages.png");
    EXPECT_EQ(figureName(OverviewFigure::Fitness), "fig8_fitness.png");
}
