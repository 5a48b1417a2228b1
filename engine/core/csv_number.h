// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace calligraphy {

/// The shortest decimal text that reads back as exactly `value` (std::to_chars), so a CSV
/// written and read again holds the same doubles; "" for NaN (an empty field).
std::string formatCsvNumber(double value);

/// Reads a number written by formatCsvNumber (or any plain decimal); an empty field is NaN.
/// InputError naming `where` for anything else.
double parseCsvNumber(std::string_view text, const std::string& where);

/// A number for a machine program: fixed `decimals` places, no "-0.000".
std::string formatFixed(double value, int decimals);

}  // namespace calligraphy

namespace calligraphy {

/// "1,2.5,3" → {1, 2.5, 3}; InputError naming `what` (e.g. "--dip-at") for a field that is not
/// a finite number, or when `count` > 0 and the list has another length.
std::vector<double> parseNumberList(const std::string& text, const std::string& what,
                                    std::size_t count = 0);

}  // namespace calligraphy
