// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "evaluation/stroke_evaluator.h"
#include "strokes/stroke_class.h"

namespace calligraphy::ui::test {

/// A real but tiny evaluator of `stroke`: trained for one epoch on 20 of the class's training
/// images (a second or so), made once per class and process. Enough for the learner and the
/// panels to show real, if unremarkable, results in a test.
StrokeEvaluator tinyEvaluator(StrokeClass stroke = StrokeClass::Heng);

}  // namespace calligraphy::ui::test
