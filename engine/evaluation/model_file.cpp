// SPDX-License-Identifier: Apache-2.0
#include "evaluation/model_file.h"

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/byte_stream.h"
#include "core/errors.h"
#include "core/json_reading.h"
#include "core/sealed_file.h"
#include "nn/network_codec.h"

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

}  // namespace

std::filesystem::path evaluatorPath(const std::filesystem::path& folder, StrokeClass stroke) {
    return folder / (std::string(strokeClassInfo(stroke).id) + ".cae");
}

std::vector<std::uint8_t> encodeEvaluator(StrokeEvaluator& evaluator) {
    ByteWriter payload;
    payload.string(strokeClassInfo(evaluator.strokeClass()).id);
    nn::Sequential& network = evaluator.autoEncoder().network();
    nn::writeArchitecture(payload, network);
    payload.string(trainingToJson(evaluator.training()).dump());
    nn::writeTensors(payload, network);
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
    nn::Sequential& network = evaluator.autoEncoder().network();
    nn::readArchitecture(in, network);
    evaluator.training() = trainingFromJson(in.string(), source);
    nn::readTensors(in, network);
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
