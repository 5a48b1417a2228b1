// SPDX-License-Identifier: Apache-2.0
#include "widgets/setting_spin_box.h"

#include <QApplication>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QSpinBox>
#include <QStyle>
#include <QStyleOptionSpinBox>

#include <algorithm>
#include <limits>

namespace calligraphy::ui {

namespace {

int clampToInt(std::int64_t value) {
    return static_cast<int>(std::clamp<std::int64_t>(value, std::numeric_limits<int>::min(),
                                                     std::numeric_limits<int>::max()));
}

std::uint64_t nonNegative(std::int64_t value) {
    return static_cast<std::uint64_t>(std::max<std::int64_t>(value, 0));
}

// The number `text` spells in decimal digits alone (no sign, no spaces, no group separators),
// or false when it spells none or one beyond 64 bits.
bool parseDigits(const QString& text, std::uint64_t& value) {
    if (text.isEmpty()) {
        return false;
    }
    for (const QChar c : text) {
        if (c < QLatin1Char('0') || c > QLatin1Char('9')) {
            return false;
        }
    }
    bool ok = false;
    value = text.toULongLong(&ok, 10);
    return ok;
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

SeedSpinBox::SeedSpinBox(const Setting& setting, const QString& toolTip, QWidget* parent)
    : QAbstractSpinBox(parent),
      minimum_(nonNegative(setting.integerMinimum)),
      maximum_(std::max(minimum_, nonNegative(setting.integerMaximum))),
      value_(std::clamp(nonNegative(setting.integerDefault), minimum_, maximum_)) {
    setToolTip(toolTip);
    lineEdit()->setText(QString::number(value_));
    connect(lineEdit(), &QLineEdit::textEdited, this, &SeedSpinBox::takeTypedText);
    // Whatever was typed, the box shows the value it holds once editing ends.
    connect(this, &QAbstractSpinBox::editingFinished, this, [this] {
        if (lineEdit()->text() != QString::number(value_)) {
            lineEdit()->setText(QString::number(value_));
        }
    });
}

void SeedSpinBox::setValue(std::uint64_t value) {
    value = std::clamp(value, minimum_, maximum_);
    const QString text = QString::number(value);
    if (lineEdit()->text() != text) {
        lineEdit()->setText(text);
    }
    if (value != value_) {
        value_ = value;
        emit valueChanged(static_cast<qulonglong>(value_));
    }
}

void SeedSpinBox::stepBy(int steps) {
    const auto magnitude = static_cast<std::uint64_t>(steps < 0 ? -std::int64_t{steps} : steps);
    if (steps >= 0) {
        setValue(maximum_ - value_ < magnitude ? maximum_ : value_ + magnitude);
    } else {
        setValue(value_ - minimum_ < magnitude ? minimum_ : value_ - magnitude);
    }
    selectAll();
}

QValidator::State SeedSpinBox::validate(QString& input, int& /*position*/) const {
    if (input.isEmpty()) {
        return QValidator::Intermediate;
    }
    std::uint64_t value = 0;
    if (!parseDigits(input, value) || value > maximum_) {
        return QValidator::Invalid;
    }
    return value < minimum_ ? QValidator::Intermediate : QValidator::Acceptable;
}

void SeedSpinBox::fixup(QString& input) const {
    std::uint64_t value = 0;
    input =
        QString::number(parseDigits(input, value) ? std::clamp(value, minimum_, maximum_) : value_);
}

QSize SeedSpinBox::sizeHint() const {
    // As QSpinBox measures itself: the widest value's text in the style's spin box frame.
    ensurePolished();
    const QString widest = QString::number(maximum_) + QLatin1Char(' ');
    const QSize text(fontMetrics().horizontalAdvance(widest) + 2, lineEdit()->sizeHint().height());
    QStyleOptionSpinBox option;
    initStyleOption(&option);
    return style()
        ->sizeFromContents(QStyle::CT_SpinBox, &option, text, this)
        .expandedTo(QApplication::globalStrut());
}

QSize SeedSpinBox::minimumSizeHint() const {
    return sizeHint();
}

QAbstractSpinBox::StepEnabled SeedSpinBox::stepEnabled() const {
    StepEnabled enabled = StepNone;
    if (value_ > minimum_) {
        enabled |= StepDownEnabled;
    }
    if (value_ < maximum_) {
        enabled |= StepUpEnabled;
    }
    return enabled;
}

void SeedSpinBox::takeTypedText(const QString& text) {
    std::uint64_t value = 0;
    if (parseDigits(text, value) && value >= minimum_ && value <= maximum_ && value != value_) {
        value_ = value;
        emit valueChanged(static_cast<qulonglong>(value_));
    }
}

}  // namespace calligraphy::ui
