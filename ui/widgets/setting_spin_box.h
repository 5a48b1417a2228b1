// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QAbstractSpinBox>
#include <QString>
#include <cstdint>

#include "core/setting.h"

class QDoubleSpinBox;
class QSpinBox;

namespace calligraphy::ui {

/// A spin box for an Integer setting of core/settings_table.h: the table's range (clamped to what
/// a QSpinBox holds) and default, and a (translated) tool tip.
QSpinBox* settingSpinBox(const Setting& setting, const QString& toolTip);

/// The same for a Number setting; an excluded minimum becomes the smallest step above it.
QDoubleSpinBox* settingDoubleSpinBox(const Setting& setting, const QString& toolTip);

/// A spin box for a seed: a whole number in an Integer setting's range (core/settings_table.h's
/// seeds reach 2^62), which a QSpinBox, holding an int, cannot show. Arrows and Page Up/Down
/// step it, saturating at the ends; typed text is taken as it is typed while it is a number in
/// the range, and anything else is refused.
class SeedSpinBox : public QAbstractSpinBox {
    Q_OBJECT

  public:
    /// The setting's range (its minimum at least 0) and default, and a (translated) tool tip.
    SeedSpinBox(const Setting& setting, const QString& toolTip, QWidget* parent = nullptr);

    std::uint64_t value() const { return value_; }
    std::uint64_t minimum() const { return minimum_; }
    std::uint64_t maximum() const { return maximum_; }
    /// Clamped to the range; emits valueChanged when the value changes.
    void setValue(std::uint64_t value);

    void stepBy(int steps) override;
    QValidator::State validate(QString& input, int& position) const override;
    void fixup(QString& input) const override;
    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

  signals:
    void valueChanged(qulonglong value);

  protected:
    StepEnabled stepEnabled() const override;

  private:
    void takeTypedText(const QString& text);

    std::uint64_t minimum_ = 0;
    std::uint64_t maximum_ = 0;
    std::uint64_t value_ = 0;
};

}  // namespace calligraphy::ui
