// SPDX-License-Identifier: Apache-2.0
#include "export/gallery_sheet.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/parallel.h"
#include "export/gallery_samples.h"
#include "learning/learned_model.h"
#include "robot/brush.h"
#include "robot/writing_setup.h"
#include "trajectory/smooth_path.h"
#include "trajectory/timed_path.h"

namespace calligraphy {

namespace {

namespace fs = std::filesystem;

// Layout in points (PDF/SVG units; the PNG is drawn at kPngScale pixels per point).
constexpr double kMargin = 28;
constexpr double kHeader = 92;
constexpr double kCell = 140;
constexpr double kGap = 8;
constexpr double kPngScale = 1.5;
constexpr const char* kFont = "Noto Sans CJK SC";
// Room around the stroke box for the brush's reach (belly and tail at full pressure), mm.
constexpr double kInkMarginMm = 9;

enum class SheetFormat { Png, Svg, Pdf };

SheetFormat formatFor(const fs::path& out) {
    std::string ext = out.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".png") {
        return SheetFormat::Png;
    }
    if (ext == ".svg") {
        return SheetFormat::Svg;
    }
    if (ext == ".pdf") {
        return SheetFormat::Pdf;
    }
    throw InputError("gallery sheet " + out.string() +
                     ": unknown format (the file name must end in .png, .svg or .pdf)");
}

struct Section {
    LearnedModel learned;
    std::vector<GrayImage> ink;  // per sample, over the stroke box; empty = unwritable
};

// Sample s's ink over the stroke box and its margin, stamped as the writers stamp.
GrayImage stampSample(const WritingSetup& setup, const StrokeTrajectory& trajectory,
                      double pixelsPerMm) {
    const StrokeToBoard& m = setup.mapping;
    const double extent = m.gamma + 2 * kInkMarginMm;
    const int size = static_cast<int>(std::lround(extent * pixelsPerMm));
    GrayImage canvas(size, size, 0.0f);
    const TimedPath timed = timePath(SmoothPath(orderedPoints(trajectory)), m, setup.timing);
    std::vector<BrushSample> samples;
    samples.reserve(timed.board.size());
    for (const Eigen::Vector3d& tip : timed.board) {
        samples.push_back({tip.x(), tip.y(), -tip.z()});
    }
    CanvasFrame frame;
    frame.left = m.originX - kInkMarginMm;
    frame.top = m.originY + m.gamma + kInkMarginMm;
    frame.pixelsPerMm = pixelsPerMm;
    stampBrushPath(canvas, frame, samples, setup.brush);
    return canvas;
}

Section makeSection(const fs::path& run, StrokeClass stroke, const GallerySheetOptions& options) {
    Section section;
    section.learned = readLearnedModel(run, stroke);
    const std::vector<StrokeTrajectory> trajectories =
        galleryTrajectories(section.learned, options.samples);
    const WritingSetup setup = defaultWritingSetup();
    section.ink.resize(trajectories.size());
    parallelFor(trajectories.size(), [&](std::size_t s) {
        try {
            section.ink[s] = stampSample(setup, trajectories[s], options.pixelsPerMm);
        } catch (const InputError&) {
            section.ink[s] = GrayImage();  // a sample collapsed to one point: scored 0, shown so
        }
    });
    return section;
}

// Owners of cairo objects (released on every path, exceptions included).
struct SurfaceDeleter {
    void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
struct ContextDeleter {
    void operator()(cairo_t* cr) const { cairo_destroy(cr); }
};
using ContextPtr = std::unique_ptr<cairo_t, ContextDeleter>;

// The ink as dark on warm white paper, as a cairo image.
SurfacePtr inkSurface(const GrayImage& ink) {
    SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, ink.width, ink.height));
    cairo_surface_flush(surface.get());
    unsigned char* data = cairo_image_surface_get_data(surface.get());
    const int stride = cairo_image_surface_get_stride(surface.get());
    // Paper (warm white) blended towards ink (near black) by coverage.
    const double paper[3] = {250, 247, 240}, inkColour[3] = {24, 22, 26};
    for (int r = 0; r < ink.height; ++r) {
        auto* row =
            reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(r) * stride);
        for (int c = 0; c < ink.width; ++c) {
            const double a = std::clamp(static_cast<double>(ink.at(c, r)), 0.0, 1.0);
            std::uint32_t pixel = 0;
            for (int k = 0; k < 3; ++k) {
                const auto v = static_cast<std::uint32_t>(
                    std::lround(paper[k] + (inkColour[k] - paper[k]) * a));
                pixel |= v << (16 - 8 * k);
            }
            row[c] = pixel;
        }
    }
    cairo_surface_mark_dirty(surface.get());
    return surface;
}

