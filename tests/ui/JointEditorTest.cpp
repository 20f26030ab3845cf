// The joint editor as a user drives it, with real key and mouse events: a value typed beyond the norm's
// limit is clamped to it and a note beside the field says so; a label drag goes over the field's range in
// kDragRangePx pixels, Shift for a tenth of that.

#include <cmath>

#include <QCheckBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QTest>

#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "core/ClinicalAngles.h"
#include "ui/document/Document.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/ViewState.h"
#include "ui/panels/JointEditor.h"

using namespace kinema;

namespace {

/// The demo gait with the editor on its left knee (flexion in field 0), shown.
struct KneeEditor {
    ui::Document doc;
    ui::ViewState state{&doc};
    ui::JointEditor editor{&doc, &state};
    core::NormLimit limit;
    KneeEditor() {
        doc.setContent(test::demoContent());
        state.selectJoint(doc.analysis()->jointOf(core::ClinicalJoint::Knee, core::Side::Left));
        limit = doc.analysis()->norms().effectiveLimit(core::ClinicalJoint::Knee, 0);
        editor.resize(500, 300);
        editor.show();
        EXPECT_TRUE(QTest::qWaitForWindowExposed(&editor));
    }
    QDoubleSpinBox& flexion() { return *editor.field(0); }
    void type(const QString& text) {
        flexion().setFocus();
        flexion().selectAll();
        QTest::keyClicks(&flexion(), text);
        QTest::keyClick(&flexion(), Qt::Key_Return);
    }
    /// Drags field 0's label from its centre `dy` pixels down (negative: up) in `steps` moves.
    void drag(int dy, Qt::KeyboardModifiers mods = Qt::NoModifier, int steps = 5) {
        QLabel& label = *editor.fieldLabel(0);
        const QPoint start = label.rect().center();
        test::sendMouse(label, QEvent::MouseButtonPress, start, Qt::LeftButton, Qt::LeftButton, mods);
        for (int i = 1; i <= steps; ++i)
            test::sendMouse(label, QEvent::MouseMove, start + QPoint(0, dy * i / steps), Qt::NoButton, Qt::LeftButton, mods);
        test::sendMouse(label, QEvent::MouseButtonRelease, start + QPoint(0, dy), Qt::LeftButton, Qt::NoButton, mods);
    }
};

}  // namespace

// "Typing 200 where the limit is 145 silently becomes 20."
TEST(JointEditorTest, AValueTypedBeyondTheLimitIsClampedToItAndSaidSo) {
    KneeEditor k;
    ASSERT_TRUE(k.limit.maxDeg.has_value());
    const double max = *k.limit.maxDeg;
    ASSERT_LT(k.flexion().value(), max);
    ASSERT_LT(max, 200.0);
    EXPECT_TRUE(k.editor.fieldNote(0)->text().isEmpty());
    k.type(QStringLiteral("200"));
    EXPECT_DOUBLE_EQ(k.flexion().value(), max);
    EXPECT_EQ(k.editor.fieldNote(0)->text().toStdString(),
              QStringLiteral("clamped to %1°, the limit of left knee flexion").arg(QLocale().toString(max, 'f', 0)).toStdString());
    EXPECT_TRUE(k.editor.fieldNote(0)->isVisible());
    EXPECT_TRUE(k.doc.isModified());  // the clamped value is the edit
    // The analysis of the edit arrives (the fields are rebuilt): the note stays.
    k.doc.setAnalysis(k.doc.analysis());
    QCoreApplication::processEvents();  // new children of a shown widget show on the next event round
    EXPECT_TRUE(k.editor.fieldNote(0)->text().startsWith(QStringLiteral("clamped to "))) << k.editor.fieldNote(0)->text().toStdString();
    EXPECT_TRUE(k.editor.fieldNote(0)->isVisible());

    // A value within the range: taken as typed, the note goes.
    k.type(QLocale().toString(max - 20.0, 'f', 1));
    EXPECT_NEAR(k.flexion().value(), max - 20.0, 1e-9);
    EXPECT_TRUE(k.editor.fieldNote(0)->text().isEmpty());
    // Below the lower limit.
    ASSERT_TRUE(k.limit.minDeg.has_value());
    k.type(QLocale().toString(*k.limit.minDeg - 50.0, 'f', 0));
    EXPECT_DOUBLE_EQ(k.flexion().value(), *k.limit.minDeg);
    EXPECT_TRUE(k.editor.fieldNote(0)->text().startsWith(QStringLiteral("clamped to "))) << k.editor.fieldNote(0)->text().toStdString();
    // Another frame: the note is of the value typed, not of this one.
    k.state.setFrame(k.state.frame() + 10);
    EXPECT_TRUE(k.editor.fieldNote(0)->text().isEmpty());
    // Beyond the norm allowed: 170 is taken (200 would be too, and read back as -160, the same pose).
    k.editor.beyondToggle()->setChecked(true);
    k.type(QStringLiteral("170"));
    EXPECT_NEAR(k.flexion().value(), 170.0, 0.051);
    EXPECT_TRUE(k.editor.fieldNote(0)->text().isEmpty());
}

// "Dragging a label is slow (30 px for one degree)": the range over kDragRangePx, Shift a tenth.
TEST(JointEditorTest, ALabelDragGoesOverTheRangeInAFewHundredPixelsAndShiftIsFine) {
    KneeEditor k;
    const double span = *k.limit.maxDeg - *k.limit.minDeg;
    const double perPixel = span / ui::JointEditor::kDragRangePx;
    const int px = 40;
    // Start mid-range so that neither drag reaches a limit.
    k.type(QLocale().toString(std::round((*k.limit.minDeg + span / 2.0) * 10.0) / 10.0, 'f', 1));
    const double start = k.flexion().value();
    k.drag(-px);  // up: more
    EXPECT_NEAR(k.flexion().value(), start + px * perPixel, 0.051);
    const double afterCoarse = k.flexion().value();
    k.drag(px, Qt::ShiftModifier);  // down, fine
    EXPECT_NEAR(k.flexion().value(), afterCoarse - px * perPixel * ui::JointEditor::kFineDragFactor, 0.051);
    EXPECT_TRUE(k.editor.fieldNote(0)->text().isEmpty());
    // A drag far beyond the range stops at the limit and says so.
    k.drag(-static_cast<int>(ui::JointEditor::kDragRangePx) * 2);
    EXPECT_DOUBLE_EQ(k.flexion().value(), *k.limit.maxDeg);
    EXPECT_FALSE(k.editor.fieldNote(0)->text().isEmpty());
}
