// SPDX-License-Identifier: Apache-2.0
#include "characters/refined_character.h"

#include "core/byte_stream.h"
#include "core/errors.h"

namespace calligraphy {

namespace {

constexpr std::uint32_t kMagic = 0x46524843;  // "CHRF"
// Bounds on what a decoder accepts, far beyond any character or stroke of the data.
constexpr std::uint64_t kMaxCharacters = 1u << 20;
constexpr std::uint64_t kMaxStrokes = 256;
constexpr std::uint64_t kMaxPoints = 1u << 16;

void writePlaced(ByteWriter& out, const PlacedTrajectory& placed) {
    out.u8(static_cast<std::uint8_t>(placed.trajectory.order));
    out.varint(placed.trajectory.points.size());
    for (const TrajectoryPoint& point : placed.trajectory.points) {
        out.f64(point.x);
        out.f64(point.y);
        out.f64(point.pressure);
    }
    for (const double value :
         {placed.placement.scale, placed.placement.rotation, placed.placement.tx,
          placed.placement.ty, placed.fitResidual, placed.prefix}) {
        out.f64(value);
    }
}

PlacedTrajectory readPlaced(ByteReader& in) {
    PlacedTrajectory placed;
    const std::uint8_t order = in.u8();
    if (order > static_cast<std::uint8_t>(PointOrder::AsGiven)) {
        in.fail("names the unknown point order " + std::to_string(order));
    }
    placed.trajectory.order = static_cast<PointOrder>(order);
    const std::uint64_t count = in.bounded(kMaxPoints, "point count");
    if (count > in.remaining() / (3 * sizeof(double))) {
        in.fail("is truncated (" + std::to_string(count) + " points announced)");
    }
    placed.trajectory.points.resize(count);
    for (TrajectoryPoint& point : placed.trajectory.points) {
        point.x = in.f64();
        point.y = in.f64();
        point.pressure = in.f64();
    }
    for (double* value : {&placed.placement.scale, &placed.placement.rotation, &placed.placement.tx,
                          &placed.placement.ty, &placed.fitResidual, &placed.prefix}) {
        *value = in.f64();
    }
    return placed;
}

}  // namespace

RefinedCharacter refineComposedCharacter(const StrokeDataset& dataset, std::uint32_t character,
                                         const CharacterModels& models, const WritingSetup& setup,
                                         const CompositionSettings& composition,
                                         const RefinementSettings& refinement) {
    ComposedCharacter composed = composeCharacter(dataset, character, models, setup, composition);
    RefinedCharacter refined;
    refined.refinement =
        refineCharacter(dataset.characters().at(character), composed, setup, refinement);
    for (ComposedStroke& stroke : composed.strokes) {
        refined.strokes.push_back(std::move(stroke.placed));
    }
    return refined;
}

std::vector<StrokeRefinement> applyRefinement(const RefinedCharacter& refined,
                                              ComposedCharacter& composed) {
    if (refined.strokes.size() != composed.strokes.size() ||
        refined.refinement.size() != composed.strokes.size()) {
        throw InputError("a refinement of " + std::to_string(refined.strokes.size()) +
                         " strokes was given for a character of " +
                         std::to_string(composed.strokes.size()));
    }
    for (std::size_t s = 0; s < composed.strokes.size(); ++s) {
        composed.strokes[s].placed = refined.strokes[s];
    }
    return refined.refinement;
}

std::string encodeRefinedCharacters(const RefinedCharacters& characters) {
    ByteWriter out;
    out.u32(kMagic);
    out.varint(characters.size());
    for (const auto& [character, refined] : characters) {
        out.varint(character);
        out.varint(refined.strokes.size());
        for (std::size_t s = 0; s < refined.strokes.size(); ++s) {
            writePlaced(out, refined.strokes[s]);
            const StrokeRefinement& r = refined.refinement.at(s);
            out.f64(r.iouBefore);
            out.f64(r.iouAfter);
            out.varint(static_cast<std::uint64_t>(r.evaluations));
        }
    }
    const std::vector<std::uint8_t>& bytes = out.bytes();
    return {bytes.begin(), bytes.end()};
}

RefinedCharacters decodeRefinedCharacters(const std::string& bytes, const std::string& source) {
    ByteReader in(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), source);
    if (in.u32() != kMagic) {
        in.fail("does not start with the refined characters' magic number");
    }
    RefinedCharacters characters;
    const std::uint64_t count = in.bounded(kMaxCharacters, "character count");
    for (std::uint64_t c = 0; c < count; ++c) {
        const auto character = static_cast<std::uint32_t>(in.bounded(UINT32_MAX, "character"));
        RefinedCharacter& refined = characters[character];
        const std::uint64_t strokes = in.bounded(kMaxStrokes, "stroke count");
        for (std::uint64_t s = 0; s < strokes; ++s) {
            refined.strokes.push_back(readPlaced(in));
            StrokeRefinement r;
            r.iouBefore = in.f64();
            r.iouAfter = in.f64();
            r.evaluations = static_cast<int>(in.bounded(INT32_MAX, "evaluation count"));
            refined.refinement.push_back(r);
        }
    }
    if (characters.size() != count) {
        in.fail("names a character twice");
    }
    if (in.remaining() != 0) {
        in.fail("has bytes after its end");
    }
    return characters;
}

}  // namespace calligraphy
