// SPDX-License-Identifier: Apache-2.0
// libFuzzer harness: the dataset file (strokes/dataset_file.h decodeDataset).
#include "fuzz_support.h"
#include "strokes/dataset_checks.h"
#include "strokes/dataset_file.h"
#include "strokes/training_sets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace calligraphy;
    const auto bytes = fuzz::bytesOf(data, size);
    fuzz::refusingOnlyWithInputError([&] { (void)decodeDataset(bytes, "fuzz.csds"); });
    fuzz::refusingOnlyWithInputError([&] {
        const StrokeDataset dataset = decodeDataset(fuzz::resealed(bytes), "fuzz.csds");
        // What every command does next with a dataset it has read.
        requireClassStrokes(dataset, {StrokeClass::Heng}, "fuzz.csds");
        SelectionOptions small;
        small.trainSize = 4;
        small.testSize = 2;
        const ClassSelection selection = selectClassSamples(dataset, StrokeClass::Heng, small);
        (void)renderSamples(dataset, selection.train);
        (void)outlineProvenance(dataset);
    });
    return 0;
}
