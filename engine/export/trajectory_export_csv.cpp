// SPDX-License-Identifier: Apache-2.0
// The trajectory CSV (docs/exports.md): one table for both record kinds, so that a
// spreadsheet or pandas reads it in one go and a `record` filter separates them.

#include <cmath>
#include <sstream>

#include "core/csv_number.h"
#include "core/errors.h"
#include "export/trajectory_export.h"

namespace calligraphy {

namespace {

constexpr const char* kFormatLine = "# calligraphy-trajectory-export v1";
constexpr const char* kHeader =
    "record,sample,index,t_s,phase,x,y,pressure,board_x_mm,board_y_mm,board_z_mm,robot_x_mm,"
    "robot_y_mm,robot_z_mm,theta1_rad,theta2_rad,theta3_rad,theta4_rad";
constexpr std::size_t kColumns = 18;

void putVector(std::ostream& out, const Eigen::Vector3d& v) {
    out << ',' << formatCsvNumber(v.x()) << ',' << formatCsvNumber(v.y()) << ','
        << formatCsvNumber(v.z());
}

void putJoints(std::ostream& out, const JointVector& q) {
    for (int j = 0; j < 4; ++j) {
        out << ',' << formatCsvNumber(q[j]);
    }
}

std::vector<std::string> splitFields(const std::string& line) {
    std::vector<std::string> fields;
    std::string field;
    std::istringstream stream(line);
    while (std::getline(stream, field, ',')) {
        fields.push_back(field);
    }
    if (!line.empty() && line.back() == ',') {
        fields.emplace_back();
    }
    return fields;
}

// The value after "key " in a comment line "# key value".
bool commentValue(const std::string& line, const std::string& key, std::string& value) {
    const std::string prefix = "# " + key + " ";
    if (line.rfind(prefix, 0) != 0) {
        return false;
    }
    value = line.substr(prefix.size());
    return true;
}

}  // namespace

std::string trajectoryExportCsv(const TrajectoryExport& exported) {
    std::ostringstream out;
    out << kFormatLine << "\n"
        << "# class " << strokeClassInfo(exported.stroke).id << "\n"
        << "# source " << exported.source << "\n"
        << "# time_step_s " << formatCsvNumber(exported.timeStep) << "\n"
        << "# frames: x,y,pressure = stroke frame (x right, y up, in [0,1]; pressure 0..5); "
           "board_* = board frame mm (origin lower-left of the board, y up the page, z = -depth); "
           "robot_* = robot frame mm (x forward, y left, z up, origin on the base axis at paper "
           "height); theta = joint angles rad\n"
        << "# point rows: the trajectory's points in writing order (index 0 = where the brush "
           "comes down); step rows: the planned motion per time step (t_s, phase); empty = does "
           "not apply\n"
        << kHeader << "\n";
    for (const ExportedPoint& p : exported.points) {
        out << "point," << p.sample << ',' << p.index << ",,," << formatCsvNumber(p.stroke.x) << ','
            << formatCsvNumber(p.stroke.y) << ',' << formatCsvNumber(p.stroke.pressure);
        putVector(out, p.board);
        putVector(out, p.robot);
        putJoints(out, p.joints);
        out << '\n';
    }
    for (const ExportedStep& s : exported.steps) {
        out << "step," << s.sample << ',' << s.step << ',' << formatCsvNumber(s.time) << ','
            << motionPhaseName(s.phase) << ",,,";
        putVector(out, s.board);
        putVector(out, s.robot);
        putJoints(out, s.joints);
        out << '\n';
    }
    return out.str();
}

TrajectoryExport parseTrajectoryExportCsv(const std::string& text, const std::string& where) {
    std::istringstream in(text);
    std::string line;
    if (!std::getline(in, line) || line != kFormatLine) {
        throw InputError(where + ": not a trajectory export (the first line must be \"" +
                         kFormatLine + "\")");
    }
    TrajectoryExport exported;
    bool haveClass = false, haveHeader = false;
    int lineNumber = 1;
    while (std::getline(in, line)) {
        ++lineNumber;
        const std::string at = where + " line " + std::to_string(lineNumber);
        if (line.empty()) {
            continue;
        }
        std::string value;
        if (line[0] == '#') {
            if (commentValue(line, "class", value)) {
                const auto stroke = strokeClassFromId(value);
                if (!stroke) {
                    throw InputError(at + ": unknown stroke class '" + value + "'");
                }
                exported.stroke = *stroke;
                haveClass = true;
            } else if (commentValue(line, "source", value)) {
                exported.source = value;
            } else if (commentValue(line, "time_step_s", value)) {
                exported.timeStep = parseCsvNumber(value, at);
            }
            continue;
        }
        if (!haveHeader) {
            if (line != kHeader) {
                throw InputError(at + ": expected the header \"" + std::string(kHeader) + "\"");
            }
            haveHeader = true;
            continue;
        }
        const std::vector<std::string> f = splitFields(line);
        if (f.size() != kColumns) {
            throw InputError(at + ": has " + std::to_string(f.size()) + " fields, not " +
                             std::to_string(kColumns));
        }
        auto number = [&](std::size_t i) { return parseCsvNumber(f[i], at); };
        auto integer = [&](std::size_t i) {
            const double v = number(i);
            if (!(std::floor(v) == v) || v < 0) {
                throw InputError(at + ": '" + f[i] + "' is not a non-negative integer");
            }
            return static_cast<int>(v);
        };
        auto vector = [&](std::size_t i) {
            return Eigen::Vector3d(number(i), number(i + 1), number(i + 2));
        };
        const JointVector q(number(14), number(15), number(16), number(17));
        if (f[0] == "point") {
            ExportedPoint p;
            p.sample = integer(1);
            p.index = integer(2);
            p.stroke = {number(5), number(6), number(7)};
            p.board = vector(8);
            p.robot = vector(11);
            p.joints = q;
            exported.points.push_back(p);
        } else if (f[0] == "step") {
            ExportedStep s;
            s.sample = integer(1);
            s.step = integer(2);
            s.time = number(3);
            try {
                s.phase = motionPhaseFromName(f[4]);
            } catch (const InputError& error) {
                throw InputError(at + ": " + error.what());
            }
            s.board = vector(8);
            s.robot = vector(11);
            s.joints = q;
            exported.steps.push_back(s);
        } else {
            throw InputError(at + ": unknown record '" + f[0] + "' (point or step)");
        }
    }
    if (!haveClass || !haveHeader) {
        throw InputError(where + ": incomplete (no \"# class\" line or no header)");
    }
    return exported;
}

}  // namespace calligraphy
