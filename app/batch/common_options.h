// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "batch/command_line.h"
#include "strokes/stroke_class.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy::batch {

/// --dataset FILE: a dataset file instead of the embedded one.
extern const OptionSpec kDatasetOption;

/// --models MODELS: a folder of trained evaluators, MODELS/<class>.cae (evaluatorPath), what
/// `train-evaluator --out` writes and `learn`, `score` and `evaluate` read.
extern const OptionSpec kEvaluatorsOption;

/// The dataset a command works on: --dataset FILE (loaded into `storage`), or the embedded one.
const StrokeDataset& chooseDataset(const ParsedOptions& options, StrokeDataset& storage);

/// The classes named by --class (repeatable), all nine when none is given. InputError
/// listing the known ids for an unknown one.
std::vector<StrokeClass> chooseClasses(const ParsedOptions& options);

/// One class id; InputError listing the known ids otherwise.
StrokeClass parseStrokeClass(const std::string& id);

/// "WxH", each 16…8192 px, into width and height; InputError naming `option` otherwise.
void parseSize(const std::string& text, int& width, int& height,
               const std::string& option = "--size");

/// Option `name` as a number in [minimum, maximum], `fallback` when absent; InputError naming
/// it otherwise.
double parseNumber(const ParsedOptions& options, const std::string& name, double fallback,
                   double minimum, double maximum);

/// True when the arguments ask for --help (then the command prints its usage and exits 0).
bool wantsHelp(const std::vector<std::string>& arguments);

/// What a command's --help says (usageText): its words, synopsis and description.
struct CommandHelp {
    std::string command;  ///< "export gallery"; also names the command in input errors
    std::string synopsis;
    std::string description;
};

/// Every batch command's preamble: with --help, prints the usage on stdout and returns nothing
/// (the command then returns kExitSuccess); otherwise the arguments checked against `specs`
/// (InputError — exit status 2 — for an unknown option, a missing value, a repeated one).
std::optional<ParsedOptions> parseCommandLine(const std::vector<std::string>& arguments,
                                              const std::vector<OptionSpec>& specs,
                                              const CommandHelp& help,
                                              Positional positional = Positional::Refused);

}  // namespace calligraphy::batch
