// SPDX-License-Identifier: Apache-2.0
#include "batch/batch_main.h"

#include <exception>
#include <iostream>
#include <sstream>
#include <utility>

#include "batch/batch_command.h"
#include "core/errors.h"

namespace calligraphy::batch {

namespace {

std::vector<BatchCommand> allCommands() {
    std::vector<BatchCommand> commands = datasetCommands();
    for (auto group : {evaluatorCommands, classifierCommands, robotCommands, learningCommands,
                       renderCommands, exportCommands, calibrationCommands, characterCommands,
                       gradingCommands, pipelineCommands}) {
        for (BatchCommand& command : group()) {
            commands.push_back(std::move(command));
        }
    }
    return commands;
}

std::size_t wordCount(const std::string& words) {
    std::istringstream stream(words);
    std::size_t count = 0;
    for (std::string word; stream >> word;) {
        ++count;
    }
    return count;
}

// True when the first words of `arguments` are the command's words.
bool matches(const BatchCommand& command, const std::vector<std::string>& arguments) {
    std::istringstream stream(command.words);
    std::size_t i = 0;
    for (std::string word; stream >> word; ++i) {
        if (i >= arguments.size() || arguments[i] != word) {
            return false;
        }
    }
    return true;
}

}  // namespace

std::string batchOverview() {
    std::ostringstream out;
    out << "Usage: calligraphy-studio --batch COMMAND [options]   (COMMAND --help for its "
           "options)\n\n"
           "Commands:\n";
    for (const BatchCommand& command : allCommands()) {
        std::string left = "  " + command.words;
        left.resize(std::max<std::size_t>(left.size() + 1, 20), ' ');
        out << left << command.summary << "\n";
    }
    out << "\nExit status: 0 success, 2 bad input (reason on stderr), 1 internal failure.\n";
    return out.str();
}

int runBatch(const std::vector<std::string>& arguments) {
    try {
        if (arguments.empty()) {  // a mistake: the usage goes where errors go
            std::cerr << batchOverview()
                      << "calligraphy-studio: error: --batch needs a COMMAND (see above)\n";
            return kExitBadInput;
        }
        if (arguments[0] == "--help" || arguments[0] == "-h") {
            std::cout << batchOverview();
            return kExitSuccess;
        }
        for (const BatchCommand& command : allCommands()) {
            if (matches(command, arguments)) {
                const std::vector<std::string> rest(
                    arguments.begin() + static_cast<std::ptrdiff_t>(wordCount(command.words)),
                    arguments.end());
                return command.run(rest);
            }
        }
        std::string given;
        for (std::size_t i = 0; i < arguments.size() && i < 2; ++i) {
            given += (i ? " " : "") + arguments[i];
        }
        throw InputError("unknown batch command '" + given +
                         "' (calligraphy-studio --batch --help lists them)");
    } catch (const InputError& error) {
        std::cerr << "calligraphy-studio: error: " << error.what() << "\n";
        return kExitBadInput;
    } catch (const std::exception& error) {
        std::cerr << "calligraphy-studio: internal error: " << error.what() << "\n";
        return kExitInternalFailure;
    }
}

}  // namespace calligraphy::batch
