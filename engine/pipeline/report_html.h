// SPDX-License-Identifier: Apache-2.0
#pragma once

// What the report's parts share (private to engine/pipeline): HTML text helpers and the
// figures, written under DIR/figures and embedded in report.html.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/gray_image.h"

namespace calligraphy::report {

/// "0.905": `digits` decimals.
std::string fixed(double value, int digits);
/// The text with & < > " as HTML entities.
std::string escape(const std::string& text);

/// The figures, written under DIR/figures and kept as PNG bytes for embedding.
class Figures {
  public:
    explicit Figures(std::filesystem::path folder) : folder_(std::move(folder)) {}

    /// Writes DIR/figures/<name> (atomically) and keeps the bytes.
    const std::vector<std::uint8_t>& add(const std::string& name, std::vector<std::uint8_t> png);
    const std::vector<std::uint8_t>& add(const std::string& name, const GrayImage& image);
    bool has(const std::string& name) const { return pngs_.count(name) > 0; }
    /// <img> with the PNG embedded.
    std::string img(const std::string& name, const std::string& alt,
                    const std::string& cssClass = "") const;
    const std::vector<std::string>& names() const { return names_; }

  private:
    std::filesystem::path folder_;
    std::map<std::string, std::vector<std::uint8_t>> pngs_;
    std::vector<std::string> names_;
};

}  // namespace calligraphy::report
