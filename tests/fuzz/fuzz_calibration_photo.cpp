// SPDX-License-Identifier: Apache-2.0
// libFuzzer harness: the photo `calibrate measure` reads: decoded, then (at the camera's size)
// measured and fitted as the command does.
#include "calibration/brush_profile_file.h"
#include "calibration/calibration_sheet.h"
#include "calibration/line_width_measurement.h"
#include "fuzz_support.h"
#include "io/image_file.h"
#include "robot/camera.h"
#include "robot/writing_setup.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace calligraphy;
    static const WritingSetup setup = defaultWritingSetup();
    static const CalibrationSheet sheet = calibrationSheet(setup.board, {0.5, 1, 2, 3, 4, 5});
    static const Camera camera = defaultCamera(setup.board);
    const auto path = fuzz::writeScratch(data, size, ".photo");
    fuzz::refusingOnlyWithInputError([&] {
        const GrayImage photo = readGrayImageFile(path);
        if (photo.width != camera.width || photo.height != camera.height) {
            return;
        }
        const auto widths = measureLineWidths(camera, setup.board, photo, sheet);
        (void)brushFromProfile(fitBrushProfile(widths));
    });
    return 0;
}
