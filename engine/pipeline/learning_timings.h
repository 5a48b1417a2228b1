// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace calligraphy {

/// Learning seconds per class, kept in DIR/timings.json across the sessions of a resumed run
/// (and across the ranks of calligraphy-mpi, whose rank 0 adds what each rank measured).
class LearningTimings {
  public:
    explicit LearningTimings(std::filesystem::path file) : file_(std::move(file)) {}

    /// Reads the file when it exists; InputError naming it when it is unreadable.
    void load();
    /// The seconds recorded for class `id` (0 when none).
    double get(const std::string& id) const;
    /// Adds `seconds` to class `id` and rewrites the file atomically.
    void add(const std::string& id, double seconds);

  private:
    std::filesystem::path file_;
    std::map<std::string, double> seconds_;
};

}  // namespace calligraphy
