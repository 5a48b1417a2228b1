// SPDX-License-Identifier: Apache-2.0
#include "pipeline/report_html.h"

#include <iomanip>
#include <sstream>

#include "core/atomic_file.h"
#include "io/image_file.h"
#include "pipeline/base64.h"

namespace calligraphy::report {

std::string fixed(double value, int digits) {
    std::ostringstream text;
    text << std::fixed << std::setprecision(digits) << value;
    return text.str();
}

std::string escape(const std::string& text) {
    std::string html;
    for (const char c : text) {
        switch (c) {
            case '&':
                html += "&amp;";
                break;
            case '<':
                html += "&lt;";
                break;
            case '>':
                html += "&gt;";
                break;
            case '"':
                html += "&quot;";
                break;
            default:
                html += c;
        }
    }
    return html;
}

const std::vector<std::uint8_t>& Figures::add(const std::string& name,
                                              std::vector<std::uint8_t> png) {
    writeFileAtomically(folder_ / name, png);
    names_.push_back("figures/" + name);
    return pngs_[name] = std::move(png);
}

const std::vector<std::uint8_t>& Figures::add(const std::string& name, const GrayImage& image) {
    return add(name, encodePng(image));
}

std::string Figures::img(const std::string& name, const std::string& alt,
                         const std::string& cssClass) const {
    return "<img class=\"" + cssClass + "\" alt=\"" + escape(alt) +
           "\" src=\"data:image/png;base64," + base64Encode(pngs_.at(name)) + "\">";
}

}  // namespace calligraphy::report
