// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QString>

namespace calligraphy::ui {

/// The names QSettings files the studio's preferences under (and QStandardPaths its data).
inline QString organizationName() {
    return QStringLiteral("CalligraphyStudio");
}
inline QString applicationName() {
    return QStringLiteral("Calligraphy Studio");
}
/// The freedesktop application id: the installed .desktop file's and the icon's name
/// (resources/desktop/), so that a desktop matches the running window with its menu entry.
inline QString desktopFileName() {
    return QStringLiteral("io.github.calligraphystudio.CalligraphyStudio");
}

}  // namespace calligraphy::ui
