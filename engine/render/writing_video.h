// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "render/writing_render.h"

namespace calligraphy::render {

/// How the video of the arm writing one stroke is made.
struct VideoOptions {
    WritingRenderOptions frame{960, 540};  ///< size, camera, ink resolution of every frame
    double fps = 30;                       ///< frames per second, 1…120
    /// Playback speed: 1 = real time; the default 0.5 shows the ~1.5 s stroke at half speed,
    /// slow enough for a class to follow the press, the fold and the lift.
    double speed = 0.5;
    double holdSeconds = 1.0;  ///< the finished stroke held still at the end, ≥ 0
    /// The camera turns this many degrees of azimuth over the whole video (0: still).
    double orbitDegrees = 0;
};

/// What was written: the file (an .avi instead of the .mp4 asked for when this OpenCV has no
/// MP4 encoder), its container and codec, and the frame count.
struct VideoResult {
    std::filesystem::path file;
    std::string container;  ///< "MP4" or "AVI"
    std::string codec;      ///< FourCC: "avc1" (H.264), "mp4v" or "MJPG"
    int frames = 0;
    int width = 0;
    int height = 0;
    double fps = 0;
};

/// Frames for a motion: ceil(duration / speed · fps) while writing (the first at the motion's
/// start, the last at its end), then round(hold · fps) of the finished stroke.
int videoFrameCount(const WritingMotion& motion, const VideoOptions& options);

/// Checks, before any frame is rendered, that `out` can take a video: it ends in .mp4 or .avi,
/// is not a folder or device, and its folder takes a quarter of a megabyte (written, flushed
/// and removed: a read-only place and a full disk are refused here). InputError "<what> OUT: …".
void checkVideoOutput(const std::filesystem::path& out, const std::string& what);

/// Renders the arm writing `trajectory` (the ink appears as it writes) through OSMesa and
/// encodes it with OpenCV's VideoWriter: `out` ending in .mp4 → MP4 (H.264, FourCC avc1; else
/// MPEG-4 Part 2, mp4v), falling back to AVI/MJPG next to it (same name, .avi) when no MP4
/// encoder opens; .avi → AVI/MJPG.
/// Written to a temporary file beside `out`, read back (every frame must be there) and only then
/// renamed over `out`: a failed run — a full disk, a write that failed, an exception from
/// `progress` — leaves no half video and the file that was there unchanged.
/// InputError for another extension, bad options (named), an unwritable folder or a full disk
/// (checkVideoOutput, then a check of the disk after every frame), or a video that does not
/// read back whole.
/// `progress(done, total)` is called after every frame when given.
VideoResult writeWritingVideo(const WritingSetup& setup, const StrokeTrajectory& trajectory,
                              const std::filesystem::path& out, const VideoOptions& options = {},
                              const std::function<void(int, int)>& progress = {});

/// The same for a motion planned elsewhere (a whole text on its board: characters/text_sheet.h).
VideoResult writeWritingVideo(const WritingSetup& setup, const WritingMotion& motion,
                              const std::filesystem::path& out, const VideoOptions& options = {},
                              const std::function<void(int, int)>& progress = {});

}  // namespace calligraphy::render
