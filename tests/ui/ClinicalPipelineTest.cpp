// The program and the command line run the one clinical analysis (core/ClinicalAnalysis.h): the deviation
// table holds `kinema analyze --format json`'s numbers on every real capture and every demo gait; the
// Analysis menu's choices (a frame as zero, a joint mapping) reach the analysis; the caption says what the
// numbers rest on.

#include <atomic>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <tuple>

#include <gtest/gtest.h>
#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QMessageBox>
#include <QTimer>
#include <nlohmann/json.hpp>

#include "UiTestSupport.h"
#include "core/ClinicalAnalysis.h"
#include "io/DemoGaits.h"
#include "support/CliRun.h"
#include "support/TestData.h"
#include "ui/app/AnalysisReactions.h"
#include "ui/document/AnalysisUpdater.h"
#include "ui/panels/DeviationPanel.h"
#include "ui/panels/DeviationTableModel.h"
#include "ui/document/Document.h"
#include "ui/document/FileLoader.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/NormLibrary.h"

using namespace kinema;
using Json = nlohmann::json;

namespace {

/// A document analysed as the program does it: loaded by the FileLoader, analysed by the AnalysisUpdater
/// against the default norm set, shown in a DeviationPanel.
struct Program {
    ui::Document doc;
    ui::AnalysisUpdater updater{&doc};
    ui::DeviationPanel panel;
    Program() {
        updater.setNormSet(ui::defaultNormSet());
        QObject::connect(&doc, &ui::Document::analysisChanged, &panel,
                         [this] { panel.setAnalysis(doc.analysis(), doc.analysisError()); });
    }
    bool open(const QString& source) {
        std::atomic<bool> cancel{false};
        ui::LoadOutcome outcome = ui::FileLoader::loadNow(source, cancel);
        EXPECT_TRUE(outcome.content) << outcome.error.toStdString();
        if (!outcome.content) return false;
        doc.setContent(std::move(outcome.content));
        updater.waitForIdle();
        return doc.analysis() != nullptr;
    }
    /// The analysis the table shows.
    std::shared_ptr<const ui::MotionAnalysis> shown() { return panel.model().analysis(); }
};

using Key = std::tuple<std::string, std::string, std::string>;  // joint, side, dof

void expectNear(const Json& v, double expected, const std::string& what) {
    ASSERT_TRUE(v.is_number()) << what;
    EXPECT_NEAR(v.get<double>(), expected, 1e-9) << what;
}

/// The table model's numbers against `kinema analyze FILE --format json`.
void expectSameAsCommandLine(Program& program, const std::string& file) {
    const test::CliRun run = test::runKinema({"analyze", file, "--format", "json"});
    ASSERT_EQ(run.code, 0) << run.err;
    const Json cli = Json::parse(run.out);
    const auto analysis = program.shown();
    ASSERT_TRUE(analysis);
    ASSERT_EQ(analysis->norms().id, core::kDefaultNormSetId);
    EXPECT_EQ(cli["norms"]["id"].get<std::string>(), analysis->norms().id);
    const core::DeviationReport& report = analysis->report();
    EXPECT_EQ(cli["frames"]["first"].get<std::size_t>(), report.firstFrame);
    EXPECT_EQ(cli["frames"]["last"].get<std::size_t>(), report.lastFrame - 1);
    EXPECT_EQ(cli["frames"]["leading_reference_frames"].get<std::size_t>(),
              analysis->clinical().leadingReferenceFrames);
    EXPECT_EQ(cli["zero"].get<std::string>(), analysis->neutralText());
    EXPECT_EQ(cli["messages"].get<std::vector<std::string>>(), analysis->notes());
    EXPECT_EQ(cli["checks"].get<std::vector<std::string>>(), analysis->calibration().checks);

    std::map<Key, Json> rows;
    for (const Json& r : cli["rows"])
        rows[{r["joint"].get<std::string>(), r["side"].get<std::string>(), r["dof"].get<std::string>()}] = r;
    const ui::DeviationTableModel& model = program.panel.model();
    std::size_t cells = 0;
    for (int row = 0; row < model.rowCount(); ++row)
        for (int col = ui::DeviationTableModel::kFirstDofColumn; col < model.columnCount(); ++col) {
            const core::DeviationRow* d = model.deviationAt(model.index(row, col));
            if (!d) continue;
            ++cells;
            const Key key{std::string(core::toString(d->dof.joint)), std::string(core::toString(d->dof.side)),
                          std::string(core::dofName(d->dof.joint, d->dof.slot))};
            const std::string what = std::get<0>(key) + " " + std::get<1>(key) + " " + std::get<2>(key);
            const auto it = rows.find(key);
            ASSERT_NE(it, rows.end()) << what << " is in the table, not in kinema analyze";
            const Json& r = it->second;
            expectNear(r["min"], d->minDeg, what + " min");
            expectNear(r["max"], d->maxDeg, what + " max");
            expectNear(r["range"], d->rangeDeg, what + " range");
            expectNear(r["worst_exceedance_deg"], d->worstExceedanceDeg, what + " worst exceedance");
            expectNear(r["frames_outside_pct"], d->framesOutsidePct, what + " frames outside %");
            EXPECT_EQ(r["frames_outside"].get<std::size_t>(), d->framesOutside) << what;
            EXPECT_EQ(r["severity"].get<std::string>(), std::string(core::toString(d->severity))) << what;
            if (d->worstExceedanceDeg > 0) {
                EXPECT_EQ(r["worst_frame"].get<std::size_t>(), d->worstFrame) << what;
            }
        }
    EXPECT_EQ(cells, rows.size()) << "every row of kinema analyze is a cell of the table";
    EXPECT_GT(cells, 0u);
}

}  // namespace

