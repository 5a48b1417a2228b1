// SPDX-License-Identifier: Apache-2.0
#include "nn/network_codec.h"

#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

namespace calligraphy::nn {

namespace {

// Every weight tensor with its file name: "layer<index in the network>.<weight|bias>".
std::vector<std::pair<std::string, Parameter>> namedTensors(Sequential& network) {
    std::vector<std::pair<std::string, Parameter>> tensors;
    for (std::size_t layer = 0; layer < network.size(); ++layer) {
        for (const Parameter& parameter : network.layer(layer).parameters()) {
            tensors.emplace_back("layer" + std::to_string(layer) + "." + parameter.name, parameter);
        }
    }
    return tensors;
}

}  // namespace

void writeArchitecture(ByteWriter& out, const Sequential& network) {
    const std::vector<std::string> architecture = network.architecture();
    out.varint(architecture.size());
    for (const std::string& line : architecture) {
        out.string(line);
    }
}

void writeTensors(ByteWriter& out, Sequential& network) {
    static_assert(sizeof(float) == 4, "model files store IEEE float32");
    const std::vector<std::pair<std::string, Parameter>> tensors = namedTensors(network);
    out.varint(tensors.size());
    for (const auto& [name, parameter] : tensors) {
        out.string(name);
        for (const int dim :
             {parameter.shape.n, parameter.shape.c, parameter.shape.h, parameter.shape.w}) {
            out.varint(static_cast<std::uint64_t>(dim));
        }
        out.raw(parameter.value->data(), parameter.value->size() * sizeof(float));
    }
}

void readArchitecture(ByteReader& in, const Sequential& network) {
    const std::vector<std::string> expected = network.architecture();
    std::vector<std::string> architecture(in.bounded(1000, "layer count"));
    for (std::string& line : architecture) {
        line = in.string();
    }
    if (architecture == expected) {
        return;
    }
    for (std::size_t i = 0; i < std::max(architecture.size(), expected.size()); ++i) {
        const std::string a = i < architecture.size() ? architecture[i] : "(none)";
        const std::string b = i < expected.size() ? expected[i] : "(none)";
        if (a != b) {
            in.fail("is of another architecture (layer " + std::to_string(i) + " is '" + a +
                    "', expected '" + b + "')");
        }
    }
}

void readTensors(ByteReader& in, Sequential& network) {
    const std::vector<std::pair<std::string, Parameter>> tensors = namedTensors(network);
    if (in.bounded(1000, "tensor count") != tensors.size()) {
        in.fail("has the wrong number of weight tensors");
    }
    for (const auto& [name, parameter] : tensors) {
        const std::string stored = in.string();
        Shape shape;
        shape.n = static_cast<int>(in.bounded(1 << 24, "dimension"));
        shape.c = static_cast<int>(in.bounded(1 << 24, "dimension"));
        shape.h = static_cast<int>(in.bounded(1 << 24, "dimension"));
        shape.w = static_cast<int>(in.bounded(1 << 24, "dimension"));
        if (stored != name || shape != parameter.shape) {
            in.fail("has tensor '" + stored + "' of shape " + shape.str() + " where '" + name +
                    "' of shape " + parameter.shape.str() + " belongs");
        }
        const std::size_t byteCount = parameter.value->size() * sizeof(float);
        std::memcpy(parameter.value->data(), in.take(byteCount), byteCount);
        for (const float value : *parameter.value) {
            if (!std::isfinite(value)) {
                in.fail("has a non-finite weight in " + name);
            }
        }
    }
}

}  // namespace calligraphy::nn
