// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "characters/character_composition.h"
#include "core/gray_image.h"
#include "robot/arm_simulation.h"
#include "robot/brush.h"
#include "robot/stroke_writer.h"
#include "robot/writing_motion.h"
#include "robot/writing_setup.h"

namespace calligraphy {

/// The character box: the em square written as a `boxMm` × `boxMm` square on the board. 60 mm
/// is the stroke box every class was learnt in (the class fitness measures strokes at true
/// size with the 1024-unit em box as that box), so a placed stroke is written at the size its
/// model was learnt at.
inline constexpr double kDefaultCharacterBoxMm = 60;

/// The default writing set-up with its stroke box made the character box: centred where the
/// stroke box is (205 mm in front of the base), the board grown to hold it with 10 mm to spare.
/// InputError for a size that is not a positive finite number, and — checkWritingSetup, which
/// samples the whole box at the paper, at full pressure and at hover height — naming the first
/// point of the box the arm cannot reach and why.
WritingSetup characterWritingSetup(double boxMm = kDefaultCharacterBoxMm,
                                   const BrushModel& brush = {});

/// The default writing set-up with its board grown to hold a widthMm × heightMm area with 10 mm
/// to spare (never smaller than the default board), centred where the stroke box is, and its
/// stroke box a boxMm square in the middle of it. Not checked for reach (checkWritingSetup).
/// InputError for a box size that is not a positive finite number.
WritingSetup boardWritingSetup(double widthMm, double heightMm, double boxMm,
                               const BrushModel& brush = {});

/// The arm's whole movement for a character: each stroke as planWritingMotion plans it (settle
/// at hover height, descend, write, lift) and, between strokes, a pen-up move at hover height
/// from above one stroke's end to above the next one's start (minimum jerk at the set-up's
/// peak speed). Board and robot frames and the joints as in WritingMotion.
struct CharacterMotion {
    WritingMotion motion;
    /// Per stroke, its entries [begin, end) in `motion` (settle to lift, travel excluded).
    std::vector<std::pair<std::size_t, std::size_t>> strokes;
};

/// A character as a writer lays it on the board: the kinematic writer's tip follows the planned
/// path exactly, the simulated arm's where its dynamics take it; the brush stamped as the
/// writers stamp.
struct WrittenCharacter {
    GrayImage ink;                          ///< the em square, pixels², 1 = ink (white on black)
    std::vector<GrayImage> strokeInk;       ///< each stroke's ink alone, same square
    CharacterMotion motion;                 ///< as planned (commanded)
    std::optional<TrackingError> tracking;  ///< simulated: the tip against the command
};

/// Plans the movement (InputError naming an unreachable tip position or a bad trajectory).
CharacterMotion planCharacterMotion(const WritingSetup& setup, const ComposedCharacter& composed);
/// The same appended to `motion` (pen-up travel from where it ends), for several characters on
/// one board; `setup`'s board must be the one `motion` was planned on.
void appendCharacterMotion(const WritingSetup& setup, const ComposedCharacter& composed,
                           CharacterMotion& motion);

/// The em square of the character box as a canvas of `pixels` rows and columns (row 0 at the
/// box's top edge, board y up).
CanvasFrame emSquareFrame(const WritingSetup& setup, int pixels);

/// The ink one placed stroke leaves in the em square at `pixels`, as the kinematic writer lays
/// it (the tip's timed path stamped; no inverse kinematics, which does not move the tip).
/// InputError for a trajectory that cannot be written.
GrayImage placedStrokeInk(const WritingSetup& setup, const StrokeTrajectory& trajectory,
                          int pixels);

/// Writes the composed character and images its ink in the em square at `pixels` (row 0 is the
/// em box's top, y = 900: the glyph's own raster). The simulated writer runs the arm in Bullet
/// through the whole movement (robot/arm_simulation.h), the ink laid where its tip went.
WrittenCharacter writeCharacter(const WritingSetup& setup, const ComposedCharacter& composed,
                                int pixels = 256, WriterKind writer = WriterKind::Kinematic);

}  // namespace calligraphy
