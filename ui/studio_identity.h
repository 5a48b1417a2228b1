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

}  // namespace calligraphy::ui
