#include "learning/learning_run_folder.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/image_grid.h"
#include "core/json_reading.h"
#include "io/image_file.h"
#include "learning/learn_checkpoint.h"
#include "strokes/training_sets.h"

namespace calligraphy {

namespace fs = std::filesystem;

namespace {

std::string historyCsv(const LearnState& state) {
    std::ostringstream csv;
    csv << "generation,mean,min,max,best\n" << std::setprecision(9);
    for (const DeLogLine& line : state.history) {
        csv << line.generation << "," << line.mean << "," << line.min << "," << line.max << ","
            << line.best << "\n";
    }
    return csv.str();
}

std::string numbered(int value, int width) {
    std::ostringstream name;
    name << std::setw(width) << std::setfill('0') << value << ".png";
    return name.str();
}

// The first 25 real test strokes of the class: the diversity the gallery is compared with.
std::vector<GrayImage> realStrokes(const StrokeDataset& dataset, StrokeClass stroke) {
    std::vector<SampleSpec> test = selectClassSamples(dataset, stroke).test;
    test.resize(std::min<std::size_t>(test.size(), 25));
    return renderSamples(dataset, test);
}

std::string qualityJson(StrokeClass stroke, const LearningQuality& quality) {
    std::ostringstream json;
    json << std::setprecision(6) << "{\n  \"class\": \"" << strokeClassInfo(stroke).id
         << "\",\n  \"gallery_mean_score\": " << quality.galleryMeanScore
         << ",\n  \"recognised_as_class\": " << quality.recognisedAsClass
         << ",\n  \"gallery_mean_pairwise_difference\": " << quality.galleryPairwiseDifference
         << ",\n  \"real_mean_pairwise_difference\": " << quality.realPairwiseDifference
         << ",\n  \"read_as\": {";
    for (const StrokeClassInfo& info : strokeClassTable()) {
        json << "\"" << info.id << "\": " << quality.readAs[static_cast<std::size_t>(info.stroke)]
             << ", ";
    }
    json << "\"none\": " << quality.readAsNone << "}\n}\n";
    return json.str();
}

}  // namespace

fs::path learningClassFolder(const fs::path& run, StrokeClass stroke) {
    return run / std::string(strokeClassInfo(stroke).id);
}

LearningQuality writeLearningResults(const fs::path& folder, StrokeLearner& learner,
                                     const StrokeTypeCheck& typeCheck, const StrokeDataset& dataset,
                                     int galleryCount, std::vector<GrayImage>* galleryOut) {
    const LearnState& state = learner.state();
    writeFileAtomically(folder / "history.csv", historyCsv(state));
    writeFileAtomically(folder / "model.json", trajectoryModelJson(state));
    std::vector<double> scores;
    const std::vector<GrayImage> gallery = learner.gallery(galleryCount, &scores);
    for (std::size_t i = 0; i < gallery.size(); ++i) {
        writePngFile(gallery[i], folder / "gallery" / numbered(static_cast<int>(i), 3));
    }
    for (std::size_t k = 0; k < state.stages.size(); ++k) {
        writePngFile(state.stages[k], folder / "stages" / numbered(static_cast<int>(k + 1), 2));
    }
    writePngFile(tileImages(gallery, 5, 3), folder / "gallery.png");
    writePngFile(tileImages(state.stages, 15, 3), folder / "stages.png");
    double sum = 0;
    for (const double s : scores) {
        sum += s;
    }
    const StrokeClass stroke = state.settings.stroke;
    LearningQuality quality;
    quality.galleryMeanScore = scores.empty() ? 0.0 : sum / static_cast<double>(scores.size());
    for (const std::optional<StrokeClass>& verdict : typeCheck.classify(gallery)) {
        ++(verdict ? quality.readAs[static_cast<std::size_t>(*verdict)] : quality.readAsNone);
    }
    quality.recognisedAsClass = gallery.empty() ? 0.0
                                                : quality.readAs[static_cast<std::size_t>(stroke)] /
                                                      static_cast<double>(gallery.size());
    quality.galleryPairwiseDifference = meanPairwiseDifference(gallery);
    quality.realPairwiseDifference = meanPairwiseDifference(realStrokes(dataset, stroke));
    // Last: its presence marks the folder as a finished run.
    writeFileAtomically(folder / "quality.json", qualityJson(stroke, quality));
    if (galleryOut != nullptr) {
        *galleryOut = gallery;
    }
    return quality;
}

std::string describeMisreadings(const LearningQuality& quality, StrokeClass stroke) {
    std::vector<std::pair<int, std::string>> misreadings;
    for (const StrokeClassInfo& info : strokeClassTable()) {
        const int count = quality.readAs[static_cast<std::size_t>(info.stroke)];
        if (info.stroke != stroke && count > 0) {
            misreadings.emplace_back(count, std::string(info.hanzi) + " " + std::string(info.id));
        }
    }
    if (quality.readAsNone > 0) {
        misreadings.emplace_back(quality.readAsNone, "unrecognised");
    }
    std::stable_sort(misreadings.begin(), misreadings.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    std::string text;
    for (const auto& [count, name] : misreadings) {
        text += (text.empty() ? "" : ", ") + name + " " + std::to_string(count);
    }
    return text;
}

bool isFinishedLearningFolder(const fs::path& folder) {
    return fs::exists(folder / "quality.json");
}

LearningQuality readLearningQuality(const fs::path& folder) {
    const fs::path file = folder / "quality.json";
    const auto json = readOutsideJson(file, file.string());
    try {
        LearningQuality quality;
        quality.galleryMeanScore = json.at("gallery_mean_score").get<double>();
        quality.recognisedAsClass = json.at("recognised_as_class").get<double>();
        quality.galleryPairwiseDifference =
            json.at("gallery_mean_pairwise_difference").get<double>();
        quality.realPairwiseDifference = json.at("real_mean_pairwise_difference").get<double>();
        if (json.contains("read_as")) {
            const auto& readAs = json.at("read_as");
            for (const StrokeClassInfo& info : strokeClassTable()) {
                quality.readAs[static_cast<std::size_t>(info.stroke)] =
                    readAs.value(std::string(info.id), 0);
            }
            quality.readAsNone = readAs.value("none", 0);
        }
        return quality;
    } catch (const nlohmann::json::exception& error) {
        throw InputError(file.string() + ": not a learning run's quality.json (" + error.what() +
                         ")");
    }
}

std::vector<GrayImage> readLearningGallery(const fs::path& folder) {
    std::vector<GrayImage> gallery;
    for (int i = 0; fs::exists(folder / "gallery" / numbered(i, 3)); ++i) {
        gallery.push_back(readGrayImageFile(folder / "gallery" / numbered(i, 3)));
    }
    return gallery;
}

fs::path learningCheckpointPath(const fs::path& folder) {
    return folder / "checkpoint";
}

void writeLearningCheckpoint(const fs::path& folder, const LearnState& state) {
    writeFileAtomically(learningCheckpointPath(folder), encodeCheckpoint(state));
}

std::optional<LearnState> readLearningCheckpoint(const fs::path& folder) {
    const fs::path checkpoint = learningCheckpointPath(folder);
    if (!fs::exists(checkpoint)) {
        return std::nullopt;
    }
    return decodeCheckpoint(readFileBytes(checkpoint), checkpoint.string());
}

bool runLearningGenerations(const fs::path& folder, StrokeLearner& learner,
                            const LearningLoop& loop) {
    const int stopAfter =
        loop.stopAfter > 0 ? loop.stopAfter : learner.state().settings.generations;
    const int every = std::max(1, loop.checkpointEvery);
    bool checkpointed = true;
    while (!learner.state().finished() && learner.state().population.generation < stopAfter) {
        if (loop.stop != nullptr && loop.stop->load()) {
            break;
        }
        const DeLogLine line = learner.step();
        checkpointed = line.generation % every == 0 || line.generation == stopAfter ||
                       learner.state().finished();
        if (checkpointed) {
            writeLearningCheckpoint(folder, learner.state());
        }
        if (loop.onGeneration) {
            loop.onGeneration(line);
        }
    }
    if (!checkpointed) {
        writeLearningCheckpoint(folder, learner.state());
    }
    return learner.state().finished();
}

}  // namespace calligraphy
