// SPDX-License-Identifier: Apache-2.0
#include "render/writing_video.h"

#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <system_error>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "render/offscreen_renderer.h"

namespace calligraphy::render {

namespace fs = std::filesystem;

namespace {

void checkOptions(const VideoOptions& options) {
    std::ostringstream why;
    if (!(options.fps >= 1 && options.fps <= 120)) {
        why << "video: fps " << options.fps << " is outside 1…120";
    } else if (!(options.speed >= 0.05 && options.speed <= 20)) {
        why << "video: speed " << options.speed << " is outside 0.05…20";
    } else if (!(options.holdSeconds >= 0 && options.holdSeconds <= 60)) {
        why << "video: hold " << options.holdSeconds << " s is outside 0…60 s";
    } else if (!std::isfinite(options.orbitDegrees)) {
        why << "video: the orbit must be a finite number of degrees";
    } else if (options.frame.width < 16 || options.frame.height < 16 ||
               options.frame.width > 4096 || options.frame.height > 4096 ||
               options.frame.width % 2 != 0 || options.frame.height % 2 != 0) {
        why << "video: the frame size " << options.frame.width << "×" << options.frame.height
            << " px must be even and within 16…4096 px (encoders need even sizes)";
    } else {
        checkOrbitView(options.frame.view);
        return;
    }
    throw InputError(why.str());
}

std::string lowerExtension(const fs::path& path) {
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension;
}

// A temporary file beside `target`, with its extension (VideoWriter picks the container by it).
fs::path temporaryBeside(const fs::path& target) {
    fs::path temporary = target;
    temporary.replace_filename("." + target.stem().string() + ".partial-" +
                               std::to_string(::getpid()) + target.extension().string());
    return temporary;
}

// What the disk must take before a writer is opened: a probe of this size is written and
// flushed beside the video (core/atomic_file.h checkWritableFolder). A place that cannot take
// it is refused before any frame is rendered, and before OpenCV's VideoWriter is asked to open
// there: its GStreamer backend, tried when FFmpeg's open fails, leaks under the sanitizers.
constexpr std::size_t kProbeBytes = 256 * 1024;

// The folder the video goes into ("." for a bare name).
fs::path folderOf(const fs::path& file) {
    return file.has_parent_path() ? file.parent_path() : fs::path(".");
}

// True when the file system holding `file` has no block left at all (statvfs), which is how
// a full disk shows while OpenCV's writer swallows the failed writes.
bool diskFull(const fs::path& file) {
    struct statvfs info {};
    return ::statvfs(folderOf(file).c_str(), &info) == 0 && info.f_bfree == 0;
}

std::string freeSpace(const fs::path& file) {
    struct statvfs info {};
    if (::statvfs(folderOf(file).c_str(), &info) != 0) {
        return "";
    }
    const double bytes = static_cast<double>(info.f_bavail) * static_cast<double>(info.f_frsize);
    std::ostringstream text;
    text.precision(3);
    text << "; " << bytes / (1024.0 * 1024.0) << " MiB free there";
    return text.str();
}

// The capture backend that reads what the writer's backend wrote: the same library, so that a
// damaged file is not handed on to another backend (GStreamer's leaks under the sanitizers).
int readerFor(const std::string& writerBackend) {
    if (writerBackend == "FFMPEG") {
        return cv::CAP_FFMPEG;
    }
    if (writerBackend == "GSTREAMER") {
        return cv::CAP_GSTREAMER;
    }
    if (writerBackend == "CV_MJPEG" || writerBackend == "OPENCV_MJPEG") {
        return cv::CAP_OPENCV_MJPEG;
    }
    return cv::CAP_ANY;
}

// How many frames the finished file holds, read back as a player would (0 when it does not
// open: a container cut short before its header or index).
int framesReadBack(const fs::path& file, int backend) {
    cv::VideoCapture capture;
    try {
        if (!capture.open(file.string(), backend)) {
            return 0;
        }
        int frames = 0;
        while (capture.grab()) {
            ++frames;
        }
        return frames;
    } catch (const cv::Exception&) {
        return 0;
    }
}

struct OpenedWriter {
    cv::VideoWriter writer;
    fs::path temporary;
};

bool tryOpen(OpenedWriter& opened, const fs::path& target, const char* fourcc, double fps,
             int width, int height) {
    opened.temporary = temporaryBeside(target);
    const int code = cv::VideoWriter::fourcc(fourcc[0], fourcc[1], fourcc[2], fourcc[3]);
    try {
        opened.writer.open(opened.temporary.string(), cv::CAP_ANY, code, fps,
                           cv::Size(width, height), true);
    } catch (const cv::Exception&) {
        return false;
    }
    if (!opened.writer.isOpened()) {
        std::error_code ignored;
        fs::remove(opened.temporary, ignored);
        return false;
    }
    return true;
}

}  // namespace

void checkVideoOutput(const fs::path& out, const std::string& what) {
    const std::string extension = lowerExtension(out);
    if (extension != ".mp4" && extension != ".avi") {
        throw InputError(what + " " + out.string() + ": must end in .mp4 (MP4) or .avi (AVI/MJPG)");
    }
    checkWritableFile(out, what, kProbeBytes);
}

int videoFrameCount(const WritingMotion& motion, const VideoOptions& options) {
    const int writing =
        std::max(2, static_cast<int>(std::ceil(motion.duration() / options.speed * options.fps)));
    return writing + static_cast<int>(std::lround(options.holdSeconds * options.fps));
}

VideoResult writeWritingVideo(const WritingSetup& setup, const StrokeTrajectory& trajectory,
                              const fs::path& requested, const VideoOptions& options,
                              const std::function<void(int, int)>& progress) {
    checkOptions(options);
    return writeWritingVideo(setup, planWritingMotion(setup, trajectory), requested, options,
                             progress);
}

VideoResult writeWritingVideo(const WritingSetup& setup, const WritingMotion& motion,
                              const fs::path& requested, const VideoOptions& options,
                              const std::function<void(int, int)>& progress) {
    checkOptions(options);
    if (motion.steps() == 0) {
        throw InputError("video: the motion is empty");
    }
    // The finished video is renamed over the target: never over what is not a regular file.
    // A link to an existing file is followed (that file is replaced, the link stays).
    std::error_code statusError;
    const fs::path out = fs::is_symlink(fs::symlink_status(requested, statusError)) &&
                                 fs::exists(requested, statusError)
                             ? fs::canonical(requested)
                             : requested;
    const fs::file_status status = fs::symlink_status(out, statusError);
    if (fs::exists(status) && !fs::is_regular_file(status)) {
        throw InputError("video: " + requested.string() +
                         " exists and is not a regular file (a folder, device or dangling link); "
                         "refusing to replace it");
    }
    const std::string extension = lowerExtension(out);
    if (extension != ".mp4" && extension != ".avi") {
        throw InputError("video: " + out.string() + " must end in .mp4 (MP4) or .avi (AVI/MJPG)");
    }
    // Before any frame: the place must take files (a read-only place, a full disk: exit 2).
    checkWritableFile(out, "video", kProbeBytes);
    if (!out.parent_path().empty()) {
        std::error_code error;
        fs::create_directories(out.parent_path(), error);
        if (error) {
            throw InputError("video: cannot create the folder " + out.parent_path().string() +
                             " (" + error.message() + ")");
        }
    }

    VideoResult result;
    result.width = options.frame.width;
    result.height = options.frame.height;
    result.fps = options.fps;
    OpenedWriter opened;
    // H.264 (avc1) plays everywhere, browsers included; MPEG-4 Part 2 (mp4v) where this
    // OpenCV's FFmpeg has no H.264 encoder.
    const char* mp4Codec = nullptr;
    if (extension == ".mp4") {
        for (const char* codec : {"avc1", "mp4v"}) {
            if (tryOpen(opened, out, codec, options.fps, result.width, result.height)) {
                mp4Codec = codec;
                break;
            }
        }
    }
    if (extension == ".mp4" && mp4Codec == nullptr) {
        // No MP4 writer opened: the place may have filled since the check above (then that is
        // the reason, not the encoders), else this OpenCV has none.
        checkWritableFile(out, "video", kProbeBytes);
    }
    if (mp4Codec != nullptr) {
        result.file = out;
        result.container = "MP4";
        result.codec = mp4Codec;
    } else {
        fs::path avi = out;
        avi.replace_extension(".avi");
        if (!tryOpen(opened, avi, "MJPG", options.fps, result.width, result.height)) {
            throw InputError("video: OpenCV cannot open a video writer for " + avi.string() +
                             " (is the folder writable?)");
        }
        result.file = avi;
        result.container = "AVI";
        result.codec = "MJPG";
    }

    try {
        const int writingFrames =
            videoFrameCount(motion, VideoOptions{options.frame, options.fps, options.speed, 0, 0});
        result.frames = videoFrameCount(motion, options);
        OffscreenRenderer renderer;
        WritingRenderOptions frameOptions = options.frame;
        cv::Mat bgr;
        for (int i = 0; i < result.frames; ++i) {
            const int writingIndex = std::min(i, writingFrames - 1);
            const double t = static_cast<double>(writingIndex) / (writingFrames - 1);
            frameOptions.view.azimuth =
                options.frame.view.azimuth +
                options.orbitDegrees *
                    (result.frames > 1 ? static_cast<double>(i) / (result.frames - 1) : 0.0);
            // The held frames of a still camera are all the last one: render it once.
            const bool same = i > 0 && i >= writingFrames && options.orbitDegrees == 0;
            if (!same) {
                const ColorImage image =
                    renderWritingStep(renderer, setup, motion, motion.stepAt(t), frameOptions);
                const cv::Mat rgb(image.height, image.width, CV_8UC3,
                                  const_cast<std::uint8_t*>(image.pixels.data()));
                cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
            }
            opened.writer.write(bgr);
            // VideoWriter::write reports nothing: a full disk is seen on the disk itself.
            if (diskFull(opened.temporary)) {
                throw InputError("video: " + result.file.string() + ": the disk is full (after " +
                                 std::to_string(i + 1) + " of " + std::to_string(result.frames) +
                                 " frames); nothing was replaced");
            }
            if (progress) {
                progress(i + 1, result.frames);
            }
        }
        const std::string backend = opened.writer.getBackendName();
        opened.writer.release();
        // The finished file, read back: every frame must be there before it replaces anything.
        std::error_code sizeError;
        const auto bytes = fs::file_size(opened.temporary, sizeError);
        const int readBack =
            sizeError || bytes == 0 ? 0 : framesReadBack(opened.temporary, readerFor(backend));
        if (readBack != result.frames) {
            throw InputError(
                "video: " + result.file.string() + ": the written video holds " +
                std::to_string(readBack) + " of its " + std::to_string(result.frames) +
                " frames (" +
                (sizeError ? std::string("no file") : std::to_string(bytes) + " bytes") +
                (diskFull(opened.temporary) ? "; the disk is full" : "") +
                freeSpace(opened.temporary) + "); nothing was replaced");
        }
        std::error_code renameError;
        fs::rename(opened.temporary, result.file, renameError);
        if (renameError) {
            throw InputError("video: " + result.file.string() +
                             ": cannot replace it: " + renameError.message());
        }
    } catch (...) {
        opened.writer.release();
        std::error_code ignored;
        fs::remove(opened.temporary, ignored);
        throw;
    }
    return result;
}

}  // namespace calligraphy::render
