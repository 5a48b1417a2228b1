// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QString>

#include "session/session_results.h"

namespace calligraphy::ui {

/// " · recognised 4/4 · diversity 0.040 (real 0.043)": the stroke-type classifier's reading of a
/// run's strokes as the Evolution status line and the Gallery's summary append it; empty when
/// the strokes were not read (no classifier).
QString strokeReadoutText(const StrokeReadout& readout);

}  // namespace calligraphy::ui
