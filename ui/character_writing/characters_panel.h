// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QWidget>
#include <optional>

#include "session/session_results.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QTableWidget;

namespace calligraphy::ui {

class StudioSession;

/// Whole characters (docs/characters.md): type any of the dataset's characters, see each one's
/// strokes listed with their types and order, the character the arm wrote beside the font's glyph
/// with its IoU, and watch the arm write it in the 3D view. The models are this session's learnt
/// runs or a run folder's; "refine" bends each placed stroke towards the glyph first.
class CharactersPanel : public QWidget {
    Q_OBJECT

  public:
    explicit CharactersPanel(StudioSession& session, QWidget* parent = nullptr);

    QLineEdit* textEdit() const { return text_; }
    QComboBox* styleBox() const { return style_; }
    QCheckBox* refineBox() const { return refine_; }
    QPushButton* writeButton() const { return write_; }
    QPushButton* watchButton() const { return watch_; }
    QPushButton* teachButton() const { return teach_; }
    QListWidget* characterList() const { return characters_; }
    QTableWidget* strokeTable() const { return strokes_; }
    QLabel* imageLabel() const { return image_; }
    QLabel* figuresLabel() const { return figures_; }
    QLabel* statusLabel() const { return status_; }
    /// Models from this run folder (what `learn` or `run` wrote) instead of the session's runs;
    /// empty: the session's runs again.
    void setModelsFolder(const QString& folder);
    const QString& modelsFolder() const { return modelsFolder_; }
    /// Writes the text as typed (what the Write button does).
    void writeText();
    /// The last text written, if any.
    const std::optional<WrittenText>& written() const { return written_; }

  signals:
    /// "Watch": the arm's whole movement for the character shown, for the 3D arm panel.
    void watchRequested(const calligraphy::WritingSetup& setup,
                        const calligraphy::WritingMotion& motion, const QString& label);
    /// "Teach": character `index` of written() stroke by stroke in teaching mode.
    void teachRequested(int index);

  private:
    void chooseModelsFolder();
    void showWritten(const WrittenText& text);
    void showCharacter(int index);

    StudioSession& session_;
    QLineEdit* text_ = nullptr;
    QComboBox* style_ = nullptr;
    QCheckBox* refine_ = nullptr;
    QComboBox* source_ = nullptr;
    QPushButton* write_ = nullptr;
    QPushButton* watch_ = nullptr;
    QPushButton* teach_ = nullptr;
    QLabel* status_ = nullptr;
    QListWidget* characters_ = nullptr;
    QTableWidget* strokes_ = nullptr;
    QLabel* image_ = nullptr;
    QLabel* figures_ = nullptr;
    QString modelsFolder_;
    std::optional<WrittenText> written_;
    bool writing_ = false;
};

}  // namespace calligraphy::ui
