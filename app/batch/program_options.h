// SPDX-License-Identifier: Apache-2.0
#pragma once

// The options of a machine program that `export program` and `write-text --program` share:
// the work area, ink dips, travel feed and the arm's base offset.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "batch/command_line.h"
#include "machine/machine_program.h"

namespace calligraphy::batch {

struct ProgramChoices {
    std::optional<WorkArea> workArea;  ///< default: the board's sheet (defaultWorkArea)
    InkDip dip;
    double travelFeed = 3000;                          ///< mm/min
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();  ///< uarm/dobot: see programFrame
};

/// --work-area, --dip-every, --dip-at, --dip-wait, --feed, --offset.
std::vector<OptionSpec> programChoiceSpecs();

/// Reads them; InputError naming the option for a bad value or --dip-every without --dip-at.
ProgramChoices programChoices(const ParsedOptions& options);

/// "X,Y,Z" of option `name` in mm.
Eigen::Vector3d triple(const ParsedOptions& options, const std::string& name);

}  // namespace calligraphy::batch
