// SPDX-License-Identifier: Apache-2.0
#include "learning/learned_model.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "core/csv_number.h"
#include "core/errors.h"
#include "core/json_reading.h"
#include "core/run_folder_layout.h"
#include "core/settings_table.h"
#include "learning/model_json_values.h"
#include "learning/path_genome.h"
#include "learning/stroke_learner.h"

namespace calligraphy {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// How far a path model's mean path may leave the stroke box (of its side): a learnt model's
// mean may stray past an edge (its samples are clamped there as they are written, and that is
// what its fitness scored: 横斜钩 learnt at the paper's settings ends at x = 1.39); a whole box
// beyond it is no stroke the learner found.
constexpr double kMeanPathMargin = 1.0;

std::vector<TrajectoryPoint> pointList(const ModelJsonValues& values, const char* key,
                                       std::size_t points) {
    const json& list = values.member(key);
    if (!list.is_array() || list.size() != points) {
        throw InputError(values.where() + ": \"" + key + "\" must be an array of " +
                         std::to_string(points) + " [x, y, pressure]");
    }
    std::vector<TrajectoryPoint> result;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const json& point = list[i];
        if (!point.is_array() || point.size() != 3 || !point[0].is_number() ||
            !point[1].is_number() || !point[2].is_number()) {
            throw InputError(values.where() + ": \"" + key + "\" entry " + std::to_string(i + 1) +
                             " is not [x, y, pressure] of three numbers");
        }
        result.push_back({point[0].get<double>(), point[1].get<double>(), point[2].get<double>()});
    }
    return result;
}

// A free-points model's spreads within the trajectory model's bounds (σ of x and y at most
// kMaxCoordinateSpread, of pressure kMaxPressureSpread): samples are drawn from them.
void checkSpread(const std::vector<TrajectoryPoint>& spread, const std::string& where) {
    for (std::size_t t = 0; t < spread.size(); ++t) {
        const TrajectoryPoint& s = spread[t];
        if (!(s.x >= 0 && s.x <= kMaxCoordinateSpread && s.y >= 0 && s.y <= kMaxCoordinateSpread &&
              s.pressure >= 0 && s.pressure <= kMaxPressureSpread)) {
            throw InputError(where + ": \"spread\" entry " + std::to_string(t + 1) +
                             " is outside the model's bounds (x and y in [0, " +
                             formatFixed(kMaxCoordinateSpread, 2) + "], pressure in [0, " +
                             formatFixed(kMaxPressureSpread, 2) + "])");
        }
    }
}

// A path model's genome (learning/path_genome.h): 6T finite numbers inside its bounds, whose
// mean path stays near the stroke box; the means and spreads shown beside it are derived from
// it again, so they cannot disagree.
TrajectoryModel pathModel(const ModelJsonValues& values, int points) {
    const std::string& where = values.where();
    const json& list = values.member("genome");
    const DeBounds bounds = pathGenomeBounds(points);
    if (!list.is_array() || list.size() != bounds.lower.size()) {
        throw InputError(where + ": \"genome\" must be an array of " +
                         std::to_string(bounds.lower.size()) + " numbers");
    }
    std::vector<double> genome;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const double value = list[i].is_number() ? list[i].get<double>() : std::nan("");
        if (!(value >= bounds.lower[i] && value <= bounds.upper[i])) {
            throw InputError(where + ": \"genome\" entry " + std::to_string(i + 1) +
                             " is not a number in [" + std::to_string(bounds.lower[i]) + ", " +
                             std::to_string(bounds.upper[i]) + "]");
        }
        genome.push_back(value);
    }
    // Each step may be a box long, so steps in one direction walk far out of the box, and
    // decoding would clamp that path onto its edge: a different stroke, silently.
    const std::vector<TrajectoryPoint> path = pathGenomePoints(genome, 0, points);
    for (std::size_t t = 0; t < path.size(); ++t) {
        const double x = path[t].x, y = path[t].y;
        if (x < -kMeanPathMargin || x > 1 + kMeanPathMargin || y < -kMeanPathMargin ||
            y > 1 + kMeanPathMargin) {
            throw InputError(where + ": \"genome\": its mean path's point " +
                             std::to_string(t + 1) + " (" + formatFixed(x, 2) + ", " +
                             formatFixed(y, 2) +
                             ") lies too far outside the stroke box (x and y within [" +
                             formatFixed(-kMeanPathMargin, 2) + ", " +
                             formatFixed(1 + kMeanPathMargin, 2) + "])");
        }
    }
    return decodeTrajectoryModel(genome, TrajectoryEncoding::Path);
}

template <typename Parse>
auto named(const ModelJsonValues& values, const char* key, Parse parse) {
    try {
        return parse(values.string(key));
    } catch (const InputError& error) {
        throw InputError(values.where() + ": \"" + key + "\": " + error.what());
    }
}

}  // namespace

