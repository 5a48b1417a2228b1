// SPDX-License-Identifier: Apache-2.0
#include "core/csv_number.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/errors.h"

namespace calligraphy {

std::string formatCsvNumber(double value) {
    if (std::isnan(value)) {
        return "";
    }
    std::array<char, 64> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), result.ptr);
}

double parseCsvNumber(std::string_view text, const std::string& where) {
    if (text.empty()) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    double value = 0;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    if (result.ec != std::errc() || result.ptr != text.data() + text.size()) {
        throw InputError(where + ": '" + std::string(text) + "' is not a number");
    }
    return value;
}

std::string formatFixed(double value, int decimals) {
    const double scale = std::pow(10.0, decimals);
    double rounded = std::round(value * scale) / scale;
    if (rounded == 0) {
        rounded = 0;  // turns −0 into 0
    }
    std::array<char, 64> buffer{};
    std::snprintf(buffer.data(), buffer.size(), "%.*f", decimals, rounded);
    return buffer.data();
}

}  // namespace calligraphy

namespace calligraphy {

std::vector<double> parseNumberList(const std::string& text, const std::string& what,
                                    std::size_t count) {
    std::vector<double> values;
    std::size_t begin = 0;
    while (begin <= text.size()) {
        const std::size_t end = std::min(text.find(',', begin), text.size());
        const std::string field = text.substr(begin, end - begin);
        double value = 0;
        const auto result = std::from_chars(field.data(), field.data() + field.size(), value);
        if (field.empty() || result.ec != std::errc() ||
            result.ptr != field.data() + field.size() || !std::isfinite(value)) {
            throw InputError(what + " '" + text + "': '" + field + "' is not a number");
        }
        values.push_back(value);
        begin = end + 1;
    }
    if (count > 0 && values.size() != count) {
        throw InputError(what + " '" + text + "' must be " + std::to_string(count) +
                         " comma-separated numbers");
    }
    return values;
}

}  // namespace calligraphy
