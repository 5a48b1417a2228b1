// SPDX-License-Identifier: Apache-2.0
#include "pipeline/run_folder_guard.h"

#include <string>

#include "core/errors.h"
#include "core/folder_lock.h"

namespace calligraphy {

namespace fs = std::filesystem;

void checkMainJobFolder(const fs::path& out) {
    std::error_code error;
    const fs::file_status status = fs::status(out, error);
    if (status.type() == fs::file_type::not_found) {
        return;
    }
    if (status.type() != fs::file_type::directory) {
        throw InputError("run --out " + out.string() + ": exists and is not a folder");
    }
    if (fs::exists(out / "config.json", error)) {
        return;  // a run folder: a fresh run replaces only what runs write
    }
    for (const fs::directory_entry& entry : fs::directory_iterator(out, error)) {
        const std::string name = entry.path().filename().string();
        if (name != "evaluators" && name != kFolderLockName) {
            throw InputError("run --out " + out.string() +
                             ": is a folder that is not empty and not a run folder (no "
                             "config.json; it holds '" +
                             name + "'); give a new or empty folder, nothing there is touched");
        }
    }
    if (error) {
        throw InputError("run --out " + out.string() + ": cannot list it: " + error.message());
    }
}

}  // namespace calligraphy
