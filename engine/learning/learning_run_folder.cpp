// SPDX-License-Identifier: Apache-2.0
#include "learning/learning_run_folder.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/image_grid.h"
#include "core/json_reading.h"
#include "core/run_folder_layout.h"
#include "core/statistics.h"
#include "io/image_file.h"
#include "learning/learn_checkpoint.h"
#include "learning/learned_model.h"
#include "learning/learned_styles.h"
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

}  // namespace

namespace {

std::string qualityJson(StrokeClass stroke, const LearningQuality& quality) {
    WidthProfileMm stations{};
    for (int k = 0; k < kWidthStations; ++k) {
        stations[static_cast<std::size_t>(k)] = widthStationFraction(k);
    }
    nlohmann::ordered_json json = {
        {"class", std::string(strokeClassInfo(stroke).id)},
        {"gallery_mean_score", quality.galleryMeanScore},
        {"recognised_as_class", quality.recognisedAsClass},
        {"knn_recognised_as_class", quality.knnRecognised},
        {"gallery_mean_pairwise_difference", quality.galleryPairwiseDifference},
        {"real_mean_pairwise_difference", quality.realPairwiseDifference},
        {"mean_path_direction_agreement", quality.meanPathDirection},
        {"mean_path_retrace", quality.meanPathRetrace},
        {"true_scale_in_range", quality.extentInRange},
        {"mean_length_mm", quality.meanLengthMm},
        {"mean_aspect", quality.meanAspect},
        {"real_length_mm_5_95", {quality.realLengthLowMm, quality.realLengthHighMm}},
        {"real_aspect_5_95", {quality.realAspectLow, quality.realAspectHigh}},
        {"mean_stroke_width_mm", quality.meanStrokeWidthMm},
        {"real_stroke_width_mm_5_95", {quality.realWidthLowMm, quality.realWidthHighMm}},
        {"read_as", quality.readAs},
        {"shape_fidelity", quality.shapeFidelity},
        {"round_pen_fidelity", quality.roundPenFidelity},
        {"blob_samples", quality.blobSamples},
        {"width_profile",
         {{"agreement", quality.widthAgreement},
          {"real_agreement", quality.realWidthAgreement},
          {"stations", stations},
          {"gallery_median_mm", quality.galleryWidthMm},
          {"real_10_mm", quality.realWidthBand.low},
          {"real_50_mm", quality.realWidthBand.median},
          {"real_90_mm", quality.realWidthBand.high}}},
    };
    return json.dump(2) + "\n";
}

}  // namespace

fs::path learningClassFolder(const fs::path& run, StrokeClass stroke) {
    return run / std::string(strokeClassInfo(stroke).id);
}