TEST(ClinicalPipelineTest, TheDefaultNormSetIsTheCommandLinesAndZhaoSaysItsFlaws) {
    ASSERT_TRUE(ui::defaultNormSet());
    EXPECT_EQ(ui::defaultNormSet()->id, core::kDefaultNormSetId);
    ui::DeviationPanel panel;
    const int zhao = panel.normChooser().findData(QStringLiteral("zhao2012"));
    ASSERT_GE(zhao, 0);  // one click away
    const QString tip = panel.normChooser().itemData(zhao, Qt::ToolTipRole).toString();
    EXPECT_TRUE(tip.contains(QStringLiteral("hip flexion (145°"))) << tip.toStdString();
    EXPECT_TRUE(tip.contains(QStringLiteral("external rotation (30°"))) << tip.toStdString();
}

TEST(ClinicalPipelineTest, TheTableHoldsTheCommandLinesNumbersOnEveryRealCapture) {
    const auto files = test::realBvhFiles();
    ASSERT_GE(files.size(), 10u);  // ../shared/data/SOURCES.md
    for (const auto& path : files) {
        SCOPED_TRACE(path.filename().string());
        Program program;
        ASSERT_TRUE(program.open(QString::fromStdString(path.string())))
            << program.doc.analysisError().toStdString();
        expectSameAsCommandLine(program, path.string());
    }
}

TEST(ClinicalPipelineTest, TheTableHoldsTheCommandLinesNumbersOnEveryDemoGait) {
    const auto demos = io::demoGaits();
    EXPECT_EQ(demos.size(), 5u);
    const auto dir = test::scratchDir("ui-pipeline-demos");
    for (const auto& demo : demos) {
        SCOPED_TRACE(demo.name);
        // The command line reads the demo baked to a file (exact: the writer round-trips every double); the
        // program opens it as File ▸ Open demo gait does, baked in memory.
        const std::string file = (dir / (demo.name + ".bvh")).string();
        const test::CliRun baked = test::runKinema({"demo", demo.name, "-o", file});
        ASSERT_EQ(baked.code, 0) << baked.err;
        Program program;
        ASSERT_TRUE(program.open(QStringLiteral("demo:") + QString::fromStdString(demo.name)));
        EXPECT_TRUE(core::isKinemaSkeleton(program.doc.skeleton()));
        expectSameAsCommandLine(program, file);
    }
}

