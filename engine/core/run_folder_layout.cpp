// SPDX-License-Identifier: Apache-2.0
#include "core/run_folder_layout.h"

#include <iomanip>
#include <sstream>

namespace calligraphy {

std::string LearnFolderLayout::numberedPng(int value, int width) {
    std::ostringstream name;
    name << std::setw(width) << std::setfill('0') << value << ".png";
    return name.str();
}

namespace {

// Indexed by the enums' values, in their order (run_folder_layout_test checks every name).
constexpr const char* kClassFigurePrefixes[] = {"fig6_",  "fig7_",  "fig8_", "fig10_",
                                                "fig11_", "width_", "path_", "render_"};
constexpr const char* kOverviewFigures[] = {"fig6_verification.png", "fig7_stages.png",
                                            "fig8_fitness.png"};

}  // namespace

std::string figureName(ClassFigure figure, std::string_view classId) {
    return kClassFigurePrefixes[static_cast<int>(figure)] + std::string(classId) + ".png";
}

std::string figureName(OverviewFigure figure) {
    return kOverviewFigures[static_cast<int>(figure)];
}

}  // namespace calligraphy
