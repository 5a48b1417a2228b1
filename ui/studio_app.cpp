#include "studio_app.h"

#include <QApplication>
#include <QMainWindow>

namespace calligraphy::ui {

int runStudio(int argc, char** argv) {
    QApplication application(argc, argv);
    QMainWindow window;
    window.setWindowTitle(QObject::tr("Calligraphy Studio"));
    window.show();
    return application.exec();
}

}  // namespace calligraphy::ui
