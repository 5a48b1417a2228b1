// SPDX-License-Identifier: Apache-2.0
#include "pipeline/run_folder_guard.h"

#include <fstream>
#include <iterator>
#include <optional>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/folder_lock.h"
#include "core/run_folder_layout.h"
#include "pipeline/run_config.h"
#include "strokes/stroke_class.h"

namespace calligraphy {

namespace fs = std::filesystem;

namespace {

// What never makes a folder the user's: the lock, the mark and the project's temporaries.
bool isBookkeeping(const std::string& name) {
    return name == kFolderLockName || name == kRunFolderMarkName || isWriterTemporaryName(name) ||
           name.rfind(".calligraphy-probe-", 0) == 0;
}

// The first few bytes of `file` (a regular file, not followed through links), or "".
std::string fileStart(const fs::path& file, std::size_t count) {
    std::error_code error;
    if (!fs::is_regular_file(fs::symlink_status(file, error))) {
        return "";
    }
    std::ifstream stream(file, std::ios::binary);
    std::string bytes(count, '\0');
    stream.read(bytes.data(), static_cast<std::streamsize>(count));
    bytes.resize(static_cast<std::size_t>(stream.gcount()));
    return bytes;
}

// `printed` without the keys (at any depth) that `stored` lacks, dumped as runConfigJson dumps.
std::string printedWithoutKeysAbsentFrom(const nlohmann::ordered_json& printed,
                                         const nlohmann::ordered_json& stored) {
    const auto prune = [](const auto& self, const nlohmann::ordered_json& from,
                          const nlohmann::ordered_json& like) -> nlohmann::ordered_json {
        if (!from.is_object() || !like.is_object()) {
            return from;
        }
        nlohmann::ordered_json kept = nlohmann::ordered_json::object();
        for (const auto& [key, value] : from.items()) {
            if (like.contains(key)) {
                kept[key] = self(self, value, like.at(key));
            }
        }
        return kept;
    };
    return prune(prune, printed, stored).dump(2) + "\n";
}

// A run of an earlier version wrote config.json first, exactly as runConfigJson writes it.
bool isEarlierMainJobFolder(const fs::path& out) {
    const fs::path stored = RunFolderLayout(out).config();
    std::error_code error;
    const auto size = fs::file_size(stored, error);
    if (error || !fs::is_regular_file(fs::symlink_status(stored, error)) || size > (1u << 20)) {
        return false;
    }
    std::ifstream stream(stored, std::ios::binary);
    const std::string text{std::istreambuf_iterator<char>(stream),
                           std::istreambuf_iterator<char>()};
    try {
        const std::string printed = runConfigJson(parseRunConfig(text, stored.string(), out));
        if (printed == text) {
            return true;
        }
        // An earlier version printed every key it had, in this version's order and layout:
        // the same text once the keys added since are left out of this version's print.
        return printedWithoutKeysAbsentFrom(nlohmann::ordered_json::parse(printed),
                                            nlohmann::ordered_json::parse(text)) == text;
    } catch (const std::exception&) {
        return false;  // not a configuration of ours
    }
}

// A learn run of an earlier version: RUN/<class>/checkpoint (the magic "CSLEARN" of every
// checkpoint version), or a class folder holding only temporaries (a run killed before its
// first checkpoint).
bool isEarlierLearnClassFolder(const fs::path& folder) {
    std::error_code error;
    if (fileStart(LearnFolderLayout(folder).checkpoint(), 7) == "CSLEARN") {
        return true;
    }
    for (const fs::directory_entry& entry : fs::directory_iterator(folder, error)) {
        if (!isWriterTemporaryName(entry.path().filename().string())) {
            return false;
        }
    }
    return !error;
}

bool isStrokeClassId(const std::string& name) {
    for (const StrokeClassInfo& info : strokeTypeTable()) {
        if (info.id == name) {
            return true;
        }
    }
    return false;
}

// The kind the folder's mark names (nullopt: none); InputError for one of another kind.
std::optional<std::string> markOf(const fs::path& folder, const std::string& option,
                                  const char* kind) {
    const std::optional<std::string> mark = readRunFolderMark(folder);
    if (mark && *mark != kind) {
        throw InputError(option + " " + folder.string() + ": is the run folder of `--batch " +
                         *mark + "` (" + (folder / kRunFolderMarkName).string() +
                         "), not of `--batch " + kind +
                         "`; give a new or empty folder, nothing there is touched");
    }
    return mark;
}

[[noreturn]] void refuseUsersFolder(const std::string& option, const fs::path& folder,
                                    const std::string& name) {
    throw InputError(option + " " + folder.string() +
                     ": is a folder that is not empty and not a run folder (it has no " +
                     kRunFolderMarkName + " mark of this program; it holds '" + name +
                     "'); give a new or empty folder, nothing there is touched");
}

// Returns false when the path does not exist; InputError when it is not a folder.
bool existingFolder(const std::string& option, const fs::path& folder) {
    std::error_code error;
    const fs::file_status status = fs::status(folder, error);
    if (status.type() == fs::file_type::not_found) {
        if (fs::is_symlink(fs::symlink_status(folder, error))) {
            throw InputError(option + " " + folder.string() +
                             ": is a dangling symbolic link; give a folder");
        }
        return false;
    }
    if (status.type() != fs::file_type::directory) {
        throw InputError(option + " " + folder.string() + ": exists and is not a folder");
    }
    return true;
}

}  // namespace

void checkMainJobFolder(const fs::path& out) {
    const std::string option = "run --out";
    if (!existingFolder(option, out) || markOf(out, option, kMainJobFolderKind)) {
        return;
    }
    std::error_code error;
    std::optional<std::string> first;
    for (const fs::directory_entry& entry : fs::directory_iterator(out, error)) {
        const std::string name = entry.path().filename().string();
        if (name != "evaluators" && !isBookkeeping(name)) {
            first = name;
            break;
        }
    }
    if (error) {
        throw InputError(option + " " + out.string() + ": cannot list it: " + error.message());
    }
    if (first && !isEarlierMainJobFolder(out)) {
        refuseUsersFolder(option, out, *first);
    }
}

void checkLearnFolder(const fs::path& run) {
    const std::string option = "learn --out";
    if (!existingFolder(option, run) || markOf(run, option, kLearnFolderKind)) {
        return;
    }
    std::error_code error;
    for (const fs::directory_entry& entry : fs::directory_iterator(run, error)) {
        const std::string name = entry.path().filename().string();
        if (isBookkeeping(name)) {
            continue;
        }
        if (!isStrokeClassId(name) || !fs::is_directory(fs::symlink_status(entry.path(), error)) ||
            !isEarlierLearnClassFolder(entry.path())) {
            refuseUsersFolder(option, run, name);
        }
    }
    if (error) {
        throw InputError(option + " " + run.string() + ": cannot list it: " + error.message());
    }
}

void markRunFolder(const fs::path& folder, const char* kind) {
    if (!readRunFolderMark(folder)) {
        writeRunFolderMark(folder, kind);
    }
}

}  // namespace calligraphy
