#pragma once

#include <vector>

#include "batch/command_line.h"
#include "strokes/stroke_class.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy::batch {

/// --dataset FILE: a dataset file instead of the embedded one.
extern const OptionSpec kDatasetOption;

/// The dataset a command works on: --dataset FILE (loaded into `storage`), or the embedded one.
const StrokeDataset& chooseDataset(const ParsedOptions& options, StrokeDataset& storage);

/// The classes named by --class (repeatable), all nine when none is given. InputError
/// listing the known ids for an unknown one.
std::vector<StrokeClass> chooseClasses(const ParsedOptions& options);

/// One class id; InputError listing the known ids otherwise.
StrokeClass parseStrokeClass(const std::string& id);

/// True when the arguments ask for --help (then the command prints its usage and exits 0).
bool wantsHelp(const std::vector<std::string>& arguments);

}  // namespace calligraphy::batch
