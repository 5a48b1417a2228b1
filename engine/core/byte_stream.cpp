// SPDX-License-Identifier: Apache-2.0
#include "core/byte_stream.h"

#include <cstring>

#include "core/errors.h"

namespace calligraphy {

void ByteWriter::u32(std::uint32_t value) {
    for (int shift = 0; shift < 32; shift += 8) {
        bytes_.push_back(static_cast<std::uint8_t>(value >> shift));
    }
}

void ByteWriter::varint(std::uint64_t value) {
    while (value >= 0x80) {
        bytes_.push_back(static_cast<std::uint8_t>(value | 0x80));
        value >>= 7;
    }
    bytes_.push_back(static_cast<std::uint8_t>(value));
}

void ByteWriter::svarint(std::int64_t value) {
    varint((static_cast<std::uint64_t>(value) << 1) ^ static_cast<std::uint64_t>(value >> 63));
}

void ByteWriter::string(std::string_view value) {
    varint(value.size());
    raw(value.data(), value.size());
}

void ByteWriter::raw(const void* data, std::size_t size) {
    const auto* begin = static_cast<const std::uint8_t*>(data);
    bytes_.insert(bytes_.end(), begin, begin + size);
}

void ByteReader::fail(const std::string& reason) const {
    throw InputError(source_ + ": " + reason + " (at byte " + std::to_string(position_) + ")");
}

void ByteReader::need(std::size_t count) const {
    if (count > size_ - position_) {
        fail("is truncated");
    }
}

std::uint8_t ByteReader::u8() {
    need(1);
    return data_[position_++];
}

double ByteReader::f64() {
    double value = 0;
    std::memcpy(&value, take(sizeof value), sizeof value);
    return value;
}

std::uint32_t ByteReader::u32() {
    need(4);
    std::uint32_t value = 0;
    for (int i = 0; i < 4; ++i) {
        value |= static_cast<std::uint32_t>(data_[position_++]) << (8 * i);
    }
    return value;
}

std::uint64_t ByteReader::varint() {
    std::uint64_t value = 0;
    for (int shift = 0; shift < 64; shift += 7) {
        const std::uint8_t byte = u8();
        value |= static_cast<std::uint64_t>(byte & 0x7F) << shift;
        if ((byte & 0x80) == 0) {
            return value;
        }
    }
    fail("has a malformed variable-length integer");
}

std::int64_t ByteReader::svarint() {
    const std::uint64_t raw = varint();
    return static_cast<std::int64_t>(raw >> 1) ^ -static_cast<std::int64_t>(raw & 1);
}

std::string ByteReader::string() {
    // The length is checked against what is left after it is read (fuzzing found that a bound
    // taken before counted the length's own bytes: a read past the end).
    const std::uint64_t length = varint();
    if (length > remaining()) {
        fail("has a string of " + std::to_string(length) + " bytes where " +
             std::to_string(remaining()) + " are left (truncated)");
    }
    std::string value(reinterpret_cast<const char*>(data_ + position_), length);
    position_ += length;
    return value;
}

const std::uint8_t* ByteReader::take(std::size_t count) {
    need(count);
    const std::uint8_t* start = data_ + position_;
    position_ += count;
    return start;
}

std::uint64_t ByteReader::bounded(std::uint64_t limit, const char* what) {
    const std::uint64_t value = varint();
    if (value > limit) {
        fail(std::string("has an impossible ") + what + " " + std::to_string(value) + " (at most " +
             std::to_string(limit) + ")");
    }
    return value;
}

}  // namespace calligraphy
