#pragma once
// Undo command for a curve over a span: one DOF of one joint-side given a value at each frame of [first,
// last] (what the chart's Bézier editing makes), solved to the rotation channels of the joint that carries
// it, the joint-side's other two DOFs kept. The frames are updated as one range.

#include <vector>

#include "core/ClinicalAngles.h"
#include "ui/document/EditCommand.h"
#include "ui/document/UndoCommandIds.h"

namespace kinema::ui {

class Document;

class SetDofCurveCommand : public EditCommand {
public:
    /// `valuesDeg[i]` is the DOF's clinical angle at frame first + i. Steps with the same nonzero
    /// `gestureId` on the same DOF over frames that overlap or touch merge into one undo step. Throws
    /// kinema::Error as Document::dofCurveEdit (no analysis, frames outside the motion, not solvable).
    SetDofCurveCommand(Document* document, core::DofId dof, int first, const std::vector<double>& valuesDeg,
                       const QString& text, int gestureId = 0);

    int id() const override { return kUndoSetDofCurve; }
    bool mergeWith(const QUndoCommand* other) override;
    core::DofId dof() const { return m_dof; }

private:
    core::DofId m_dof;
};

}  // namespace kinema::ui
