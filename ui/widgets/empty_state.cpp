// SPDX-License-Identifier: Apache-2.0
#include "widgets/empty_state.h"

namespace calligraphy::ui {

EmptyState::EmptyState(const QString& text, QWidget* parent) : QLabel(text, parent) {
    setObjectName(QStringLiteral("emptyState"));
    setWordWrap(true);
    setFrameShape(QFrame::StyledPanel);
    setMargin(8);
    setTextFormat(Qt::PlainText);
}

}  // namespace calligraphy::ui
