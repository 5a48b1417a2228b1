// SPDX-License-Identifier: Apache-2.0
// libFuzzer harness: `dataset build`'s inputs (strokes/dataset_builder.h) — cnchar's stroke
// names (tools/stroke-names.js's JSON) and a hanzi-writer-data character file (一.json), given as
// the names file's text, a NUL byte, then the character file's text. The builder may refuse
// them only with InputError (exit status 2 naming the file), never with a JSON type error or
// anything else; and what it builds must be a dataset its own reader reads.
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "fuzz_support.h"
#include "strokes/dataset_builder.h"
#include "strokes/dataset_file.h"

namespace {

namespace fs = std::filesystem;

// This process's own folder of npm data, removed when it exits.
struct ScratchFolder {
    fs::path path = fs::temp_directory_path() /
                    ("calligraphy-fuzz-" + std::to_string(::getpid()) + "-dataset-build");
    ~ScratchFolder() {
        std::error_code ignored;
        fs::remove_all(path, ignored);
    }
};

void write(const fs::path& file, const std::string& text) {
    std::ofstream stream(file, std::ios::binary | std::ios::trunc);
    stream << text;
    if (!stream) {
        std::abort();
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace calligraphy;
    static const ScratchFolder scratch;
    const std::string input = fuzz::textOf(data, size);
    const std::size_t split = input.find('\0');
    fs::create_directories(scratch.path / "data");
    write(scratch.path / "names.json", input.substr(0, split));
    write(scratch.path / "data" / "一.json",
          split == std::string::npos ? std::string() : input.substr(split + 1));
    fuzz::refusingOnlyWithInputError([&] {
        const StrokeDataset built =
            buildDataset(scratch.path / "data", scratch.path / "names.json");
        // What the builder accepts, its own reader reads (strokes/dataset_limits.h holds both
        // to the same rules): a refusal here is a fault, not bad input.
        try {
            (void)decodeDataset(encodeDataset(built), "built");
        } catch (const std::exception&) {
            std::abort();
        }
    });
    return 0;
}
