// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QLocale>
#include <QStringList>

class QCoreApplication;

namespace calligraphy::ui {

/// The language the studio speaks: `--lang NAME` or `--lang=NAME` among `arguments` (as
/// QCoreApplication::arguments() gives them), else the CALLIGRAPHY_LANG environment
/// variable, else the language chosen in View ▸ Language (savedLanguage), else the system
/// locale. NAME is a locale name such as zh_CN or en.
QLocale chooseUiLocale(const QStringList& arguments);

/// The language chosen in the studio's menu (QSettings key "language"; empty: the system's).
QString savedLanguage();
/// Remembers `name` (e.g. "zh_CN", "en"; empty: follow the system) for the next start.
void saveLanguage(const QString& name);

/// Installs in `application` the studio's translation for `locale` (embedded as
/// :/translations/calligraphy_studio_<locale>.qm) and Qt's own, where they exist, and makes
/// `locale` the default for number formatting. English needs no translation. Returns whether
/// a studio translation was installed.
bool installTranslations(QCoreApplication& application, const QLocale& locale);

}  // namespace calligraphy::ui
