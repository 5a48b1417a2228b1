// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>

#include "core/byte_stream.h"
#include "nn/sequential.h"

namespace calligraphy::nn {

/// The two parts every model file of the studio stores about a network (evaluator .cae,
/// stroke-type classifier .cls), so that the formats read and check them the same way:
///
///   architecture  varint n, n × string: one describe() line per layer
///   tensors       varint n, n × (string name "layer<i>.<weight|bias>", 4 × varint dims (NCHW),
///                 dims' product × float32, IEEE 754 little-endian)
void writeArchitecture(ByteWriter& out, const Sequential& network);
void writeTensors(ByteWriter& out, Sequential& network);

/// InputError (through `in`, which names the source) when the stored architecture is not this
/// network's, naming the first layer that differs.
void readArchitecture(ByteReader& in, const Sequential& network);
/// Reads the weights into `network`; InputError for a tensor of the wrong name or shape, a
/// wrong count or a non-finite weight.
void readTensors(ByteReader& in, Sequential& network);

}  // namespace calligraphy::nn
