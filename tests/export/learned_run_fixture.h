// SPDX-License-Identifier: Apache-2.0
#pragma once

// A run folder written directly (RUN/<class>/model.json in trajectoryModelJson's format), so the
// export tests need no learning: a horizontal stroke written left to right and a right-falling
// one from top left to bottom right, with small spreads.

#include <filesystem>
#include <fstream>
#include <string>

namespace calligraphy::testing {

inline void writeModelJson(const std::filesystem::path& run, const std::string& id,
                           const std::string& mean, std::uint64_t seed) {
    std::filesystem::create_directories(run / id);
    std::ofstream(run / id / "model.json")
        << R"({"format":"calligraphy-trajectory-model","version":1,"class":")" << id
        << R"(","order":"as-given","writer":"kinematic","points":6,"mean":)" << mean
        << R"(,"spread":[[0.01,0.01,0.1],[0.01,0.01,0.1],[0.01,0.01,0.1],[0.01,0.01,0.1],)"
        << R"([0.01,0.01,0.1],[0.01,0.01,0.1]],"fitness":0.8,"found_at_generation":40,)"
        << R"("generations":50,"population":12,"samples":2,"F":0.9,"Cr":0.6,"seed":)" << seed
        << "}\n";
}

/// heng (first point x = 0.1, last x = 0.9) and na (top left → bottom right).
inline void writeTestRun(const std::filesystem::path& run) {
    writeModelJson(run, "heng",
                   "[[0.1,0.52,1.2],[0.25,0.53,2.0],[0.45,0.54,2.2],[0.65,0.55,2.1],"
                   "[0.82,0.55,2.6],[0.9,0.5,1.0]]",
                   7);
    writeModelJson(run, "na",
                   "[[0.2,0.9,0.6],[0.35,0.7,1.5],[0.5,0.5,2.2],[0.65,0.3,3.0],"
                   "[0.8,0.15,3.8],[0.95,0.12,1.0]]",
                   3);
}

}  // namespace calligraphy::testing
