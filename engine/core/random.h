// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cmath>
#include <cstdint>

namespace calligraphy {

/// SplitMix64 (Steele, Lea & Flood 2014): a tiny, well-mixed 64-bit generator.
/// We use our own generator and distributions instead of <random>'s, whose distributions are
/// implementation-defined: a seed must give the same dataset on every standard library.
class Random {
  public:
    explicit Random(std::uint64_t seed) : state_(seed) {}

    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }

    /// Uniform in [0, 1), 53 random bits.
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

    /// Uniform in [low, high).
    double uniform(double low, double high) { return low + (high - low) * uniform(); }

    /// Standard normal (Box–Muller; one value per call, the pair's sine half is dropped for
    /// simplicity of state).
    double normal() {
        const double u1 = 1.0 - uniform();  // in (0, 1]: the log is finite
        const double u2 = uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
    }

    /// Uniform integer in [0, bound), bound > 0 (Lemire's multiply-shift; the tiny bias for
    /// bounds near 2^64 is irrelevant at our sizes).
    std::uint64_t below(std::uint64_t bound) {
        __extension__ using Wide = unsigned __int128;
        return static_cast<std::uint64_t>((static_cast<Wide>(next()) * bound) >> 64);
    }

  private:
    std::uint64_t state_;
};

/// A stateless 64-bit mix of one value (SplitMix64's finaliser), for hash-based decisions
/// such as the train/test split of a character.
inline std::uint64_t mix64(std::uint64_t value) {
    return Random(value).next();
}

}  // namespace calligraphy
