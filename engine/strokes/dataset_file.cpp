// SPDX-License-Identifier: Apache-2.0
#include "strokes/dataset_file.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include "core/atomic_file.h"
#include "core/byte_stream.h"
#include "core/errors.h"
#include "core/sealed_file.h"
#include "strokes/dataset_limits.h"
#include "strokes/embedded_dataset.h"

namespace calligraphy {

namespace {

const SealedFormat kDatasetFormat{
    {'C', 'S', 'D', 'S', 'E', 'T', '\r', '\n'}, kDatasetFormatVersion, "dataset file", "dataset"};
constexpr std::uint8_t kNoClass = 255;

// Coordinates are stored in quarter font units: hanzi-writer-data's are integers except a
// few dozen halves and quarters, which this keeps exact (a handful of repeating decimals in
// characters we do not use would round by under 1/8 unit).
constexpr float kUnitsPerFontUnit = 4;

std::int64_t toStoredUnit(float value) {
    if (!std::isfinite(value) || std::abs(value) > kMaxDatasetCoordinate) {
        throw InputError("dataset: coordinate " + std::to_string(value) + " is out of range");
    }
    return static_cast<std::int64_t>(std::lround(value * kUnitsPerFontUnit));
}

void writePoints(ByteWriter& out, const std::vector<Point2>& points) {
    std::int64_t x = 0, y = 0;
    for (const Point2& point : points) {
        const std::int64_t px = toStoredUnit(point.x), py = toStoredUnit(point.y);
        out.svarint(px - x);
        out.svarint(py - y);
        x = px;
        y = py;
    }
}

std::vector<Point2> readPoints(ByteReader& in, std::size_t count) {
    std::vector<Point2> points(count);
    std::int64_t x = 0, y = 0;
    // Each step is bounded before it is added (fuzzing found a step of 2^63 overflowing x).
    constexpr std::int64_t kFar = 400000;
    for (Point2& point : points) {
        const std::int64_t dx = in.svarint(), dy = in.svarint();
        if (dx < -2 * kFar || dx > 2 * kFar || dy < -2 * kFar || dy > 2 * kFar) {
            in.fail("has a coordinate far outside the character box");
        }
        x += dx;
        y += dy;
        if (x < -kFar || x > kFar || y < -kFar || y > kFar) {
            in.fail("has a coordinate far outside the character box");
        }
        point = {static_cast<float>(x) / kUnitsPerFontUnit,
                 static_cast<float>(y) / kUnitsPerFontUnit};
    }
    return points;
}

}  // namespace

std::vector<std::uint8_t> encodeDataset(const StrokeDataset& dataset) {
    ByteWriter payload;
    payload.varint(dataset.provenance().size());
    for (const auto& [key, value] : dataset.provenance()) {
        payload.string(key);
        payload.string(value);
    }
    payload.varint(dataset.strokeNames().size());
    for (const std::string& name : dataset.strokeNames()) {
        payload.string(name);
    }
    payload.varint(dataset.characters().size());
    for (const CharacterRecord& character : dataset.characters()) {
        payload.varint(character.codepoint);
        payload.u8(static_cast<std::uint8_t>(character.split));
        payload.varint(character.strokes.size());
        for (const StrokeRecord& stroke : character.strokes) {
            payload.varint(stroke.nameIndex);
            payload.u8(stroke.stroke ? static_cast<std::uint8_t>(*stroke.stroke) : kNoClass);
            payload.varint(stroke.outline.verbs.size());
            for (const PathVerb verb : stroke.outline.verbs) {
                payload.u8(static_cast<std::uint8_t>(verb));
            }
            writePoints(payload, stroke.outline.points);
            payload.varint(stroke.median.size());
            writePoints(payload, stroke.median);
        }
    }
    return sealPayload(kDatasetFormat, payload.bytes());
}

StrokeDataset decodeDataset(const std::vector<std::uint8_t>& bytes, const std::string& source) {
    const PayloadView payload = openSealedPayload(bytes, kDatasetFormat, source);
    ByteReader in(payload.data, payload.size, source);
    std::map<std::string, std::string> provenance;
    for (std::uint64_t n = in.bounded(in.remaining(), "provenance count"); n > 0; --n) {
        std::string key = in.string();
        provenance[key] = in.string();
    }
    std::vector<std::string> names(in.bounded(kMaxDatasetStrokeNames, "stroke name count"));
    for (std::string& name : names) {
        name = in.string();
    }
    std::vector<CharacterRecord> characters(in.bounded(in.remaining(), "character count"));
    for (std::size_t c = 0; c < characters.size(); ++c) {
        CharacterRecord& character = characters[c];
        character.codepoint = static_cast<char32_t>(in.bounded(0x10FFFF, "code point"));
        if (c > 0 && character.codepoint <= characters[c - 1].codepoint) {
            in.fail("has characters out of order");
        }
        const std::uint8_t split = in.u8();
        if (split > static_cast<std::uint8_t>(Split::Test)) {
            in.fail("has an unknown split " + std::to_string(split));
        }
        character.split = static_cast<Split>(split);
        character.strokes.resize(in.bounded(kMaxCharacterStrokes, "stroke count"));
        for (StrokeRecord& stroke : character.strokes) {
            stroke.nameIndex = static_cast<std::uint16_t>(
                in.bounded(names.empty() ? 0 : names.size() - 1, "stroke name index"));
            const std::uint8_t strokeClass = in.u8();
            if (strokeClass != kNoClass) {
                if (strokeClass >= kStrokeClassCount) {
                    in.fail("has an unknown stroke class " + std::to_string(strokeClass));
                }
                stroke.stroke = static_cast<StrokeClass>(strokeClass);
            }
            stroke.outline.verbs.resize(in.bounded(kMaxStrokePathLength, "outline length"));
            std::size_t pointCount = 0;
            for (PathVerb& verb : stroke.outline.verbs) {
                const std::uint8_t raw = in.u8();
                if (raw > static_cast<std::uint8_t>(PathVerb::Close)) {
                    in.fail("has an unknown path verb " + std::to_string(raw));
                }
                verb = static_cast<PathVerb>(raw);
                pointCount += static_cast<std::size_t>(pointsPerVerb(verb));
            }
            stroke.outline.points = readPoints(in, pointCount);
            stroke.median = readPoints(in, in.bounded(kMaxStrokePathLength, "median length"));
        }
        // The rules `dataset build` holds the npm data to (strokes/dataset_limits.h).
        for (std::size_t s = 0; s < character.strokes.size(); ++s) {
            if (const auto problem = strokeRecordProblem(character.strokes[s])) {
                in.fail("has a stroke (" + encodeUtf8(character.codepoint) + ", stroke " +
                        std::to_string(s + 1) + ") whose " + problem->field + " " +
                        problem->reason);
            }
        }
    }
    if (in.remaining() != 0) {
        in.fail("has unexpected bytes after the last character");
    }
    return StrokeDataset(std::move(provenance), std::move(names), std::move(characters));
}

StrokeDataset loadDatasetFile(const std::filesystem::path& path) {
    return decodeDataset(readFileBytes(path), path.string());
}

void saveDatasetFile(const StrokeDataset& dataset, const std::filesystem::path& path) {
    writeFileAtomically(path, encodeDataset(dataset));
}

void checkDatasetOutput(const std::filesystem::path& path, const std::string& what) {
    checkWritableFile(path, what);
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error) ||
        std::filesystem::file_size(path, error) == 0) {
        return;  // new, empty (mktemp's), or a device written straight through
    }
    char magic[sizeof kDatasetFormat.magic] = {};
    std::ifstream(path, std::ios::binary).read(magic, sizeof magic);
    if (std::memcmp(magic, kDatasetFormat.magic, sizeof magic) != 0) {
        throw InputError(what + " " + path.string() +
                         ": exists and is not a dataset file (it does not begin with the "
                         "dataset's magic); it is not replaced: name a new file");
    }
}

const StrokeDataset& defaultDataset() {
    static const StrokeDataset dataset = [] {
        const std::vector<std::uint8_t> bytes(embeddedDatasetBegin(), embeddedDatasetEnd());
        if (bytes.empty()) {
            throw InputError(
                "this build has no embedded dataset (resources/dataset/strokes.csds was missing "
                "at configure time); pass --dataset FILE or rebuild it with "
                "tools/rebuild-dataset.sh");
        }
        return decodeDataset(bytes, "embedded dataset");
    }();
    return dataset;
}

}  // namespace calligraphy
