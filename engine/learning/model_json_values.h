// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "core/setting.h"

namespace calligraphy {

/// The values of a JSON object the program writes in full (a run's model.json, its
/// styles.json): every key present, of its type and within what it means, else an InputError
/// "WHERE: "KEY" is VALUE, not EXPECTATION". Whole numbers are read as 64 bits and checked
/// before anything narrows them (a 4294967298 read into an int would be 2), and a negative one
/// never becomes an unsigned seed. `object` must outlive the reader.
class ModelJsonValues {
  public:
    /// InputError when `object` is not a JSON object.
    ModelJsonValues(const nlohmann::json& object, std::string where);

    const std::string& where() const { return where_; }
    /// The raw value; InputError "WHERE: missing "KEY"" when absent.
    const nlohmann::json& member(const char* key) const;
    /// A JSON integer (not 6.0) in [low, high].
    std::int64_t integer(const char* key, std::int64_t low, std::int64_t high) const;
    /// An Integer row of core/settings_table.h, held to its range.
    std::int64_t integer(const char* key, const Setting& setting) const;
    /// A finite number in [low, high].
    double number(const char* key, double low, double high) const;
    /// A Number row, held to its range.
    double number(const char* key, const Setting& setting) const;
    /// Any finite number.
    double finite(const char* key) const;
    std::string string(const char* key) const;

  private:
    [[noreturn]] void refuse(const char* key, const std::string& expectation) const;

    const nlohmann::json& object_;
    std::string where_;
};

}  // namespace calligraphy
