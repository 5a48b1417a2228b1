// SPDX-License-Identifier: Apache-2.0
#include "task_messages.h"

#include "core/byte_stream.h"
#include "core/errors.h"

namespace calligraphy::mpi {

namespace {

std::string asString(const std::vector<std::uint8_t>& bytes) {
    return {bytes.begin(), bytes.end()};
}

ByteReader readerOf(const std::string& bytes, const std::string& source) {
    return ByteReader(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), source);
}

void expectEnd(const ByteReader& in, const std::string& source) {
    if (in.remaining() != 0) {
        throw InputError(source + ": " + std::to_string(in.remaining()) + " bytes after its end");
    }
}

}  // namespace

std::string encodeBundle(const FileBundle& files) {
    return asString(encodeFileBundle(files));
}

FileBundle decodeBundle(const std::string& bytes, const std::string& source) {
    return decodeFileBundle(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(),
                            source);
}

std::string encodeTaskOrder(const TaskOrder& order) {
    ByteWriter out;
    out.string(order.configJson);
    out.string(encodeMainJobTask(order.task));
    out.string(encodeBundle(order.inputs));
    return asString(out.take());
}

TaskOrder decodeTaskOrder(const std::string& bytes) {
    ByteReader in = readerOf(bytes, "a task order");
    TaskOrder order;
    order.configJson = in.string();
    order.task = decodeMainJobTask(in.string());
    order.inputs = decodeBundle(in.string(), "a task order's input files");
    expectEnd(in, "a task order");
    return order;
}

std::string encodeGeneration(const DeLogLine& line) {
    ByteWriter out;
    out.varint(static_cast<std::uint64_t>(line.generation));
    out.f64(line.best);
    out.f64(line.mean);
    return asString(out.take());
}

DeLogLine decodeGeneration(const std::string& bytes) {
    ByteReader in = readerOf(bytes, "a progress message");
    DeLogLine line;
    line.generation = static_cast<int>(in.bounded(1u << 30, "generation"));
    line.best = in.f64();
    line.mean = in.f64();
    expectEnd(in, "a progress message");
    return line;
}

std::string encodeTaskResult(const MainJobTaskResult& result) {
    ByteWriter out;
    out.u8(result.finished ? 1 : 0);
    out.string(result.failure);
    out.f64(result.learningSeconds);
    out.string(encodeBundle(result.files));
    out.string(result.refinedCharacters);
    return asString(out.take());
}

MainJobTaskResult decodeTaskResult(const std::string& bytes) {
    ByteReader in = readerOf(bytes, "a task's result");
    MainJobTaskResult result;
    result.finished = in.u8() != 0;
    result.failure = in.string();
    result.learningSeconds = in.f64();
    result.files = decodeBundle(in.string(), "a task's result files");
    result.refinedCharacters = in.string();
    expectEnd(in, "a task's result");
    return result;
}

}  // namespace calligraphy::mpi
