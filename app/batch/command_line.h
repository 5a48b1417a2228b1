// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/setting.h"

namespace calligraphy::batch {

/// One option a batch command accepts.
struct OptionSpec {
    std::string name;       ///< with the dashes: "--out"
    std::string valueName;  ///< "DIR"; empty for a flag
    std::string help;
    bool repeatable = false;
};

/// Whether a command takes arguments that are not options (`score`'s FILE_OR_DIR…).
enum class Positional { Refused, Accepted };

/// What a command line said, after checking it against the command's options. Unknown
/// options, missing values, repeated single options and — unless the command accepts them —
/// arguments that are not options throw InputError (exit status 2).
class ParsedOptions {
  public:
    ParsedOptions(const std::vector<std::string>& arguments, const std::vector<OptionSpec>& specs,
                  const std::string& command, Positional positional = Positional::Refused);

    bool has(const std::string& name) const { return values_.count(name) > 0; }
    /// The value of a required option; InputError naming it when absent.
    const std::string& required(const std::string& name) const;
    std::string value(const std::string& name, const std::string& fallback) const;
    std::vector<std::string> all(const std::string& name) const;
    /// An integer option in [minimum, maximum]; InputError naming it otherwise.
    long integer(const std::string& name, long fallback, long minimum, long maximum) const;
    const std::vector<std::string>& positional() const { return positional_; }

    // A setting of core/settings_table.h by its flag: its default when absent, InputError naming
    // the flag when outside the table's range (the configuration refuses the same values).
    long integer(const Setting& setting) const;
    double number(const Setting& setting) const;
    std::string choice(const Setting& setting) const;

  private:
    std::string command_;
    std::map<std::string, std::vector<std::string>> values_;
    std::vector<std::string> positional_;
};

/// The option of a setting of core/settings_table.h: its flag, value name and help with the
/// range and the default, "trajectory points T (2 … 32, default 6)".
OptionSpec settingOption(const Setting& setting);

/// A usage line's synopsis generated from `specs`, the table the parser reads, so that it names
/// every option the command takes: those in `required` bare ("--out RUN"), the rest in brackets
/// ("[--seed S]"), a repeatable one with "…" after it; wrapped (continuation lines indented) to
/// keep "Usage: calligraphy-studio --batch COMMAND " and it within 100 columns.
std::string synopsisOf(const std::string& command, const std::vector<OptionSpec>& specs,
                       const std::vector<std::string>& required);

/// "Usage: calligraphy-studio --batch COMMAND [options]" and the options, for --help.
std::string usageText(const std::string& command, const std::string& synopsis,
                      const std::string& description, const std::vector<OptionSpec>& specs);

}  // namespace calligraphy::batch
