// SPDX-License-Identifier: Apache-2.0
#include "widgets/stroke_readout_text.h"

#include <QCoreApplication>

namespace calligraphy::ui {

namespace {

QString brushworkText(const StrokeReadout& readout) {
    if (readout.shapeFidelity < 0) {
        return {};
    }
    //: The brushwork of a gallery: %1 its mean shape fidelity (overlap with the nearest real
    //: stroke), %2 the same of a round pen tracing real strokes' medians, %3 blobs among them.
    return QCoreApplication::translate("calligraphy::ui::StrokeReadout",
                                       " · shape %1 (round pen %2) · blobs %3")
        .arg(readout.shapeFidelity, 0, 'f', 2)
        .arg(readout.roundPenFidelity, 0, 'f', 2)
        .arg(readout.blobs);
}

}  // namespace

QString strokeReadoutText(const StrokeReadout& readout) {
    if (readout.count <= 0) {
        return {};
    }
    //: The stroke-type classifier's reading of a run's strokes: %1 of %2 read as the run's
    //: class, their diversity %3 beside real strokes' %4.
    return QCoreApplication::translate("calligraphy::ui::StrokeReadout",
                                       " · recognised %1/%2 · diversity %3 (real %4)")
               .arg(readout.recognised)
               .arg(readout.count)
               .arg(readout.diversity, 0, 'f', 3)
               .arg(readout.realDiversity, 0, 'f', 3) +
           brushworkText(readout);
}

}  // namespace calligraphy::ui
