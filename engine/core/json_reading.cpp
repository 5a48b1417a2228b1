// SPDX-License-Identifier: Apache-2.0
#include "core/json_reading.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "core/errors.h"

namespace calligraphy {

namespace fs = std::filesystem;

namespace {

// nlohmann's messages start with "[json.exception.parse_error.101] "; the id helps nobody.
std::string reasonOf(const nlohmann::json::exception& error) {
    std::string text = error.what();
    if (!text.empty() && text.front() == '[') {
        if (const auto end = text.find("] "); end != std::string::npos) {
            text.erase(0, end + 2);
        }
    }
    return text;
}

// Thrown from the parser callback to abandon a parse that nests too deep; never escapes.
struct TooDeep {};

}  // namespace

nlohmann::json parseOutsideJson(std::string_view text, const std::string& where) {
    if (text.size() > kMaxJsonBytes) {
        throw InputError(where + ": not valid JSON (" + std::to_string(text.size()) +
                         " bytes, more than the " + std::to_string(kMaxJsonBytes) +
                         " this build reads)");
    }
    // nlohmann's parser keeps its own stack, but the values it builds are recursive (dump(),
    // comparisons, our readers' error messages), so depth is refused while parsing.
    const nlohmann::json::parser_callback_t limitDepth =
        [](int depth, nlohmann::json::parse_event_t event, nlohmann::json&) {
            if ((event == nlohmann::json::parse_event_t::object_start ||
                 event == nlohmann::json::parse_event_t::array_start) &&
                depth >= kMaxJsonDepth) {
                throw TooDeep{};
            }
            return true;
        };
    try {
        return nlohmann::json::parse(text.begin(), text.end(), limitDepth);
    } catch (const TooDeep&) {
        throw InputError(where + ": not valid JSON (nested more than " +
                         std::to_string(kMaxJsonDepth) + " levels deep)");
    } catch (const nlohmann::json::exception& error) {
        throw InputError(where + ": not valid JSON (" + reasonOf(error) + ")");
    }
}

std::string readOutsideText(const fs::path& path, const std::string& where, std::size_t maxBytes) {
    std::error_code error;
    const fs::file_status status = fs::status(path, error);
    if (status.type() == fs::file_type::not_found) {
        throw InputError(where + ": no such file");
    }
    if (status.type() == fs::file_type::directory) {
        throw InputError(where + ": is a folder, not a file");
    }
    if (status.type() != fs::file_type::regular) {
        throw InputError(where + ": is not a regular file");
    }
    const std::uintmax_t size = fs::file_size(path, error);
    if (!error && size > maxBytes) {
        throw InputError(where + ": is " + std::to_string(size) + " bytes, more than the " +
                         std::to_string(maxBytes) + " this build reads");
    }
    const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                               &std::fclose);
    if (!file) {
        throw InputError(where + ": cannot open: " + std::strerror(errno));
    }
    std::string text;
    char buffer[65536];
    std::size_t got = 0;
    while ((got = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
        text.append(buffer, got);
        if (text.size() > maxBytes) {  // grew while we read it
            throw InputError(where + ": is more than the " + std::to_string(maxBytes) +
                             " bytes this build reads");
        }
    }
    if (std::ferror(file.get()) != 0) {
        throw InputError(where + ": read error: " + std::strerror(errno));
    }
    return text;
}

nlohmann::json readOutsideJson(const fs::path& path, const std::string& where) {
    return parseOutsideJson(readOutsideText(path, where), where);
}

}  // namespace calligraphy
