// SPDX-License-Identifier: Apache-2.0
#include "learning/model_json_values.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "core/errors.h"

namespace calligraphy {

namespace {

// A value as the message shows it, cut so a huge string cannot flood the line.
std::string shown(const nlohmann::json& value) {
    std::string text = value.dump();
    constexpr std::size_t kShown = 60;
    if (text.size() > kShown) {
        text = text.substr(0, kShown) + "… (" + std::to_string(text.size()) + " bytes)";
    }
    return text;
}

std::string wholeRange(std::int64_t low, std::int64_t high) {
    return "a whole number in " + std::to_string(low) + " … " + std::to_string(high);
}

std::string numberRange(double low, double high) {
    std::ostringstream text;
    text << "a number in [" << low << ", " << high << "]";
    return text.str();
}

}  // namespace

ModelJsonValues::ModelJsonValues(const nlohmann::json& object, std::string where)
    : object_(object), where_(std::move(where)) {
    if (!object_.is_object()) {
        throw InputError(where_ + ": must be a JSON object");
    }
}

const nlohmann::json& ModelJsonValues::member(const char* key) const {
    const auto found = object_.find(key);
    if (found == object_.end()) {
        throw InputError(where_ + ": missing \"" + key + "\"");
    }
    return *found;
}

void ModelJsonValues::refuse(const char* key, const std::string& expectation) const {
    throw InputError(where_ + ": \"" + key + "\" is " + shown(member(key)) + ", not " +
                     expectation);
}

std::int64_t ModelJsonValues::integer(const char* key, std::int64_t low, std::int64_t high) const {
    const nlohmann::json& value = member(key);
    // nlohmann keeps a JSON integer as int64 or, above int64's range, uint64: read it as what
    // it is, so no conversion wraps it into the range.
    bool inside = false;
    std::int64_t whole = 0;
    if (value.is_number_unsigned()) {
        const auto u = value.get<std::uint64_t>();
        inside = u <= static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
        whole = inside ? static_cast<std::int64_t>(u) : 0;
    } else if (value.is_number_integer()) {
        whole = value.get<std::int64_t>();
        inside = true;
    }
    if (!inside || whole < low || whole > high) {
        refuse(key, wholeRange(low, high));
    }
    return whole;
}

std::int64_t ModelJsonValues::integer(const char* key, const Setting& setting) const {
    return integer(key, setting.integerMinimum, setting.integerMaximum);
}

double ModelJsonValues::number(const char* key, double low, double high) const {
    const nlohmann::json& value = member(key);
    const double number = value.is_number() ? value.get<double>() : std::nan("");
    if (!(std::isfinite(number) && number >= low && number <= high)) {
        refuse(key, numberRange(low, high));
    }
    return number;
}

double ModelJsonValues::number(const char* key, const Setting& setting) const {
    const nlohmann::json& value = member(key);
    const double number = value.is_number() ? value.get<double>() : std::nan("");
    if (!setting.accepts(number)) {
        refuse(key, "a number in " + setting.rangeText());
    }
    return number;
}

double ModelJsonValues::finite(const char* key) const {
    const nlohmann::json& value = member(key);
    const double number = value.is_number() ? value.get<double>() : std::nan("");
    if (!std::isfinite(number)) {
        refuse(key, "a finite number");
    }
    return number;
}

std::string ModelJsonValues::string(const char* key) const {
    const nlohmann::json& value = member(key);
    if (!value.is_string()) {
        refuse(key, "a string");
    }
    return value.get<std::string>();
}

}  // namespace calligraphy
