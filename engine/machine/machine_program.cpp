// SPDX-License-Identifier: Apache-2.0
#include "machine/machine_program.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/csv_number.h"
#include "core/errors.h"

namespace calligraphy {

namespace {

std::string point3(const Eigen::Vector3d& p) {
    return "(" + formatFixed(p.x(), 3) + ", " + formatFixed(p.y(), 3) + ", " +
           formatFixed(p.z(), 3) + ")";
}

const char* kindName(ProgramMove::Kind kind) {
    switch (kind) {
        case ProgramMove::Kind::Travel:
            return "travel";
        case ProgramMove::Kind::Write:
            return "write";
        case ProgramMove::Kind::Dip:
            return "dip";
        case ProgramMove::Kind::Dwell:
            return "dwell";
    }
    return "?";
}

// The header every dialect starts with (as comments in its own syntax, prefixed by the caller).
std::vector<std::string> commonHeader(const std::vector<ToolPath>& paths,
                                      const ProgramOptions& options) {
    std::vector<std::string> lines = options.headerLines;
    lines.push_back("units: millimetres; feeds in mm/min (G-code) or mm/s (Dobot velocity)");
    lines.push_back("work area (checked for every point): " + options.workArea.describe());
    lines.push_back("writing feeds follow the simulated timing (minimum-jerk, " +
                    formatFixed(paths.empty() ? 0.001 : paths.front().timeStep, 3) +
                    " s steps), one point every " + formatFixed(options.chordMm, 2) +
                    " mm of tip travel; travel feed " + formatFixed(options.travelFeed, 0) +
                    " mm/min");
    if (options.dip.everyStrokes > 0) {
        lines.push_back("ink dip every " + std::to_string(options.dip.everyStrokes) +
                        " stroke(s), before the first: above " + point3(options.dip.at) +
                        ", down to it, wait " + formatFixed(options.dip.dwellSeconds, 2) +
                        " s, up");
    }
    lines.push_back(std::to_string(paths.size()) + " stroke(s)");
    return lines;
}

std::string gcodeWord(char letter, double value) {
    return std::string(1, letter) + formatFixed(value, 3);
}

std::string gcodeProgram(const std::vector<ToolPath>& paths, const ProgramOptions& options,
                         const std::vector<ProgramMove>& moves) {
    const bool uarm = options.dialect == ProgramDialect::UArm;
    std::ostringstream out;
    if (uarm) {
        out << "; uArm Swift Pro G-code (uArm protocol: G0/G1 X Y Z F, G2004 P = wait in ms)\n"
               "; frame: the uArm's base frame, mm: x forward, y to the arm's left, z up; this "
               "file takes it as the studio's robot frame (origin on the base axis at the "
               "paper's height) plus --offset\n"
               "; set the end-effector mode (M2400) for your brush holder before running; "
               "M2019 (detach motors) is deliberately never sent: the brush would drop\n";
    } else {
        out << "; GRBL G-code with variable Z (pen plotter or GRBL arm)\n"
               "; frame: the board (paper) frame, mm: origin at the sheet's lower-left corner "
               "as the writer sees it, X to the right, Y up the page, Z up from the paper "
               "surface; Z < 0 is the brush pressed that deep into the paper\n"
               "; set the work origin (G10 L20 P1 X0 Y0 Z0) at that corner with the brush "
               "just touching the paper\n";
    }
    for (const std::string& line : commonHeader(paths, options)) {
        out << "; " << line << "\n";
    }
    if (uarm) {
        out << "M2120 V0 ; no position reports between the replies\nG90\n";
    } else {
        out << "G21 ; millimetres\nG90 ; absolute\nG94 ; feed per minute\n";
    }
    int stroke = -2;
    bool first = true;
    for (const ProgramMove& move : moves) {
        if (move.stroke != stroke && move.stroke >= 0) {
            stroke = move.stroke;
            out << "; stroke " << stroke + 1 << ": "
                << paths[static_cast<std::size_t>(stroke)].label << "\n";
        } else if (move.stroke < 0 && stroke != -1) {
            stroke = -1;
            out << "; ink dip\n";
        }
        const std::string xyz = gcodeWord('X', move.at.x()) + " " + gcodeWord('Y', move.at.y()) +
                                " " + gcodeWord('Z', move.at.z());
        switch (move.kind) {
            case ProgramMove::Kind::Travel:
                if (uarm) {
                    out << "G0 " << xyz << " F" << formatFixed(move.feed, 0) << "\n";
                } else if (first) {
                    // Rise first, then cross: the brush never drags over the paper.
                    out << "G0 Z" << formatFixed(move.at.z(), 3) << "\nG0 "
                        << gcodeWord('X', move.at.x()) << " " << gcodeWord('Y', move.at.y())
                        << "\n";
                } else {
                    out << "G0 " << xyz << "\n";
                }
                break;
            case ProgramMove::Kind::Write:
            case ProgramMove::Kind::Dip:
                out << "G1 " << xyz << " F" << formatFixed(move.feed, 0) << "\n";
                break;
            case ProgramMove::Kind::Dwell:
                if (uarm) {
                    out << "G2004 P" << formatFixed(move.dwell * 1000, 0) << "\n";
                } else {
                    out << "G4 P" << formatFixed(move.dwell, 3) << "\n";
                }
                break;
        }
        first = false;
    }
    if (!uarm) {
        out << "M2 ; end\n";
    }
    return out.str();
}

std::string dobotProgram(const std::vector<ToolPath>& paths, const ProgramOptions& options,
                         const std::vector<ProgramMove>& moves) {
    std::ostringstream out;
    out << "# Dobot Magician continuous-path point list (CP mode, absolute coordinates: "
           "cpMode = 1)\n"
           "# frame: the Magician's base frame, mm: x forward, y to the arm's left, z up; this "
           "file takes it as the studio's robot frame (origin on the base axis at the paper's "
           "height) plus --offset; r = end-effector rotation, deg (0: a round brush has no "
           "heading)\n"
           "# send write rows with SetCPCmd(cpMode=1, x, y, z, velocity) after "
           "SetCPParams(planAcc, junctionVel, acc, realTimeTrack=0), travel rows with "
           "SetPTPCmd(MOVL_XYZ, x, y, z, r), dwell rows with SetWAITCmd(dwell_s*1000 ms)\n";
    for (const std::string& line : commonHeader(paths, options)) {
        out << "# " << line << "\n";
    }
    out << "index,stroke,kind,x_mm,y_mm,z_mm,r_deg,velocity_mm_s,dwell_s\n";
    for (std::size_t i = 0; i < moves.size(); ++i) {
        const ProgramMove& m = moves[i];
        out << i << ',' << (m.stroke >= 0 ? std::to_string(m.stroke + 1) : std::string("dip"))
            << ',' << kindName(m.kind) << ',' << formatFixed(m.at.x(), 3) << ','
            << formatFixed(m.at.y(), 3) << ',' << formatFixed(m.at.z(), 3) << ",0,"
            << formatFixed(m.feed / 60, 3) << ',' << formatFixed(m.dwell, 3) << '\n';
    }
    return out.str();
}

}  // namespace

const char* programDialectName(ProgramDialect dialect) {
    switch (dialect) {
        case ProgramDialect::Grbl:
            return "grbl";
        case ProgramDialect::UArm:
            return "uarm";
        case ProgramDialect::Dobot:
            return "dobot";
    }
    return "?";
}

ProgramDialect programDialectFromName(const std::string& name) {
    for (ProgramDialect d : {ProgramDialect::Grbl, ProgramDialect::UArm, ProgramDialect::Dobot}) {
        if (name == programDialectName(d)) {
            return d;
        }
    }
    throw InputError("unknown program dialect '" + name + "' (grbl, uarm or dobot)");
}

bool WorkArea::contains(const Eigen::Vector3d& point) const {
    // A micrometre of slack: the default area's bounds are computed from the same numbers.
    constexpr double kSlack = 1e-3;
    return (point.array() >= min.array() - kSlack).all() &&
           (point.array() <= max.array() + kSlack).all();
}

std::string WorkArea::describe() const {
    return "x " + formatFixed(min.x(), 2) + ".." + formatFixed(max.x(), 2) + ", y " +
           formatFixed(min.y(), 2) + ".." + formatFixed(max.y(), 2) + ", z " +
           formatFixed(min.z(), 2) + ".." + formatFixed(max.z(), 2) + " mm";
}

WorkArea parseWorkArea(const std::string& text) {
    std::vector<double> values;
    std::istringstream stream(text);
    for (std::string field; std::getline(stream, field, ',');) {
        try {
            std::size_t used = 0;
            values.push_back(std::stod(field, &used));
            if (used != field.size()) {
                throw std::invalid_argument(field);
            }
        } catch (const std::exception&) {
            throw InputError("--work-area '" + text + "': '" + field + "' is not a number");
        }
    }
    if (values.size() != 6) {
        throw InputError("--work-area '" + text +
                         "' must be six numbers X0,Y0,Z0,X1,Y1,Z1 (mm: min corner, max corner)");
    }
    WorkArea area;
    area.min = {values[0], values[1], values[2]};
    area.max = {values[3], values[4], values[5]};
    checkWorkArea(area, "--work-area '" + text + "'");
    return area;
}

void checkWorkArea(const WorkArea& area, const std::string& what) {
    const bool bounded = area.min.allFinite() && area.max.allFinite() &&
                         (area.min.array().abs() <= kMaxProgramCoordinateMm).all() &&
                         (area.max.array().abs() <= kMaxProgramCoordinateMm).all();
    if (!bounded) {
        throw InputError(what + ": every bound must be a finite number within ±" +
                         formatFixed(kMaxProgramCoordinateMm, 0) +
                         " mm (no machine this writes for is larger)");
    }
    if (!(area.min.array() < area.max.array()).all()) {
        throw InputError(what + ": each minimum must be below its maximum");
    }
}

std::vector<ProgramMove> programMoves(const std::vector<ToolPath>& paths,
                                      const ProgramOptions& options) {
    if (!(options.chordMm > 0) || !(options.chordMm <= 100) || !(options.travelFeed > 0)) {
        throw InputError(
            "machine program: the chord (0…100 mm) and the travel feed must be "
            "positive");
    }
    if (!(options.travelFeed <= kMaxProgramFeedMmPerMin)) {
        throw InputError("machine program: the travel feed " + formatFixed(options.travelFeed, 0) +
                         " mm/min is above " + formatFixed(kMaxProgramFeedMmPerMin, 0) +
                         " mm/min (1 m/s)");
    }
    checkWorkArea(options.workArea, "machine program: the work area");
    const Eigen::Isometry3d& frame = options.programFromBoard;
    if (!frame.matrix().allFinite() ||
        !(frame.translation().array().abs() <= kMaxProgramCoordinateMm).all()) {
        throw InputError("machine program: the frame's offset must be finite and within ±" +
                         formatFixed(kMaxProgramCoordinateMm, 0) + " mm");
    }
    if (options.dip.everyStrokes > 0) {
        if (!options.dip.at.allFinite() ||
            !(options.dip.at.array().abs() <= kMaxProgramCoordinateMm).all()) {
            throw InputError("machine program: the ink well must be finite and within ±" +
                             formatFixed(kMaxProgramCoordinateMm, 0) + " mm");
        }
        if (!(options.dip.dwellSeconds >= 0 &&
              options.dip.dwellSeconds <= kMaxProgramDwellSeconds)) {
            throw InputError("machine program: the dip's wait must be 0…" +
                             formatFixed(kMaxProgramDwellSeconds, 0) + " s");
        }
    }
    std::vector<ProgramMove> moves;
    for (std::size_t k = 0; k < paths.size(); ++k) {
        const ToolPath& path = paths[k];
        if (path.board.size() < 2 || !(path.timeStep > 0)) {
            throw InputError("machine program: stroke " + std::to_string(k + 1) + " is empty");
        }
        const int stroke = static_cast<int>(k);
        const Eigen::Vector3d hover = frame * path.board.front();
        if (options.dip.everyStrokes > 0 &&
            k % static_cast<std::size_t>(options.dip.everyStrokes) == 0) {
            const Eigen::Vector3d well = options.dip.at;
            // Above the well by as much as the brush hovers above the paper.
            const Eigen::Vector3d above =
                well + Eigen::Vector3d(0, 0, hover.z() - frame.translation().z());
            moves.push_back({ProgramMove::Kind::Travel, above, options.travelFeed, 0, -1});
            moves.push_back({ProgramMove::Kind::Dip, well, options.travelFeed / 4, 0, -1});
            moves.push_back({ProgramMove::Kind::Dwell, well, 0, options.dip.dwellSeconds, -1});
            moves.push_back({ProgramMove::Kind::Dip, above, options.travelFeed / 4, 0, -1});
        }
        moves.push_back({ProgramMove::Kind::Travel, hover, options.travelFeed, 0, stroke});
        Eigen::Vector3d last = path.board.front();
        std::size_t lastIndex = 0;
        for (std::size_t i = 1; i < path.board.size(); ++i) {
            const Eigen::Vector3d& p = path.board[i];
            const bool end = i + 1 == path.board.size();
            // The contact points (brush touching down or lifting off) are always kept.
            const bool contact = (p.z() < 0) != (path.board[i - 1].z() < 0);
            if ((p - last).norm() < options.chordMm && !end && !contact) {
                continue;
            }
            const double seconds = path.timeStep * static_cast<double>(i - lastIndex);
            const double feed = std::max(1.0, (p - last).norm() / seconds * 60);
            moves.push_back({ProgramMove::Kind::Write, frame * p, feed, 0, stroke});
            last = p;
            lastIndex = i;
        }
    }
    for (const ProgramMove& move : moves) {
        // Nothing that is not a finite number reaches a machine (a path of NaNs would pass
        // the area's comparisons as "outside", but never silently).
        if (!move.at.allFinite() || !std::isfinite(move.feed) || !std::isfinite(move.dwell) ||
            move.feed > kMaxProgramFeedMmPerMin) {
            const std::string where =
                move.stroke >= 0 ? "stroke " + std::to_string(move.stroke + 1) + " '" +
                                       paths[static_cast<std::size_t>(move.stroke)].label + "'"
                                 : std::string("the ink dip");
            throw InputError("machine program: a " + std::string(kindName(move.kind)) +
                             " move of " + where + " is not a finite position and feed within " +
                             formatFixed(kMaxProgramFeedMmPerMin, 0) +
                             " mm/min; nothing was written");
        }
        if (!options.workArea.contains(move.at)) {
            const std::string where =
                move.stroke >= 0 ? "stroke " + std::to_string(move.stroke + 1) + " '" +
                                       paths[static_cast<std::size_t>(move.stroke)].label + "'"
                                 : std::string("the ink dip");
            throw InputError("machine program: point " + point3(move.at) + " mm (" + where + ", " +
                             kindName(move.kind) + ") leaves the work area " +
                             options.workArea.describe() +
                             "; give a larger --work-area, or fewer classes");
        }
    }
    return moves;
}

std::string machineProgram(const std::vector<ToolPath>& paths, const ProgramOptions& options) {
    const std::vector<ProgramMove> moves = programMoves(paths, options);
    return options.dialect == ProgramDialect::Dobot ? dobotProgram(paths, options, moves)
                                                    : gcodeProgram(paths, options, moves);
}

}  // namespace calligraphy
