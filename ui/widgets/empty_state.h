// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QLabel>

namespace calligraphy::ui {

/// What a panel says while it has nothing to show yet: one framed, word-wrapped line telling
/// the user what to do next (open a run folder, train the evaluators, start a run), in place of
/// empty charts and grey boxes. Its object name is "emptyState" (tests and screenshots find it).
class EmptyState : public QLabel {
  public:
    explicit EmptyState(const QString& text, QWidget* parent = nullptr);

    /// Shown while `empty`, hidden otherwise.
    void showWhile(bool empty) { setVisible(empty); }
};

}  // namespace calligraphy::ui