TEST(ClinicalPipelineTest, TheMotionbuilderCaptureReadsAsOnTheCommandLine) {
    // The issue's case: the program's table read left knee flexion min 0.0 / range 73.5 (the T-pose frame
    // analysed), kinema analyze 8.6 / 64.9.
    Program program;
    ASSERT_TRUE(program.open(QString::fromStdString(
        (test::sharedDataDir() / "bvh" / "cmu_cgspeed_walk_motionbuilder_names.bvh").string())));
    const auto a = program.shown();
    ASSERT_TRUE(a);
    EXPECT_EQ(a->report().firstFrame, 1u);
    bool found = false;
    for (const auto& r : a->report().rows)
        if (r.dof.joint == core::ClinicalJoint::Knee && r.dof.side == core::Side::Left && r.dof.slot == 0) {
            found = true;
            EXPECT_NEAR(r.minDeg, 8.6, 0.05);
            EXPECT_NEAR(r.rangeDeg, 64.9, 0.05);
        }
    EXPECT_TRUE(found);
}

TEST(ClinicalPipelineTest, UseCurrentFrameAsZeroReadsZeroThereOnEveryJointButTheShoulder) {
    for (const QString& source :
         {QString::fromStdString(
              (test::sharedDataDir() / "bvh" / "cmu_cgspeed_walk_motionbuilder_names.bvh").string()),
          QStringLiteral("demo:normal")}) {
        SCOPED_TRACE(source.toStdString());
        Program program;
        ASSERT_TRUE(program.open(source));
        const int frame = 40;
        ui::useFrameAsZeroReaction(program.doc, frame);
        EXPECT_TRUE(program.updater.isBusy());  // a full analysis with the new choice
        program.updater.waitForIdle();
        const auto a = program.shown();
        ASSERT_TRUE(a);
        ASSERT_EQ(a->choices().referenceFrame, std::optional<std::size_t>(frame));
        EXPECT_EQ(a->calibration().neutral.kind, core::Neutral::Kind::ReferenceFrame);
        int checked = 0;
        for (int c = 0; c < core::kAngleColumnCount; ++c) {
            const core::DofId dof = core::dofOfColumn(c);
            if (dof.joint == core::ClinicalJoint::Shoulder || !a->angles().available(dof.joint, dof.side))
                continue;
            EXPECT_NEAR(a->angles().value(frame, c), 0.0, 1e-6) << core::columnName(dof);
            ++checked;
        }
        EXPECT_GE(checked, 24);  // hip, knee, ankle, elbow x 3 DOFs x 2 sides
        const QString caption = program.panel.caption().text();
        EXPECT_TRUE(caption.contains(QStringLiteral("frame 41 of the timeline"))) << caption.toStdString();
        EXPECT_TRUE(caption.contains(QStringLiteral("frame 40")))
            << caption.toStdString();  // the neutral's words

        ui::neutralFromMotionReaction(program.doc);
        program.updater.waitForIdle();
        ASSERT_TRUE(program.shown());
        EXPECT_FALSE(program.shown()->choices().referenceFrame);
        EXPECT_NE(program.shown()->calibration().neutral.kind, core::Neutral::Kind::ReferenceFrame);
        EXPECT_FALSE(program.panel.caption().text().contains(QStringLiteral("of the timeline")));
    }
}

