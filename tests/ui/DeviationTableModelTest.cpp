// The deviation table's text (cells and Copy) for a real capture: one row per joint-side, and values that
// round to zero read "0.0", not "-0.0" (CMU 131_01's knee minimum is -0.04 degrees).

#include <atomic>

#include <QRegularExpression>
#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "support/TestData.h"
#include "ui/panels/DeviationTableModel.h"
#include "ui/document/FileLoader.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/NormLibrary.h"

using namespace kinema;

namespace {

TEST(DeviationTableModelTest, ARealCapturesTableHasItsJointsAndNoNegativeZero) {
    std::atomic<bool> cancel{false};
    const auto path = test::sharedDataDir() / "bvh" / "cmu_cgspeed_131_01_startwalkstop.bvh";
    const ui::LoadOutcome outcome = ui::FileLoader::loadNow(QString::fromStdString(path.string()), cancel);
    ASSERT_TRUE(outcome.content) << outcome.error.toStdString();
    const ui::DocumentContent& c = *outcome.content;
    ui::DeviationTableModel model;
    const ui::AnalysisResult result = ui::MotionAnalysis::create(c.bvh.skeleton, *c.effective, *c.poses, ui::defaultNormSet());
    ASSERT_TRUE(result.analysis) << result.error;
    model.setAnalysis(result.analysis);
    EXPECT_EQ(model.rowCount(), 10);  // hip, knee, ankle, shoulder, elbow on both sides
    EXPECT_GE(model.rowOf(core::ClinicalJoint::Knee, core::Side::Left), 0);
    const QString text = model.toText();
    const QRegularExpression negativeZero(QStringLiteral("-0\\.0(?!\\d)"));
    EXPECT_FALSE(negativeZero.match(text).hasMatch()) << text.toStdString();
    for (int r = 0; r < model.rowCount(); ++r)
        for (int c2 = ui::DeviationTableModel::kFirstDofColumn; c2 < model.columnCount(); ++c2) {
            const QString cell = model.data(model.index(r, c2), Qt::DisplayRole).toString();
            EXPECT_FALSE(negativeZero.match(cell).hasMatch()) << cell.toStdString();
        }
}

}  // namespace
