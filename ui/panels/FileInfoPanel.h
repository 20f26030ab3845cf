#pragma once
// The file information panel: what the open document is (file, skeleton, frames, units, warnings, edits).

#include <QTextBrowser>

namespace kinema::ui {

class Document;

class FileInfoPanel : public QTextBrowser {
    Q_OBJECT
public:
    explicit FileInfoPanel(QWidget* parent = nullptr);
    /// Shows the facts of `document` (empty text when it has no content).
    void showDocument(const Document& document);
};

}  // namespace kinema::ui
