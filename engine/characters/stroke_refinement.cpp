// SPDX-License-Identifier: Apache-2.0
#include "characters/stroke_refinement.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "characters/character_writer.h"
#include "characters/em_square.h"
#include "characters/procrustes.h"
#include "core/errors.h"
#include "core/random.h"
#include "learning/differential_evolution.h"
#include "trajectory/smooth_path.h"

namespace calligraphy {

namespace {

// The coverage threshold of compareInk: a pixel is ink at half coverage.
constexpr float kInkThreshold = 0.5f;

std::vector<char> inkMask(const GrayImage& image) {
    std::vector<char> mask(image.pixels.size());
    for (std::size_t p = 0; p < mask.size(); ++p) {
        mask[p] = image.pixels[p] >= kInkThreshold ? 1 : 0;
    }
    return mask;
}

double maskIou(const GrayImage& written, const std::vector<char>& reference) {
    std::size_t both = 0, either = 0;
    for (std::size_t p = 0; p < reference.size(); ++p) {
        const bool ink = written.pixels[p] >= kInkThreshold;
        both += ink && reference[p] ? 1 : 0;
        either += ink || reference[p] ? 1 : 0;
    }
    return either == 0 ? 1.0 : static_cast<double>(both) / static_cast<double>(either);
}

// The vector layout: per point t, (dx, dy) at 3t and 3t + 1 (unit character frame), the
// pressure factor at 3t + 2.
StrokeTrajectory refined(const StrokeTrajectory& placed, const std::vector<double>& omega) {
    StrokeTrajectory result = placed;
    for (std::size_t t = 0; t < result.points.size(); ++t) {
        TrajectoryPoint& point = result.points[t];
        point.x = std::clamp(point.x + omega[3 * t], 0.0, 1.0);
        point.y = std::clamp(point.y + omega[3 * t + 1], 0.0, 1.0);
        point.pressure = std::clamp(point.pressure * omega[3 * t + 2], 0.0, kMaxPressure);
    }
    return result;
}

std::vector<double> placementVector(std::size_t points) {
    std::vector<double> omega(3 * points, 0.0);
    for (std::size_t t = 0; t < points; ++t) {
        omega[3 * t + 2] = 1.0;
    }
    return omega;
}

// The member that moves every placed point onto the glyph's median at the same fraction of its
// length (as far as the reach allows), pressures as placed: the placement's line traced along
// the glyph, where the image loss usually finds the most of the outline. DE then searches
// between it and the placement.
std::vector<double> medianVector(const StrokeTrajectory& placed, const StrokeRecord& stroke,
                                 double reach) {
    std::vector<double> omega = placementVector(placed.points.size());
    std::vector<PlanePoint> median;
    for (const Point2& p : stroke.median) {
        median.push_back({p.x, p.y});
    }
    if (median.size() < 2 || placed.points.size() < 2) {
        return omega;
    }
    const std::vector<PlanePoint> target =
        resampleByArcLength(median, static_cast<int>(placed.points.size()));
    for (std::size_t t = 0; t < placed.points.size(); ++t) {
        const PlanePoint unit = characterFrameOf(target[t]);
        omega[3 * t] = std::clamp(unit.x - placed.points[t].x, -reach, reach);
        omega[3 * t + 1] = std::clamp(unit.y - placed.points[t].y, -reach, reach);
    }
    return omega;
}

class RefinementProblem : public DeProblem {
  public:
    RefinementProblem(const StrokeTrajectory& placed, const GrayImage& outline,
                      const WritingSetup& setup, const RefinementSettings& settings)
        : placed_(placed),
          reference_(inkMask(outline)),
          setup_(setup),
          settings_(settings),
          pixels_(outline.width) {}

    std::size_t dimension() const override { return 3 * placed_.points.size(); }

    DeBounds bounds() const override {
        const double reach = settings_.reachUnits / kEmUnits;
        DeBounds bounds;
        for (std::size_t t = 0; t < placed_.points.size(); ++t) {
            bounds.lower.insert(bounds.lower.end(), {-reach, -reach, settings_.pressureLow});
            bounds.upper.insert(bounds.upper.end(), {reach, reach, settings_.pressureHigh});
        }
        return bounds;
    }

    std::vector<double> fitness(const std::vector<std::vector<double>>& candidates,
                                std::uint64_t /*seed: the IoU is not noisy*/) override {
        std::vector<double> values;
        values.reserve(candidates.size());
        for (const auto& omega : candidates) {
            values.push_back(iouOf(omega));
        }
        return values;
    }

    double iouOf(const std::vector<double>& omega) const {
        try {
            return maskIou(placedStrokeInk(setup_, refined(placed_, omega), pixels_), reference_);
        } catch (const InputError&) {
            return 0;  // collapsed onto one point: no stroke
        }
    }

    // Near the placement: the search starts where the learnt stroke lies, a third of the box
    // around it, and the placement itself is one member (refinePlacedStroke).
    bool drawsInitialMembers() const override { return true; }
    std::vector<double> initialMember(Random& random) const override {
        const DeBounds box = bounds();
        std::vector<double> omega = placementVector(placed_.points.size());
        for (std::size_t j = 0; j < omega.size(); ++j) {
            const double sigma = (box.upper[j] - box.lower[j]) / 6;
            omega[j] = std::clamp(omega[j] + sigma * random.normal(), box.lower[j], box.upper[j]);
        }
        return omega;
    }