LearningQuality judgeGallery(const std::vector<GrayImage>& gallery,
                             const std::vector<SampleMeasure>& measures,
                             const StrokeTrajectory& meanPath, const WritingSetup& setup,
                             StrokeClass stroke, const QualityJudge& judge) {
    LearningQuality quality;
    const StrokePriors& priors = *judge.priors;
    double scoreSum = 0, lengthSum = 0, aspectSum = 0, widthSum = 0;
    int inRange = 0;
    for (const SampleMeasure& m : measures) {
        scoreSum += m.score;
        lengthSum += std::max(m.inkWidthMm, m.inkHeightMm);
        aspectSum += m.inkWidthMm / std::max(m.inkHeightMm, 1e-6);
        widthSum += m.strokeWidthMm;
        inRange +=
            extentExcess(m.inkWidthMm, m.inkHeightMm, m.strokeWidthMm, priors) == 0.0 ? 1 : 0;
    }
    const double count = std::max<double>(1, static_cast<double>(gallery.size()));
    quality.galleryMeanScore = scoreSum / count;
    quality.meanLengthMm = lengthSum / count;
    quality.meanAspect = aspectSum / count;
    quality.meanStrokeWidthMm = widthSum / count;
    quality.realWidthLowMm = priors.widthLowMm;
    quality.realWidthHighMm = priors.widthHighMm;
    quality.realLengthLowMm = priors.lengthLowMm;
    quality.realLengthHighMm = priors.lengthHighMm;
    quality.realAspectLow = priors.aspectLow;
    quality.realAspectHigh = priors.aspectHigh;
    quality.extentInRange = inRange / count;
    const std::vector<int> own = judge.classifier->labelsOf(stroke);
    quality.readAs[std::string(strokeClassInfo(stroke).id)] = 0;  // always listed, even when 0
    int recognised = 0;
    for (const StrokeTypeReading& reading : judge.classifier->read(gallery)) {
        const std::string name =
            reading.accepted || reading.label == judge.classifier->rejectLabel()
                ? judge.classifier->labels()[static_cast<std::size_t>(reading.label)]
                : "unrecognised";
        ++quality.readAs[name];
        recognised += StrokeTypeClassifier::readsAs(reading, own) ? 1 : 0;
    }
    quality.recognisedAsClass = recognised / count;
    if (judge.knn != nullptr && isPaperClass(stroke)) {  // its references are the nine's
        quality.knnRecognised = judge.knn->recognitionRate(gallery, stroke);
    }
    quality.galleryPairwiseDifference = meanPairwiseDifference(gallery);
    quality.realPairwiseDifference = priors.realDiversity;
    const StrokeMotion motion = measureStrokeMotion(meanPath, setup);
    quality.meanPathRetrace = motion.retrace();
    quality.meanPathDirection = directionAgreement(motion.shape, priors);
    if (!measures.empty()) {
        quality.shapeFidelity = meanShapeFidelity(gallery, priors);
        quality.roundPenFidelity = priors.brushwork.roundPenFidelity;
        quality.blobSamples = countInkBlobs(measures, priors);
        quality.widthAgreement = meanWidthAgreement(measures, priors);
        quality.realWidthAgreement = priors.brushwork.realWidthAgreement;
        for (std::size_t k = 0; k < kWidthStations; ++k) {
            std::vector<double> at;
            for (const SampleMeasure& m : measures) {
                at.push_back(m.widthProfileMm[k]);
            }
            quality.galleryWidthMm[k] = quantile(at, 0.5);
        }
        quality.realWidthBand = priors.brushwork.widthBand;
    }
    return quality;
}

LearningQuality writeLearningResults(const fs::path& folder, StrokeLearner& learner,
                                     const QualityJudge& judge, int galleryCount,
                                     std::vector<GrayImage>* galleryOut) {
    const LearnState& state = learner.state();
    const LearnFolderLayout layout(folder);
    writeFileAtomically(layout.history(), historyCsv(state));
    writeFileAtomically(layout.model(), trajectoryModelJson(state));
    std::vector<SampleMeasure> measures;
    const std::vector<GrayImage> gallery = learner.gallery(galleryCount, nullptr, &measures);
    for (std::size_t i = 0; i < gallery.size(); ++i) {
        writePngFile(gallery[i], layout.gallerySample(static_cast<int>(i)));
    }
    for (std::size_t k = 0; k < state.stages.size(); ++k) {
        writePngFile(state.stages[k], layout.stage(static_cast<int>(k + 1)));
    }
    writePngFile(tileImages(gallery, 5, 3), layout.gallerySheet());
    writePngFile(tileImages(state.stages, 15, 3), layout.stagesSheet());
    StrokeTrajectory meanPath;
    meanPath.points = bestModel(state).mean;
    meanPath.order = state.settings.order;
    const LearningQuality quality = judgeGallery(
        gallery, measures, meanPath, learner.writingSetup(), state.settings.stroke, judge);
    if (state.settings.fitness == FitnessKind::Class) {
        writeLearnedStyles(folder,
                           judgeLearnedStyles(learner, *judge.classifier, gallery, measures));
    }
    // Last: its presence marks the folder as a finished run.
    writeFileAtomically(layout.quality(), qualityJson(state.settings.stroke, quality));
    if (galleryOut != nullptr) {
        *galleryOut = gallery;
    }
    return quality;
}

