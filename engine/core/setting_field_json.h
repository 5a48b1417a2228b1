// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <vector>

#include "core/json_section_reader.h"
#include "core/setting_fields.h"

/// Reading and writing a SettingField (core/setting_fields.h) in a JSON section: what makes each
/// of a file's sections one loop over its fields.
namespace calligraphy {

/// Reads one field from `section` into `owner`, with the row's range and the member's current
/// value as the default for an absent key.
template <typename Owner>
void readSettingField(JsonSectionReader& section, const SettingField<Owner>& field, Owner& owner) {
    const std::string_view name = field.name();
    if (field.integer != nullptr) {
        owner.*field.integer =
            static_cast<int>(section.integer(name, owner.*field.integer, *field.setting));
    } else if (field.seed != nullptr) {
        owner.*field.seed = section.seed(name, owner.*field.seed, *field.setting);
    } else if (field.number != nullptr) {
        owner.*field.number = section.number(name, owner.*field.number, *field.setting);
    } else if (field.boolean != nullptr) {
        owner.*field.boolean = section.boolean(name, owner.*field.boolean);
    } else if (field.text != nullptr) {
        owner.*field.text = section.string(name, owner.*field.text);
    } else {
        field.setChoice(owner,
                        section.choice(name, field.choiceName(owner), field.setting->choiceList()));
    }
}

/// How a file writes a seed: as a JSON integer, or as its decimal text.
enum class SeedForm { Number, Text };

/// Writes one field of `owner` into the JSON object `object` (nlohmann::json or ordered_json).
template <typename Json, typename Owner>
void writeSettingField(Json& object, const SettingField<Owner>& field, const Owner& owner,
                       SeedForm seedForm) {
    Json& value = object[std::string(field.name())];
    if (field.integer != nullptr) {
        value = owner.*field.integer;
    } else if (field.seed != nullptr) {
        if (seedForm == SeedForm::Text) {
            value = std::to_string(owner.*field.seed);
        } else {
            value = owner.*field.seed;
        }
    } else if (field.number != nullptr) {
        value = owner.*field.number;
    } else if (field.boolean != nullptr) {
        value = owner.*field.boolean;
    } else if (field.text != nullptr) {
        value = owner.*field.text;
    } else {
        value = field.choiceName(owner);
    }
}

/// Every field of `fields`, in order, then the section's unknown keys refused.
template <typename Owner>
void readSettingFields(JsonSectionReader section, const std::vector<SettingField<Owner>>& fields,
                       Owner& owner) {
    for (const SettingField<Owner>& field : fields) {
        readSettingField(section, field, owner);
    }
    section.rejectUnknownKeys();
}

/// The JSON object of every field of `fields`, in order.
template <typename Json, typename Owner>
Json settingFieldsJson(const std::vector<SettingField<Owner>>& fields, const Owner& owner,
                       SeedForm seedForm) {
    Json object = Json::object();
    for (const SettingField<Owner>& field : fields) {
        writeSettingField(object, field, owner, seedForm);
    }
    return object;
}

}  // namespace calligraphy
