// The chart's time axis in % of the gait cycle (C, Chart menu): one cycle in view, following the current
// frame from cycle to cycle; the two cursor lines of a curve set's gait stay within the cycle shown; on a
// capture the cycles are the left foot's from the gait analysis; zooming or Home go back to seconds.

#include <atomic>
#include <cmath>
#include <filesystem>

#include <QTest>
#include <gtest/gtest.h>

#include "DemoChart.h"
#include "UiTestSupport.h"
#include "support/TestData.h"
#include "ui/chart/ChartView.h"
#include "ui/document/AnalysisUpdater.h"
#include "ui/document/Document.h"
#include "ui/document/FileLoader.h"
#include "ui/document/GaitModel.h"
#include "ui/document/NormLibrary.h"
#include "ui/document/ViewState.h"

using namespace kinema;

namespace {

/// The demo chart, analysed, and its cycle in frames.
struct DemoChart : test::DemoChart {
    DemoChart() { analysisCurrent(); }
    int framesPerCycle() const { return static_cast<int>(std::lround(cycle() / dt())); }
};

}  // namespace

TEST(ChartCycleAxisTest, CShowsTheCurrentFramesCycleAndTheViewFollowsPlayback) {
    DemoChart d;
    ASSERT_GE(d.doc.frameCount(), 2 * d.framesPerCycle()) << "the demo holds at least two cycles";
    d.view.setFrame(d.framesPerCycle() / 4);
    QTest::keyClick(&d.chart, Qt::Key_C);
    ASSERT_TRUE(d.chart.showsCyclePercent()) << d.chart.lastMessage().toStdString();
    EXPECT_NEAR(d.chart.viewStart(), 0.0, 1e-9);
    EXPECT_NEAR(d.chart.viewEnd(), d.cycle(), 1e-9);
    // The axis spans the cycle: 0 % at the plot's left edge, 100 % at its right edge.
    const QRectF r = d.chart.plotRect(0);
    EXPECT_NEAR(d.chart.toPixel(0, 0.0, 0.0).x(), r.left(), 1e-6);
    EXPECT_NEAR(d.chart.toPixel(0, d.cycle(), 0.0).x(), r.right(), 1e-6);

    // A frame in the next cycle: the view is that cycle.
    d.view.setFrame(d.framesPerCycle() + d.framesPerCycle() / 2);
    EXPECT_NEAR(d.chart.viewStart(), d.cycle(), 1e-9);
    EXPECT_NEAR(d.chart.viewEnd(), 2.0 * d.cycle(), 1e-9);
    EXPECT_TRUE(d.chart.showsCyclePercent());
}

TEST(ChartCycleAxisTest, BothCursorLinesStayInTheCycleShownHalfACycleApart) {
    DemoChart d;
    ASSERT_TRUE(d.chart.setCyclePercent(true));
    ASSERT_TRUE(d.chart.showsCycleCursors());
    // The left line at 70 % of the first cycle: the right line (left + 50 %) would be at 120 %, and wraps to
    // 20 % of the cycle shown.
    d.view.setFrame(static_cast<int>(std::lround(0.7 * d.framesPerCycle())));
    const double left = d.chart.cycleCursorSeconds(core::Side::Left);
    const double right = d.chart.cycleCursorSeconds(core::Side::Right);
    for (double t : {left, right}) {
        EXPECT_GE(t, d.chart.viewStart() - 1e-9);
        EXPECT_LE(t, d.chart.viewEnd() + 1e-9);
    }
    EXPECT_NEAR(std::abs(right - left), 0.5 * d.cycle(), 1.5 * d.doc.frameTimeSeconds());
    // Each line still reads its own side's percent of its cycle: the same part of the gait for a symmetric walk.
    EXPECT_NEAR(d.chart.cycleCursorPercent(core::Side::Left), d.chart.cycleCursorPercent(core::Side::Right), 1.0);
}

TEST(ChartCycleAxisTest, ZoomingOrHomeGoBackToSecondsAndCTurnsItOffWhereItWas) {
    DemoChart d;
    d.chart.setTimeView(0.5, 2.5);
    ASSERT_TRUE(d.chart.setCyclePercent(true));
    QTest::keyClick(&d.chart, Qt::Key_C);
    EXPECT_FALSE(d.chart.showsCyclePercent());
    EXPECT_NEAR(d.chart.viewStart(), 0.5, 1e-9) << "the view in seconds it left comes back";
    EXPECT_NEAR(d.chart.viewEnd(), 2.5, 1e-9);

    ASSERT_TRUE(d.chart.setCyclePercent(true));
    QTest::keyClick(&d.chart, Qt::Key_Minus);
    EXPECT_FALSE(d.chart.showsCyclePercent()) << "zooming out shows seconds";
    ASSERT_TRUE(d.chart.setCyclePercent(true));
    QTest::keyClick(&d.chart, Qt::Key_Home);
    EXPECT_FALSE(d.chart.showsCyclePercent());
    EXPECT_NEAR(d.chart.viewEnd() - d.chart.viewStart(), (d.doc.frameCount() - 1) * d.doc.frameTimeSeconds(), 1e-9);
}

TEST(ChartCycleAxisTest, OnACaptureTheCyclesAreTheLeftFootsFromTheGaitAnalysis) {
    ui::Document doc;
    ui::AnalysisUpdater updater{&doc};
    ui::GaitModel gait{&doc};
    ui::ViewState view{&doc};
    ui::ChartView chart{&doc, &view};
    chart.setGaitModel(&gait);
    chart.resize(1200, 700);
    updater.setNormSet(ui::defaultNormSet());
    // Before a file: nothing to show in %, and it says why.
    EXPECT_FALSE(chart.setCyclePercent(true));
    EXPECT_FALSE(chart.lastMessage().isEmpty());

    std::atomic<bool> cancel{false};
    const auto file = test::sharedDataDir() / "bvh" / "cmu_cgspeed_walk_motionbuilder_names.bvh";
    ui::LoadOutcome outcome = ui::FileLoader::loadNow(QString::fromStdString(file.string()), cancel);
    ASSERT_TRUE(outcome.content) << outcome.error.toStdString();
    doc.setContent(std::move(outcome.content));
    updater.waitForIdle();
    gait.waitForIdle();
    ASSERT_TRUE(gait.analysis());
    std::vector<core::GaitCycle> left;
    for (const core::GaitCycle& c : gait.analysis()->cycles)
        if (c.side == core::Side::Left) left.push_back(c);
    ASSERT_GE(left.size(), 2u) << "the walk has left foot cycles";
    // The frame in the second left cycle: the view is exactly that cycle.
    const core::GaitCycle& second = left[1];
    view.setFrame(static_cast<int>(std::ceil(0.5 * (second.start + second.end))));
    ASSERT_TRUE(chart.setCyclePercent(true)) << chart.lastMessage().toStdString();
    EXPECT_NEAR(chart.viewStart(), second.start * doc.frameTimeSeconds(), 1e-9);
    EXPECT_NEAR(chart.viewEnd(), second.end * doc.frameTimeSeconds(), 1e-9);
    // On to the first cycle.
    view.setFrame(static_cast<int>(std::ceil(0.5 * (left[0].start + left[0].end))));
    EXPECT_NEAR(chart.viewStart(), left[0].start * doc.frameTimeSeconds(), 1e-9);
}
