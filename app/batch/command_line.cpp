// SPDX-License-Identifier: Apache-2.0
#include "batch/command_line.h"

#include <algorithm>
#include <sstream>

#include "core/errors.h"

namespace calligraphy::batch {

namespace {

// Whether an option's value names a file or folder ("FILE", "DIR", "RUN", "BRUSH.json", …): an
// empty one names nothing, and would only fail later with a message that names nothing.
bool namesAPath(const std::string& valueName) {
    for (const char* word : {"FILE", "DIR", "RUN", "MODELS", "OUT", "PHOTO", ".json", ".png"}) {
        if (valueName.find(word) != std::string::npos) {
            return true;
        }
    }
    return false;
}

}  // namespace

ParsedOptions::ParsedOptions(const std::vector<std::string>& arguments,
                             const std::vector<OptionSpec>& specs, const std::string& command,
                             Positional positional)
    : command_(command) {
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string& argument = arguments[i];
        if (argument.rfind("--", 0) != 0 || argument == "--") {
            if (positional == Positional::Refused) {
                throw InputError(command_ + ": unexpected argument '" + argument +
                                 "' (every argument of " + command_ +
                                 " is an --option; see --help)");
            }
            positional_.push_back(argument);
            continue;
        }
        std::string name = argument, inlineValue;
        bool hasInlineValue = false;
        if (const auto equals = argument.find('='); equals != std::string::npos) {
            name = argument.substr(0, equals);
            inlineValue = argument.substr(equals + 1);
            hasInlineValue = true;
        }
        const auto spec = std::find_if(specs.begin(), specs.end(),
                                       [&](const OptionSpec& s) { return s.name == name; });
        if (spec == specs.end()) {
            throw InputError(command_ + ": unknown option " + name + " (see --help)");
        }
        if (!spec->repeatable && values_.count(name)) {
            throw InputError(command_ + ": option " + name + " given twice");
        }
        if (spec->valueName.empty()) {
            if (hasInlineValue) {
                throw InputError(command_ + ": option " + name + " takes no value");
            }
            values_[name].push_back("");
        } else if (hasInlineValue) {
            values_[name].push_back(inlineValue);
        } else if (i + 1 < arguments.size()) {
            values_[name].push_back(arguments[++i]);
        } else {
            throw InputError(command_ + ": option " + name + " needs a value " + spec->valueName);
        }
        if (!spec->valueName.empty() && values_[name].back().empty() &&
            namesAPath(spec->valueName)) {
            throw InputError(command_ + ": option " + name + " needs a value " + spec->valueName +
                             ", not an empty one");
        }
    }
}

const std::string& ParsedOptions::required(const std::string& name) const {
    const auto found = values_.find(name);
    if (found == values_.end()) {
        throw InputError(command_ + ": missing required option " + name);
    }
    return found->second.front();
}

std::string ParsedOptions::value(const std::string& name, const std::string& fallback) const {
    const auto found = values_.find(name);
    return found == values_.end() ? fallback : found->second.front();
}

std::vector<std::string> ParsedOptions::all(const std::string& name) const {
    const auto found = values_.find(name);
    return found == values_.end() ? std::vector<std::string>{} : found->second;
}

long ParsedOptions::integer(const std::string& name, long fallback, long minimum,
                            long maximum) const {
    if (!has(name)) {
        return fallback;
    }
    const std::string& text = required(name);
    std::size_t used = 0;
    long value = 0;
    try {
        value = std::stol(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != text.size()) {
        throw InputError(command_ + ": " + name + " must be an integer, not '" + text + "'");
    }
    if (value < minimum || value > maximum) {
        throw InputError(command_ + ": " + name + " must be in [" + std::to_string(minimum) + ", " +
                         std::to_string(maximum) + "], not " + text);
    }
    return value;
}

long ParsedOptions::integer(const Setting& setting) const {
    const std::string flag(setting.flag);
    return integer(flag, static_cast<long>(setting.integerDefault),
                   static_cast<long>(setting.integerMinimum),
                   static_cast<long>(setting.integerMaximum));
}

double ParsedOptions::number(const Setting& setting) const {
    const std::string flag(setting.flag);
    if (!has(flag)) {
        return setting.numberDefault;
    }
    const std::string& text = required(flag);
    std::size_t used = 0;
    double value = 0;
    try {
        value = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != text.size() || !setting.accepts(value)) {
        throw InputError(command_ + ": " + flag + " must be a number in " + setting.rangeText() +
                         ", not '" + text + "'");
    }
    return value;
}

std::string ParsedOptions::choice(const Setting& setting) const {
    const std::string flag(setting.flag);
    const std::string text = value(flag, setting.choiceDefault());
    if (!setting.acceptsChoice(text)) {
        throw InputError(command_ + ": " + flag + " must be " + setting.rangeText() + ", not '" +
                         text + "'");
    }
    return text;
}

OptionSpec settingOption(const Setting& setting) {
    std::string help(setting.help);
    if (!setting.symbol.empty()) {
        help += " " + std::string(setting.symbol);
    }
    help += " (" + setting.rangeText() + ", default " + setting.defaultText() + ")";
    return {std::string(setting.flag), std::string(setting.valueName), help};
}

std::string synopsisOf(const std::string& command, const std::vector<OptionSpec>& specs,
                       const std::vector<std::string>& required) {
    constexpr std::size_t kWidth = 100;
    const std::string indent(8, ' ');
    std::string synopsis;
    std::size_t column = std::string("Usage: calligraphy-studio --batch ").size() + command.size();
    for (const OptionSpec& spec : specs) {
        std::string word = spec.name + (spec.valueName.empty() ? "" : " " + spec.valueName);
        if (std::find(required.begin(), required.end(), spec.name) == required.end()) {
            word = "[" + word + "]";
        }
        if (spec.repeatable) {
            word += "…";
        }
        if (!synopsis.empty() && column + 1 + word.size() > kWidth) {
            synopsis += "\n" + indent;
            column = indent.size();
        } else if (!synopsis.empty()) {
            synopsis += " ";
            ++column;
        } else {
            ++column;  // the space usageText puts before the synopsis
        }
        synopsis += word;
        column += word.size();
    }
    return synopsis;
}

std::string usageText(const std::string& command, const std::string& synopsis,
                      const std::string& description, const std::vector<OptionSpec>& specs) {
    std::ostringstream out;
    out << "Usage: calligraphy-studio --batch " << command << " " << synopsis << "\n\n"
        << description << "\n\nOptions:\n";
    for (const OptionSpec& spec : specs) {
        std::string left = "  " + spec.name + (spec.valueName.empty() ? "" : " " + spec.valueName);
        if (left.size() < 28) {
            left.resize(28, ' ');
        } else {
            left += "\n" + std::string(28, ' ');
        }
        out << left << spec.help << (spec.repeatable ? " (repeatable)" : "") << "\n";
    }
    out << "  --help                    this text\n";
    return out.str();
}

}  // namespace calligraphy::batch
