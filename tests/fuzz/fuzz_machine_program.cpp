// SPDX-License-Identifier: Apache-2.0
// libFuzzer harness: the machine-program writer's numbers (machine/machine_program.h) — the
// options a user's flags make (--work-area, --offset, --dip-at, --dip-wait, --feed) and the tool
// path a learned model makes — as text, one line of comma-separated numbers each:
//   dialect, dip every N strokes, dip wait s, travel feed mm/min, chord mm, time step s
//   the work area: x0, y0, z0, x1, y1, z1
//   the frame's offset: x, y, z
//   the ink well: x, y, z
//   then the path's points, x, y, z a line (board frame, mm)
// ("inf", "nan" and "1e308" read as numbers). The writer may refuse them only with InputError;
// whatever it writes must hold only finite numbers of a machine's size (README.md,
// "Reliability": nothing non-finite in a machine program).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_support.h"
#include "machine/machine_program.h"

namespace {

std::vector<std::vector<double>> numberLines(const std::string& text) {
    std::vector<std::vector<double>> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line) && lines.size() < 2000;) {
        std::vector<double> numbers;
        const char* at = line.c_str();
        while (*at != '\0' && numbers.size() < 8) {
            char* end = nullptr;
            const double value = std::strtod(at, &end);
            if (end == at) {
                ++at;  // not a number here: skip a character
                continue;
            }
            numbers.push_back(value);
            at = end;
        }
        lines.push_back(numbers);
    }
    return lines;
}

double at(const std::vector<std::vector<double>>& lines, std::size_t line, std::size_t index,
          double fallback) {
    return line < lines.size() && index < lines[line].size() ? lines[line][index] : fallback;
}

// Every number outside comments must be finite and of a machine's size (feeds up to
// 60000 mm/min, waits up to 600000 ms, coordinates up to 10 m, indices of rows).
void checkNumbers(const std::string& program) {
    std::istringstream in(program);
    for (std::string line; std::getline(in, line);) {
        line = line.substr(0, line.find(';'));
        if (line.empty() || line[0] == '#' || line.rfind("index,", 0) == 0) {
            continue;
        }
        for (char& c : line) {
            c = c == ',' ? ' ' : c;
        }
        std::istringstream words(line);
        for (std::string word; words >> word;) {
            const std::string number = word.size() > 1 &&
                                               std::isalpha(static_cast<unsigned char>(word[0])) &&
                                               !std::isalpha(static_cast<unsigned char>(word[1]))
                                           ? word.substr(1)
                                           : word;
            char* end = nullptr;
            const double value = std::strtod(number.c_str(), &end);
            const bool isNumber = end != number.c_str();
            if (isNumber && (!std::isfinite(value) || std::abs(value) > 1e6)) {
                std::fprintf(stderr, "a machine program holds '%s' (line '%s')\n", word.c_str(),
                             line.c_str());
                std::abort();
            }
        }
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace calligraphy;
    const std::vector<std::vector<double>> lines = numberLines(fuzz::textOf(data, size));
    ProgramOptions options;
    const double dialect = at(lines, 0, 0, 0);
    options.dialect = dialect >= 2   ? ProgramDialect::Dobot
                      : dialect >= 1 ? ProgramDialect::UArm
                                     : ProgramDialect::Grbl;
    const double every = at(lines, 0, 1, 0);
    options.dip.everyStrokes = every >= 1 && every <= 1000 ? static_cast<int>(every) : 0;
    options.dip.dwellSeconds = at(lines, 0, 2, 0.5);
    options.travelFeed = at(lines, 0, 3, 3000);
    options.chordMm = at(lines, 0, 4, 0.25);
    const double timeStep = at(lines, 0, 5, 0.001);
    options.workArea.min = {at(lines, 1, 0, 0), at(lines, 1, 1, 0), at(lines, 1, 2, -10)};
    options.workArea.max = {at(lines, 1, 3, 120), at(lines, 1, 4, 120), at(lines, 1, 5, 30)};
    options.programFromBoard = Eigen::Isometry3d::Identity();
    options.programFromBoard.translation() =
        Eigen::Vector3d(at(lines, 2, 0, 0), at(lines, 2, 1, 0), at(lines, 2, 2, 0));
    options.dip.at = {at(lines, 3, 0, 10), at(lines, 3, 1, 10), at(lines, 3, 2, 0)};
    std::vector<ToolPath> paths(1);
    paths[0].label = "fuzz";
    paths[0].timeStep = timeStep;
    for (std::size_t line = 4; line < lines.size(); ++line) {
        if (line > 4 && at(lines, line, 0, 0) == 0 && lines[line].size() == 1) {
            paths.emplace_back();  // a line "0": the next stroke
            paths.back().label = "fuzz";
            paths.back().timeStep = timeStep;
            continue;
        }
        paths.back().board.emplace_back(at(lines, line, 0, 0), at(lines, line, 1, 0),
                                        at(lines, line, 2, 0));
    }
    fuzz::refusingOnlyWithInputError([&] { checkNumbers(machineProgram(paths, options)); });
    return 0;
}
