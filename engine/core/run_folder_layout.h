// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace calligraphy {

/// Every file name of a learn folder, in one place: what `--batch learn --out DIR` writes, and
/// each class's folder of a main job's run (RunFolderLayout::learn). The names are a public
/// interface (scripts, the studio, old runs): they never change.
///
///   history.csv   the fitness per generation        model.json   the final trajectory model
///   checkpoint    the learner's state (resumable)   quality.json written last: "finished"
///   styles.json   the learnt styles (class fitness) styles/K/NN.png   their samples
///   gallery.png   the gallery's sheet               gallery/NNN.png  its samples, from 000
///   stages.png    the learning stages' sheet        stages/NN.png    the stages, from 01
class LearnFolderLayout {
  public:
    explicit LearnFolderLayout(std::filesystem::path folder) : folder_(std::move(folder)) {}

    const std::filesystem::path& folder() const { return folder_; }
    std::filesystem::path history() const { return folder_ / "history.csv"; }
    std::filesystem::path model() const { return folder_ / "model.json"; }
    std::filesystem::path checkpoint() const { return folder_ / "checkpoint"; }
    std::filesystem::path quality() const { return folder_ / "quality.json"; }
    std::filesystem::path styles() const { return folder_ / "styles.json"; }
    std::filesystem::path stylesFolder() const { return folder_ / "styles"; }
    /// styles/K/, K from 1 for `index` 0.
    std::filesystem::path styleFolder(std::size_t index) const {
        return stylesFolder() / std::to_string(index + 1);
    }
    /// styles/K/NN.png: sample `sample` (from 0) of style `index` (from 0).
    std::filesystem::path styleSample(std::size_t index, int sample) const {
        return styleFolder(index) / numberedPng(sample, 2);
    }
    std::filesystem::path gallerySheet() const { return folder_ / "gallery.png"; }
    /// gallery/NNN.png, `index` from 0.
    std::filesystem::path gallerySample(int index) const {
        return folder_ / "gallery" / numberedPng(index, 3);
    }
    std::filesystem::path stagesSheet() const { return folder_ / "stages.png"; }
    /// stages/NN.png, `stage` from 1.
    std::filesystem::path stage(int stage) const {
        return folder_ / "stages" / numberedPng(stage, 2);
    }

    /// "007.png" for (7, 3): the numbered images of a learn folder's galleries and stages.
    static std::string numberedPng(int value, int width);

  private:
    std::filesystem::path folder_;
};

/// Every file name of a main job's run folder (`--batch run --out DIR`), in one place; each
/// class's learn folder is learn(id) (LearnFolderLayout). Names never change (see above).
///
///   config.json  the configuration run with      summary.json  the results, machine-readable
///   timings.json each class's learning seconds    report.html   the self-contained report
///   figures/     every figure of the report       run/<class>/  each class's learn folder
///   evaluators/<key>/  the evaluator cache (key.txt says what the key stands for)
///   verification/  renders/  characters/          each step's own files
class RunFolderLayout {
  public:
    explicit RunFolderLayout(std::filesystem::path folder) : folder_(std::move(folder)) {}

    const std::filesystem::path& folder() const { return folder_; }
    std::filesystem::path config() const { return folder_ / "config.json"; }
    std::filesystem::path summary() const { return folder_ / "summary.json"; }
    std::filesystem::path timings() const { return folder_ / "timings.json"; }
    std::filesystem::path report() const { return folder_ / "report.html"; }
    std::filesystem::path figures() const { return folder_ / "figures"; }
    /// The folder of the classes' learn folders: what `write-text --models` and the studio read.
    std::filesystem::path learnFolders() const { return folder_ / "run"; }
    LearnFolderLayout learn(std::string_view classId) const {
        return LearnFolderLayout(learnFolders() / std::string(classId));
    }
    std::filesystem::path evaluators() const { return folder_ / "evaluators"; }
    std::filesystem::path verification() const { return folder_ / "verification"; }
    std::filesystem::path renders() const { return folder_ / "renders"; }
    /// renders/<class>.png
    std::filesystem::path render(std::string_view classId) const {
        return renders() / (std::string(classId) + ".png");
    }
    std::filesystem::path characters() const { return folder_ / "characters"; }

    /// The folders and the files the main job owns at the top of its run folder: what a fresh
    /// run replaces (never the evaluator cache, nor anything else found there).
    std::vector<std::filesystem::path> ownedFolders() const {
        return {learnFolders(), figures(), verification(), renders(), characters()};
    }
    std::vector<std::filesystem::path> ownedFiles() const {
        return {report(), summary(), timings()};
    }

  private:
    std::filesystem::path folder_;
};

/// The report's figures, RunFolderLayout::figures()/<name>: each class's, and the overviews of
/// all classes. The names are the paper's figure numbers where the figure is one of its.
enum class ClassFigure {
    Verification,  ///< fig6_<class>.png: scores of graded strokes (Fig. 6)
    Stages,        ///< fig7_<class>.png: the learning stages (Fig. 7)
    Fitness,       ///< fig8_<class>.png: fitness per generation (Fig. 8)
    Gallery,       ///< fig10_<class>.png: the final gallery (Fig. 10)
    Styles,        ///< fig11_<class>.png: the style variants (Fig. 11)
    WidthProfile,  ///< width_<class>.png: the width along the stroke
    MeanPath,      ///< path_<class>.png: the best model's mean path
    Render,        ///< render_<class>.png: the arm writing
};
enum class OverviewFigure {
    Verification,  ///< fig6_verification.png
    Stages,        ///< fig7_stages.png
    Fitness,       ///< fig8_fitness.png
};
std::string figureName(ClassFigure figure, std::string_view classId);
std::string figureName(OverviewFigure figure);

/// An evaluator cache folder's description of its key (RunFolderLayout::evaluators).
inline std::filesystem::path evaluatorCacheKeyFile(const std::filesystem::path& cacheFolder) {
    return cacheFolder / "key.txt";
}

}  // namespace calligraphy
