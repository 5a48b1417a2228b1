// SPDX-License-Identifier: Apache-2.0
#include "batch/batch_main.h"

#include <exception>
#include <iostream>
#include <sstream>
#include <utility>

#include "batch/batch_command.h"
#include "batch/stop_on_signals.h"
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

// Bytes of quoted text a reason shows before it is cut (more than any path or value a reason
// quotes in earnest).
constexpr std::size_t kMaxQuotedBytes = 240;

// The reason as one short line, whatever the input held: what it quotes ("…" or '…') is cut to
// kMaxQuotedBytes (at a character boundary, with the full length said), so that a 10 MB JSON
// key is not printed whole, and line breaks and other control characters are written as
// escapes.
std::string oneLineReason(const std::string& reason) {
    std::string out;
    std::size_t i = 0;
    const auto appendEscaped = [&out](unsigned char c) {
        if (c == '\n') {
            out += "\\n";
        } else if (c == '\r') {
            out += "\\r";
        } else if (c == '\t') {
            out += "\\t";
        } else if (c < 0x20 || c == 0x7F) {
            static const char* digits = "0123456789abcdef";
            out += "\\x";
            out += digits[c >> 4];
            out += digits[c & 15];
        } else {
            out += static_cast<char>(c);
        }
    };
    while (i < reason.size()) {
        const char quote = reason[i];
        // A single quote opens a quotation only after a space, a bracket or at the start (not
        // the apostrophe of "the user's").
        const bool opens =
            quote == '"' ||
            (quote == '\'' && (i == 0 || reason[i - 1] == ' ' || reason[i - 1] == '('));
        const std::size_t close = opens ? reason.find(quote, i + 1) : std::string::npos;
        if (close != std::string::npos && close - i - 1 > kMaxQuotedBytes) {
            std::size_t cut = i + 1 + kMaxQuotedBytes;
            while (cut > i + 1 && (static_cast<unsigned char>(reason[cut]) & 0xC0) == 0x80) {
                --cut;  // not inside a UTF-8 sequence
            }
            out += quote;
            for (std::size_t k = i + 1; k < cut; ++k) {
                appendEscaped(static_cast<unsigned char>(reason[k]));
            }
            out += "…";
            out += quote;
            out += " (" + std::to_string(close - i - 1) + " bytes)";
            i = close + 1;
            continue;
        }
        appendEscaped(static_cast<unsigned char>(reason[i]));
        ++i;
    }
    return out;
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
        std::cerr << "calligraphy-studio: error: " << oneLineReason(error.what()) << "\n";
        return kExitBadInput;
    } catch (const StoppedBySignal& stopped) {
        std::cerr << "calligraphy-studio: " << stopped.what() << "\n";
        return kExitStoppedBySignal;
    } catch (const std::exception& error) {
        std::cerr << "calligraphy-studio: internal error: " << oneLineReason(error.what()) << "\n";
        return kExitInternalFailure;
    }
}

}  // namespace calligraphy::batch
