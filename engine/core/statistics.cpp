// SPDX-License-Identifier: Apache-2.0
#include "core/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace calligraphy {

double quantile(std::vector<double> values, double q) {
    if (values.empty()) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    std::sort(values.begin(), values.end());
    const double position = q * static_cast<double>(values.size() - 1);
    const auto below = static_cast<std::size_t>(std::floor(position));
    const std::size_t above = std::min(below + 1, values.size() - 1);
    return values[below] +
           (position - static_cast<double>(below)) * (values[above] - values[below]);
}

double median(std::vector<double> values) {
    return quantile(std::move(values), 0.5);
}

double mean(const std::vector<double>& values) {
    if (values.empty()) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

std::vector<double> averageRanks(const std::vector<double>& values) {
    std::vector<std::size_t> order(values.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
    std::vector<double> ranks(values.size());
    for (std::size_t i = 0; i < order.size();) {
        std::size_t j = i;
        while (j + 1 < order.size() && values[order[j + 1]] == values[order[i]]) {
            ++j;
        }
        const double rank = 0.5 * static_cast<double>(i + j) + 1.0;
        for (std::size_t k = i; k <= j; ++k) {
            ranks[order[k]] = rank;
        }
        i = j + 1;
    }
    return ranks;
}

namespace {

// U statistic of `a` against `b` from the average ranks of the pooled sample.
double uStatistic(const std::vector<double>& a, const std::vector<double>& b, double* tieTerm) {
    std::vector<double> pooled(a);
    pooled.insert(pooled.end(), b.begin(), b.end());
    const std::vector<double> ranks = averageRanks(pooled);
    const double rankSum =
        std::accumulate(ranks.begin(), ranks.begin() + static_cast<std::ptrdiff_t>(a.size()), 0.0);
    if (tieTerm != nullptr) {
        std::vector<double> sorted = pooled;
        std::sort(sorted.begin(), sorted.end());
        double sum = 0;
        for (std::size_t i = 0; i < sorted.size();) {
            std::size_t j = i;
            while (j < sorted.size() && sorted[j] == sorted[i]) {
                ++j;
            }
            const double t = static_cast<double>(j - i);
            sum += t * t * t - t;
            i = j;
        }
        *tieTerm = sum;
    }
    const double n1 = static_cast<double>(a.size());
    return rankSum - n1 * (n1 + 1) / 2;
}

}  // namespace

double rocAuc(const std::vector<double>& positive, const std::vector<double>& negative) {
    if (positive.empty() || negative.empty()) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    return uStatistic(positive, negative, nullptr) /
           (static_cast<double>(positive.size()) * static_cast<double>(negative.size()));
}

double spearmanRho(const std::vector<double>& x, const std::vector<double>& y) {
    if (x.size() != y.size()) {
        throw std::invalid_argument("spearmanRho: samples differ in size");
    }
    if (x.size() < 2) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    const std::vector<double> rx = averageRanks(x), ry = averageRanks(y);
    const double mx = mean(rx), my = mean(ry);
    double sxy = 0, sxx = 0, syy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sxy += (rx[i] - mx) * (ry[i] - my);
        sxx += (rx[i] - mx) * (rx[i] - mx);
        syy += (ry[i] - my) * (ry[i] - my);
    }
    return sxy / std::sqrt(sxx * syy);
}

double mannWhitneyPValue(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.empty() || b.empty()) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    double ties = 0;
    const double u = uStatistic(a, b, &ties);
    const double n1 = static_cast<double>(a.size()), n2 = static_cast<double>(b.size()),
                 n = n1 + n2;
    const double meanU = n1 * n2 / 2;
    const double variance = n1 * n2 / 12 * ((n + 1) - ties / (n * (n - 1)));
    if (variance <= 0) {
        return 1.0;  // every value equal: no evidence of a difference
    }
    const double z = std::max(0.0, std::abs(u - meanU) - 0.5) / std::sqrt(variance);
    return std::erfc(z / std::sqrt(2.0));
}

}  // namespace calligraphy
