// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace calligraphy {

/// Limits on JSON that comes from outside (a user's file, a run folder, a model file): checked
/// while parsing, before anything is built, so a hostile file costs neither memory nor stack.
inline constexpr std::size_t kMaxJsonBytes = 16u << 20;  ///< 16 MiB; ours are a few KiB
inline constexpr int kMaxJsonDepth = 64;                 ///< ours nest at most 4 deep

/// The one way the engine parses outside JSON. Every nlohmann error — a syntax error, a number
/// too large for a double (`1e999`), invalid UTF-8 — and a text over kMaxJsonBytes or nesting
/// deeper than kMaxJsonDepth becomes an InputError "WHERE: not valid JSON (REASON)". `where`
/// names the thing ("config run.json").
nlohmann::json parseOutsideJson(std::string_view text, const std::string& where);

/// Reads a file's text for parseOutsideJson: InputError naming `where` when the path is missing,
/// a folder, not a regular file, unreadable or larger than `maxBytes`.
std::string readOutsideText(const std::filesystem::path& path, const std::string& where,
                            std::size_t maxBytes = kMaxJsonBytes);

/// True when `document` is an object whose `key` is the string `expected` (a "format" tag). Never
/// throws: `json::value(key, "")` throws a type_error when the key holds a number, which is how
/// `{"format": 1}` once escaped as an internal error (found by fuzzing).
inline bool hasStringKey(const nlohmann::json& document, const char* key,
                         std::string_view expected) {
    if (!document.is_object()) {
        return false;
    }
    const auto found = document.find(key);
    return found != document.end() && found->is_string() &&
           found->get_ref<const std::string&>() == expected;
}

/// readOutsideText then parseOutsideJson.
nlohmann::json readOutsideJson(const std::filesystem::path& path, const std::string& where);

}  // namespace calligraphy
