// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace calligraphy {

/// What kind of value a setting holds.
enum class SettingType { Integer, Number, Choice, Boolean };

/// One user-facing setting: its name in every front end (the run configuration's key, the batch
/// command line's flag, the paper's symbol), its default and its limits. The rows live in
/// core/settings_table.h, the one place a default or a limit is written; the configuration
/// reader, the batch commands, the studio's panels, --help and the manual's configuration table
/// (docs/configuration.md) read them.
struct Setting {
    SettingType type = SettingType::Integer;
    std::string_view key;     ///< the run configuration's dotted key: "learning.points"
    std::string_view symbol;  ///< the paper's symbol ("T", "Np"), or ""
    std::string_view help;    ///< one line, English: "trajectory points"
    // Integer: the default and the inclusive range.
    std::int64_t integerDefault = 0, integerMinimum = 0, integerMaximum = 0;
    // Number: the default and the range [minimum, maximum], or (minimum, maximum] when
    // minimumExcluded.
    double numberDefault = 0, numberMinimum = 0, numberMaximum = 0;
    bool minimumExcluded = false;
    // Choice: "kinematic|simulated", the default first. Boolean: the default.
    std::string_view choices;
    bool booleanDefault = false;
    // The batch command line: the commands that take the setting ("learn", or several separated
    // by spaces), its flag and the flag's value name; empty when only the configuration has it.
    std::string_view commands;
    std::string_view flag;
    std::string_view valueName;

    /// The last part of the key ("points" of "learning.points").
    std::string_view name() const;
    /// The choices, in order; the default is the first.
    std::vector<std::string> choiceList() const;
    std::string choiceDefault() const;
    /// True when `command` (e.g. "learn") takes this setting's flag.
    bool takenBy(std::string_view command) const;

    bool accepts(std::int64_t value) const;  ///< an Integer setting: within the range
    bool accepts(double value) const;        ///< a Number setting: finite and within the range
    bool acceptsChoice(const std::string& value) const;

    /// "2 … 32", "(0, 2]", "kinematic | simulated", "true | false": what the manual and --help
    /// print as the range.
    std::string rangeText() const;
    /// "6", "0.9", "kinematic", "true".
    std::string defaultText() const;
};

/// An Integer row.
constexpr Setting integerSetting(std::string_view key, std::string_view symbol,
                                 std::int64_t fallback, std::int64_t minimum, std::int64_t maximum,
                                 std::string_view help) {
    Setting s;
    s.type = SettingType::Integer;
    s.key = key;
    s.symbol = symbol;
    s.help = help;
    s.integerDefault = fallback;
    s.integerMinimum = minimum;
    s.integerMaximum = maximum;
    return s;
}

/// A Number row, [minimum, maximum] or (minimum, maximum].
constexpr Setting numberSetting(std::string_view key, std::string_view symbol, double fallback,
                                double minimum, bool minimumExcluded, double maximum,
                                std::string_view help) {
    Setting s;
    s.type = SettingType::Number;
    s.key = key;
    s.symbol = symbol;
    s.help = help;
    s.numberDefault = fallback;
    s.numberMinimum = minimum;
    s.numberMaximum = maximum;
    s.minimumExcluded = minimumExcluded;
    return s;
}

/// A Choice row: `choices` separated by '|', the default first.
constexpr Setting choiceSetting(std::string_view key, std::string_view choices,
                                std::string_view help) {
    Setting s;
    s.type = SettingType::Choice;
    s.key = key;
    s.help = help;
    s.choices = choices;
    return s;
}

/// A Boolean row.
constexpr Setting booleanSetting(std::string_view key, bool fallback, std::string_view help) {
    Setting s;
    s.type = SettingType::Boolean;
    s.key = key;
    s.help = help;
    s.booleanDefault = fallback;
    return s;
}

/// The row with its batch command line: taken by `commands` as `flag VALUE`.
constexpr Setting onCommandLine(Setting s, std::string_view commands, std::string_view flag,
                                std::string_view valueName) {
    s.commands = commands;
    s.flag = flag;
    s.valueName = valueName;
    return s;
}

}  // namespace calligraphy
