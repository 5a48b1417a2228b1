// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QComboBox>
#include <QString>

#include "strokes/stroke_class.h"

namespace calligraphy::ui {

class StudioSession;

/// Refills `selector` with the session's runs that have a best model so far, as
/// "Run N · <class>" (the item's data is the run's index), the class named by `classLabel`;
/// keeps the current run selected when it is still there, else selects the newest. Emits no
/// signals while it fills (the caller reacts to the final selection).
void fillRunSelector(QComboBox& selector, const StudioSession& session,
                     QString (*classLabel)(StrokeClass));

}  // namespace calligraphy::ui