TEST(ClinicalPipelineTest, AJointMappingChangesTheRolesAndABadOneChangesNothing) {
    Program program;
    ASSERT_TRUE(program.open(QString::fromStdString(
        (test::sharedDataDir() / "bvh" / "cmu_cgspeed_walk_motionbuilder_names.bvh").string())));
    const auto before = program.doc.analysis();
    const core::JointRoleMap& roles = before->clinical().roles.roles;
    const int leftElbow = roles.joint(core::Role::Elbow, core::Side::Left);
    const int leftWrist = roles.joint(core::Role::Wrist, core::Side::Left);
    ASSERT_GE(leftElbow, 0);
    ASSERT_GE(leftWrist, 0);
    const std::string elbowName = program.doc.skeleton().joint(leftElbow).name;
    const std::string wristName = program.doc.skeleton().joint(leftWrist).name;
    const auto dir = test::scratchDir("ui-pipeline-mapping");

    // Bad files: the reader's message, and nothing changes.
    const auto badJoint = dir / "bad-joint.json";
    std::ofstream(badJoint) << R"({"roles": {"left_knee": "NoSuchJoint"}})";
    const auto badRole = dir / "bad-role.json";
    std::ofstream(badRole) << R"({"roles": {"left_kne": "LeftLeg"}})";
    const auto badJson = dir / "bad-json.json";
    std::ofstream(badJson) << R"({"roles": {"left_knee": )";
    for (const auto& [file, expected] :
         {std::pair{badJoint, "no joint 'NoSuchJoint'"}, std::pair{badRole, "unknown role"},
          std::pair{badJson, "bad-json.json:1:"}, std::pair{dir / "missing.json", "missing.json"}}) {
        SCOPED_TRACE(file.filename().string());
        const QString error = ui::chooseJointMapping(program.doc, QString::fromStdString(file.string()));
        EXPECT_TRUE(error.contains(QString::fromLatin1(expected))) << error.toStdString();
        EXPECT_FALSE(program.doc.analysisChoices().hasMapping());
        EXPECT_FALSE(program.updater.isBusy());
        program.updater.waitForIdle();
        EXPECT_EQ(program.doc.analysis(), before);  // the same analysis object: not even recomputed
    }
    // The reaction shows that message in a dialog.
    QString dialogText;
    QTimer::singleShot(0, [&] {
        if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
            dialogText = box->text();
            box->done(QMessageBox::Ok);
        }
    });
    ui::loadJointMappingFileReaction(nullptr, program.doc, QString::fromStdString(badJoint.string()));
    EXPECT_TRUE(dialogText.contains(QStringLiteral("no joint 'NoSuchJoint'"))) << dialogText.toStdString();
    EXPECT_EQ(program.doc.analysis(), before);

    // A good one: the left elbow and wrist swapped.
    const auto swap = dir / "swap.json";
    std::ofstream(swap) << R"({"roles": {"left_elbow": ")" << wristName << R"(", "left_wrist": ")"
                        << elbowName << R"("}})";
    EXPECT_EQ(ui::chooseJointMapping(program.doc, QString::fromStdString(swap.string())), QString());
    program.updater.waitForIdle();
    const auto after = program.shown();
    ASSERT_TRUE(after);
    ASSERT_NE(after, before);
    EXPECT_EQ(after->clinical().roles.roles.joint(core::Role::Elbow, core::Side::Left), leftWrist);
    EXPECT_EQ(after->clinical().roles.roles.joint(core::Role::Wrist, core::Side::Left), leftElbow);
    EXPECT_EQ(after->choices().mappingPath, swap.string());
    EXPECT_TRUE(program.panel.caption().text().contains(QStringLiteral("joint mapping swap.json")));
    // The same as the command line with --mapping.
    const test::CliRun run = test::runKinema(
        {"analyze", (test::sharedDataDir() / "bvh" / "cmu_cgspeed_walk_motionbuilder_names.bvh").string(),
         "--format", "json", "--mapping", swap.string()});
    ASSERT_EQ(run.code, 0) << run.err;
    const Json cli = Json::parse(run.out);
    std::size_t compared = 0;
    for (const Json& r : cli["rows"])
        for (const auto& d : after->report().rows)
            if (r["joint"] == std::string(core::toString(d.dof.joint)) &&
                r["side"] == std::string(core::toString(d.dof.side)) &&
                r["dof"] == std::string(core::dofName(d.dof.joint, d.dof.slot))) {
                EXPECT_NEAR(r["min"].get<double>(), d.minDeg, 1e-9);
                EXPECT_NEAR(r["max"].get<double>(), d.maxDeg, 1e-9);
                ++compared;
            }
    EXPECT_EQ(compared, cli["rows"].size());

    ui::clearJointMappingReaction(program.doc);
    program.updater.waitForIdle();
    ASSERT_TRUE(program.shown());
    EXPECT_EQ(program.shown()->clinical().roles.roles.joint(core::Role::Elbow, core::Side::Left), leftElbow);
}

