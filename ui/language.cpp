// SPDX-License-Identifier: Apache-2.0
#include "language.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QSettings>
#include <QTranslator>

#include "studio_identity.h"

// Q_INIT_RESOURCE must name the resource from the global namespace. The translations live in
// a static library, whose resource initialiser the linker would otherwise drop as unused.
static void initTranslationResources() {
    Q_INIT_RESOURCE(calligraphy_translations);
}

namespace calligraphy::ui {

namespace {

const QString kLangOption = QStringLiteral("--lang");

QString requestedLanguage(const QStringList& arguments) {
    for (int i = 1; i < arguments.size(); ++i) {
        const QString& argument = arguments[i];
        if (argument == kLangOption && i + 1 < arguments.size()) {
            return arguments[i + 1];
        }
        if (argument.startsWith(kLangOption + QLatin1Char('='))) {
            return argument.mid(kLangOption.size() + 1);
        }
    }
    return qEnvironmentVariable("CALLIGRAPHY_LANG");
}

}  // namespace

QLocale chooseUiLocale(const QStringList& arguments) {
    QString requested = requestedLanguage(arguments);
    if (requested.isEmpty()) {
        requested = savedLanguage();
    }
    return requested.isEmpty() ? QLocale::system() : QLocale(requested);
}

QString savedLanguage() {
    const QSettings settings(organizationName(), applicationName());
    return settings.value(QStringLiteral("language")).toString();
}

void saveLanguage(const QString& name) {
    QSettings settings(organizationName(), applicationName());
    settings.setValue(QStringLiteral("language"), name);
}

bool installTranslations(QCoreApplication& application, const QLocale& locale) {
    initTranslationResources();
    QLocale::setDefault(locale);
    // Qt's own strings (standard buttons, the About Qt box), when the system ships them.
    auto* qtTranslator = new QTranslator(&application);
    if (qtTranslator->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                           QLibraryInfo::location(QLibraryInfo::TranslationsPath))) {
        application.installTranslator(qtTranslator);
    } else {
        delete qtTranslator;
    }
    auto* studioTranslator = new QTranslator(&application);
    if (studioTranslator->load(locale, QStringLiteral("calligraphy_studio"), QStringLiteral("_"),
                               QStringLiteral(":/translations"))) {
        application.installTranslator(studioTranslator);
        return true;
    }
    delete studioTranslator;
    return false;
}

}  // namespace calligraphy::ui
