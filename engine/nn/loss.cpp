#include "nn/loss.h"

#include <stdexcept>

namespace calligraphy::nn {

double mseLoss(const Tensor& prediction, const Tensor& target, Tensor* gradient) {
    if (prediction.shape() != target.shape() || prediction.shape().n <= 0) {
        throw std::invalid_argument("mseLoss: prediction " + prediction.shape().str() +
                                    " and target " + target.shape().str() + " differ");
    }
    const double batch = prediction.shape().n;
    if (gradient != nullptr) {
        gradient->resize(prediction.shape());
    }
    double sum = 0;
    for (std::size_t i = 0; i < prediction.size(); ++i) {
        const double difference = static_cast<double>(prediction[i]) - target[i];
        sum += difference * difference;
        if (gradient != nullptr) {
            (*gradient)[i] = static_cast<float>(difference / batch);
        }
    }
    return sum / (2.0 * batch);
}

}  // namespace calligraphy::nn