TEST(ClinicalPipelineTest, TheCaptionSaysTheNeutralAndTheNotes) {
    Program program;
    ASSERT_TRUE(program.open(QString::fromStdString(
        (test::sharedDataDir() / "bvh" / "neuron_xyz_milad_125fps_blankline.bvh").string())));
    const auto a = program.shown();
    ASSERT_TRUE(a);
    const QString caption = program.panel.caption().text();
    const QString tip = program.panel.caption().toolTip();
    const auto escaped = [](const std::string& s) { return QString::fromStdString(s).toHtmlEscaped(); };
    EXPECT_TRUE(caption.contains(QStringLiteral("Neutral:</b> ") + escaped(a->neutralText())))
        << caption.toStdString();
    EXPECT_TRUE(a->neutralText().rfind("from the motion: knee axes from", 0) == 0) << a->neutralText();
    // The pelvis cross-check of this capture, in the caption itself; every note in full in the tooltip.
    ASSERT_FALSE(a->calibration().checks.empty());
    for (const auto& check : a->calibration().checks) EXPECT_TRUE(caption.contains(escaped(check))) << check;
    for (const auto& note : a->notes()) EXPECT_TRUE(tip.contains(escaped(note))) << note;
    EXPECT_TRUE(caption.contains(QString::fromStdString(a->norms().name).toHtmlEscaped()));
    EXPECT_TRUE(caption.contains(QStringLiteral("frames 1–422 of 422 analysed"))) << caption.toStdString();
    EXPECT_TRUE(program.panel.caption().wordWrap());

    // The source paper's set: its flaws beside the numbers.
    program.panel.setCurrentNormSet(QStringLiteral("zhao2012"));  // as a click in the chooser
    program.updater.setNormSet(ui::findNormSet(QStringLiteral("zhao2012")));
    program.updater.waitForIdle();
    EXPECT_TRUE(program.panel.caption().text().contains(QStringLiteral("too permissive for hip flexion")));
}

TEST(ClinicalPipelineTest, AFailedAnalysisSaysWhyInTheTable) {
    // Joints without a known name in one straight chain: no roles from the names, nor from the shape.
    const auto file = test::scratchDir("ui-pipeline-noroles") / "chain.bvh";
    {
        std::ofstream out(file);
        out << "HIERARCHY\nROOT A\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
               "  JOINT B\n  {\n    OFFSET 0 1 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
               "    End Site\n    {\n      OFFSET 0 1 0\n    }\n  }\n}\n"
               "MOTION\nFrames: 3\nFrame Time: 0.01\n0 0 0 0 0 0\n0 10 0 5 0 0\n0 20 0 10 0 0\n";
    }
    Program program;
    EXPECT_FALSE(program.open(QString::fromStdString(file.string())));
    const QString error = program.doc.analysisError();
    EXPECT_TRUE(error.startsWith(QStringLiteral("No clinical angles: "))) << error.toStdString();
    EXPECT_TRUE(error.contains(QStringLiteral("left_hip"))) << error.toStdString();
    EXPECT_EQ(program.panel.model().rowCount(), 0);
    for (const QString& line : error.split(QLatin1Char('\n')))
        EXPECT_TRUE(program.panel.caption().text().contains(line.toHtmlEscaped())) << line.toStdString();
}

TEST(ClinicalPipelineTest, TheCaptionSaysWhenRolesCameFromTheSkeletonsShape) {
    // The motionbuilder capture with every joint renamed J1, J2, ...: the names say nothing.
    std::ifstream in(test::sharedDataDir() / "bvh" / "cmu_cgspeed_walk_motionbuilder_names.bvh");
    std::string text, line;
    int n = 0;
    while (std::getline(in, line)) {
        const std::size_t start = line.find_first_not_of(" \t");
        for (const char* keyword : {"ROOT ", "JOINT "})
            if (start != std::string::npos && line.compare(start, std::strlen(keyword), keyword) == 0)
                line = line.substr(0, start) + keyword + "J" + std::to_string(++n);
        text += line + "\n";
    }
    ASSERT_GT(n, 20);
    const auto file = test::scratchDir("ui-pipeline-shape") / "renamed.bvh";
    std::ofstream(file) << text;
    Program program;
    ASSERT_TRUE(program.open(QString::fromStdString(file.string())))
        << program.doc.analysisError().toStdString();
    const QString caption = program.panel.caption().text();
    EXPECT_TRUE(caption.contains(QStringLiteral("roles found from the skeleton's shape")))
        << caption.toStdString();
    expectSameAsCommandLine(program, file.string());
}
