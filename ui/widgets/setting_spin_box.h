#pragma once

#include <QString>

#include "core/setting.h"

class QDoubleSpinBox;
class QSpinBox;

namespace calligraphy::ui {

/// A spin box for an Integer setting of core/settings_table.h: the table's range (clamped to what
/// a QSpinBox holds) and default, and a (translated) tool tip.
QSpinBox* settingSpinBox(const Setting& setting, const QString& toolTip);

/// The same for a Number setting; an excluded minimum becomes the smallest step above it.
QDoubleSpinBox* settingDoubleSpinBox(const Setting& setting, const QString& toolTip);

}  // namespace calligraphy::ui
