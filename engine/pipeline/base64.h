// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace calligraphy {

/// Standard base64 (RFC 4648 §4, with '=' padding): how the report embeds its images as
/// data: URIs so that one HTML file carries everything.
std::string base64Encode(const std::vector<std::uint8_t>& bytes);

}  // namespace calligraphy
