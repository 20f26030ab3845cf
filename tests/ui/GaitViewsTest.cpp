// The gait views of the program (ui/document/GaitModel, ui/gait): the Gait panel holds `kinema gait`'s
// numbers, the cycle view's cursors and clicks follow the frame, events edited on the strip are one undo
// step each and are saved beside the capture (never in it), the feet's contact, and the gait norm judging
// the crouch demo's knees in the deviation table.

#include <atomic>
#include <QElapsedTimer>
#include <filesystem>

#include <gtest/gtest.h>
#include <QLabel>
#include <QMouseEvent>
#include <QTableWidget>
#include <QTest>
#include <nlohmann/json.hpp>

#include "UiTestSupport.h"
#include "io/GaitEventsFile.h"
#include "support/CliRun.h"
#include "support/TestData.h"
#include "ui/document/AnalysisUpdater.h"
#include "ui/document/Document.h"
#include "ui/document/FileLoader.h"
#include "ui/document/GaitModel.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/NormLibrary.h"
#include "ui/document/ViewState.h"
#include "ui/chart/ChartView.h"
#include "ui/gait/CycleView.h"
#include "ui/gait/GaitEventStrip.h"
#include "ui/gait/GaitPanel.h"

using namespace kinema;
using core::GaitEventKind;
using core::Side;

namespace {

/// A document analysed as the program does it, with its gait model and views.
struct Program {
    ui::Document doc;
    ui::AnalysisUpdater updater{&doc};
    ui::GaitModel gait{&doc};
    ui::ViewState view{&doc};
    ui::GaitPanel panel{&gait};
    ui::CycleView cycles{&gait, &view};
    ui::GaitEventStrip strip{&gait, &view};
    Program() {
        updater.setNormSet(ui::defaultNormSet());
        cycles.resize(900, 640);
        strip.resize(1000, strip.sizeHint().height());
    }
    bool open(const QString& source) {
        std::atomic<bool> cancel{false};
        ui::LoadOutcome outcome = ui::FileLoader::loadNow(source, cancel);
        EXPECT_TRUE(outcome.content) << outcome.error.toStdString();
        if (!outcome.content) return false;
        doc.setContent(std::move(outcome.content));
        updater.waitForIdle();
        gait.waitForIdle();
        return gait.analysis() != nullptr;
    }
};

/// A copy of a walking capture in a scratch folder (its events file is written beside it).
QString walkCopy(const std::string& test) {
    const auto dir = test::scratchDir(test);
    const auto to = dir / "walk.bvh";
    std::filesystem::copy_file(test::sharedDataDir() / "bvh" / "xia_style_neutral_01_000.bvh", to,
                               std::filesystem::copy_options::overwrite_existing);
    return QString::fromStdString(to.string());
}

const core::GaitParameter* parameter(const core::GaitAnalysis& a, const std::string& id) { return a.parameter(id); }

}  // namespace

TEST(GaitViewsTest, ThePanelHoldsTheCommandLinesNumbers) {
    Program p;
    const QString file = walkCopy("GaitViewsCli");
    ASSERT_TRUE(p.open(file));
    const auto a = p.gait.analysis();
    ASSERT_TRUE(a->hasCycles());
    const test::CliRun run = test::runKinema({"gait", file.toStdString(), "--format", "json"});
    ASSERT_EQ(run.code, 0) << run.err;
    const nlohmann::json cli = nlohmann::json::parse(run.out);
    ASSERT_EQ(cli["cycles"].size(), a->cycles.size());
    for (const auto& row : cli["parameters"]) {
        const core::GaitParameter* q = parameter(*a, row["id"].get<std::string>());
        ASSERT_NE(q, nullptr) << row["id"];
        if (row["both"].is_number()) {
            EXPECT_NEAR(row["both"].get<double>(), q->both, 1e-9) << row["id"];
        }
    }
    EXPECT_NEAR(cli["scores"]["gps"].get<double>(), a->scores.overallGps, 1e-9);
    // The panel shows them: the cadence row, rounded as shown.
    QTableWidget* table = p.panel.parameterTable();
    bool found = false;
    for (int r = 0; r < table->rowCount(); ++r)
        if (table->item(r, 0)->text() == QStringLiteral("Cadence")) {
            found = true;
            EXPECT_EQ(table->item(r, 4)->text(), QString::number(parameter(*a, "cadence")->both, 'f', 1));
        }
    EXPECT_TRUE(found);
    EXPECT_TRUE(p.panel.summaryLabel()->text().contains(QStringLiteral("walking")));
}

