// SPDX-License-Identifier: Apache-2.0
#include "robot/camera.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/errors.h"
#include "core/opencv_image.h"
#include "core/random.h"

namespace calligraphy {

namespace {

// Board plane (z = 0) → camera pixels, as a homography on (x, y, 1).
Eigen::Matrix3d boardToCameraHomography(const Camera& camera) {
    const Eigen::Isometry3d cameraFromBoard = camera.boardFromCamera.inverse();
    Eigen::Matrix3d rt;
    rt.col(0) = cameraFromBoard.linear().col(0);
    rt.col(1) = cameraFromBoard.linear().col(1);
    rt.col(2) = cameraFromBoard.translation();
    Eigen::Matrix3d k;
    k << camera.focalPixels, 0, (camera.width - 1) / 2.0, 0, camera.focalPixels,
        (camera.height - 1) / 2.0, 0, 0, 1;
    return k * rt;
}

// Canvas pixel (u, v) (centre convention) → board (x, y, 1), for a canvas covering the board.
Eigen::Matrix3d canvasToBoard(const Board& board, double pixelsPerMm) {
    Eigen::Matrix3d a;
    a << 1 / pixelsPerMm, 0, 0.5 / pixelsPerMm, 0, -1 / pixelsPerMm,
        board.height - 0.5 / pixelsPerMm, 0, 0, 1;
    return a;
}

cv::Matx33d toMatx(const Eigen::Matrix3d& m) {
    cv::Matx33d out;
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
            out(r, c) = m(r, c);
        }
    }
    return out;
}

}  // namespace

Camera defaultCamera(const Board& board) {
    Camera camera;
    const Eigen::Vector3d target(board.width / 2, board.height / 2, 0);
    const Eigen::Vector3d centre = target + Eigen::Vector3d(0, -120, 420);
    const Eigen::Vector3d z = (target - centre).normalized();
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX();  // image right = page right
    const Eigen::Vector3d y = z.cross(x);                // image down = page down
    camera.boardFromCamera = Eigen::Isometry3d::Identity();
    camera.boardFromCamera.linear().col(0) = x;
    camera.boardFromCamera.linear().col(1) = y;
    camera.boardFromCamera.linear().col(2) = z;
    camera.boardFromCamera.translation() = centre;
    return camera;
}

Eigen::Vector2d projectToCamera(const Camera& camera, const Eigen::Vector3d& boardPoint) {
    const Eigen::Vector3d p = camera.boardFromCamera.inverse() * boardPoint;
    return {camera.focalPixels * p.x() / p.z() + (camera.width - 1) / 2.0,
            camera.focalPixels * p.y() / p.z() + (camera.height - 1) / 2.0};
}

std::array<Eigen::Vector2d, 4> boardCornersInCamera(const Camera& camera, const Board& board) {
    return {projectToCamera(camera, {0, 0, 0}), projectToCamera(camera, {board.width, 0, 0}),
            projectToCamera(camera, {board.width, board.height, 0}),
            projectToCamera(camera, {0, board.height, 0})};
}

GrayImage capturePhoto(const Camera& camera, const Board& board, const GrayImage& ink,
                       double pixelsPerMm, std::uint64_t seed) {
    if (ink.empty() || !(pixelsPerMm > 0)) {
        throw InputError("camera: the paper canvas is empty");
    }
    // The paper as it reflects light: white where bare, dark where inked.
    cv::Mat paper = asMat(ink) * (camera.inkBlack - camera.paperWhite) + camera.paperWhite;
    const Eigen::Matrix3d homography =
        boardToCameraHomography(camera) * canvasToBoard(board, pixelsPerMm);
    GrayImage photo(camera.width, camera.height);
    cv::Mat out = asMat(photo);
    cv::warpPerspective(paper, out, toMatx(homography), out.size(), cv::INTER_LINEAR,
                        cv::BORDER_CONSTANT, cv::Scalar(camera.tableGrey));
    if (camera.blurSigma > 0) {
        cv::GaussianBlur(out, out, cv::Size(0, 0), camera.blurSigma);
    }
    if (camera.noiseSigma > 0) {
        // Triangular noise from two 16-bit uniforms per value (variance 1/6 before scaling):
        // bell-shaped enough for sensor noise, and one generator call per two pixels.
        Random random(seed);
        const float scale = static_cast<float>(camera.noiseSigma * std::sqrt(6.0));
        auto noise = [scale](std::uint32_t bits) {
            const float u = static_cast<float>(bits & 0xFFFFu) * (1.0f / 65536.0f);
            const float v = static_cast<float>(bits >> 16) * (1.0f / 65536.0f);
            return scale * (u + v - 1.0f);
        };
        std::vector<float>& pixels = photo.pixels;
        for (std::size_t i = 0; i < pixels.size(); i += 2) {
            const std::uint64_t bits = random.next();
            pixels[i] = std::clamp(pixels[i] + noise(static_cast<std::uint32_t>(bits)), 0.0f, 1.0f);
            if (i + 1 < pixels.size()) {
                pixels[i + 1] = std::clamp(
                    pixels[i + 1] + noise(static_cast<std::uint32_t>(bits >> 32)), 0.0f, 1.0f);
            }
        }
    }
    return photo;
}

GrayImage rectifyPhoto(const Camera& camera, const Board& board, const GrayImage& photo,
                       double pixelsPerMm, double insetMm) {
    if (photo.empty() || !(pixelsPerMm > 0) || insetMm < 0 ||
        2 * insetMm >= std::min(board.width, board.height)) {
        throw InputError("camera: nothing to rectify (empty photo or inset larger than the board)");
    }
    const auto corners = boardCornersInCamera(camera, board);
    const Eigen::Vector2d boardCorners[4] = {
        {0, 0}, {board.width, 0}, {board.width, board.height}, {0, board.height}};
    std::vector<cv::Point2f> source, target;
    for (int i = 0; i < 4; ++i) {
        source.emplace_back(static_cast<float>(corners[static_cast<std::size_t>(i)].x()),
                            static_cast<float>(corners[static_cast<std::size_t>(i)].y()));
        // Board corner → rectified pixel coordinates (centre convention, rows down the page).
        target.emplace_back(
            static_cast<float>((boardCorners[i].x() - insetMm) * pixelsPerMm - 0.5),
            static_cast<float>((board.height - insetMm - boardCorners[i].y()) * pixelsPerMm - 0.5));
    }
    const cv::Mat transform = cv::getPerspectiveTransform(source, target);
    const int width = static_cast<int>(std::lround((board.width - 2 * insetMm) * pixelsPerMm));
    const int height = static_cast<int>(std::lround((board.height - 2 * insetMm) * pixelsPerMm));
    GrayImage rectified(width, height);
    cv::Mat out = asMat(rectified);
    cv::warpPerspective(asMat(photo), out, transform, out.size(), cv::INTER_LINEAR,
                        cv::BORDER_REPLICATE);
    return rectified;
}

}  // namespace calligraphy
