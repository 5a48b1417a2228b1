// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>

#include "robot/camera.h"

using namespace calligraphy;

namespace {

constexpr double kPixelsPerMm = 4;

// A known board image: a filled rectangle, a disc and a diagonal bar, as ink coverage.
GrayImage knownBoard(const Board& board) {
    GrayImage ink(static_cast<int>(board.width * kPixelsPerMm),
                  static_cast<int>(board.height * kPixelsPerMm));
    for (int r = 0; r < ink.height; ++r) {
        for (int c = 0; c < ink.width; ++c) {
            const double x = (c + 0.5) / kPixelsPerMm, y = board.height - (r + 0.5) / kPixelsPerMm;
            const bool rectangle = x > 20 && x < 50 && y > 70 && y < 95;
            const bool disc = std::hypot(x - 80, y - 40) < 15;
            const bool bar = std::abs((x - 20) - (y - 20)) < 3 && x > 20 && x < 60;
            ink.at(c, r) = rectangle || disc || bar ? 1.0f : 0.0f;
        }
    }
    return ink;
}

}  // namespace

TEST(Camera, SeesTheWholeBoardInPerspective) {
    const Board board = defaultWritingSetup().board;
    const Camera camera = defaultCamera(board);
    const auto corners = boardCornersInCamera(camera, board);
    for (const Eigen::Vector2d& corner : corners) {
        EXPECT_GT(corner.x(), 10);
        EXPECT_LT(corner.x(), camera.width - 10);
        EXPECT_GT(corner.y(), 10);
        EXPECT_LT(corner.y(), camera.height - 10);
    }
    // Page up is image up, and the near (bottom) edge looks wider than the far one.
    EXPECT_GT(corners[0].y(), corners[3].y());
    EXPECT_GT(corners[1].x() - corners[0].x(), corners[2].x() - corners[3].x() + 5);
    // The board centre is on the optical axis.
    const Eigen::Vector2d centre = projectToCamera(camera, {60, 60, 0});
    EXPECT_NEAR(centre.x(), (camera.width - 1) / 2.0, 1e-9);
    EXPECT_NEAR(centre.y(), (camera.height - 1) / 2.0, 1e-9);
}

TEST(Camera, RectificationRecoversAKnownBoardImage) {
    const Board board = defaultWritingSetup().board;
    const Camera camera = defaultCamera(board);
    const GrayImage ink = knownBoard(board);
    const GrayImage photo = capturePhoto(camera, board, ink, kPixelsPerMm, 7);
    const double inset = 3;
    const GrayImage rectified = rectifyPhoto(camera, board, photo, kPixelsPerMm, inset);
    const int offset = static_cast<int>(inset * kPixelsPerMm);
    ASSERT_EQ(rectified.width, ink.width - 2 * offset);
    // Thresholded half-way between paper and ink.
    const float threshold = static_cast<float>((camera.paperWhite + camera.inkBlack) / 2);
    std::size_t both = 0, either = 0;
    for (int r = 0; r < rectified.height; ++r) {
        for (int c = 0; c < rectified.width; ++c) {
            const bool seen = rectified.at(c, r) < threshold;
            const bool truth = ink.at(c + offset, r + offset) > 0.5f;
            both += seen && truth;
            either += seen || truth;
        }
    }
    const double iou = static_cast<double>(both) / static_cast<double>(either);
    EXPECT_GE(iou, 0.95);
}

TEST(Camera, SameSeedSamePhotoAndTheNoiseIsSmall) {
    const Board board = defaultWritingSetup().board;
    const Camera camera = defaultCamera(board);
    const GrayImage ink = knownBoard(board);
    const GrayImage a = capturePhoto(camera, board, ink, kPixelsPerMm, 1);
    const GrayImage b = capturePhoto(camera, board, ink, kPixelsPerMm, 1);
    const GrayImage c = capturePhoto(camera, board, ink, kPixelsPerMm, 2);
    EXPECT_EQ(a.pixels, b.pixels);
    EXPECT_NE(a.pixels, c.pixels);
    double squared = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        squared += (a.pixels[i] - c.pixels[i]) * (a.pixels[i] - c.pixels[i]);
    }
    // Two independent noise draws differ by √2·σ in RMS.
    const double rms = std::sqrt(squared / static_cast<double>(a.pixels.size()));
    EXPECT_NEAR(rms, std::sqrt(2.0) * camera.noiseSigma, 0.3 * camera.noiseSigma);
}
