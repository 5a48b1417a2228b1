// SPDX-License-Identifier: Apache-2.0
#include "studio_app.h"

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QMessageBox>
#include <exception>

#include "language.h"
#include "main_window.h"
#include "strokes/dataset_file.h"
#include "studio_identity.h"

namespace calligraphy::ui {

QString pathToOpen(const QStringList& arguments) {
    for (int i = 1; i < arguments.size(); ++i) {
        const QString& argument = arguments[i];
        if (argument == QStringLiteral("--lang")) {
            ++i;  // its value (language.h)
        } else if (!argument.startsWith(QLatin1Char('-'))) {
            return argument;
        }
    }
    return {};
}

void openPath(MainWindow& window, const QString& path) {
    const QFileInfo info(path);
    const QString what = QApplication::translate("StudioApp", "Opening %1").arg(path);
    if (!info.exists()) {
        window.showWorkError(
            what, QApplication::translate("StudioApp", "There is no such file or folder."));
    } else if (info.isDir()) {
        const QString folder = info.absoluteFilePath();
        if (QFileInfo(QDir(folder).filePath(QStringLiteral("project.json"))).isFile()) {
            window.openProject(folder);
        } else {
            window.openRunFolder(folder);
        }
    } else if (info.fileName() == QStringLiteral("project.json")) {
        window.openProject(info.absolutePath());
    } else {
        window.showWorkError(what,
                             QApplication::translate(
                                 "StudioApp",
                                 "The studio opens a project folder (or the project.json in it), "
                                 "a --batch run folder or a --batch learn folder."));
    }
}

int runStudio(int argc, char** argv) {
    // High-DPI: layouts in device-independent pixels, crisp icons; the 3D view renders at the
    // device pixel ratio (arm/arm_view.cpp). Must precede the application object.
    QApplication::setAttribute(Qt::AA_EnableHighDpiScaling);
    QApplication::setAttribute(Qt::AA_UseHighDpiPixmaps);
    QApplication application(argc, argv);
    QApplication::setOrganizationName(organizationName());
    QApplication::setApplicationName(applicationName());
    QGuiApplication::setDesktopFileName(desktopFileName());
    installTranslations(application, chooseUiLocale(QApplication::arguments()));

    const StrokeDataset* dataset = nullptr;
    try {
        dataset = &defaultDataset();
    } catch (const std::exception& error) {
        // InputError (a corrupt or missing embedded dataset) or anything else decoding threw:
        // the studio is useless without its data, so say why and stop.
        QMessageBox::critical(
            nullptr, QApplication::translate("StudioApp", "Calligraphy Studio"),
            QApplication::translate("StudioApp", "The stroke dataset could not be loaded:\n%1")
                .arg(QString::fromStdString(error.what())));
        return 1;
    }

    MainWindow window(*dataset);
    window.show();
    // `calligraphy-studio PATH`, and a file manager's "Open with".
    const QString path = pathToOpen(QApplication::arguments());
    if (!path.isEmpty()) {
        openPath(window, path);
    }
    return QApplication::exec();
}

}  // namespace calligraphy::ui