TEST(GaitViewsTest, TheDemoUsesItsEventsByConstructionAndTheCursorsFollowTheFrame) {
    Program p;
    ASSERT_TRUE(p.open(QStringLiteral("demo:normal")));
    const auto a = p.gait.analysis();
    ASSERT_TRUE(a->hasCycles());
    EXPECT_TRUE(p.gait.eventsSource().contains(QStringLiteral("construction")));
    const core::GaitCycle& first = a->cycles.front();
    EXPECT_NEAR(first.footOffPercent(), 60.0, 1e-9);
    // A quarter into the first cycle the cursor of its side reads 25 %.
    p.view.setFrame(static_cast<int>(std::lround(first.start + 0.25 * (first.end - first.start))));
    const auto cursor = p.cycles.cursorPercent(first.side);
    ASSERT_TRUE(cursor);
    EXPECT_NEAR(*cursor, 25.0, 100.0 / (first.end - first.start));
    // The foot is on the floor in stance, not in swing.
    EXPECT_EQ(p.gait.footInContact(first.side, first.start + 0.3 * (first.end - first.start)), std::optional<bool>(true));
    EXPECT_EQ(p.gait.footInContact(first.side, first.start + 0.8 * (first.end - first.start)), std::optional<bool>(false));
    // A click at 50 % of the knee's plot moves the frame to half-way through the current cycle.
    const QRectF plot = p.cycles.plotRect(core::GaitVariable::KneeFlexion);
    ASSERT_FALSE(plot.isEmpty());
    QTest::mouseClick(&p.cycles, Qt::LeftButton, {}, QPointF(plot.left() + 0.5 * plot.width(), plot.center().y()).toPoint());
    const core::GaitCycle* now = a->cycleAt(Side::Left, p.view.frame());
    ASSERT_NE(now, nullptr);
    EXPECT_NEAR(now->percentOf(p.view.frame()), 50.0, 2.0 * 100.0 / (now->end - now->start));
}

TEST(GaitViewsTest, MovingAnEventIsOneUndoStepSavedBesideTheCapture) {
    Program p;
    const QString file = walkCopy("GaitViewsEdit");
    const auto bvhSize = std::filesystem::file_size(file.toStdString());
    ASSERT_TRUE(p.open(file));
    ASSERT_FALSE(p.gait.userEvents());
    const std::vector<core::GaitEvent> detected = p.gait.events();
    ASSERT_FALSE(detected.empty());
    const auto sidecar = io::gaitEventsPathFor(file.toStdString());
    ASSERT_FALSE(std::filesystem::exists(sidecar));
    // Drag the first event's handle 6 frames later with the mouse.
    const core::GaitEvent e = detected.front();
    const QPoint from(static_cast<int>(std::lround(p.strip.xOfFrame(e.frame))), static_cast<int>(p.strip.rowCentre(e.side)));
    const QPoint to(static_cast<int>(std::lround(p.strip.xOfFrame(e.frame + 6.0))), from.y());
    ASSERT_EQ(p.strip.eventAt(from), std::optional<std::size_t>(0));
    QTest::mousePress(&p.strip, Qt::LeftButton, {}, from);
    QMouseEvent move(QEvent::MouseMove, to, Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&p.strip, &move);
    QTest::mouseRelease(&p.strip, Qt::LeftButton, {}, to);
    EXPECT_EQ(p.doc.undoStack()->count(), 1);
    EXPECT_TRUE(p.gait.userEvents());
    ASSERT_TRUE(std::filesystem::exists(sidecar));
    const io::GaitEventsFile saved = io::readGaitEventsFile(sidecar);
    bool moved = false;
    for (const core::GaitEvent& s : saved.events)
        moved = moved || (s.side == e.side && s.kind == e.kind && s.manual && std::abs(s.frame - e.frame - 6.0) < 1.0);
    EXPECT_TRUE(moved);
    EXPECT_EQ(std::filesystem::file_size(file.toStdString()), bvhSize);  // the capture is never written
    p.gait.waitForIdle();
    // Undo: the detected events again, the file gone.
    p.doc.undoStack()->undo();
    p.gait.waitForIdle();
    EXPECT_FALSE(p.gait.userEvents());
    EXPECT_FALSE(std::filesystem::exists(sidecar));
    ASSERT_EQ(p.gait.events().size(), detected.size());
    EXPECT_DOUBLE_EQ(p.gait.events().front().frame, detected.front().frame);
    // Add and delete, each one step; the file is read back when the capture opens again.
    p.strip.addGaitEvent(Side::Left, GaitEventKind::FootStrike, 20.0);
    EXPECT_EQ(p.gait.events().size(), detected.size() + 1);
    p.strip.deleteGaitEvent(0);
    EXPECT_EQ(p.gait.events().size(), detected.size());
    EXPECT_EQ(p.doc.undoStack()->count(), 2);
    Program again;
    ASSERT_TRUE(again.open(file));
    EXPECT_TRUE(again.gait.userEvents());
    EXPECT_TRUE(again.gait.eventsSource().contains(QStringLiteral("events.json")));
    EXPECT_EQ(again.gait.events().size(), p.gait.events().size());
}

