// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QString>
#include <QStringList>

namespace calligraphy::ui {

class MainWindow;

/// Creates the QApplication, installs translations, shows the main window, opens the path the
/// command line names (pathToOpen, openPath) and runs the event loop; returns the exit status.
int runStudio(int argc, char** argv);

/// The file or folder `calligraphy-studio PATH` names among `arguments` (as
/// QApplication::arguments() gives them: the program first, Qt's own options already taken out):
/// the first argument that is not an option, `--lang NAME`'s value skipped; empty when there is
/// none. A file manager's "Open with" passes its path so (the .desktop entry's %F).
QString pathToOpen(const QStringList& arguments);

/// Opens `path` in `window` as File ▸ Open does: a studio project — its folder, or the
/// project.json in it — with Open project, any other folder with Open run folder (a `--batch
/// run` or `learn` folder; it names what such a folder lacks). Anything else (a path that does
/// not exist, a file that is not a project.json) is named in the window's error box.
void openPath(MainWindow& window, const QString& path);

}  // namespace calligraphy::ui