  private:
    const StrokeTrajectory& placed_;
    std::vector<char> reference_;
    const WritingSetup& setup_;
    const RefinementSettings& settings_;
    int pixels_;
};

// The path the writer draws through the placed points, resampled at `count` points evenly by
// arc length (the ends kept), so the refinement has control points where the spline bends.
StrokeTrajectory resampled(const StrokeTrajectory& placed, int count) {
    const SmoothPath path(orderedPoints(placed));
    StrokeTrajectory result;
    result.order = PointOrder::AsGiven;
    for (int i = 0; i < count; ++i) {
        result.points.push_back(path.at(path.length() * i / (count - 1)));
    }
    return result;
}

}  // namespace

void checkRefinementSettings(const RefinementSettings& settings) {
    const auto fail = [](const std::string& why) {
        throw std::invalid_argument("refinement: " + why);
    };
    if (!(settings.reachUnits > 0)) {
        fail("the reach must be a positive number of font units");
    }
    if (!(settings.pressureLow > 0 && settings.pressureLow < 1 && settings.pressureHigh > 1)) {
        fail("the pressure factors must satisfy 0 < low < 1 < high");
    }
    if (settings.population < 4) {
        fail("the population must be at least 4 (got " + std::to_string(settings.population) + ")");
    }
    if (settings.generations < 0) {
        fail("the generations must not be negative");
    }
    if (settings.pixels < 16 || settings.pixels > 1024) {
        fail("the refinement image must be 16–1024 px (got " + std::to_string(settings.pixels) +
             ")");
    }
}

StrokeRefinement refinePlacedStroke(PlacedTrajectory& placed, const GrayImage& outline,
                                    const WritingSetup& setup, const RefinementSettings& settings,
                                    std::uint64_t strokeSeed, const StrokeRecord* glyphStroke) {
    checkRefinementSettings(settings);
    if (settings.points > static_cast<int>(placed.trajectory.points.size())) {
        placed.trajectory = resampled(placed.trajectory, settings.points);
    }
    RefinementProblem problem(placed.trajectory, outline, setup, settings);
    const std::vector<double> placement = placementVector(placed.trajectory.points.size());
    StrokeRefinement result;
    result.iouBefore = problem.iouOf(placement);

    DeSettings de;
    de.populationSize = settings.population;
    de.seed = mix64(settings.seed ^ strokeSeed);
    de.repair = BoundRepair::BounceBack;
    DePopulation population = initialiseDe(problem, de);
    const auto seedMember = [&](std::size_t index, const std::vector<double>& member,
                                double fitness) {
        population.members[index] = member;
        population.fitness[index] = fitness;
        if (fitness >= population.bestEverFitness) {
            population.bestEver = member;
            population.bestEverFitness = fitness;
        }
    };
    seedMember(0, placement, result.iouBefore);
    if (glyphStroke != nullptr && population.members.size() > 1) {
        const std::vector<double> traced =
            medianVector(placed.trajectory, *glyphStroke, settings.reachUnits / kEmUnits);
        seedMember(1, traced, problem.iouOf(traced));
    }
    evolveDe(problem, de, population, settings.generations);

    result.evaluations = static_cast<int>(population.evaluations) + 1;
    result.iouAfter = population.bestEverFitness;
    if (result.iouAfter > result.iouBefore) {
        placed.trajectory = refined(placed.trajectory, population.bestEver);
    } else {
        result.iouAfter = result.iouBefore;
    }
    return result;
}

std::vector<StrokeRefinement> refineCharacter(const CharacterRecord& record,
                                              ComposedCharacter& composed,
                                              const WritingSetup& setup,
                                              const RefinementSettings& settings) {
    std::vector<StrokeRefinement> results;
    for (std::size_t s = 0; s < composed.strokes.size(); ++s) {
        const GrayImage outline = strokeOutlineImage(record.strokes.at(s), settings.pixels);
        const std::uint64_t strokeSeed =
            mix64((static_cast<std::uint64_t>(record.codepoint) << 16) | s);
        // The image loss alone bends a stroke into whatever fills the outline (a zigzag, a
        // scribble, two strokes in one): a refinement is kept only while the stroke is still
        // written as its stroke, by the same quiz check a student's stroke is held to.
        PlacedTrajectory& placed = composed.strokes[s].placed;
        const PlacedTrajectory before = placed;
        StrokeRefinement result =
            refinePlacedStroke(placed, outline, setup, settings, strokeSeed, &record.strokes.at(s));
        if (placedQuizProblem(placed.trajectory, record, s) != "none" &&
            placedQuizProblem(before.trajectory, record, s) == "none") {
            placed = before;
            result.iouAfter = result.iouBefore;
            // DE's best is no longer the stroke; the placement traced along the median, where
            // it fills more of the outline and is still the stroke, is the next best.
            PlacedTrajectory traced = before;
            if (settings.points > static_cast<int>(traced.trajectory.points.size())) {
                traced.trajectory = resampled(traced.trajectory, settings.points);
            }
            traced.trajectory =
                refined(traced.trajectory, medianVector(traced.trajectory, record.strokes.at(s),
                                                        settings.reachUnits / kEmUnits));
            const RefinementProblem problem(traced.trajectory, outline, setup, settings);
            const double iou = problem.iouOf(placementVector(traced.trajectory.points.size()));
            if (iou > result.iouBefore &&
                placedQuizProblem(traced.trajectory, record, s) == "none") {
                placed = traced;
                result.iouAfter = iou;
            }
        }
        results.push_back(result);
    }
    return results;
}

}  // namespace calligraphy
