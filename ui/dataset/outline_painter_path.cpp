// SPDX-License-Identifier: Apache-2.0
#include "dataset/outline_painter_path.h"

#include <cstddef>

namespace calligraphy::ui {

QPointF toBoxPoint(Point2 point) {
    return {static_cast<double>(point.x), kCharacterBoxTop - static_cast<double>(point.y)};
}

QPainterPath toPainterPath(const OutlinePath& outline) {
    QPainterPath path;
    path.setFillRule(Qt::WindingFill);
    std::size_t next = 0;
    for (const PathVerb verb : outline.verbs) {
        const auto count = static_cast<std::size_t>(pointsPerVerb(verb));
        // The dataset loader validates outlines; stop rather than read past a truncated one.
        if (next + count > outline.points.size()) {
            break;
        }
        const Point2* p = outline.points.data() + next;
        switch (verb) {
            case PathVerb::MoveTo:
                path.moveTo(toBoxPoint(p[0]));
                break;
            case PathVerb::LineTo:
                path.lineTo(toBoxPoint(p[0]));
                break;
            case PathVerb::QuadTo:
                path.quadTo(toBoxPoint(p[0]), toBoxPoint(p[1]));
                break;
            case PathVerb::CubicTo:
                path.cubicTo(toBoxPoint(p[0]), toBoxPoint(p[1]), toBoxPoint(p[2]));
                break;
            case PathVerb::Close:
                path.closeSubpath();
                break;
        }
        next += count;
    }
    return path;
}

}  // namespace calligraphy::ui
