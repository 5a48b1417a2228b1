// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/setting.h"

namespace calligraphy {

/// One key of a settings struct `Owner` bound to the member that holds it, so that reading a
/// section of a file and writing it are each one loop over a list of these instead of a list of
/// every key written twice. A key is a row of core/settings_table.h (`setting`) or, for the few
/// free-text keys that are not rows (a title, a folder), just a name (`textKey`). The member is
/// reached through the one accessor that matches the row's type: `integer` for an Integer row held
/// in an int, `seed` for a seed (64 bits), `number` for a Number row, `boolean` for a Boolean row,
/// `text` for a free-text key, and the pair `choiceName` / `setChoice` for a Choice row.
template <typename Owner>
struct SettingField {
    const Setting* setting = nullptr;
    std::string_view textKey;
    int Owner::*integer = nullptr;
    std::uint64_t Owner::*seed = nullptr;
    double Owner::*number = nullptr;
    bool Owner::*boolean = nullptr;
    std::string Owner::*text = nullptr;
    std::function<std::string(const Owner&)> choiceName;
    std::function<void(Owner&, const std::string&)> setChoice;

    /// The key within its section: the row's last part ("points"), or `textKey` where a file
    /// names it otherwise (SettingFields::as) or it is a free-text key.
    std::string_view name() const { return textKey.empty() ? setting->name() : textKey; }
};

/// Builds a list of SettingField, in the file's key order.
template <typename Owner>
class SettingFields {
  public:
    SettingFields& integer(const Setting& setting, int Owner::*member) {
        return add(setting).integer = member, *this;
    }
    SettingFields& seed(const Setting& setting, std::uint64_t Owner::*member) {
        return add(setting).seed = member, *this;
    }
    SettingFields& number(const Setting& setting, double Owner::*member) {
        return add(setting).number = member, *this;
    }
    SettingFields& boolean(const Setting& setting, bool Owner::*member) {
        return add(setting).boolean = member, *this;
    }
    SettingFields& text(std::string_view key, std::string Owner::*member) {
        SettingField<Owner> field;
        field.textKey = key;
        field.text = member;
        fields_.push_back(field);
        return *this;
    }
    /// A Choice row held as an enum: `name` and `fromName` convert (fromName: InputError for a
    /// name that is not one of the row's choices).
    template <typename Enum>
    SettingFields& choice(const Setting& setting, Enum Owner::*member, const char* (*name)(Enum),
                          Enum (*fromName)(const std::string&)) {
        SettingField<Owner>& field = add(setting);
        field.choiceName = [member, name](const Owner& owner) {
            return std::string(name(owner.*member));
        };
        field.setChoice = [member, fromName](Owner& owner, const std::string& choice) {
            owner.*member = fromName(choice);
        };
        return *this;
    }
    /// The last field under another key than its row's name (a file older than the table, whose
    /// key the table cannot take: project.json's "maxEpochs" for evaluator.epochs).
    SettingFields& as(std::string_view key) {
        fields_.back().textKey = key;
        return *this;
    }
    std::vector<SettingField<Owner>> list() const { return fields_; }

  private:
    SettingField<Owner>& add(const Setting& setting) {
        SettingField<Owner> field;
        field.setting = &setting;
        fields_.push_back(field);
        return fields_.back();
    }

    std::vector<SettingField<Owner>> fields_;
};

}  // namespace calligraphy
