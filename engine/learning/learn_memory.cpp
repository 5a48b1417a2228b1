// SPDX-License-Identifier: Apache-2.0
#include "learning/learn_memory.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <limits>

#include "core/errors.h"
#include "learning/trajectory_model.h"

namespace calligraphy {

namespace {

// Saturating arithmetic: the settings' ranges allow products beyond 64 bits.
std::uint64_t times(std::uint64_t a, std::uint64_t b) {
    if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a) {
        return std::numeric_limits<std::uint64_t>::max();
    }
    return a * b;
}
std::uint64_t plus(std::uint64_t a, std::uint64_t b) {
    return b > std::numeric_limits<std::uint64_t>::max() - a
               ? std::numeric_limits<std::uint64_t>::max()
               : a + b;
}

constexpr std::uint64_t kScoredImageBytes = 28 * 28 * sizeof(float) + 64;  // pixels + headers

}  // namespace

LearnMemoryEstimate estimateLearnMemory(const LearnSettings& s) {
    // Every island's members are written and scored in the generation's one batch.
    const auto np = times(static_cast<std::uint64_t>(std::max(s.populationSize, 0)),
                          static_cast<std::uint64_t>(std::max(s.islands, 1)));
    const auto l = static_cast<std::uint64_t>(std::max(s.samples, 0));
    const auto g = static_cast<std::uint64_t>(std::max(s.generations, 0));
    const auto d = static_cast<std::uint64_t>(trajectoryModelDimension(std::max(s.points, 2)));
    LearnMemoryEstimate estimate;
    estimate.strokesPerGeneration = times(2 * np, l);
    std::uint64_t bytes = times(estimate.strokesPerGeneration, 2 * kScoredImageBytes + 16);
    bytes = plus(bytes, times(g, sizeof(DeLogLine)));                    // history
    bytes = plus(bytes, times(times(3 * np, d), sizeof(double)));        // members, trials, donors
    bytes = plus(bytes, times(kLearningStages + l, kScoredImageBytes));  // stages, best samples
    estimate.bytes = bytes;
    return estimate;
}

std::uint64_t usableMemoryBytes() {
    const long pages = ::sysconf(_SC_PHYS_PAGES);
    const long pageSize = ::sysconf(_SC_PAGESIZE);
    std::uint64_t usable = pages > 0 && pageSize > 0 ? times(static_cast<std::uint64_t>(pages),
                                                             static_cast<std::uint64_t>(pageSize))
                                                     : std::numeric_limits<std::uint64_t>::max();
    rlimit limit{};
    if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
        usable = std::min<std::uint64_t>(usable, limit.rlim_cur);
    }
    return usable;
}

std::string describeBytes(double bytes) {
    const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    int unit = 0;
    while (bytes >= 1024.0 && unit < 6) {
        bytes /= 1024.0;
        ++unit;
    }
    char text[64];
    std::snprintf(text, sizeof text, unit == 0 ? "%.0f %s" : "%.1f %s", bytes, units[unit]);
    return text;
}

void checkLearnMemory(const LearnSettings& settings, std::uint64_t usable) {
    const LearnMemoryEstimate estimate = estimateLearnMemory(settings);
    if (estimate.bytes > usable) {
        throw InputError("learning with Np = " + std::to_string(settings.populationSize) +
                         (settings.islands > 1
                              ? " on " + std::to_string(settings.islands) + " islands"
                              : std::string()) +
                         " and l = " + std::to_string(settings.samples) + " needs about " +
                         describeBytes(static_cast<double>(estimate.bytes)) + " of memory (" +
                         std::to_string(estimate.strokesPerGeneration) +
                         " strokes written and scored per generation), more than the " +
                         describeBytes(static_cast<double>(usable)) +
                         " this machine allows: lower --population, --samples or --islands");
    }
}

}  // namespace calligraphy
