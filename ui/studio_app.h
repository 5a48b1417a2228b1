#pragma once

namespace calligraphy::ui {

/// Creates the QApplication, installs translations, shows the main window and runs the event
/// loop; returns the exit status.
int runStudio(int argc, char** argv);

}  // namespace calligraphy::ui