LearnedModel parseLearnedModelJson(const std::string& text, const std::string& where) {
    const json document = parseOutsideJson(text, where);
    if (!hasStringKey(document, "format", "calligraphy-trajectory-model")) {
        throw InputError(
            where + ": not a learned model (\"format\" must be \"calligraphy-trajectory-model\")");
    }
    const ModelJsonValues values(document, where);
    if (!values.member("version").is_number_integer() ||
        values.member("version").get<std::int64_t>() != 1) {
        throw InputError(where + ": unsupported model format version (this build reads 1)");
    }
    LearnedModel learned;
    const std::string id = values.string("class");
    const auto stroke = strokeClassFromId(id);
    if (!stroke) {
        throw InputError(where + ": unknown stroke class '" + id + "'");
    }
    learned.stroke = *stroke;
    learned.order = named(values, "order", pointOrderFromName);
    learned.writer = named(values, "writer", writerKindFromName);
    // Every setting within what `learn` accepts (core/settings_table.h), read as 64 bits first.
    const auto points = static_cast<int>(values.integer("points", settings::kPoints));
    learned.model.mean = pointList(values, "mean", static_cast<std::size_t>(points));
    learned.model.spread = pointList(values, "spread", static_cast<std::size_t>(points));
    if (document.contains("encoding") &&
        named(values, "encoding", trajectoryEncodingFromName) == TrajectoryEncoding::Path) {
        // The spreads shown beside a path model are its samples' (which grow along the path):
        // derived from the genome again, not bounded like free points' own.
        learned.model = pathModel(values, points);
    } else {
        checkSpread(learned.model.spread, where);
    }
    learned.fitness = values.finite("fitness");
    learned.generations =
        static_cast<int>(values.integer("generations", 0, settings::kGenerations.integerMaximum));
    learned.foundAtGeneration =
        static_cast<int>(values.integer("found_at_generation", 0, learned.generations));
    learned.populationSize = static_cast<int>(values.integer("population", settings::kPopulation));
    if (document.contains("islands")) {
        learned.islands = static_cast<int>(values.integer("islands", settings::kIslands));
    }
    learned.samples = static_cast<int>(values.integer("samples", settings::kSamples));
    learned.F = values.number("F", settings::kF);
    learned.Cr = values.number("Cr", settings::kCr);
    learned.seed = static_cast<std::uint64_t>(values.integer("seed", settings::kSeed));
    try {
        validateTrajectory(meanTrajectory(learned));
    } catch (const InputError& error) {
        throw InputError(where + ": \"mean\": " + error.what());
    }
    return learned;
}

fs::path learnedModelPath(const fs::path& run, StrokeClass stroke) {
    return LearnFolderLayout(run / strokeClassInfo(stroke).id).model();
}

LearnedModel readLearnedModel(const fs::path& run, StrokeClass stroke) {
    if (!fs::is_directory(run)) {
        throw InputError("run folder " + run.string() + " does not exist");
    }
    const fs::path path = learnedModelPath(run, stroke);
    std::error_code error;
    if (!fs::exists(path, error)) {
        throw InputError("run " + run.string() + " has no learned model for class '" +
                         std::string(strokeClassInfo(stroke).id) + "' (" + path.string() +
                         " is missing: run `learn` for it first)");
    }
    const std::string where = "model file " + path.string();
    return parseLearnedModelJson(readOutsideText(path, where), where);
}

StrokeTrajectory meanTrajectory(const LearnedModel& learned) {
    StrokeTrajectory trajectory;
    trajectory.points = learned.model.mean;
    trajectory.order = learned.order;
    return trajectory;
}

std::string trajectoryModelJson(const LearnState& state) {
    const TrajectoryModel model = bestModel(state);
    nlohmann::json mean = nlohmann::json::array(), spread = nlohmann::json::array();
    for (std::size_t t = 0; t < model.mean.size(); ++t) {
        mean.push_back({model.mean[t].x, model.mean[t].y, model.mean[t].pressure});
        spread.push_back({model.spread[t].x, model.spread[t].y, model.spread[t].pressure});
    }
    const LearnSettings& s = state.settings;
    nlohmann::json json = {
        {"format", "calligraphy-trajectory-model"},
        {"version", 1},
        {"class", std::string(strokeClassInfo(s.stroke).id)},
        {"order", pointOrderName(s.order)},
        {"writer", writerKindName(s.writer)},
        {"fitness_kind", fitnessKindName(s.fitness)},
        {"points", s.points},
        {"mean", mean},
        {"spread", spread},
        {"encoding", trajectoryEncodingName(model.encoding)},
        {"fitness", state.population.bestEverFitness},
        {"found_at_generation", state.population.bestEverGeneration},
        {"generations", state.population.generation},
        {"population", s.populationSize},
        {"samples", s.samples},
        {"F", s.F},
        {"Cr", s.Cr},
        {"seed", s.seed},
    };
    if (s.islands > 1) {  // one population (the paper's) leaves the file as it always was
        json["islands"] = s.islands;
        json["migration_interval"] = s.migrationInterval;
    }
    if (model.encoding == TrajectoryEncoding::Path) {
        json["genome"] = model.genome;  // what samples are drawn from (learning/path_genome.h)
    }
    return json.dump(2) + "\n";
}

}  // namespace calligraphy
