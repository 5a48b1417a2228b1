// SPDX-License-Identifier: Apache-2.0
#include "learning/learned_styles.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/json_reading.h"
#include "core/run_folder_layout.h"
#include "io/image_file.h"
#include "learning/learning_run_folder.h"
#include "learning/model_json_values.h"

namespace calligraphy {

namespace fs = std::filesystem;

namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

double recognisedShare(StrokeTypeClassifier& classifier, const std::vector<GrayImage>& images,
                       StrokeClass stroke) {
    if (images.empty()) {
        return 0;
    }
    const std::vector<int> own = classifier.labelsOf(stroke);
    int recognised = 0;
    for (const StrokeTypeReading& reading : classifier.read(images)) {
        recognised += StrokeTypeClassifier::readsAs(reading, own) ? 1 : 0;
    }
    return static_cast<double>(recognised) / static_cast<double>(images.size());
}

}  // namespace

std::vector<LearnedStyle> judgeLearnedStyles(StrokeLearner& learner,
                                             StrokeTypeClassifier& classifier,
                                             const std::vector<GrayImage>& gallery,
                                             const std::vector<SampleMeasure>& measures) {
    const LearnState& state = learner.state();
    const StrokeClass stroke = state.settings.stroke;
    const auto first = [](const auto& all) {
        return std::vector(all.begin(),
                           all.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(
                                             all.size(), static_cast<std::size_t>(kStyleSamples))));
    };
    std::vector<LearnedStyle> styles(1);
    styles[0].samples = first(gallery);
    styles[0].style = styleOfSamples(first(measures));
    styles[0].fitness = state.population.bestEverFitness;
    styles[0].recognised = recognisedShare(classifier, styles[0].samples, stroke);
    for (std::size_t v = 0; v < state.styleVariants.size(); ++v) {
        LearnedStyle style;
        std::vector<SampleMeasure> variantMeasures;
        style.samples = learner.styleGallery(v, kStyleSamples, &variantMeasures);
        style.style = styleOfSamples(variantMeasures);
        style.fitness = state.styleVariants[v].fitness;
        style.recognised = recognisedShare(classifier, style.samples, stroke);
        styles.push_back(std::move(style));
    }
    return styles;
}

namespace {

bool allDigits(const std::string& text) {
    return !text.empty() &&
           std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// A name this module writes: styles/<k>/<NN>.png, numbers only.
bool writtenByUs(const fs::directory_entry& style, const fs::directory_entry& file) {
    const std::string name = file.path().filename().string();
    return style.is_directory() && !style.is_symlink() &&
           allDigits(style.path().filename().string()) && file.is_regular_file() &&
           !file.is_symlink() && name.size() > 4 && name.substr(name.size() - 4) == ".png" &&
           allDigits(name.substr(0, name.size() - 4));
}

// Walks `folder`/styles/: removes this module's files and the folders they leave empty when
// `removeOurs`; returns the rest.
std::vector<fs::path> sweepStyles(const fs::path& folder, bool removeOurs) {
    std::vector<fs::path> others;
    const fs::path styles = LearnFolderLayout(folder).stylesFolder();
    if (!fs::is_directory(fs::symlink_status(styles))) {
        if (fs::exists(fs::symlink_status(styles))) {
            others.push_back(styles);
        }
        return others;
    }
    for (const fs::directory_entry& style : fs::directory_iterator(styles)) {
        if (!style.is_directory() || style.is_symlink()) {
            others.push_back(style.path());
            continue;
        }
        for (const fs::directory_entry& file : fs::directory_iterator(style.path())) {
            if (!writtenByUs(style, file)) {
                others.push_back(file.path());
            } else if (removeOurs) {
                fs::remove(file.path());
            }
        }
        if (removeOurs && fs::is_empty(style.path())) {
            fs::remove(style.path());
        }
    }
    if (removeOurs && fs::is_empty(styles)) {
        fs::remove(styles);
    }
    std::sort(others.begin(), others.end());
    return others;
}

}  // namespace

std::vector<fs::path> clearLearnedStyles(const fs::path& folder) {
    return sweepStyles(folder, true);
}

std::vector<fs::path> foreignStyleFiles(const fs::path& folder) {
    return sweepStyles(folder, false);
}

void writeLearnedStyles(const fs::path& folder, const std::vector<LearnedStyle>& styles) {
    // An earlier run's, perhaps with more variants; whatever else a user put there stays.
    clearLearnedStyles(folder);
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < styles.size(); ++k) {
        const LearnedStyle& s = styles[k];
        for (std::size_t i = 0; i < s.samples.size(); ++i) {
            writePngFile(s.samples[i],
                         LearnFolderLayout(folder).styleSample(k, static_cast<int>(i)));
        }
        list.push_back({{"source", k == 0 ? "model" : "variant"},
                        {"length_mm", s.style.lengthMm},
                        {"width_mm", s.style.widthMm},
                        {"slant_deg", s.style.slant * kDegrees},
                        {"fitness", s.fitness},
                        {"recognised_as_class", s.recognised},
                        {"samples", s.samples.size()}});
    }
    const nlohmann::ordered_json json = {{"format", "calligraphy-styles"}, {"styles", list}};
    writeFileAtomically(LearnFolderLayout(folder).styles(), json.dump(2) + "\n");
}

std::vector<LearnedStyle> readLearnedStyles(const fs::path& folder) {
    const fs::path file = LearnFolderLayout(folder).styles();
    if (!fs::exists(file)) {
        return {};
    }
    const auto json = readOutsideJson(file, file.string());
    if (!hasStringKey(json, "format", "calligraphy-styles")) {
        throw InputError(file.string() +
                         ": not a run's styles.json (no \"format\": "
                         "\"calligraphy-styles\")");
    }
    std::vector<LearnedStyle> styles;
    const auto found = json.find("styles");
    if (found == json.end() || !found->is_array() || found->size() > kMaxStyleVariants + 1) {
        throw InputError(file.string() + ": \"styles\" must be a list of at most " +
                         std::to_string(kMaxStyleVariants + 1) + " styles");
    }
    for (std::size_t k = 0; k < found->size(); ++k) {
        // Each value within what it means (learning/stroke_style.h), or the file is damaged.
        const ModelJsonValues values((*found)[k],
                                     file.string() + ": style " + std::to_string(k + 1));
        LearnedStyle style;
        style.style.lengthMm = values.number("length_mm", 0, kMaxStyleLengthMm);
        style.style.widthMm = values.number("width_mm", 0, kMaxStyleWidthMm);
        style.style.slant = values.number("slant_deg", -180, 180) / kDegrees;
        style.fitness = values.finite("fitness");
        style.recognised = values.number("recognised_as_class", 0, 1);
        const auto count = values.integer("samples", 0, kStyleSamples);
        for (std::int64_t i = 0; i < count; ++i) {
            style.samples.push_back(
                readGrayImageFile(LearnFolderLayout(folder).styleSample(k, static_cast<int>(i))));
        }
        styles.push_back(std::move(style));
    }
    return styles;
}

std::string describeStyle(const StrokeStyle& style) {
    std::ostringstream text;
    text << std::fixed << std::setprecision(0) << style.lengthMm << " mm long, "
         << std::setprecision(1) << style.widthMm << " mm wide, chord at " << std::setprecision(0)
         << style.slant * kDegrees << "°";
    return text.str();
}

}  // namespace calligraphy
