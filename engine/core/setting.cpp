// SPDX-License-Identifier: Apache-2.0
#include "core/setting.h"

#include <cmath>
#include <sstream>

namespace calligraphy {

namespace {

std::string formatNumber(double value) {
    std::ostringstream text;
    text << value;
    return text.str();
}

}  // namespace

std::string_view Setting::name() const {
    const auto dot = key.rfind('.');
    return dot == std::string_view::npos ? key : key.substr(dot + 1);
}

std::vector<std::string> Setting::choiceList() const {
    std::vector<std::string> list;
    std::string_view rest = choices;
    while (!rest.empty()) {
        const auto bar = rest.find('|');
        list.emplace_back(rest.substr(0, bar));
        rest = bar == std::string_view::npos ? std::string_view{} : rest.substr(bar + 1);
    }
    return list;
}

std::string Setting::choiceDefault() const {
    return std::string(choices.substr(0, choices.find('|')));
}

bool Setting::takenBy(std::string_view command) const {
    std::string_view rest = commands;
    while (!rest.empty()) {
        const auto space = rest.find(' ');
        if (rest.substr(0, space) == command) {
            return true;
        }
        rest = space == std::string_view::npos ? std::string_view{} : rest.substr(space + 1);
    }
    return false;
}

bool Setting::accepts(std::int64_t value) const {
    return value >= integerMinimum && value <= integerMaximum;
}

bool Setting::accepts(double value) const {
    return std::isfinite(value) && value <= numberMaximum &&
           (minimumExcluded ? value > numberMinimum : value >= numberMinimum);
}

bool Setting::acceptsChoice(const std::string& value) const {
    for (const std::string& choice : choiceList()) {
        if (choice == value) {
            return true;
        }
    }
    return false;
}

std::string Setting::rangeText() const {
    switch (type) {
        case SettingType::Integer:
            return std::to_string(integerMinimum) + " … " + std::to_string(integerMaximum);
        case SettingType::Number:
            return (minimumExcluded ? "(" : "[") + formatNumber(numberMinimum) + ", " +
                   formatNumber(numberMaximum) + "]";
        case SettingType::Choice: {
            std::string text;
            for (const std::string& choice : choiceList()) {
                text += (text.empty() ? "" : " | ") + choice;
            }
            return text;
        }
        case SettingType::Boolean:
            return "true | false";
    }
    return "";
}

std::string Setting::defaultText() const {
    switch (type) {
        case SettingType::Integer:
            return std::to_string(integerDefault);
        case SettingType::Number:
            return formatNumber(numberDefault);
        case SettingType::Choice:
            return choiceDefault();
        case SettingType::Boolean:
            return booleanDefault ? "true" : "false";
    }
    return "";
}

}  // namespace calligraphy
