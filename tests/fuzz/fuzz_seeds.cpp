// SPDX-License-Identifier: Apache-2.0
// Writes the fuzzers' seed corpora that the repository holds no real file of, made by the
// engine's own writers from real data: a small dataset file (the first characters of the
// shipped one), an evaluator model, learning checkpoints and a model.json of a short real run,
// studio projects' project.json, and a brush profile. The repository's own files (configs,
// trajectories, golden photos, the full dataset) are copied beside them by tools/fuzz.sh.
//   fuzz_seeds OUT_DIR

#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "calibration/brush_profile_file.h"
#include "core/atomic_file.h"
#include "core/file_bundle.h"
#include "evaluation/model_file.h"
#include "learning/learn_checkpoint.h"
#include "learning/learned_model.h"
#include "learning/practice_log.h"
#include "learning/studio_project.h"
#include "robot/stroke_writer.h"
#include "strokes/dataset_file.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

using namespace calligraphy;
namespace fs = std::filesystem;

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: fuzz_seeds OUT_DIR\n");
        return 2;
    }
    const fs::path out = argv[1];

    // Machine programs (fuzz_machine_program.cpp's lines): a GRBL stroke, a uArm one with an ink
    // dip and an offset, a Dobot one with two strokes.
    writeFileAtomically(out / "machine_program" / "grbl.txt",
                        std::string("0,0,0.5,3000,0.25,0.001\n0,0,-10,120,120,30\n0,0,0\n"
                                    "10,10,0\n10,60,5\n10,60,-1\n40,61,-2\n80,62,-1.5\n"
                                    "100,60,-0.5\n100,60,5\n"));
    writeFileAtomically(out / "machine_program" / "uarm.txt",
                        std::string("1,1,0.5,3000,0.25,0.01\n100,-200,-20,400,200,80\n"
                                    "150,-60,0\n20,30,0\n10,60,5\n10,60,-1\n60,61,-2\n"
                                    "100,60,5\n"));
    writeFileAtomically(out / "machine_program" / "dobot.txt",
                        std::string("2,0,0,2000,0.5,0.002\n-300,-300,-10,300,300,60\n0,0,0\n"
                                    "0,0,0\n10,10,5\n10,10,-1\n50,50,-1\n50,50,5\n0\n"
                                    "60,10,5\n60,10,-2\n60,50,5\n"));
    // `dataset build`'s inputs (fuzz_dataset_build.cpp): the names file, NUL, 一.json.
    writeFileAtomically(
        out / "dataset_build" / "one-stroke.txt",
        std::string(R"({"names": {"一": ["横"]}, "sources": {"cnchar-order": "1"}})") +
            std::string(1, '\0') +
            R"({"strokes": ["M 100 480 Q 500 470 900 480 L 900 520 C 600 530 400 530 100 520 Z"],)"
            R"( "medians": [[[100, 500], [500, 498], [900, 500]]]})");
    writeFileAtomically(out / "dataset_build" / "two-names.txt",
                        std::string(R"({"names": {"一": ["横", "竖"], "二": ["横", "横"]}})") +
                            std::string(1, '\0') +
                            R"({"strokes": ["M 1 1 L 2 2 Z", "M 3 3 L 4 4 Z"],)"
                            R"( "medians": [[[1, 1], [2, 2]], [[3, 3], [4, 4]]]})");

    const StrokeDataset& full = defaultDataset();
    std::vector<CharacterRecord> some(full.characters().begin(), full.characters().begin() + 12);
    const StrokeDataset small(full.provenance(), full.strokeNames(), some);
    writeFileAtomically(out / "dataset_file" / "small.csds", encodeDataset(small));
    const StrokeDataset bare({}, full.strokeNames(), {some.begin(), some.begin() + 2});
    writeFileAtomically(out / "dataset_file" / "bare.csds", encodeDataset(bare));

    StrokeEvaluator evaluator(StrokeClass::Heng);  // initialised weights, as training starts
    writeFileAtomically(out / "model_file" / "heng.cae", encodeEvaluator(evaluator));

    LearnSettings settings;
    settings.generations = 3;
    settings.populationSize = 4;
    settings.samples = 2;
    settings.fitness = FitnessKind::Paper;  // a seed checkpoint needs no classifier
    const auto writer = makeStrokeWriter(WriterKind::Kinematic);
    StrokeLearner learner(settings, *writer, evaluator);
    learner.start();
    writeFileAtomically(out / "checkpoint" / "generation-0", encodeCheckpoint(learner.state()));
    learner.step();
    writeFileAtomically(out / "checkpoint" / "generation-1", encodeCheckpoint(learner.state()));
    learner.step();
    learner.step();
    writeFileAtomically(out / "checkpoint" / "finished", encodeCheckpoint(learner.state()));
    writeFileAtomically(out / "learned_model" / "model.json", trajectoryModelJson(learner.state()));
    // A learning checkpoint as calligraphy-mpi's ranks send it: the class folder's files.
    const FileBundle bundle{{"run/heng/checkpoint", std::string(80, 'c')},
                            {"run/heng/gallery/000.png", "png"},
                            {"cache/key.txt", "epochs=1\n"}};
    writeFileAtomically(out / "file_bundle" / "checkpoint", encodeFileBundle(bundle));

    // Studio projects, saved by the studio's own writer (what Save Project runs): one holding
    // the evaluator and two runs, one empty with other settings. Only their project.json is a
    // seed; the folders stay outside the corpus (libFuzzer reads a corpus folder recursively).
    StudioProject project;
    project.evaluators[StrokeClass::Heng] =
        std::make_shared<const std::vector<std::uint8_t>>(encodeEvaluator(evaluator));
    project.runs = {learner.state(), learner.state()};
    project.learnSettings = settings;
    project.trainingOptions.maxEpochs = 12;
    writeStudioProject(out / "projects" / "full", project);
    StudioProject empty;
    empty.learnSettings.stroke = StrokeClass::HengZheGou;
    empty.learnSettings.order = PointOrder::SortedXY;
    empty.learnSettings.writer = WriterKind::Simulated;
    empty.learnSettings.seed = 18446744073709551615u;
    writeStudioProject(out / "projects" / "empty", empty);
    for (const char* name : {"full", "empty"}) {
        fs::create_directories(out / "project_file");
        fs::copy_file(out / "projects" / name / "project.json",
                      out / "project_file" / (std::string(name) + ".json"));
    }

    // A practice log as the studio keeps it: one session, an accepted and a rejected stroke.
    PracticeAttempt attempt;
    attempt.character = "永";
    attempt.stroke = 1;
    attempt.type = "heng";
    attempt.accepted = true;
    attempt.problem = "none";
    attempt.readsAs = "heng";
    attempt.score = 0.8;
    attempt.percentile = 40.0;
    attempt.brushPercentile = 55.0;
    attempt.robotScore = 0.9;
    attempt.startSeconds = 1.0;
    attempt.seconds = 0.5;
    attempt.points = {{100, 600, 0.5, 1.0}, {500, 610, 0.6, 1.5}};
    PracticeAttempt missed = attempt;
    missed.accepted = false;
    missed.problem = "backwards";
    missed.score.reset();
    writeFileAtomically(
        out / "practice_log" / "one-session.json",
        practiceLogJson({{"student", "2026-12-22T09:30:00+08:00", {attempt, missed}}}));

    BrushProfileRecord brush;
    brush.profile = {0.6, 0.8};
    brush.measurements = {{1.0, 1.2}, {2.0, 2.1}};
    brush.rmsError = 0.01;
    brush.source = "seed";
    writeFileAtomically(out / "brush_profile" / "brush.json", brushProfileJson(brush));

    // JPEG seeds for the image readers (the repository's pictures are PNG): a stroke photo
    // re-encoded, whole and cut short.
    const std::string source =
        std::string(CALLIGRAPHY_SOURCE_DIR) + "/tests/robot/golden/na-simulated.png";
    const cv::Mat photo = cv::imread(source, cv::IMREAD_COLOR);
    std::vector<std::uint8_t> jpeg;
    if (photo.empty() || !cv::imencode(".jpg", photo, jpeg)) {
        std::fprintf(stderr, "fuzz_seeds: cannot make a JPEG of %s\n", source.c_str());
        return 1;
    }
    for (const char* harness : {"image_import", "calibration_photo"}) {
        writeFileAtomically(out / harness / "na-simulated.jpg", jpeg);
    }
    cv::Mat thumbnail;
    cv::resize(photo, thumbnail, cv::Size(64, 64));
    cv::imencode(".jpg", thumbnail, jpeg);
    writeFileAtomically(out / "image_import" / "small.jpg", jpeg);
    jpeg.resize(jpeg.size() / 2);
    writeFileAtomically(out / "image_import" / "truncated.jpg", jpeg);
    // The other formats the readers accept (io/image_format.h), so their decoders are fuzzed too.
    cv::Mat grey;
    cv::cvtColor(thumbnail, grey, cv::COLOR_BGR2GRAY);
    const std::vector<std::pair<const char*, cv::Mat>> formats = {{".bmp", thumbnail},
                                                                  {".tiff", thumbnail},
                                                                  {".ppm", thumbnail},
                                                                  {".pgm", grey},
                                                                  {".pbm", grey}};
    for (const auto& [extension, picture] : formats) {
        std::vector<std::uint8_t> encoded;
        if (!cv::imencode(extension, picture, encoded)) {
            std::fprintf(stderr, "fuzz_seeds: cannot encode a %s\n", extension);
            return 1;
        }
        writeFileAtomically(out / "image_import" / (std::string("small") + extension), encoded);
    }
    return 0;
}
