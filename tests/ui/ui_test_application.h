// SPDX-License-Identifier: Apache-2.0
#pragma once

class QApplication;

namespace calligraphy::ui::test {

/// The QApplication every ui test runs in, made on first use: the offscreen platform (no
/// display needed), and QSettings / QStandardPaths pointed at a throwaway folder so that a
/// test never reads or overwrites the user's saved layout. Call it before making a widget.
QApplication& uiTestApplication();

}  // namespace calligraphy::ui::test
