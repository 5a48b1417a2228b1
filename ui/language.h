#pragma once

#include <QLocale>
#include <QStringList>

class QCoreApplication;

namespace calligraphy::ui {

/// The language the studio speaks: `--lang NAME` or `--lang=NAME` among `arguments` (as
/// QCoreApplication::arguments() gives them), else the CALLIGRAPHY_LANG environment
/// variable, else the system locale. NAME is a locale name such as zh_CN or en.
QLocale chooseUiLocale(const QStringList& arguments);

/// Installs in `application` the studio's translation for `locale` (embedded as
/// :/translations/calligraphy_studio_<locale>.qm) and Qt's own, where they exist, and makes
/// `locale` the default for number formatting. English needs no translation. Returns whether
/// a studio translation was installed.
bool installTranslations(QCoreApplication& application, const QLocale& locale);

}  // namespace calligraphy::ui
