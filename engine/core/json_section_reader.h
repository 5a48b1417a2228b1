// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/setting.h"

namespace calligraphy {

/// What a key that is not in the section reads as: the caller's default (a configuration a
/// person writes, where every key is optional) or a refusal (a file the program writes in full,
/// where a missing key means a damaged file).
enum class AbsentKey { TakesDefault, IsRefused };

/// The one reader of a JSON object's keys, for every file with settings in it (the run
/// configuration, pipeline/run_config.cpp; the studio's project.json, learning/studio_project.cpp),
/// so that both hold a key to the same rules:
///  - an integer is a JSON integer (60.0 is refused: the command line refuses it too) within the
///    row's range; a number is finite and within the row's range; a choice is one of the row's
///    names; a boolean is true or false; a seed is an integer in the row's range, written as a
///    JSON integer or as decimal text (a file may keep it as text: a JSON reader that reads
///    numbers as doubles would round it);
///  - every key the reader was not asked about is refused (rejectUnknownKeys): a misspelt key must
///    not silently fall back to its default;
///  - every refusal is an InputError "WHERE: "KEY" must be EXPECTATION, got VALUE", naming the
///    file, the full dotted key and the allowed range.
/// `object` must outlive the reader and its sections.
class JsonSectionReader {
  public:
    /// `where` names the file ("config run.json"); `prefix` is the section's dotted key with its
    /// dot ("learning."), "" at the top level. InputError when `object` is not an object.
    JsonSectionReader(const nlohmann::json& object, std::string where, AbsentKey absent,
                      std::string prefix = "");

    const std::string& where() const { return where_; }
    /// The full dotted key of `name` in this section.
    std::string key(std::string_view name) const { return prefix_ + std::string(name); }
    bool has(std::string_view name) const;

    /// The raw value, marked as read; nullptr when absent (whatever the AbsentKey).
    const nlohmann::json* find(std::string_view name);
    [[noreturn]] void fail(std::string_view name, const std::string& expectation,
                           const nlohmann::json& value) const;

    /// Values by key name, with a fallback for an absent key (AbsentKey::TakesDefault).
    std::int64_t integer(std::string_view name, std::int64_t fallback, const Setting& range);
    std::uint64_t seed(std::string_view name, std::uint64_t fallback, const Setting& range);
    double number(std::string_view name, double fallback, const Setting& range);
    bool boolean(std::string_view name, bool fallback);
    std::string string(std::string_view name, const std::string& fallback);
    /// One of `choices`; "EXPECTATION" lists them.
    std::string choice(std::string_view name, const std::string& fallback,
                       const std::vector<std::string>& choices);

    /// A nested object. An absent one reads as empty (every key its default) when absent keys
    /// take defaults, and is refused otherwise.
    JsonSectionReader section(std::string_view name);
    /// An array of objects ("runs": [{…}, …]), one reader each, keyed "runs[1].", "runs[2].", ….
    std::vector<JsonSectionReader> objects(std::string_view name);

    /// InputError naming the first key nobody asked about, with the keys this section has.
    void rejectUnknownKeys() const;

  private:
    // The value of `name`, or nullptr for an absent key that takes its default.
    const nlohmann::json* value(std::string_view name, const std::string& expectation);

    const nlohmann::json& object_;
    std::string where_;
    AbsentKey absent_;
    std::string prefix_;
    std::set<std::string, std::less<>> known_;
};

/// "an integer in 4 … 100000", "a number in (0, 2]", ""kinematic" or "simulated"": what a key
/// of `setting`'s type and range must be.
std::string expectationOf(const Setting& setting);

}  // namespace calligraphy
