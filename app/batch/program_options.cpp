// SPDX-License-Identifier: Apache-2.0
#include "batch/program_options.h"

#include "core/csv_number.h"
#include "core/errors.h"

namespace calligraphy::batch {

Eigen::Vector3d triple(const ParsedOptions& options, const std::string& name) {
    const std::vector<double> v = parseNumberList(options.required(name), name, 3);
    const Eigen::Vector3d p(v[0], v[1], v[2]);
    // A position sent to a machine: finite, and within the size of any machine this writes for.
    if (!p.allFinite() || !(p.array().abs() <= kMaxProgramCoordinateMm).all()) {
        throw InputError(name + " " + options.required(name) +
                         ": each coordinate must be a finite number of mm within ±" +
                         formatFixed(kMaxProgramCoordinateMm, 0));
    }
    return p;
}

std::vector<OptionSpec> programChoiceSpecs() {
    return {
        {"--work-area", "X0,Y0,Z0,X1,Y1,Z1",
         "the box every point must stay in, mm in the program's frame (default: the board's "
         "sheet, from full depth to 10 mm above hover height)"},
        {"--dip-every", "N", "an ink-dip macro before stroke 1 and every N strokes"},
        {"--dip-at", "X,Y,Z", "the ink well, mm in the program's frame (with --dip-every)"},
        {"--dip-wait", "S", "seconds the brush stays in the ink (default 0.5)"},
        {"--feed", "F", "travel feed between strokes, mm/min (default 3000)"},
        {"--offset", "X,Y,Z",
         "uarm/dobot: where the studio's robot frame origin lies in the arm's base frame, mm "
         "(default 0,0,0)"},
    };
}

ProgramChoices programChoices(const ParsedOptions& options) {
    ProgramChoices choices;
    if (options.has("--offset")) {
        choices.offset = triple(options, "--offset");
    }
    if (options.has("--work-area")) {
        choices.workArea = parseWorkArea(options.required("--work-area"));
    }
    if (options.has("--dip-every") != options.has("--dip-at")) {
        throw InputError("--dip-every N and --dip-at X,Y,Z go together");
    }
    if (options.has("--dip-every")) {
        choices.dip.everyStrokes = static_cast<int>(options.integer("--dip-every", 1, 1, 100000));
        choices.dip.at = triple(options, "--dip-at");
        if (options.has("--dip-wait")) {
            choices.dip.dwellSeconds =
                parseNumberList(options.required("--dip-wait"), "--dip-wait", 1)[0];
            if (!(choices.dip.dwellSeconds >= 0 &&
                  choices.dip.dwellSeconds <= kMaxProgramDwellSeconds)) {
                throw InputError("--dip-wait " + options.required("--dip-wait") +
                                 ": the wait in the ink must be 0…" +
                                 formatFixed(kMaxProgramDwellSeconds, 0) + " s");
            }
        }
    } else if (options.has("--dip-wait")) {
        throw InputError(
            "--dip-wait S is the wait of the ink dip: give --dip-every N and "
            "--dip-at X,Y,Z too");
    }
    if (options.has("--feed")) {
        choices.travelFeed = parseNumberList(options.required("--feed"), "--feed", 1)[0];
        if (!(choices.travelFeed > 0 && choices.travelFeed <= kMaxProgramFeedMmPerMin)) {
            throw InputError("--feed " + options.required("--feed") +
                             ": the travel feed must be a positive number of mm/min up to " +
                             formatFixed(kMaxProgramFeedMmPerMin, 0) + " (1 m/s)");
        }
    }
    return choices;
}

}  // namespace calligraphy::batch
