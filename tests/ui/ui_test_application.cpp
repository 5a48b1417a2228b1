// SPDX-License-Identifier: Apache-2.0
#include "ui_test_application.h"

#include <QApplication>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>

namespace calligraphy::ui::test {

QApplication& uiTestApplication() {
    // Made before the application and so destroyed after it: the settings outlive every
    // widget that might write them on its way out.
    static QTemporaryDir settingsFolder;
    static int argc = 1;
    static char name[] = "calligraphy-ui-test";
    static char* argv[] = {name, nullptr};
    static QApplication& application = []() -> QApplication& {
        qputenv("QT_QPA_PLATFORM", "offscreen");
        qputenv("XDG_RUNTIME_DIR", settingsFolder.path().toLocal8Bit());
        QStandardPaths::setTestModeEnabled(true);
        // QSettings reads this path when the first QSettings object is made: set it first.
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsFolder.path());
        static QApplication instance(argc, argv);
        return instance;
    }();
    return application;
}

}  // namespace calligraphy::ui::test
