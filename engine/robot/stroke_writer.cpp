// SPDX-License-Identifier: Apache-2.0
#include "robot/stroke_writer.h"

#include "core/errors.h"
#include "robot/kinematic_writer.h"
#include "robot/simulated_writer.h"

namespace calligraphy {

const char* writerKindName(WriterKind kind) {
    return kind == WriterKind::Kinematic ? "kinematic" : "simulated";
}

WriterKind writerKindFromName(const std::string& name) {
    if (name == "kinematic") {
        return WriterKind::Kinematic;
    }
    if (name == "simulated") {
        return WriterKind::Simulated;
    }
    throw InputError("unknown writer '" + name + "' (known: kinematic, simulated)");
}

std::unique_ptr<StrokeWriter> makeStrokeWriter(WriterKind kind, const WritingSetup& setup) {
    if (kind == WriterKind::Kinematic) {
        return std::make_unique<KinematicWriter>(setup);
    }
    return std::make_unique<SimulatedWriter>(setup);
}

}  // namespace calligraphy
