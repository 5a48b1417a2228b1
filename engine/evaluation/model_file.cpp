#include "evaluation/model_file.h"

#include <cmath>
#include <cstring>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/byte_stream.h"
#include "core/errors.h"
#include "core/json_reading.h"
#include "core/sealed_file.h"

namespace calligraphy {

namespace {

const SealedFormat kModelFormat{
    {'C', 'S', 'C', 'A', 'E', '\r', '\n', '\x1a'}, kModelFormatVersion, "evaluator model", "model"};

nlohmann::json trainingToJson(const TrainingRecord& record) {
    nlohmann::json history = nlohmann::json::array();
    for (const EpochRecord& epoch : record.history) {
        history.push_back({{"epoch", epoch.epoch},
                           {"train_loss", epoch.trainLoss},
                           {"validation_loss", epoch.validationLoss},
                           {"seconds", epoch.seconds}});
    }
    return {{"seed", record.seed},
            {"epochs_run", record.epochsRun},
            {"best_epoch", record.bestEpoch},
            {"stopped_early", record.stoppedEarly},
            {"cancelled", record.cancelled},
            {"train_images", record.trainImages},
            {"validation_images", record.validationImages},
            {"dataset", record.datasetSource},
            {"history", history}};
}

TrainingRecord trainingFromJson(const std::string& text, const std::string& source) {
    const nlohmann::json json = parseOutsideJson(text, source + ": the training record");
    if (!json.is_object()) {
        throw InputError(source + ": the training record is not a JSON object");
    }
    TrainingRecord record;
    try {
        record.seed = json.value("seed", std::uint64_t{0});
        record.epochsRun = json.value("epochs_run", 0);
        record.bestEpoch = json.value("best_epoch", 0);
        record.stoppedEarly = json.value("stopped_early", false);
        record.cancelled = json.value("cancelled", false);
        record.trainImages = json.value("train_images", std::size_t{0});
        record.validationImages = json.value("validation_images", std::size_t{0});
        record.datasetSource = json.value("dataset", std::string());
        for (const auto& epoch : json.value("history", nlohmann::json::array())) {
            record.history.push_back(
                {epoch.at("epoch").get<int>(), epoch.at("train_loss").get<double>(),
                 epoch.at("validation_loss").get<double>(), epoch.value("seconds", 0.0)});
        }
    } catch (const nlohmann::json::exception& error) {
        throw InputError(source + ": the training record is malformed: " + error.what());
    }
    return record;
}

// Every weight tensor with its file name: "layer<index in the network>.<weight|bias>".
std::vector<std::pair<std::string, nn::Parameter>> namedTensors(nn::Sequential& network) {
    std::vector<std::pair<std::string, nn::Parameter>> tensors;
    for (std::size_t layer = 0; layer < network.size(); ++layer) {
        for (const nn::Parameter& parameter : network.layer(layer).parameters()) {
            tensors.emplace_back("layer" + std::to_string(layer) + "." + parameter.name, parameter);
        }
    }
    return tensors;
}

}  // namespace

std::filesystem::path evaluatorPath(const std::filesystem::path& folder, StrokeClass stroke) {
    return folder / (std::string(strokeClassInfo(stroke).id) + ".cae");
}

std::vector<std::uint8_t> encodeEvaluator(StrokeEvaluator& evaluator) {
    ByteWriter payload;
    payload.string(strokeClassInfo(evaluator.strokeClass()).id);
    const std::vector<std::string> architecture = evaluator.autoEncoder().architecture();
    payload.varint(architecture.size());
    for (const std::string& line : architecture) {
        payload.string(line);
    }
    payload.string(trainingToJson(evaluator.training()).dump());
    nn::Sequential& network = evaluator.autoEncoder().network();
    const std::vector<std::pair<std::string, nn::Parameter>> tensors = namedTensors(network);
    payload.varint(tensors.size());
    for (const auto& [name, parameter] : tensors) {
        payload.string(name);
        for (const int dim :
             {parameter.shape.n, parameter.shape.c, parameter.shape.h, parameter.shape.w}) {
            payload.varint(static_cast<std::uint64_t>(dim));
        }
        static_assert(sizeof(float) == 4, "model files store IEEE float32");
        payload.raw(parameter.value->data(), parameter.value->size() * sizeof(float));
    }
    return sealPayload(kModelFormat, payload.bytes());
}

void saveEvaluator(StrokeEvaluator& evaluator, const std::filesystem::path& path) {
    writeFileAtomically(path, encodeEvaluator(evaluator));
}

StrokeEvaluator decodeEvaluator(const std::vector<std::uint8_t>& bytes, const std::string& source) {
    const PayloadView payload = openSealedPayload(bytes, kModelFormat, source);
    ByteReader in(payload.data, payload.size, source);
    const std::string id = in.string();
    const auto stroke = strokeClassFromId(id);
    if (!stroke) {
        throw InputError(source + ": unknown stroke class '" + id + "'");
    }
    StrokeEvaluator evaluator(*stroke);
    const std::vector<std::string> expected = evaluator.autoEncoder().architecture();
    std::vector<std::string> architecture(in.bounded(1000, "layer count"));
    for (std::string& line : architecture) {
        line = in.string();
    }
    if (architecture != expected) {
        std::string first;
        for (std::size_t i = 0; i < std::max(architecture.size(), expected.size()); ++i) {
            const std::string a = i < architecture.size() ? architecture[i] : "(none)";
            const std::string b = i < expected.size() ? expected[i] : "(none)";
            if (a != b) {
                first = "layer " + std::to_string(i) + " is '" + a + "', expected '" + b + "'";
                break;
            }
        }
        throw InputError(source + ": of another architecture (" + first + ")");
    }
    evaluator.training() = trainingFromJson(in.string(), source);

    nn::Sequential& network = evaluator.autoEncoder().network();
    const std::vector<std::pair<std::string, nn::Parameter>> tensors = namedTensors(network);
    if (in.bounded(1000, "tensor count") != tensors.size()) {
        in.fail("has the wrong number of weight tensors");
    }
    for (const auto& [name, parameter] : tensors) {
        const std::string stored = in.string();
        nn::Shape shape;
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
    if (in.remaining() != 0) {
        in.fail("has unexpected bytes after the last tensor");
    }
    return evaluator;
}

StrokeEvaluator loadEvaluator(const std::filesystem::path& path) {
    return decodeEvaluator(readFileBytes(path), path.string());
}

StrokeEvaluator loadEvaluatorFor(const std::filesystem::path& path, StrokeClass expected) {
    StrokeEvaluator evaluator = loadEvaluator(path);
    if (evaluator.strokeClass() != expected) {
        throw InputError(path.string() + ": holds the evaluator of class '" +
                         std::string(strokeClassInfo(evaluator.strokeClass()).id) + "', not '" +
                         std::string(strokeClassInfo(expected).id) + "' (a renamed file?)");
    }
    return evaluator;
}

}  // namespace calligraphy
