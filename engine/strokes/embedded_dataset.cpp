// SPDX-License-Identifier: Apache-2.0
#include "strokes/embedded_dataset.h"

// The build passes CALLIGRAPHY_EMBEDDED_DATASET, the absolute path of the dataset file, and
// the assembler's .incbin copies it into read-only data. This keeps a 5 MB blob out of the C++
// compiler (a generated array would take minutes to compile) and needs no Qt resource system,
// which the engine must not use.
#ifdef CALLIGRAPHY_EMBEDDED_DATASET
__asm__(
    ".section .rodata\n"
    ".balign 16\n"
    "calligraphy_embedded_dataset_begin:\n"
    ".incbin \"" CALLIGRAPHY_EMBEDDED_DATASET
    "\"\n"
    "calligraphy_embedded_dataset_end:\n"
    ".previous\n");
extern "C" const std::uint8_t calligraphy_embedded_dataset_begin[];
extern "C" const std::uint8_t calligraphy_embedded_dataset_end[];
#endif

namespace calligraphy {

const std::uint8_t* embeddedDatasetBegin() {
#ifdef CALLIGRAPHY_EMBEDDED_DATASET
    return calligraphy_embedded_dataset_begin;
#else
    return nullptr;
#endif
}

const std::uint8_t* embeddedDatasetEnd() {
#ifdef CALLIGRAPHY_EMBEDDED_DATASET
    return calligraphy_embedded_dataset_end;
#else
    return nullptr;
#endif
}

}  // namespace calligraphy
