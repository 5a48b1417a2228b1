// SPDX-License-Identifier: Apache-2.0
#include "pipeline/progress_reporter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace calligraphy {

ProgressReporter::ProgressReporter(std::ostream& out, std::chrono::duration<double> interval)
    : out_(out),
      interval_(interval),
      runStart_(Clock::now()),
      stepStart_(runStart_),
      lastLine_(runStart_) {}

void ProgressReporter::beginStep(int number, int steps, const std::string& name,
                                 const std::string& detail, double units) {
    step_ = name;
    units_ = units;
    skipped_ = 0;
    stepStart_ = Clock::now();
    printedOnce_ = false;
    out_ << "run: step " << number << "/" << steps << " " << name
         << (detail.empty() ? "" : ": " + detail) << std::endl;
}

void ProgressReporter::update(double done, const std::string& detail, bool force) {
    const Clock::time_point now = Clock::now();
    if (!force && printedOnce_ && now - lastLine_ < interval_) {
        return;
    }
    lastLine_ = now;
    printedOnce_ = true;
    out_ << "run: " << step_ << " " << detail << " | elapsed " << formatDuration(elapsedSeconds());
    const double finished = done + skipped_;
    const double stepSeconds = std::chrono::duration<double>(now - stepStart_).count();
    if (units_ > 0 && finished > 0 && finished < units_) {
        out_ << ", step ETA " << formatDuration(stepSeconds * (units_ - finished) / finished);
    }
    out_ << std::endl;
}

void ProgressReporter::note(const std::string& line) {
    out_ << "run: " << line << std::endl;
}

double ProgressReporter::elapsedSeconds() const {
    return std::chrono::duration<double>(Clock::now() - runStart_).count();
}

std::string ProgressReporter::formatDuration(double seconds) {
    const long total = std::lround(std::max(0.0, seconds));
    char text[32];
    if (total >= 3600) {
        std::snprintf(text, sizeof text, "%ldh%02ldm", total / 3600, (total / 60) % 60);
    } else if (total >= 60) {
        std::snprintf(text, sizeof text, "%ldm%02lds", total / 60, total % 60);
    } else {
        std::snprintf(text, sizeof text, "%lds", total);
    }
    return text;
}

namespace {

// Discards what a progress stream would say when the caller wants silence.
class NullBuffer : public std::streambuf {
  protected:
    int overflow(int c) override { return c; }
};

}  // namespace

std::ostream& discardedOutput() {
    // One per thread: a stream's state (its flags) is not safe to share between writers.
    thread_local NullBuffer buffer;
    thread_local std::ostream stream(&buffer);
    return stream;
}

}  // namespace calligraphy
