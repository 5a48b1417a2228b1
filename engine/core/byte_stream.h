// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace calligraphy {

/// Appends little-endian integers, LEB128 varints and length-prefixed strings to a buffer.
class ByteWriter {
  public:
    void u8(std::uint8_t value) { bytes_.push_back(value); }
    void u32(std::uint32_t value);
    void varint(std::uint64_t value);
    /// Zig-zag encoded signed varint: small magnitudes of either sign take one byte.
    void svarint(std::int64_t value);
    void string(std::string_view value);
    void raw(const void* data, std::size_t size);
    /// A double's IEEE 754 bytes as they are (x86-64 and AArch64: little-endian), so it reads
    /// back bit for bit.
    void f64(double value) { raw(&value, sizeof value); }

    const std::vector<std::uint8_t>& bytes() const { return bytes_; }
    std::vector<std::uint8_t> take() { return std::move(bytes_); }

  private:
    std::vector<std::uint8_t> bytes_;
};

/// Reads what ByteWriter wrote. Every read is bounds-checked: running past the end throws
/// InputError naming `source` ("… is truncated"), so a short file is an error, never a misread.
class ByteReader {
  public:
    ByteReader(const std::uint8_t* data, std::size_t size, std::string source)
        : data_(data), size_(size), source_(std::move(source)) {}

    std::uint8_t u8();
    std::uint32_t u32();
    std::uint64_t varint();
    std::int64_t svarint();
    std::string string();
    double f64();
    /// A varint that must not exceed `limit` (a count or an index); names `what` otherwise.
    std::uint64_t bounded(std::uint64_t limit, const char* what);

    /// The next `count` raw bytes (valid as long as the underlying buffer); advances past them.
    const std::uint8_t* take(std::size_t count);

    std::size_t position() const { return position_; }
    std::size_t remaining() const { return size_ - position_; }
    [[noreturn]] void fail(const std::string& reason) const;

  private:
    void need(std::size_t count) const;

    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t position_ = 0;
    std::string source_;
};

}  // namespace calligraphy
