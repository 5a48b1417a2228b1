// SPDX-License-Identifier: Apache-2.0
#include "widgets/run_selector.h"

#include <QCoreApplication>
#include <QSignalBlocker>
#include <QVariant>

#include "session/studio_session.h"

namespace calligraphy::ui {

void fillRunSelector(QComboBox& selector, const StudioSession& session,
                     QString (*classLabel)(StrokeClass)) {
    const QVariant previous = selector.currentData();
    const QSignalBlocker blocker(&selector);
    selector.clear();
    for (int run = 0; run < static_cast<int>(session.runs().size()); ++run) {
        const LearnState& state = session.runs()[static_cast<std::size_t>(run)].state;
        if (!state.population.bestEver.empty()) {
            //: A learning run in a run selector: %1 its number, %2 the class.
            selector.addItem(
                QCoreApplication::translate("calligraphy::ui::RunSelector", "Run %1 · %2")
                    .arg(run + 1)
                    .arg(classLabel(state.settings.stroke)),
                run);
        }
    }
    const int index = selector.findData(previous);
    selector.setCurrentIndex(index >= 0 ? index : selector.count() - 1);
}

}  // namespace calligraphy::ui
