// SPDX-License-Identifier: Apache-2.0
#include "learning/learned_model.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/json_reading.h"
#include "learning/path_genome.h"
#include "learning/stroke_learner.h"

namespace calligraphy {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const json& member(const json& document, const char* key, const std::string& where) {
    if (!document.contains(key)) {
        throw InputError(where + ": missing \"" + key + "\"");
    }
    return document[key];
}

template <typename Value>
Value typed(const json& document, const char* key, const std::string& where, const char* expected) {
    const json& value = member(document, key, where);
    const bool ok = std::is_same_v<Value, std::string> ? value.is_string()
                    : std::is_integral_v<Value>        ? value.is_number_integer()
                                                       : value.is_number();
    if (!ok) {
        throw InputError(where + ": \"" + key + "\" must be " + expected);
    }
    return value.get<Value>();
}

std::vector<TrajectoryPoint> pointList(const json& document, const char* key,
                                       const std::string& where, int points) {
    const json& list = member(document, key, where);
    if (!list.is_array() || static_cast<int>(list.size()) != points) {
        throw InputError(where + ": \"" + key + "\" must be an array of " + std::to_string(points) +
                         " [x, y, pressure]");
    }
    std::vector<TrajectoryPoint> result;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const json& point = list[i];
        if (!point.is_array() || point.size() != 3 || !point[0].is_number() ||
            !point[1].is_number() || !point[2].is_number()) {
            throw InputError(where + ": \"" + key + "\" entry " + std::to_string(i + 1) +
                             " is not [x, y, pressure] of three numbers");
        }
        result.push_back({point[0].get<double>(), point[1].get<double>(), point[2].get<double>()});
    }
    return result;
}

// A path model's genome (learning/path_genome.h): 6T finite numbers inside its bounds; the
// means and spreads shown beside it are derived from it again, so they cannot disagree.
TrajectoryModel pathModel(const json& document, const std::string& where, int points) {
    const json& list = member(document, "genome", where);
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
    return decodeTrajectoryModel(genome, TrajectoryEncoding::Path);
}

template <typename Parse>
auto named(const std::string& where, const char* key, Parse parse) {
    try {
        return parse();
    } catch (const InputError& error) {
        throw InputError(where + ": \"" + key + "\": " + error.what());
    }
}

}  // namespace

LearnedModel parseLearnedModelJson(const std::string& text, const std::string& where) {
    const json document = parseOutsideJson(text, where);
    if (!hasStringKey(document, "format", "calligraphy-trajectory-model")) {
        throw InputError(
            where + ": not a learned model (\"format\" must be \"calligraphy-trajectory-model\")");
    }
    if (typed<int>(document, "version", where, "an integer") != 1) {
        throw InputError(where + ": unsupported model format version (this build reads 1)");
    }
    LearnedModel learned;
    const std::string id = typed<std::string>(document, "class", where, "a class id");
    const auto stroke = strokeClassFromId(id);
    if (!stroke) {
        throw InputError(where + ": unknown stroke class '" + id + "'");
    }
    learned.stroke = *stroke;
    learned.order = named(where, "order", [&] {
        return pointOrderFromName(typed<std::string>(document, "order", where, "a string"));
    });
    learned.writer = named(where, "writer", [&] {
        return writerKindFromName(typed<std::string>(document, "writer", where, "a string"));
    });
    const int points = typed<int>(document, "points", where, "an integer");
    if (points < 2) {
        throw InputError(where + ": \"points\" must be at least 2");
    }
    learned.model.mean = pointList(document, "mean", where, points);
    learned.model.spread = pointList(document, "spread", where, points);
    if (document.contains("encoding")) {
        const TrajectoryEncoding encoding = named(where, "encoding", [&] {
            return trajectoryEncodingFromName(
                typed<std::string>(document, "encoding", where, "a string"));
        });
        if (encoding == TrajectoryEncoding::Path) {
            learned.model = pathModel(document, where, points);
        }
    }
    learned.fitness = typed<double>(document, "fitness", where, "a number");
    learned.foundAtGeneration = typed<int>(document, "found_at_generation", where, "an integer");
    learned.generations = typed<int>(document, "generations", where, "an integer");
    learned.populationSize = typed<int>(document, "population", where, "an integer");
    if (document.contains("islands")) {
        learned.islands = typed<int>(document, "islands", where, "an integer");
        if (learned.islands < 1) {
            throw InputError(where + ": \"islands\" must be at least 1");
        }
    }
    learned.samples = typed<int>(document, "samples", where, "an integer");
    learned.F = typed<double>(document, "F", where, "a number");
    learned.Cr = typed<double>(document, "Cr", where, "a number");
    learned.seed = typed<std::uint64_t>(document, "seed", where, "an integer");
    named(where, "mean", [&] {
        validateTrajectory(meanTrajectory(learned));
        return 0;
    });
    return learned;
}

fs::path learnedModelPath(const fs::path& run, StrokeClass stroke) {
    return run / strokeClassInfo(stroke).id / "model.json";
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
