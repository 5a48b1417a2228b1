// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <vector>

#include "core/setting_fields.h"
#include "core/settings_table.h"
#include "learning/stroke_learner.h"
#include "robot/stroke_writer.h"
#include "trajectory/stroke_trajectory.h"

namespace calligraphy {

/// Every setting a run holds (core/settings_table.h) bound to the LearnSettings member that holds
/// it (core/setting_fields.h), so that what carries a run's settings by name (a studio project's
/// "learn" section, learning/studio_project.cpp) loops over these rows instead of re-listing each
/// setting.
using LearnSettingField = SettingField<LearnSettings>;

/// The seed and every "learning." row of the table but learning.checkpoint_every (how often a run
/// is saved is not a setting of the run), in the table's order. The stroke class is not a row of
/// the table and is not here.
inline const std::vector<LearnSettingField>& learnSettingFields() {
    static const std::vector<LearnSettingField> fields =
        SettingFields<LearnSettings>()
            .seed(settings::kSeed, &LearnSettings::seed)
            .integer(settings::kPoints, &LearnSettings::points)
            .integer(settings::kPopulation, &LearnSettings::populationSize)
            .integer(settings::kGenerations, &LearnSettings::generations)
            .integer(settings::kSamples, &LearnSettings::samples)
            .number(settings::kF, &LearnSettings::F)
            .number(settings::kCr, &LearnSettings::Cr)
            .choice(settings::kWriter, &LearnSettings::writer, writerKindName, writerKindFromName)
            .choice(settings::kOrder, &LearnSettings::order, pointOrderName, pointOrderFromName)
            .choice(settings::kFitness, &LearnSettings::fitness, fitnessKindName,
                    fitnessKindFromName)
            .integer(settings::kIslands, &LearnSettings::islands)
            .integer(settings::kMigrationInterval, &LearnSettings::migrationInterval)
            .list();
    return fields;
}

}  // namespace calligraphy
