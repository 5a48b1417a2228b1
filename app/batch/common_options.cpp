// SPDX-License-Identifier: Apache-2.0
#include "batch/common_options.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "core/errors.h"
#include "strokes/dataset_file.h"

namespace calligraphy::batch {

const OptionSpec kDatasetOption{"--dataset", "FILE",
                                "a dataset file instead of the embedded one (.csds)"};

const OptionSpec kEvaluatorsOption{"--models", "MODELS",
                                   "folder of trained evaluators (MODELS/<class>.cae)"};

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
    for (const StrokeClassInfo& info : strokeTypeTable()) {
        known += (known.empty() ? "" : ", ") + std::string(info.id);
    }
    throw InputError("unknown stroke class or type '" + id + "' (known: " + known + ")");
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

void parseSize(const std::string& text, int& width, int& height, const std::string& option) {
    std::istringstream stream(text);
    char x = 0;
    long w = 0, h = 0;
    if (!(stream >> w >> x >> h) || (x != 'x' && x != 'X') || !stream.eof() || w < 16 || h < 16 ||
        w > 8192 || h > 8192) {
        throw InputError(option + ": '" + text +
                         "' is not WxH with each 16…8192 px (e.g. 1280x720)");
    }
    width = static_cast<int>(w);
    height = static_cast<int>(h);
}

double parseNumber(const ParsedOptions& options, const std::string& name, double fallback,
                   double minimum, double maximum) {
    if (!options.has(name)) {
        return fallback;
    }
    const std::string& text = options.required(name);
    std::size_t used = 0;
    double value = 0;
    try {
        value = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || !std::isfinite(value) || value < minimum || value > maximum) {
        std::ostringstream why;
        why << name << ": '" << text << "' is not a number in [" << minimum << ", " << maximum
            << "]";
        throw InputError(why.str());
    }
    return value;
}

}  // namespace calligraphy::batch
