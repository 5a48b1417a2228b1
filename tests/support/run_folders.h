// SPDX-License-Identifier: Apache-2.0
#pragma once

// Comparing two main-job run folders file by file: what must be the same whatever the number of
// processes or threads, and what may not be (wall-clock times, the folder's own path).

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "evaluation/model_file.h"

namespace calligraphy::testing {

inline std::string fileBytes(const std::filesystem::path& file) {
    std::ifstream stream(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
}

/// Every file under `folder` (relative path → bytes) but the top-level names in `skipped`.
inline std::map<std::string, std::string> filesUnder(const std::filesystem::path& folder,
                                                     const std::set<std::string>& skipped) {
    std::map<std::string, std::string> files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(folder)) {
        const std::string path = std::filesystem::relative(entry.path(), folder).generic_string();
        if (entry.is_regular_file() && skipped.count(path.substr(0, path.find('/'))) == 0) {
            files[path] = fileBytes(entry.path());
        }
    }
    return files;
}

/// summary.json without what differs between any two runs: durations ("…seconds") and the
/// folders' paths ("folder").
inline nlohmann::json summaryWithoutTimings(const std::filesystem::path& runFolder) {
    nlohmann::json summary = nlohmann::json::parse(fileBytes(runFolder / "summary.json"));
    const auto strip = [](auto& self, nlohmann::json& node) -> void {
        if (node.is_object()) {
            for (auto it = node.begin(); it != node.end();) {
                const std::string& key = it.key();
                const bool timing =
                    key == "folder" ||
                    (key.size() >= 7 && key.compare(key.size() - 7, 7, "seconds") == 0);
                if (timing) {
                    it = node.erase(it);
                } else {
                    self(self, *it);
                    ++it;
                }
            }
        } else if (node.is_array()) {
            for (nlohmann::json& item : node) {
                self(self, item);
            }
        }
    };
    strip(strip, summary);
    return summary;
}

/// Whether the evaluators of `stroke` in two cache folders have the same weights, bit for bit
/// (their files also hold the seconds their training took, which differ between any two runs).
inline bool sameEvaluatorWeights(const std::filesystem::path& a, const std::filesystem::path& b,
                                 StrokeClass stroke) {
    StrokeEvaluator x = loadEvaluatorFor(evaluatorPath(a, stroke), stroke);
    StrokeEvaluator y = loadEvaluatorFor(evaluatorPath(b, stroke), stroke);
    const auto p = x.autoEncoder().network().parameters();
    const auto q = y.autoEncoder().network().parameters();
    if (p.size() != q.size()) {
        return false;
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!(*p[i].value == *q[i].value)) {
            return false;
        }
    }
    return true;
}

}  // namespace calligraphy::testing
