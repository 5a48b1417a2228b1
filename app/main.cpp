// SPDX-License-Identifier: Apache-2.0
// calligraphy-studio: the desktop studio, or with --batch the headless command line.
//
// As in QGIS's qgis_process, --version, --help and the whole --batch path are answered before
// any Qt object exists: batch runs need no display and never touch the ui library.

#include <iostream>
#include <string>
#include <vector>

#include "batch/batch_main.h"
#include "nn/gemm.h"
#include "version.h"

#ifdef CALLIGRAPHY_HAVE_UI
#include "studio_app.h"
#endif

int main(int argc, char** argv) {
    // The engine's one piece of process-wide set-up, before any thread (nn/gemm.h).
    calligraphy::nn::initialiseBlas();
    const std::vector<std::string> arguments(argv + 1, argv + argc);
    if (!arguments.empty() && arguments[0] == "--version") {
        std::cout << "calligraphy-studio " << calligraphy::kVersion << "\n";
        return 0;
    }
    if (!arguments.empty() && arguments[0] == "--batch") {
        return calligraphy::batch::runBatch({arguments.begin() + 1, arguments.end()});
    }
    if (!arguments.empty() && (arguments[0] == "--help" || arguments[0] == "-h")) {
        // PATH: what File ▸ Open opens (ui/studio_app.h, openPath).
        std::cout << "Usage: calligraphy-studio [Qt options] [PATH]  the studio, opening PATH: a "
                     "project, run or learn folder\n"
                     "       calligraphy-studio --batch COMMAND …  headless (--batch --help)\n"
                     "       calligraphy-studio --version\n";
        return 0;
    }
#ifdef CALLIGRAPHY_HAVE_UI
    return calligraphy::ui::runStudio(argc, argv);
#else
    std::cerr << "calligraphy-studio: this build has no GUI (configured with "
                 "CALLIGRAPHY_BUILD_UI=OFF); use --batch\n";
    return 2;
#endif
}
