// SPDX-License-Identifier: Apache-2.0
// libFuzzer harness: the bundles of files calligraphy-mpi's ranks send rank 0
// (core/file_bundle.h). What decodes has only safe paths and encodes to bytes that decode to the
// same files.
#include <cstdlib>

#include "core/file_bundle.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace calligraphy;
    fuzz::refusingOnlyWithInputError([&] {
        const FileBundle bundle = decodeFileBundle(data, size, "fuzz.bundle");
        for (const BundledFile& file : bundle) {
            if (!isSafeBundlePath(file.path)) {
                std::abort();
            }
        }
        const std::vector<std::uint8_t> written = encodeFileBundle(bundle);
        const FileBundle again = fuzz::mustAccept(
            [&] { return decodeFileBundle(written.data(), written.size(), "written"); });
        if (again.size() != bundle.size()) {
            std::abort();
        }
        for (std::size_t i = 0; i < again.size(); ++i) {
            if (again[i].path != bundle[i].path || again[i].bytes != bundle[i].bytes) {
                std::abort();
            }
        }
    });
    return 0;
}
