#include "batch/common_options.h"

#include <algorithm>
#include <iostream>

#include "core/errors.h"
#include "strokes/dataset_file.h"

namespace calligraphy::batch {

const OptionSpec kDatasetOption{"--dataset", "FILE",
                                "a dataset file instead of the embedded one (.csds)"};

const StrokeDataset& chooseDataset(const ParsedOptions& options, StrokeDataset& storage) {
    if (options.has("--dataset")) {
        storage = loadDatasetFile(options.required("--dataset"));
        return storage;
    }
    return defaultDataset();
}

StrokeClass parseStrokeClass(const std::string& id) {
    if (const auto stroke = strokeClassFromId(id)) {
        return *stroke;
    }
    std::string known;
    for (const StrokeClassInfo& info : strokeClassTable()) {
        known += (known.empty() ? "" : ", ") + std::string(info.id);
    }
    throw InputError("unknown stroke class '" + id + "' (known: " + known + ")");
}

std::vector<StrokeClass> chooseClasses(const ParsedOptions& options) {
    std::vector<StrokeClass> classes;
    for (const std::string& id : options.all("--class")) {
        classes.push_back(parseStrokeClass(id));
    }
    if (classes.empty()) {
        for (const StrokeClassInfo& info : strokeClassTable()) {
            classes.push_back(info.stroke);
        }
    }
    return classes;
}

bool wantsHelp(const std::vector<std::string>& arguments) {
    return std::find(arguments.begin(), arguments.end(), "--help") != arguments.end();
}

std::optional<ParsedOptions> parseCommandLine(const std::vector<std::string>& arguments,
                                              const std::vector<OptionSpec>& specs,
                                              const CommandHelp& help, Positional positional) {
    if (wantsHelp(arguments)) {
        std::cout << usageText(help.command, help.synopsis, help.description, specs);
        return std::nullopt;
    }
    return ParsedOptions(arguments, specs, help.command, positional);
}

}  // namespace calligraphy::batch
