// SPDX-License-Identifier: Apache-2.0
#include "characters/character_sheet.h"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace calligraphy {

namespace {

using Rgb = std::array<double, 3>;

constexpr Rgb kPaper{250, 246, 236};
constexpr Rgb kInk{18, 16, 14};
constexpr Rgb kGhost{205, 205, 205};
constexpr Rgb kGrid{200, 62, 50};
constexpr int kGap = 8;  // px between cells and round the sheet
constexpr int kDash = 6;

void blend(ColorImage& image, int x, int y, const Rgb& colour, double amount) {
    for (int c = 0; c < 3; ++c) {
        std::uint8_t& channel = image.at(x, y, c);
        channel = static_cast<std::uint8_t>(channel + amount * (colour[c] - channel) + 0.5);
    }
}

// The 田字格 of a cell whose top-left corner is (left, top): its border and dashed centre lines.
void drawGrid(ColorImage& image, int left, int top, int size) {
    for (int i = 0; i < size; ++i) {
        blend(image, left + i, top, kGrid, 0.9);
        blend(image, left + i, top + size - 1, kGrid, 0.9);
        blend(image, left, top + i, kGrid, 0.9);
        blend(image, left + size - 1, top + i, kGrid, 0.9);
        if ((i / kDash) % 2 == 0) {
            blend(image, left + i, top + size / 2, kGrid, 0.45);
            blend(image, left + size / 2, top + i, kGrid, 0.45);
        }
    }
}

void drawInk(ColorImage& image, int left, int top, const GrayImage& ink, const Rgb& colour) {
    for (int y = 0; y < ink.height; ++y) {
        for (int x = 0; x < ink.width; ++x) {
            const float amount = std::clamp(ink.at(x, y), 0.0f, 1.0f);
            if (amount > 0) {
                blend(image, left + x, top + y, colour, amount);
            }
        }
    }
}

ColorImage blankSheet(int columns, int rows, int cell) {
    ColorImage image(kGap + columns * (cell + kGap), kGap + rows * (cell + kGap));
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            for (int c = 0; c < 3; ++c) {
                image.at(x, y, c) = static_cast<std::uint8_t>(kPaper[c]);
            }
        }
    }
    return image;
}

int cellLeft(int column, int cell) {
    return kGap + column * (cell + kGap);
}

}  // namespace

ColorImage characterBesideGlyph(const GrayImage& written, const GrayImage& glyph) {
    return characterSheet({&written, &glyph}, {nullptr, nullptr}, 2);
}

ColorImage characterSheet(const std::vector<const GrayImage*>& written,
                          const std::vector<const GrayImage*>& glyphs, int columns) {
    if (written.empty() || glyphs.size() != written.size() || columns < 1) {
        throw std::invalid_argument("characterSheet: as many glyphs as characters, columns ≥ 1");
    }
    const int cell = written.front()->width;
    std::vector<const GrayImage*> all = written;
    all.insert(all.end(), glyphs.begin(), glyphs.end());
    for (const GrayImage* image : all) {
        if (image != nullptr && (image->width != cell || image->height != cell)) {
            throw std::invalid_argument("characterSheet: square images of one size");
        }
    }
    const int count = static_cast<int>(written.size());
    const int used = std::min(columns, count);
    const int rows = (count + used - 1) / used;
    ColorImage sheet = blankSheet(used, rows, cell);
    for (int i = 0; i < count; ++i) {
        const int left = cellLeft(i % used, cell), top = cellLeft(i / used, cell);
        // A null glyph draws no ghost (the side-by-side picture shows the glyph on its own).
        if (glyphs[static_cast<std::size_t>(i)] != nullptr) {
            drawInk(sheet, left, top, *glyphs[static_cast<std::size_t>(i)], kGhost);
        }
        drawGrid(sheet, left, top, cell);
        drawInk(sheet, left, top, *written[static_cast<std::size_t>(i)], kInk);
    }
    return sheet;
}

}  // namespace calligraphy