std::string describeMisreadings(const LearningQuality& quality, StrokeClass stroke) {
    std::vector<std::pair<int, std::string>> misreadings;
    const std::string own(strokeClassInfo(stroke).id);
    for (const auto& [name, count] : quality.readAs) {
        if (name == own || count <= 0) {
            continue;
        }
        const auto other = strokeClassFromId(name);
        misreadings.emplace_back(
            count, other ? std::string(strokeClassInfo(*other).hanzi) + " " + name : name);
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
    return fs::exists(LearnFolderLayout(folder).quality());
}

LearningQuality readLearningQuality(const fs::path& folder) {
    const fs::path file = LearnFolderLayout(folder).quality();
    const auto json = readOutsideJson(file, file.string());
    try {
        LearningQuality quality;
        quality.galleryMeanScore = json.at("gallery_mean_score").get<double>();
        quality.recognisedAsClass = json.at("recognised_as_class").get<double>();
        quality.galleryPairwiseDifference =
            json.at("gallery_mean_pairwise_difference").get<double>();
        quality.realPairwiseDifference = json.at("real_mean_pairwise_difference").get<double>();
        quality.knnRecognised = json.value("knn_recognised_as_class", -1.0);
        quality.meanPathDirection = json.value("mean_path_direction_agreement", -1.0);
        quality.meanPathRetrace = json.value("mean_path_retrace", -1.0);
        quality.extentInRange = json.value("true_scale_in_range", -1.0);
        quality.meanLengthMm = json.value("mean_length_mm", 0.0);
        quality.meanAspect = json.value("mean_aspect", 0.0);
        if (json.contains("real_length_mm_5_95")) {
            quality.realLengthLowMm = json.at("real_length_mm_5_95").at(0).get<double>();
            quality.realLengthHighMm = json.at("real_length_mm_5_95").at(1).get<double>();
            quality.realAspectLow = json.at("real_aspect_5_95").at(0).get<double>();
            quality.realAspectHigh = json.at("real_aspect_5_95").at(1).get<double>();
        }
        if (json.contains("read_as")) {
            for (const auto& [name, count] : json.at("read_as").items()) {
                quality.readAs[name] = count.get<int>();
            }
        }
        // Runs before the brushwork measures have none of these: −1, not measured.
        quality.shapeFidelity = json.value("shape_fidelity", -1.0);
        quality.roundPenFidelity = json.value("round_pen_fidelity", -1.0);
        quality.blobSamples = json.value("blob_samples", -1);
        if (json.contains("width_profile")) {
            const auto& profile = json.at("width_profile");
            quality.widthAgreement = profile.at("agreement").get<double>();
            quality.realWidthAgreement = profile.at("real_agreement").get<double>();
            quality.galleryWidthMm = profile.at("gallery_median_mm").get<WidthProfileMm>();
            quality.realWidthBand.low = profile.at("real_10_mm").get<WidthProfileMm>();
            quality.realWidthBand.median = profile.at("real_50_mm").get<WidthProfileMm>();
            quality.realWidthBand.high = profile.at("real_90_mm").get<WidthProfileMm>();
            quality.realWidthBand.measured = true;
        }
        return quality;
    } catch (const nlohmann::json::exception& error) {
        throw InputError(file.string() + ": not a learning run's quality.json (" + error.what() +
                         ")");
    }
}

std::vector<GrayImage> readLearningGallery(const fs::path& folder) {
    std::vector<GrayImage> gallery;
    const LearnFolderLayout layout(folder);
    for (int i = 0; fs::exists(layout.gallerySample(i)); ++i) {
        gallery.push_back(readGrayImageFile(layout.gallerySample(i)));
    }
    return gallery;
}

fs::path learningCheckpointPath(const fs::path& folder) {
    return LearnFolderLayout(folder).checkpoint();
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
