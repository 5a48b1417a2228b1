// SPDX-License-Identifier: Apache-2.0
#include "evaluation/evaluator_training.h"

#include <chrono>
#include <limits>
#include <numeric>

#include "core/errors.h"
#include "core/random.h"
#include "nn/adam.h"
#include "nn/loss.h"

namespace calligraphy {

namespace {

void checkOptions(const TrainingOptions& options, std::size_t images) {
    if (images < 10) {
        throw InputError("training needs at least 10 images, got " + std::to_string(images));
    }
    if (options.maxEpochs <= 0 || options.batchSize <= 0 || options.patience <= 0) {
        throw InputError("training: epochs, batch size and patience must be positive");
    }
    if (!(options.validationFraction > 0 && options.validationFraction <= 0.5)) {
        throw InputError("training: validation fraction must be in (0, 0.5], not " +
                         std::to_string(options.validationFraction));
    }
}

void shuffle(std::vector<std::size_t>& order, Random& random) {
    for (std::size_t i = order.size(); i > 1; --i) {
        std::swap(order[i - 1], order[random.below(i)]);
    }
}

std::vector<GrayImage> pick(const std::vector<GrayImage>& images, const std::size_t* indices,
                            std::size_t count) {
    std::vector<GrayImage> picked;
    picked.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        picked.push_back(images[indices[i]]);
    }
    return picked;
}

double meanLoss(AutoEncoder& autoEncoder, const std::vector<GrayImage>& images) {
    const nn::Tensor batch = imagesToBatch(images, 0, images.size());
    return nn::mseLoss(autoEncoder.reconstruct(batch), batch);
}

}  // namespace

void trainEvaluator(StrokeEvaluator& evaluator, const std::vector<GrayImage>& images,
                    const TrainingOptions& options, const TrainingCallbacks& callbacks) {
    checkOptions(options, images.size());
    Random random(options.seed);
    AutoEncoder& autoEncoder = evaluator.autoEncoder();
    autoEncoder.initialize(mix64(options.seed));
    double inkSum = 0;
    for (const GrayImage& image : images) {
        inkSum += std::accumulate(image.pixels.begin(), image.pixels.end(), 0.0);
    }
    autoEncoder.setOutputPrior(inkSum / (static_cast<double>(images.size()) *
                                         AutoEncoder::kImageSize * AutoEncoder::kImageSize));

    std::vector<std::size_t> order(images.size());
    std::iota(order.begin(), order.end(), 0);
    shuffle(order, random);
    const auto validationCount = std::max<std::size_t>(
        1,
        static_cast<std::size_t>(options.validationFraction * static_cast<double>(images.size())));
    const std::vector<GrayImage> validation = pick(images, order.data(), validationCount);
    std::vector<std::size_t> trainOrder(
        order.begin() + static_cast<std::ptrdiff_t>(validationCount), order.end());

    TrainingRecord& record = evaluator.training();
    record = TrainingRecord{};
    record.seed = options.seed;
    record.trainImages = trainOrder.size();
    record.validationImages = validation.size();

    nn::Sequential& network = autoEncoder.network();
    std::vector<nn::Parameter> parameters = network.parameters();
    nn::Adam adam(parameters, {options.learningRate});
    std::vector<std::vector<float>> bestWeights;
    double bestLoss = std::numeric_limits<double>::infinity();
    const int batches =
        static_cast<int>((trainOrder.size() + static_cast<std::size_t>(options.batchSize) - 1) /
                         static_cast<std::size_t>(options.batchSize));
    nn::Tensor gradient;
    auto stopRequested = [&] { return callbacks.stop != nullptr && callbacks.stop->load(); };

    for (int epoch = 1; epoch <= options.maxEpochs && !stopRequested(); ++epoch) {
        const auto start = std::chrono::steady_clock::now();
        shuffle(trainOrder, random);
        double lossSum = 0;
        for (int b = 0; b < batches && !stopRequested(); ++b) {
            const std::size_t first =
                static_cast<std::size_t>(b) * static_cast<std::size_t>(options.batchSize);
            const std::size_t count = std::min<std::size_t>(
                static_cast<std::size_t>(options.batchSize), trainOrder.size() - first);
            const nn::Tensor batch =
                imagesToBatch(pick(images, trainOrder.data() + first, count), 0, count);
            network.zeroGradients();
            lossSum +=
                nn::mseLoss(network.forward(batch), batch, &gradient) * static_cast<double>(count);
            network.backward(gradient);
            adam.step();
            if (callbacks.onBatch) {
                callbacks.onBatch(epoch, b + 1, batches);
            }
        }
        if (stopRequested()) {
            record.cancelled = true;
            break;
        }
        EpochRecord epochRecord;
        epochRecord.epoch = epoch;
        epochRecord.trainLoss = lossSum / static_cast<double>(trainOrder.size());
        epochRecord.validationLoss = meanLoss(autoEncoder, validation);
        epochRecord.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        record.history.push_back(epochRecord);
        record.epochsRun = epoch;
        if (epochRecord.validationLoss < bestLoss) {
            bestLoss = epochRecord.validationLoss;
            record.bestEpoch = epoch;
            bestWeights.clear();
            for (const nn::Parameter& parameter : parameters) {
                bestWeights.push_back(*parameter.value);
            }
        }
        if (callbacks.onEpoch && !callbacks.onEpoch(epochRecord)) {
            record.cancelled = true;
            break;
        }
        if (epoch - record.bestEpoch >= options.patience) {
            record.stoppedEarly = true;
            break;
        }
    }
    record.cancelled = record.cancelled || stopRequested();
    // Early stop or cancel: keep the best complete epoch (none if cancelled during the first).
    for (std::size_t p = 0; p < bestWeights.size(); ++p) {
        *parameters[p].value = bestWeights[p];
    }
    network.zeroGradients();
}

}  // namespace calligraphy
