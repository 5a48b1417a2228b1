// SPDX-License-Identifier: Apache-2.0
#include "core/json_section_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

#include "core/errors.h"

namespace calligraphy {

using nlohmann::json;

namespace {

// A value as the refusal shows it: short enough for one line whatever the file holds.
std::string describe(const json& value) {
    std::string text = value.dump();
    if (text.size() > 40) {
        text = text.substr(0, 37) + "...";
    }
    return text;
}

std::string listOf(const std::vector<std::string>& choices) {
    std::string text;
    for (const std::string& choice : choices) {
        text += (text.empty() ? "" : " or ") + ("\"" + choice + "\"");
    }
    return text;
}

}  // namespace

std::string expectationOf(const Setting& setting) {
    switch (setting.type) {
        case SettingType::Integer:
            return "an integer in " + setting.rangeText();
        case SettingType::Number:
            return "a number in " + setting.rangeText();
        case SettingType::Choice:
            return listOf(setting.choiceList());
        case SettingType::Boolean:
            break;
    }
    return "true or false";
}

JsonSectionReader::JsonSectionReader(const json& object, std::string where, AbsentKey absent,
                                     std::string prefix)
    : object_(object), where_(std::move(where)), absent_(absent), prefix_(std::move(prefix)) {
    if (!object_.is_object()) {
        // The whole file, or a section of it.
        const std::string what =
            prefix_.empty() ? std::string("must be a JSON object")
                            : "\"" + prefix_.substr(0, prefix_.size() - 1) + "\" must be an object";
        throw InputError(where_ + ": " + what + ", got " + describe(object_));
    }
}

bool JsonSectionReader::has(std::string_view name) const {
    return object_.contains(name);
}

const json* JsonSectionReader::find(std::string_view name) {
    known_.emplace(name);
    const auto it = object_.find(name);
    return it == object_.end() ? nullptr : &*it;
}

void JsonSectionReader::fail(std::string_view name, const std::string& expectation,
                             const json& value) const {
    throw InputError(where_ + ": \"" + key(name) + "\" must be " + expectation + ", got " +
                     describe(value));
}

const json* JsonSectionReader::value(std::string_view name, const std::string& expectation) {
    const json* found = find(name);
    if (found == nullptr && absent_ == AbsentKey::IsRefused) {
        throw InputError(where_ + ": \"" + key(name) + "\" is missing (it must be " + expectation +
                         ")");
    }
    return found;
}

std::int64_t JsonSectionReader::integer(std::string_view name, std::int64_t fallback,
                                        const Setting& range) {
    const std::string expectation = expectationOf(range);
    const json* found = value(name, expectation);
    if (found == nullptr) {
        return fallback;
    }
    // Unsigned values beyond int64 are out of every row's range anyway.
    if (!found->is_number_integer() ||
        (found->is_number_unsigned() &&
         found->get<std::uint64_t>() > static_cast<std::uint64_t>(range.integerMaximum)) ||
        !range.accepts(found->get<std::int64_t>())) {
        fail(name, expectation, *found);
    }
    return found->get<std::int64_t>();
}

std::uint64_t JsonSectionReader::seed(std::string_view name, std::uint64_t fallback,
                                      const Setting& range) {
    const std::string expectation = expectationOf(range) + " (a number, or its decimal text)";
    const json* found = value(name, expectation);
    if (found == nullptr) {
        return fallback;
    }
    std::uint64_t seed = 0;
    bool read = false;
    if (found->is_number_unsigned()) {
        seed = found->get<std::uint64_t>();
        read = true;
    } else if (found->is_string()) {
        const std::string& text = found->get_ref<const std::string&>();
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, seed);
        read = !text.empty() && error == std::errc() && stop == end;
    }
    const auto low = static_cast<std::uint64_t>(range.integerMinimum);
    const auto high = static_cast<std::uint64_t>(range.integerMaximum);
    if (!read || seed < low || seed > high) {
        fail(name, expectation, *found);
    }
    return seed;
}

double JsonSectionReader::number(std::string_view name, double fallback, const Setting& range) {
    const std::string expectation = expectationOf(range);
    const json* found = value(name, expectation);
    if (found == nullptr) {
        return fallback;
    }
    if (!found->is_number() || !range.accepts(found->get<double>())) {
        fail(name, expectation, *found);
    }
    return found->get<double>();
}

bool JsonSectionReader::boolean(std::string_view name, bool fallback) {
    const json* found = value(name, "true or false");
    if (found == nullptr) {
        return fallback;
    }
    if (!found->is_boolean()) {
        fail(name, "true or false", *found);
    }
    return found->get<bool>();
}

std::string JsonSectionReader::string(std::string_view name, const std::string& fallback) {
    const json* found = value(name, "a string");
    if (found == nullptr) {
        return fallback;
    }
    if (!found->is_string()) {
        fail(name, "a string", *found);
    }
    return found->get<std::string>();
}

std::string JsonSectionReader::choice(std::string_view name, const std::string& fallback,
                                      const std::vector<std::string>& choices) {
    const std::string expectation = listOf(choices);
    const json* found = value(name, expectation);
    if (found == nullptr) {
        return fallback;
    }
    if (!found->is_string() ||
        std::find(choices.begin(), choices.end(), found->get<std::string>()) == choices.end()) {
        fail(name, expectation, *found);
    }
    return found->get<std::string>();
}

JsonSectionReader JsonSectionReader::section(std::string_view name) {
    static const json kEmpty = json::object();
    const json* found = value(name, "an object");
    if (found != nullptr && !found->is_object()) {
        fail(name, "an object", *found);
    }
    return JsonSectionReader(found == nullptr ? kEmpty : *found, where_, absent_, key(name) + ".");
}

std::vector<JsonSectionReader> JsonSectionReader::objects(std::string_view name) {
    static const json kNone = json::array();
    const json* found = value(name, "an array of objects");
    if (found != nullptr && !found->is_array()) {
        fail(name, "an array of objects", *found);
    }
    std::vector<JsonSectionReader> list;
    const json& items = found == nullptr ? kNone : *found;
    for (std::size_t i = 0; i < items.size(); ++i) {
        list.emplace_back(items[i], where_, absent_,
                          key(name) + "[" + std::to_string(i + 1) + "].");
    }
    return list;
}

void JsonSectionReader::rejectUnknownKeys() const {
    for (auto it = object_.begin(); it != object_.end(); ++it) {
        if (known_.count(it.key()) == 0) {
            std::string known;
            for (const std::string& k : known_) {
                known += (known.empty() ? "" : ", ") + k;
            }
            throw InputError(
                where_ + ": \"" + key(it.key()) + "\" is not a known key (" +
                (prefix_.empty() ? "top level" : prefix_.substr(0, prefix_.size() - 1)) +
                " keys: " + known + ")");
        }
    }
}

}  // namespace calligraphy