std::string number(double value, int precision) {
    std::ostringstream out;
    out.precision(precision);
    out << value;
    return out.str();
}

void text(cairo_t* cr, double x, double y, double size, bool bold, const std::string& line,
          double grey = 0.1) {
    cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
    cairo_set_source_rgb(cr, grey, grey, grey);
    cairo_move_to(cr, x, y);
    cairo_show_text(cr, line.c_str());
}

double sectionWidth(const GallerySheetOptions& options) {
    return 2 * kMargin + options.columns * kCell + (options.columns - 1) * kGap;
}

double sectionHeight(const GallerySheetOptions& options) {
    const int rows = (options.samples + options.columns - 1) / options.columns;
    return 2 * kMargin + kHeader + rows * kCell + (rows - 1) * kGap;
}

void drawSection(cairo_t* cr, const Section& section, const GallerySheetOptions& options,
                 double top) {
    const LearnedModel& l = section.learned;
    const StrokeClassInfo& info = strokeClassInfo(l.stroke);
    const double width = sectionWidth(options);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_rectangle(cr, 0, top, width, sectionHeight(options));
    cairo_fill(cr);

    const double x = kMargin;
    double y = top + kMargin + 26;
    text(cr, x, y, 28, true, std::string(info.hanzi));
    cairo_text_extents_t extents;
    cairo_text_extents(cr, std::string(info.hanzi).c_str(), &extents);
    const double after = x + extents.x_advance + 14;
    text(cr, after, y - 12, 13, false, std::string(info.pinyin) + "   ·   " + std::string(info.id));
    text(cr, after, y + 4, 15, true, std::string(info.english));
    y += 28;
    text(cr, x, y, 11, false,
         "seed " + std::to_string(l.seed) + "   ·   G = " + std::to_string(l.generations) +
             " generations, Np = " + std::to_string(l.populationSize) +
             (l.islands > 1 ? " on " + std::to_string(l.islands) + " islands" : "") + ", l = " +
             std::to_string(l.samples) + ", F = " + number(l.F, 3) + ", Cr = " + number(l.Cr, 3) +
             ", T = " + std::to_string(l.model.mean.size()) + "   ·   " + pointOrderName(l.order) +
             " order, " + writerKindName(l.writer) + " writer",
         0.25);
    y += 17;
    text(cr, x, y, 11, false,
         "best fitness " + number(l.fitness, 4) + " (generation " +
             std::to_string(l.foundAtGeneration) + ")   ·   " + std::to_string(section.ink.size()) +
             " gallery samples, re-sampled with the run's seed, stamped at full resolution",
         0.25);

    const double gridTop = top + kMargin + kHeader;
    for (std::size_t s = 0; s < section.ink.size(); ++s) {
        const int column = static_cast<int>(s) % options.columns;
        const int row = static_cast<int>(s) / options.columns;
        const double cx = kMargin + column * (kCell + kGap);
        const double cy = gridTop + row * (kCell + kGap);
        const GrayImage& ink = section.ink[s];
        if (ink.empty()) {
            cairo_set_source_rgb(cr, 0.95, 0.93, 0.9);
            cairo_rectangle(cr, cx, cy, kCell, kCell);
            cairo_fill(cr);
            text(cr, cx + 10, cy + kCell / 2, 10, false, "not writable", 0.4);
        } else {
            const SurfacePtr surface = inkSurface(ink);
            cairo_save(cr);
            cairo_translate(cr, cx, cy);
            cairo_scale(cr, kCell / ink.width, kCell / ink.height);
            cairo_set_source_surface(cr, surface.get(), 0, 0);
            cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_GOOD);
            cairo_paint(cr);
            cairo_restore(cr);
        }
        cairo_set_source_rgb(cr, 0.8, 0.78, 0.74);
        cairo_set_line_width(cr, 0.6);
        cairo_rectangle(cr, cx, cy, kCell, kCell);
        cairo_stroke(cr);
        // The sample's number (its gallery/NNN.png), on a paper tab so ink cannot hide it.
        char label[8];
        std::snprintf(label, sizeof label, "%03d", static_cast<int>(s));
        cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
        cairo_rectangle(cr, cx + 1, cy + kCell - 13, 20, 12);
        cairo_fill(cr);
        text(cr, cx + 4, cy + kCell - 4, 8, false, label, 0.45);
    }
}

