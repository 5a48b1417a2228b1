// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace calligraphy {

/// The machines a program can be written for (docs/exports.md states each one's frame).
enum class ProgramDialect {
    Grbl,   ///< GRBL G-code with variable Z: a pen plotter or a GRBL arm; the board frame
    UArm,   ///< uArm Swift Pro G-code (G0/G1 X Y Z F in its base frame)
    Dobot,  ///< Dobot Magician continuous-path point list (CSV of x, y, z, r, velocity)
};

const char* programDialectName(ProgramDialect dialect);  ///< "grbl" / "uarm" / "dobot"
/// InputError naming the known dialects for anything else.
ProgramDialect programDialectFromName(const std::string& name);

/// An axis-aligned box in the program's own frame (mm) that every emitted point must lie in.
struct WorkArea {
    Eigen::Vector3d min = Eigen::Vector3d::Zero();
    Eigen::Vector3d max = Eigen::Vector3d::Zero();
    bool contains(const Eigen::Vector3d& point) const;
    std::string describe() const;  ///< "x 0..120, y 0..120, z -6..18 mm"
};

/// The limits every number of every program is held to, whatever the dialect, besides the work
/// area: no desktop arm or plotter this writes for spans more than 10 m, moves faster than
/// 1 m/s, or should be told to wait longer than 10 minutes. A program never holds a number that
/// is not finite (README.md, "Reliability").
inline constexpr double kMaxProgramCoordinateMm = 10000;
inline constexpr double kMaxProgramFeedMmPerMin = 60000;
inline constexpr double kMaxProgramDwellSeconds = 600;

/// InputError "<what> …" unless every bound is finite, within ±kMaxProgramCoordinateMm, and
/// each minimum below its maximum.
void checkWorkArea(const WorkArea& area, const std::string& what);

/// "X0,Y0,Z0,X1,Y1,Z1" in mm (min corner, then max corner); InputError otherwise (as
/// checkWorkArea).
WorkArea parseWorkArea(const std::string& text);

/// One stroke as the machine follows it: the brush tip's commanded positions at a fixed time
/// step in the board frame (mm; z = −depth, positive while hovering), as TimedPath plans them:
/// hover above the first point, descend, write, lift.
struct ToolPath {
    std::string label;  ///< for the program's comments, e.g. "heng 横"
    double timeStep = 0.001;
    std::vector<Eigen::Vector3d> board;
};

/// An ink-dip macro before stroke 1, 1 + N, 1 + 2N, …: travel above the ink well, dip to `at`,
/// wait, come back up. `at` is in the program's frame.
struct InkDip {
    int everyStrokes = 0;  ///< 0 = no dipping
    Eigen::Vector3d at = Eigen::Vector3d::Zero();
    double dwellSeconds = 0.5;
};

struct ProgramOptions {
    ProgramDialect dialect = ProgramDialect::Grbl;
    /// Board frame → the program's frame (identity for GRBL; the arm's base frame otherwise).
    Eigen::Isometry3d programFromBoard = Eigen::Isometry3d::Identity();
    WorkArea workArea;
    InkDip dip;
    double travelFeed = 3000;  ///< mm/min for moves between strokes (where the dialect takes one)
    double chordMm = 0.25;     ///< a point is emitted every chordMm of tip travel (and at ends)
    std::vector<std::string> headerLines;  ///< extra comment lines (source, brush, layout)
};

/// One emitted position of the program, in its frame.
struct ProgramMove {
    enum class Kind { Travel, Write, Dip, Dwell } kind = Kind::Travel;
    Eigen::Vector3d at = Eigen::Vector3d::Zero();
    double feed = 0;   ///< mm/min (Write and Dip: from the timing; Travel: travelFeed)
    double dwell = 0;  ///< s (Dwell)
    int stroke = -1;   ///< 0-based stroke, −1 for the dip macro
};

/// The program's moves: for each path, the dip macro when due, a travel move above its first
/// point, then its points every chordMm with feeds = distance / time of the timing. Throws
/// InputError for options out of their limits (the work area, the feed up to
/// kMaxProgramFeedMmPerMin, the dip's well and its wait up to kMaxProgramDwellSeconds, a frame
/// that is not finite), and naming the first move outside the work area (its coordinates, its
/// stroke, and the area) or holding a number that is not finite.
std::vector<ProgramMove> programMoves(const std::vector<ToolPath>& paths,
                                      const ProgramOptions& options);

/// The program text in the dialect, its conventions stated in a header comment.
std::string machineProgram(const std::vector<ToolPath>& paths, const ProgramOptions& options);

}  // namespace calligraphy
