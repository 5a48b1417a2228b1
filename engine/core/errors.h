// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdexcept>
#include <string>

namespace calligraphy {

/// Bad input from the user or a file: a missing or corrupt file, an image that is not an
/// image, an out-of-range value. The message names the thing and the reason; the batch
/// command line maps it to exit status 2.
class InputError : public std::runtime_error {
  public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace calligraphy
