#include "widgets/setting_spin_box.h"

#include <QDoubleSpinBox>
#include <QSpinBox>

#include <algorithm>
#include <limits>

namespace calligraphy::ui {

namespace {

int clampToInt(std::int64_t value) {
    return static_cast<int>(std::clamp<std::int64_t>(value, std::numeric_limits<int>::min(),
                                                     std::numeric_limits<int>::max()));
}

}  // namespace

QSpinBox* settingSpinBox(const Setting& setting, const QString& toolTip) {
    auto* spinBox = new QSpinBox;
    spinBox->setRange(clampToInt(setting.integerMinimum), clampToInt(setting.integerMaximum));
    spinBox->setValue(clampToInt(setting.integerDefault));
    spinBox->setToolTip(toolTip);
    return spinBox;
}

QDoubleSpinBox* settingDoubleSpinBox(const Setting& setting, const QString& toolTip) {
    constexpr int kDecimals = 2;
    constexpr double kStep = 0.01;  // 10^-kDecimals
    auto* spinBox = new QDoubleSpinBox;
    spinBox->setDecimals(kDecimals);
    spinBox->setRange(setting.numberMinimum + (setting.minimumExcluded ? kStep : 0.0),
                      setting.numberMaximum);
    spinBox->setSingleStep(0.05);
    spinBox->setValue(setting.numberDefault);
    spinBox->setToolTip(toolTip);
    return spinBox;
}

}  // namespace calligraphy::ui
