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

std::string figureName(ClassFigure figure, std::string_view classId) {
    const char* prefix = "";
    switch (figure) {
        case ClassFigure::Verification:
            prefix = "fig6_";
            break;
        case ClassFigure::Stages:
            prefix = "fig7_";
            break;
        case ClassFigure::Fitness:
            prefix = "fig8_";
            break;
        case ClassFigure::Gallery:
            prefix = "fig10_";
            break;
        case ClassFigure::Styles:
            prefix = "fig11_";
            break;
        case ClassFigure::WidthProfile:
            prefix = "width_";
            break;
        case ClassFigure::MeanPath:
            prefix = "path_";
            break;
        case ClassFigure::Render:
            prefix = "render_";
            break;
    }
    return prefix + std::string(classId) + ".png";
}

std::string figureName(OverviewFigure figure) {
    switch (figure) {
        case OverviewFigure::Verification:
            return "fig6_verification.png";
        case OverviewFigure::Stages:
            return "fig7_stages.png";
        case OverviewFigure::Fitness:
            break;
    }
    return "fig8_fitness.png";
}

}  // namespace calligraphy