cairo_status_t appendBytes(void* closure, const unsigned char* data, unsigned int length) {
    auto* bytes = static_cast<std::vector<std::uint8_t>*>(closure);
    bytes->insert(bytes->end(), data, data + length);
    return CAIRO_STATUS_SUCCESS;
}

void check(cairo_status_t status, const fs::path& out) {
    if (status != CAIRO_STATUS_SUCCESS) {
        throw std::runtime_error("gallery sheet " + out.string() +
                                 ": cairo failed: " + cairo_status_to_string(status));
    }
}

}  // namespace

void writeGallerySheet(const fs::path& run, const std::vector<StrokeClass>& classes,
                       const fs::path& out, const GallerySheetOptions& options) {
    const SheetFormat format = formatFor(out);
    if (classes.empty() || options.samples < 1 || options.columns < 1 ||
        !(options.pixelsPerMm > 0)) {
        throw InputError("gallery sheet: nothing to draw (no class, or no samples)");
    }
    std::vector<Section> sections;
    for (StrokeClass stroke : classes) {
        sections.push_back(makeSection(run, stroke, options));
    }
    const double width = sectionWidth(options), height = sectionHeight(options);
    const double total = height * static_cast<double>(sections.size());
    std::vector<std::uint8_t> bytes;
    cairo_surface_t* surface = nullptr;
    switch (format) {
        case SheetFormat::Png:
            surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24,
                                                 static_cast<int>(std::ceil(width * kPngScale)),
                                                 static_cast<int>(std::ceil(total * kPngScale)));
            break;
        case SheetFormat::Svg:
            surface = cairo_svg_surface_create_for_stream(appendBytes, &bytes, width, total);
            break;
        case SheetFormat::Pdf:
            surface = cairo_pdf_surface_create_for_stream(appendBytes, &bytes, width, height);
            break;
    }
    const SurfacePtr owner(surface);
    check(cairo_surface_status(surface), out);
    const ContextPtr context(cairo_create(surface));
    cairo_t* cr = context.get();
    if (format == SheetFormat::Png) {
        cairo_scale(cr, kPngScale, kPngScale);
    }
    for (std::size_t i = 0; i < sections.size(); ++i) {
        if (format == SheetFormat::Pdf) {
            drawSection(cr, sections[i], options, 0);
            cairo_show_page(cr);  // one page per class
        } else {
            drawSection(cr, sections[i], options, height * static_cast<double>(i));
        }
    }
    check(cairo_status(cr), out);
    if (format == SheetFormat::Png) {
        check(cairo_surface_write_to_png_stream(surface, appendBytes, &bytes), out);
    } else {
        cairo_surface_finish(surface);  // flushes the document into `bytes`
        check(cairo_surface_status(surface), out);
    }
    writeFileAtomically(out, bytes);
}

}  // namespace calligraphy

#if defined(__SANITIZE_ADDRESS__)
// The sanitizer build's leak check (LeakSanitizer reads this hook from the executable; it is
// here because this file is linked into every program that draws a sheet). cairo 1.16 leaks a
// little in cairo_surface_finish of its PDF and SVG surfaces, and fontconfig keeps the
// configuration it parsed until FcFini, which a library must not call (Qt shares fontconfig in
// the studio). Their allocations are made inside those libraries, so they are matched by
// module; our cairo objects are all owned by RAII holders above, so no leak of ours hides here.
extern "C" const char* __lsan_default_suppressions() {
    return "leak:libcairo.so\nleak:libfontconfig.so\n";
}
#endif
