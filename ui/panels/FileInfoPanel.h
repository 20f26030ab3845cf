#pragma once
// The file information panel: what the open document is (file, skeleton, frames, units, warnings, edits)
// and whether it is saved, in the same terms as the window title's `*` and the close prompt
// (Document::isModified()): the edit layer relative to the captured data, and the changes relative to the
// file as last saved.

#include <QPointer>
#include <QTextBrowser>

namespace kinema::ui {

class Document;

class FileInfoPanel : public QTextBrowser {
    Q_OBJECT
public:
    explicit FileInfoPanel(QWidget* parent = nullptr);
    /// Shows the facts of `document` (empty text when it has no content) and follows its saved state from
    /// then on (an undo, a redo, a save).
    void showDocument(const Document& document);
    /// The "Saved" row: "yes, as edited.bvh", "no: 1 edit undone since saved as edited.bvh", "no: 2 edits
    /// not saved yet"; empty when there is nothing to save (the captured data as read).
    static QString savedStateText(const Document& document);

private:
    QPointer<const Document> m_followed;
};

}  // namespace kinema::ui
