#pragma once
// Undo command for one editing gesture: sets channel overrides at one frame (the numeric joint editor).

#include <optional>
#include <vector>

#include <QUndoCommand>

#include "ui/Document.h"

namespace kinema::ui {

/// Sets overrides of some columns at one frame; undo restores the previous overrides (or none).
/// Consecutive commands on the same frame and columns with the same gesture id merge into one.
class SetChannelValuesCommand : public QUndoCommand {
public:
    /// `gestureId` groups wheel steps / drags of one field: pass the same id while the gesture lasts.
    SetChannelValuesCommand(Document* document, int frame, std::vector<ChannelValue> values, const QString& text,
                            int gestureId = 0);

    void redo() override;
    void undo() override;
    int id() const override { return kId; }
    bool mergeWith(const QUndoCommand* other) override;

    static constexpr int kId = 0x4b53;  ///< "KS"

private:
    Document* m_document;
    int m_frame;
    std::vector<ChannelValue> m_values;
    std::vector<std::optional<double>> m_previous;  ///< previous override of each column
    int m_gestureId;
};

}  // namespace kinema::ui
