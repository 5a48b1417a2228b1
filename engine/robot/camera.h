// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/gray_image.h"
#include "robot/writing_setup.h"

namespace calligraphy {

/// The camera on its bracket above the board (the paper's Fig. 3): an ideal pinhole with square
/// pixels and the principal point at the image centre, a little lens blur and sensor noise.
///
/// Frames: `boardFromCamera` places the camera in the board frame (mm); camera axes follow
/// OpenCV — x to the image's right, y down the image, z along the optical axis. Pixel
/// coordinates put pixel (u, v)'s centre at (u, v).
///
/// Default (our choice): 512 × 384 pixels, f = 1150 px, 420 mm above the board and 120 mm
/// behind its centre towards the robot, looking at the board's centre (16° off vertical), so the
/// board is seen as a trapezoid about 2.6 px/mm across; Gaussian blur σ = 0.7 px; noise
/// σ = 0.01 of full scale; paper 0.9, ink 0.08, the table around the board 0.35.
struct Camera {
    int width = 512;
    int height = 384;
    double focalPixels = 1150;
    Eigen::Isometry3d boardFromCamera = Eigen::Isometry3d::Identity();
    double blurSigma = 0.7;    ///< px
    double noiseSigma = 0.01;  ///< of full scale (0 = black, 1 = white)
    double paperWhite = 0.9;
    double inkBlack = 0.08;
    double tableGrey = 0.35;
};

/// The default camera for a board (aimed at its centre).
Camera defaultCamera(const Board& board);

/// A board-frame point (mm) → camera pixel coordinates.
Eigen::Vector2d projectToCamera(const Camera& camera, const Eigen::Vector3d& boardPoint);

/// The board's corners (0,0), (w,0), (w,h), (0,h) in camera pixels: what the rectification
/// trusts as known.
std::array<Eigen::Vector2d, 4> boardCornersInCamera(const Camera& camera, const Board& board);

/// What the camera sees: `ink` is a canvas covering the whole board (pixel rows down the page,
/// `pixelsPerMm` of them per mm, 1 = ink), drawn as dark ink on light paper, seen in
/// perspective, blurred, with seeded sensor noise (same seed → same photo). 1 = white.
GrayImage capturePhoto(const Camera& camera, const Board& board, const GrayImage& ink,
                       double pixelsPerMm, std::uint64_t seed);

/// Rectifies a photo back to the board frame with the board's known corners
/// (cv::getPerspectiveTransform, cv::warpPerspective): the board less `insetMm` along each edge
/// (the edge's pixels blend paper with the table, which would look like a frame of ink), at
/// `pixelsPerMm`, rows down the page, still a photo (1 = white). Pixel (c, r)'s centre is board
/// point (inset + (c + 0.5)/ppm, height − inset − (r + 0.5)/ppm).
GrayImage rectifyPhoto(const Camera& camera, const Board& board, const GrayImage& photo,
                       double pixelsPerMm, double insetMm = 3);

}  // namespace calligraphy
