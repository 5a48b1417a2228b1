// SPDX-License-Identifier: Apache-2.0
// score_stroke: loads a trained stroke evaluator (a .cae file written by
// `calligraphy-studio --batch train-evaluator`) and scores one image of a stroke with it —
// any PNG/JPEG, any size, either polarity, normalised exactly as the dataset is (§3.1) and
// scored with the paper's Eq. 10. Prints "<class> <score>".
//
//   score_stroke MODELS/heng.cae stroke.png
//
// Exit status: 0 scored, 2 bad input (the reason on stderr), 1 anything else.

#include <cstdio>
#include <exception>

#include "core/errors.h"
#include "evaluation/model_file.h"
#include "evaluation/stroke_evaluator.h"
#include "nn/gemm.h"
#include "strokes/image_import.h"
#include "strokes/stroke_class.h"

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: score_stroke EVALUATOR.cae IMAGE\n");
        return 2;
    }
    // The engine's one piece of start-up set-up, before any other thread (nn/gemm.h).
    calligraphy::nn::initialiseBlas();
    try {
        calligraphy::StrokeEvaluator evaluator = calligraphy::loadEvaluator(argv[1]);
        const calligraphy::GrayImage image = calligraphy::importStrokeImage(argv[2]);
        const double score = evaluator.score({image}).front();
        const auto id = calligraphy::strokeClassInfo(evaluator.strokeClass()).id;
        std::printf("%.*s %.6f\n", static_cast<int>(id.size()), id.data(), score);
        return 0;
    } catch (const calligraphy::InputError& error) {
        std::fprintf(stderr, "score_stroke: %s\n", error.what());
        return 2;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "score_stroke: internal error: %s\n", error.what());
        return 1;
    }
}