TEST(GaitViewsTest, AnEventDraggedInTheChartMovesAsOneUndoStep) {
    Program p;
    const QString file = walkCopy("GaitViewsChart");
    ASSERT_TRUE(p.open(file));
    ui::ChartView chart(&p.doc, &p.view);
    chart.setGaitModel(&p.gait);
    chart.resize(1200, 600);
    ASSERT_FALSE(p.gait.events().empty());
    const std::size_t index = p.gait.events().size() / 2;
    const core::GaitEvent e = p.gait.events()[index];
    const QPointF handle = chart.gaitEventHandle(index);
    ASSERT_EQ(chart.gaitEventAt(handle), std::optional<std::size_t>(index));
    // 10 frames later on the chart's time axis.
    const double x10 = chart.toPixel(0, (e.frame + 10.0) * p.doc.frameTimeSeconds(), 0.0).x();
    const QPoint from = handle.toPoint(), to(static_cast<int>(std::lround(x10)), from.y());
    QTest::mousePress(&chart, Qt::LeftButton, {}, from);
    QMouseEvent move(QEvent::MouseMove, to, Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&chart, &move);
    QTest::mouseRelease(&chart, Qt::LeftButton, {}, to);
    ASSERT_EQ(p.doc.undoStack()->count(), 1);
    bool moved = false;
    for (const core::GaitEvent& m : p.gait.events())
        moved = moved || (m.side == e.side && m.kind == e.kind && m.manual && std::abs(m.frame - e.frame - 10.0) <= 1.0);
    EXPECT_TRUE(moved);
    EXPECT_TRUE(std::filesystem::exists(io::gaitEventsPathFor(file.toStdString())));
    p.doc.undoStack()->undo();
    EXPECT_DOUBLE_EQ(p.gait.events()[index].frame, e.frame);
}

TEST(GaitViewsTest, TheGaitNormJudgesTheCrouchDemosKneesInTheTable) {
    Program p;
    std::shared_ptr<const core::NormSet> gaitNorm;
    for (const auto& n : ui::normLibrary())
        if (n->judgesAgainstGaitBand()) gaitNorm = n;
    ASSERT_TRUE(gaitNorm) << "the gait norm is listed beside the ranges of motion";
    p.updater.setNormSet(gaitNorm);
    ASSERT_TRUE(p.open(QStringLiteral("demo:crouch")));
    const auto analysis = p.doc.analysis();
    ASSERT_TRUE(analysis);
    ASSERT_TRUE(analysis->clinical().judgedBand);
    bool kneeOutside = false;
    for (const auto& row : analysis->report().rows)
        kneeOutside = kneeOutside || (row.dof.joint == core::ClinicalJoint::Knee && row.dof.slot == 0 &&
                                      row.severity == core::Severity::Outside);
    EXPECT_TRUE(kneeOutside);
    // The 3D colours: in the middle of a stance, the crouched knee is outside the band.
    const core::GaitCycle& c = analysis->clinical().gaitCycles.front();
    const int knee = analysis->jointOf(core::ClinicalJoint::Knee, c.side);
    ASSERT_GE(knee, 0);
    const auto states = analysis->jointStates(static_cast<int>(std::lround(c.start + 0.3 * (c.end - c.start))));
    EXPECT_EQ(states[static_cast<std::size_t>(knee)], ui::RangeState::Outside);
}

// While edits come in (the steps of a drag), the gait waits for them to pause: no gait job competes with
// the steps or makes the next one wait for it; once they pause, the gait follows the edited motion.
TEST(GaitViewsTest, TheGaitIsAnalysedAgainOnceEditsPause) {
    Program p;
    ASSERT_TRUE(p.open(walkCopy("GaitViewsEditPause")));
    // A pause longer than any step takes here, also under the sanitizers (one step: about 10 ms, 300 ms there).
    constexpr int kPauseMs = 3000;
    p.gait.setEditPause(kPauseMs);
    const auto before = p.gait.analysis();
    const core::DofId knee{core::ClinicalJoint::Knee, Side::Left, 0};
    const int first = p.doc.frameCount() / 3;
    int last = 0;
    for (int step = 1; step <= 12; ++step) {
        // A drag step every 15 ms or more: the knee over 40 frames bent a little more each time.
        QElapsedTimer sinceEdit;
        sinceEdit.start();
        const std::vector<double> values(40, 20.0 + step);
        p.doc.applyEdits(p.doc.dofCurveEdit(knee, first, values));
        last = step;
        p.updater.waitForIdle();
        while (sinceEdit.elapsed() < 15) QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        if (sinceEdit.elapsed() >= kPauseMs) break;  // a paused machine: the gait may rightly run now
        EXPECT_EQ(p.gait.analysis(), before) << "step " << step << ": the gait was analysed during the edits";
        EXPECT_TRUE(p.gait.isBusy());
    }
    p.gait.waitForIdle();
    ASSERT_NE(p.gait.analysis(), before);
    EXPECT_FALSE(p.gait.isBusy());
    // The knee of the edited frames as the gait's variables read it now: the last step's.
    EXPECT_NEAR(p.gait.analysis()->variables.value(static_cast<std::size_t>(first + 20), core::GaitVariable::KneeFlexion,
                                                   Side::Left),
                20.0 + last, 1e-6);
}
