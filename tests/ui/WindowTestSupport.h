#pragma once
// What the window tests (Gl*) share: the main window shown on a real walking capture, and an edit made as
// the user makes it (the joint editor's first field).

#include <QDoubleSpinBox>
#include <QTest>

#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "support/TestData.h"
#include "ui/app/MainWindow.h"
#include "ui/document/Document.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/ViewState.h"
#include "ui/panels/JointEditor.h"

namespace kinema::test {

/// Shows `w` at 1280x860 and opens the first real walking capture in it; false (with a failure) when it did
/// not open and analyse.
inline bool showRealWalk(ui::MainWindow& w) {
    w.resize(1280, 860);
    w.show();
    if (!QTest::qWaitForWindowExposed(&w)) return false;
    w.openFile(QString::fromStdString(realWalkingFiles().front().string()));
    EXPECT_TRUE(waitUntil([&] { return !w.isBusy(); }, 60000));
    EXPECT_TRUE(w.document().analysis());
    return !w.isBusy() && w.document().analysis();
}

/// The left knee's flexion lowered by `degrees` in the joint editor (one undo step).
inline void lowerLeftKnee(ui::MainWindow& w, double degrees) {
    w.viewState().selectJoint(w.document().analysis()->jointOf(core::ClinicalJoint::Knee, core::Side::Left));
    w.jointEditor().field(0)->setValue(w.jointEditor().field(0)->value() - degrees);
}

}  // namespace kinema::test
