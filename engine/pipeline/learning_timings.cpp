// SPDX-License-Identifier: Apache-2.0
#include "pipeline/learning_timings.h"

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/json_reading.h"

namespace calligraphy {

void LearningTimings::load() {
    if (!std::filesystem::exists(file_)) {
        return;
    }
    const auto json = readOutsideJson(file_, file_.string());
    try {
        for (auto it = json.begin(); it != json.end(); ++it) {
            seconds_[it.key()] = it->at("learning_seconds").get<double>();
        }
    } catch (const nlohmann::json::exception& error) {
        throw InputError(file_.string() + ": unreadable (" + error.what() + ")");
    }
}

double LearningTimings::get(const std::string& id) const {
    const auto it = seconds_.find(id);
    return it == seconds_.end() ? 0.0 : it->second;
}

void LearningTimings::add(const std::string& id, double seconds) {
    seconds_[id] += seconds;
    nlohmann::ordered_json json = nlohmann::ordered_json::object();
    for (const auto& [key, value] : seconds_) {
        json[key] = {{"learning_seconds", value}};
    }
    writeFileAtomically(file_, json.dump(2) + "\n");
}

}  // namespace calligraphy
