// SPDX-License-Identifier: Apache-2.0
// The studio's language: how it is chosen (--lang, CALLIGRAPHY_LANG, the system), that the
// embedded zh_CN translation loads and reaches the widgets, and that the .ts file has a
// finished translation for every string.

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QFile>
#include <QMenuBar>
#include <QXmlStreamReader>

#include "evaluator/evaluator_panel.h"
#include "evolution/evolution_panel.h"
#include "language.h"
#include "main_window.h"
#include "strokes/dataset_file.h"
#include "ui_test_application.h"

namespace calligraphy::ui {
namespace {

QStringList args(std::initializer_list<const char*> list) {
    QStringList result{QStringLiteral("calligraphy-studio")};
    for (const char* item : list) {
        result << QString::fromUtf8(item);
    }
    return result;
}

TEST(LanguageTest, CommandLineBeatsEnvironmentBeatsSystem) {
    qunsetenv("CALLIGRAPHY_LANG");
    EXPECT_EQ(chooseUiLocale(args({})), QLocale::system());
    EXPECT_EQ(chooseUiLocale(args({"--lang", "zh_CN"})).name(), QStringLiteral("zh_CN"));
    EXPECT_EQ(chooseUiLocale(args({"--lang=zh_CN"})).name(), QStringLiteral("zh_CN"));

    qputenv("CALLIGRAPHY_LANG", "zh_CN");
    EXPECT_EQ(chooseUiLocale(args({})).name(), QStringLiteral("zh_CN"));
    EXPECT_EQ(chooseUiLocale(args({"--lang", "en_GB"})).name(), QStringLiteral("en_GB"));
    qunsetenv("CALLIGRAPHY_LANG");
}

TEST(LanguageTest, TheMenusChoiceHoldsFromTheNextStartUnlessOverridden) {
    test::uiTestApplication();  // throwaway settings
    qunsetenv("CALLIGRAPHY_LANG");
    saveLanguage(QStringLiteral("zh_CN"));
    EXPECT_EQ(chooseUiLocale(args({})).name(), QStringLiteral("zh_CN"));
    EXPECT_EQ(chooseUiLocale(args({"--lang", "en_GB"})).name(), QStringLiteral("en_GB"));
    saveLanguage(QString());
    EXPECT_EQ(chooseUiLocale(args({})), QLocale::system());
}

TEST(LanguageTest, EmbeddedChineseTranslationReachesTheWindow) {
    QApplication& application = test::uiTestApplication();
    ASSERT_TRUE(installTranslations(application, QLocale(QStringLiteral("zh_CN"))));
    MainWindow window(defaultDataset());
    QStringList menus;
    for (const QAction* action : window.menuBar()->actions()) {
        menus << action->text();
    }
    EXPECT_EQ(menus, (QStringList{QStringLiteral("文件(&F)"), QStringLiteral("评估器(&E)"),
                                  QStringLiteral("学习(&L)"), QStringLiteral("视图(&V)"),
                                  QStringLiteral("帮助(&H)")}));
    // The work panels speak Chinese too.
    EXPECT_EQ(window.evolutionPanel()->startAction()->text(), QStringLiteral("开始学习(&S)"));
    EXPECT_EQ(window.evaluatorPanel()->trainAction()->text(), QStringLiteral("训练评估器(&T)"));
    EXPECT_EQ(window.windowTitle(), QStringLiteral("书法工作室"));
    EXPECT_EQ(QCoreApplication::translate("Split", "Test"), QStringLiteral("测试集"));
    EXPECT_EQ(QCoreApplication::translate("StrokeClass", "horizontal, fold and hook"),
              QStringLiteral("先横后折竖，末端向左钩"));
}

TEST(LanguageTest, EveryStringOfTheChineseTsIsTranslated) {
    QFile file(QStringLiteral(CALLIGRAPHY_SOURCE_DIR "/translations/calligraphy_studio_zh_CN.ts"));
    ASSERT_TRUE(file.open(QIODevice::ReadOnly)) << file.fileName().toStdString();
    QXmlStreamReader xml(&file);
    int messages = 0;
    QString source;
    while (!xml.atEnd()) {
        if (xml.readNext() != QXmlStreamReader::StartElement) {
            continue;
        }
        if (xml.name() == QLatin1String("source")) {
            source = xml.readElementText();
            ++messages;
        } else if (xml.name() == QLatin1String("translation")) {
            const QString type = xml.attributes().value(QLatin1String("type")).toString();
            EXPECT_TRUE(type.isEmpty()) << type.toStdString() << ": " << source.toStdString();
            EXPECT_FALSE(xml.readElementText().isEmpty()) << source.toStdString();
        }
    }
    EXPECT_FALSE(xml.hasError()) << xml.errorString().toStdString();
    EXPECT_GT(messages, 190);
}

}  // namespace
}  // namespace calligraphy::ui
