// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/settings_table.h"
#include "learning/stroke_learner.h"
#include "robot/stroke_writer.h"
#include "trajectory/stroke_trajectory.h"

namespace calligraphy {

/// One setting of core/settings_table.h bound to the LearnSettings member that holds it, so
/// that what carries a run's settings by name (a studio project's "learn" section,
/// learning/studio_project.cpp) loops over these rows instead of re-listing each setting. The
/// member is reached through the one pointer that matches the row's type: `integer` for an
/// Integer row held in an int, `seed` for the seed (64 bits), `number` for a Number row, and the
/// pair `choiceName` / `setChoice` for a Choice row (setChoice: InputError for a name that is
/// not one of the row's choices).
struct LearnSettingField {
    const Setting* setting = nullptr;
    int LearnSettings::*integer = nullptr;
    std::uint64_t LearnSettings::*seed = nullptr;
    double LearnSettings::*number = nullptr;
    std::string (*choiceName)(const LearnSettings&) = nullptr;
    void (*setChoice)(LearnSettings&, const std::string& name) = nullptr;
};

/// Every setting a run holds: the seed and every "learning." row of the table but
/// learning.checkpoint_every (how often a run is saved is not a setting of the run), in the
/// table's order. The stroke class is not a row of the table and is not here.
inline const std::vector<LearnSettingField>& learnSettingFields() {
    static const std::vector<LearnSettingField> fields = [] {
        std::vector<LearnSettingField> list;
        const auto integer = [&](const Setting& setting, int LearnSettings::*member) {
            LearnSettingField field;
            field.setting = &setting;
            field.integer = member;
            list.push_back(field);
        };
        const auto number = [&](const Setting& setting, double LearnSettings::*member) {
            LearnSettingField field;
            field.setting = &setting;
            field.number = member;
            list.push_back(field);
        };
        const auto choice = [&](const Setting& setting, std::string (*name)(const LearnSettings&),
                                void (*set)(LearnSettings&, const std::string&)) {
            LearnSettingField field;
            field.setting = &setting;
            field.choiceName = name;
            field.setChoice = set;
            list.push_back(field);
        };
        LearnSettingField seed;
        seed.setting = &settings::kSeed;
        seed.seed = &LearnSettings::seed;
        list.push_back(seed);
        integer(settings::kPoints, &LearnSettings::points);
        integer(settings::kPopulation, &LearnSettings::populationSize);
        integer(settings::kGenerations, &LearnSettings::generations);
        integer(settings::kSamples, &LearnSettings::samples);
        number(settings::kF, &LearnSettings::F);
        number(settings::kCr, &LearnSettings::Cr);
        choice(
            settings::kWriter,
            [](const LearnSettings& s) { return std::string(writerKindName(s.writer)); },
            [](LearnSettings& s, const std::string& name) { s.writer = writerKindFromName(name); });
        choice(
            settings::kOrder,
            [](const LearnSettings& s) { return std::string(pointOrderName(s.order)); },
            [](LearnSettings& s, const std::string& name) { s.order = pointOrderFromName(name); });
        choice(
            settings::kFitness,
            [](const LearnSettings& s) { return std::string(fitnessKindName(s.fitness)); },
            [](LearnSettings& s, const std::string& name) {
                s.fitness = fitnessKindFromName(name);
            });
        integer(settings::kIslands, &LearnSettings::islands);
        integer(settings::kMigrationInterval, &LearnSettings::migrationInterval);
        return list;
    }();
    return fields;
}

}  // namespace calligraphy
