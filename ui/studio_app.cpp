#include "studio_app.h"

#include <QApplication>
#include <QMessageBox>
#include <exception>

#include "language.h"
#include "main_window.h"
#include "strokes/dataset_file.h"
#include "studio_identity.h"

namespace calligraphy::ui {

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
    return QApplication::exec();
}

}  // namespace calligraphy::ui
