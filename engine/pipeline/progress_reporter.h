// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <chrono>
#include <ostream>
#include <string>

namespace calligraphy {

/// The main job's progress lines on stderr: the step, what it is doing (class, generation,
/// best fitness…), the time elapsed since the run started and the step's estimated time left.
/// Step changes are always printed; updates within a step at most once per `interval` (about a
/// second), so a fast step does not flood the terminal and a slow one still shows life.
///
///   run: step 4/7 learning: 9 classes, 1800 generations
///   run: learning na (4/9) generation 120/200: best 0.9055, mean 0.8400 | elapsed 1m12s, step ETA
///   2m30s
class ProgressReporter {
  public:
    explicit ProgressReporter(std::ostream& out,
                              std::chrono::duration<double> interval = std::chrono::seconds(1));

    /// Starts step `number` of `steps`; `units` is the step's work (epochs, generations…) for
    /// its ETA, 0 when there is nothing to estimate.
    void beginStep(int number, int steps, const std::string& name, const std::string& detail,
                   double units);
    /// `done` units of the current step are finished; prints `detail` when the last line is
    /// older than the interval or `force` is set.
    void update(double done, const std::string& detail, bool force = false);
    /// Adds units discovered to be unnecessary (an early-stopped training) as done.
    void skip(double units) { skipped_ += units; }
    /// An unthrottled line (a class finished, a cache hit…).
    void note(const std::string& line);

    double elapsedSeconds() const;
    /// "1h02m", "3m05s", "12s".
    static std::string formatDuration(double seconds);

  private:
    using Clock = std::chrono::steady_clock;
    std::ostream& out_;
    std::chrono::duration<double> interval_;
    Clock::time_point runStart_, stepStart_, lastLine_;
    std::string step_;
    double units_ = 0, skipped_ = 0;
    bool printedOnce_ = false;
};

/// A stream that discards what it is told: the progress of a job run silently.
std::ostream& discardedOutput();

}  // namespace calligraphy
