// SPDX-License-Identifier: Apache-2.0
#include "session/writing_playback.h"

#include <algorithm>
#include <cmath>

namespace calligraphy::ui {

WritingPlayback::WritingPlayback()
    : setup_(defaultWritingSetup()), camera_(defaultCamera(setup_.board)) {}

void WritingPlayback::setTrajectory(const StrokeTrajectory& trajectory) {
    setMotion(defaultWritingSetup(), planWritingMotion(defaultWritingSetup(), trajectory));
}

void WritingPlayback::setMotion(const WritingSetup& setup, WritingMotion motion) {
    setup_ = setup;
    camera_ = defaultCamera(setup_.board);
    motion_ = std::move(motion);
    inkStep_.reset();
}

void WritingPlayback::clear() {
    motion_.reset();
    inkStep_.reset();
}

const GrayImage& WritingPlayback::inkAt(std::size_t step) {
    if (!motion_) {
        ink_ = GrayImage();
        return ink_;
    }
    step = std::min(step, motion_->steps() - 1);
    if (inkStep_ != step) {
        ink_ = boardInkAfter(setup_, *motion_, step + 1, kInkPixelsPerMm);
        inkStep_ = step;
    }
    return ink_;
}

render::SceneState WritingPlayback::scene(std::size_t step) {
    render::SceneState state;
    state.setup = setup_;
    if (motion_) {
        state.joints = motion_->joints[std::min(step, motion_->steps() - 1)];
        state.ink = inkAt(step);
    }
    return state;
}

GrayImage WritingPlayback::cameraPhoto(std::size_t step) {
    const GrayImage& ink = inkAt(step);
    const GrayImage blank(static_cast<int>(setup_.board.width * kInkPixelsPerMm),
                          static_cast<int>(setup_.board.height * kInkPixelsPerMm), 0.0f);
    return capturePhoto(camera_, setup_.board, ink.empty() ? blank : ink, kInkPixelsPerMm,
                        static_cast<std::uint64_t>(step));
}

GrayImage WritingPlayback::strokeBoxInk(std::size_t step, double marginMm) {
    const GrayImage& ink = inkAt(step);
    if (ink.empty()) {
        return {};
    }
    const StrokeToBoard& mapping = setup_.mapping;
    const int side =
        static_cast<int>(std::lround((mapping.gamma + 2 * marginMm) * kInkPixelsPerMm));
    const int left = static_cast<int>(std::lround((mapping.originX - marginMm) * kInkPixelsPerMm));
    // Canvas row 0 is the board's far edge (y = board.height); the box's top is y = y_s + γ.
    const int top = static_cast<int>(std::lround(
        (setup_.board.height - mapping.originY - mapping.gamma - marginMm) * kInkPixelsPerMm));
    GrayImage box(side, side, 0.0f);
    for (int y = 0; y < side; ++y) {
        for (int x = 0; x < side; ++x) {
            const int cx = left + x, cy = top + y;
            if (cx >= 0 && cy >= 0 && cx < ink.width && cy < ink.height) {
                box.at(x, y) = ink.at(cx, cy);
            }
        }
    }
    return box;
}

}  // namespace calligraphy::ui
