// One frame numbering for people: the worst frame of a capture reads the same in `kinema analyze`'s text
// table, in the program's copied deviation table and in the timeline's frame field after a click on the
// cell (1-based: the first frame is frame 1). The json keeps its 0-based index, one less (docs/file-formats.md).

#include <atomic>
#include <map>
#include <sstream>
#include <tuple>

#include <QSortFilterProxyModel>
#include <QSpinBox>
#include <QTableView>
#include <QTest>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "UiTestSupport.h"
#include "support/CliRun.h"
#include "support/TestData.h"
#include "ui/document/AnalysisUpdater.h"
#include "ui/document/Document.h"
#include "ui/document/FileLoader.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/NormLibrary.h"
#include "ui/document/ViewState.h"
#include "ui/panels/DeviationPanel.h"
#include "ui/panels/DeviationTableModel.h"
#include "ui/panels/TimelineWidget.h"

using namespace kinema;

namespace {

using Key = std::tuple<std::string, std::string, std::string>;  // joint, side, dof

/// The `frame` column of `kinema analyze FILE`'s text table, by joint, side, DOF (rows with a worst frame).
std::map<Key, int> analyzeTextFrames(const std::string& file) {
    const test::CliRun run = test::runKinema({"analyze", file});
    EXPECT_EQ(run.code, 0) << run.err;
    std::map<Key, int> frames;
    std::istringstream in(run.out);
    std::string line;
    bool table = false;
    while (std::getline(in, line)) {
        std::istringstream cells(line);
        std::vector<std::string> c;
        for (std::string w; cells >> w;) c.push_back(w);
        if (c.size() > 10 && c[0] == "joint" && c[10] == "frame") {
            table = true;
            continue;
        }
        if (!table) continue;
        if (c.size() < 14) break;  // the end of the table
        if (c[10] != "-") frames[{c[0], c[1], c[2]}] = std::stoi(c[10]);
    }
    return frames;
}

}  // namespace

TEST(FrameNumberingTest, TheWorstFrameReadsTheSameInKinemaAnalyzeTheCopiedTableAndTheTimeline) {
    const std::string file = test::realWalkingFiles().front().string();
    const std::map<Key, int> cli = analyzeTextFrames(file);
    ASSERT_FALSE(cli.empty()) << "no DOF beyond its norm in " << file;
    const test::CliRun json = test::runKinema({"analyze", file, "--format", "json"});
    const auto rows = nlohmann::json::parse(json.out)["rows"];

    ui::Document doc;
    ui::AnalysisUpdater updater{&doc};
    ui::ViewState state{&doc};
    ui::DeviationPanel panel(&state);
    ui::TimelineWidget timeline(&state);
    updater.setNormSet(ui::defaultNormSet());
    std::atomic<bool> cancel{false};
    ui::LoadOutcome outcome = ui::FileLoader::loadNow(QString::fromStdString(file), cancel);
    ASSERT_TRUE(outcome.content);
    doc.setContent(std::move(outcome.content));
    updater.waitForIdle();
    ASSERT_TRUE(doc.analysis());
    panel.setAnalysis(doc.analysis());

    // The copied table (tab-separated; worst_frame is column 9).
    std::map<Key, int> copied;
    const QStringList lines = panel.model().toText().split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    ASSERT_EQ(lines.front().split(QLatin1Char('\t')).at(8), QStringLiteral("worst_frame"));
    for (int i = 1; i < lines.size(); ++i) {
        const QStringList c = lines[i].split(QLatin1Char('\t'));
        copied[{c[0].toStdString(), c[1].toStdString(), c[2].toStdString()}] = c[8].toInt();
    }
    for (const auto& [key, frame] : cli) {
        const std::string what = std::get<0>(key) + " " + std::get<1>(key) + " " + std::get<2>(key);
        ASSERT_EQ(copied.count(key), 1u) << what;
        EXPECT_EQ(copied[key], frame) << what;
        for (const auto& r : rows)
            if (r["joint"] == std::get<0>(key) && r["side"] == std::get<1>(key) && r["dof"] == std::get<2>(key)) {
                EXPECT_EQ(r["worst_frame"].get<int>(), frame - 1) << what << ": the json's 0-based index";
            }
    }

    // A click on a cell: the timeline shows the cell's worst frame, by the same number.
    panel.resize(1000, 500);
    panel.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
    QTableView& view = panel.view();
    int checked = 0;
    for (int row = 0; row < view.model()->rowCount() && checked < 3; ++row) {
        const QModelIndex proxy = view.model()->index(row, ui::DeviationTableModel::kFirstDofColumn);
        auto* sorted = qobject_cast<QSortFilterProxyModel*>(view.model());
        const QModelIndex source = sorted ? sorted->mapToSource(proxy) : proxy;
        const core::DeviationRow* d = panel.model().deviationAt(source);
        if (!d || d->worstExceedanceDeg <= 0) continue;
        const Key key{std::string(core::toString(d->dof.joint)), std::string(core::toString(d->dof.side)),
                      std::string(core::dofName(d->dof.joint, d->dof.slot))};
        if (!cli.count(key)) continue;
        view.scrollTo(proxy);
        QTest::mouseClick(view.viewport(), Qt::LeftButton, {}, view.visualRect(proxy).center());
        EXPECT_EQ(timeline.frameField().value(), cli.at(key)) << std::get<0>(key) << " " << std::get<2>(key);
        ++checked;
    }
    EXPECT_GT(checked, 0);
}
