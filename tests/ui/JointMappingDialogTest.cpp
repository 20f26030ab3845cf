// Roles without a joint: the deviation panel says which roles are missing and offers "Map joints…"; choosing the joints in the dialog brings the hips and knees back into the table,
// and the mapping saved from the dialog gives `kinema analyze --mapping FILE` the same rows.

#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QtTest/QTest>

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
#include "ui/panels/JointMappingDialog.h"

using namespace kinema;

namespace {

/// The CMU walk with its thighs and shins renamed to words no name rule knows (the file's text, edited).
std::string renamedCapture(const std::string& testName) {
    std::ifstream in(test::sharedDataDir() / "bvh" / "cmu_cgspeed_walk_motionbuilder_names.bvh", std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    std::string text = s.str();
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"JOINT LeftUpLeg", "JOINT Thigh_A"},
                                   {"JOINT LeftLeg", "JOINT Shin_A"},
                                   {"JOINT RightUpLeg", "JOINT Thigh_B"},
                                   {"JOINT RightLeg", "JOINT Shin_B"}}) {
        const std::size_t at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        if (at != std::string::npos) text.replace(at, from.size(), to);
    }
    const auto file = test::scratchDir(testName) / "renamed.bvh";
    std::ofstream(file, std::ios::binary) << text;
    return file.string();
}

/// The document as the program analyses it (FileLoader, AnalysisUpdater), shown in a DeviationPanel.
struct Program {
    ui::Document doc;
    ui::ViewState view{&doc};
    ui::AnalysisUpdater updater{&doc};
    ui::DeviationPanel panel{&view};
    Program() {
        updater.setNormSet(ui::defaultNormSet());
        QObject::connect(&doc, &ui::Document::analysisChanged, &panel,
                         [this] { panel.setAnalysis(doc.analysis(), doc.analysisError()); });
    }
    void open(const std::string& file) {
        std::atomic<bool> cancel{false};
        ui::LoadOutcome outcome = ui::FileLoader::loadNow(QString::fromStdString(file), cancel);
        ASSERT_TRUE(outcome.content) << outcome.error.toStdString();
        doc.setContent(std::move(outcome.content));
        updater.waitForIdle();
    }
    /// (joint, side, dof) of every row of the table's analysis.
    std::set<std::tuple<std::string, std::string, std::string>> rows() const {
        std::set<std::tuple<std::string, std::string, std::string>> out;
        if (!doc.analysis()) return out;
        for (const core::DeviationRow& r : doc.analysis()->report().rows)
            out.insert({std::string(core::toString(r.dof.joint)), std::string(core::toString(r.dof.side)),
                        std::string(core::dofName(r.dof.joint, r.dof.slot))});
        return out;
    }
    bool hasJoint(const char* joint, const char* side) const {
        for (const auto& [j, s, d] : rows())
            if (j == joint && s == side) return true;
        return false;
    }
};

core::RoleKey role(const char* name) { return *core::roleKeyFromName(name); }

/// Chooses `joint` in the dialog's combo box of `roleName` by typing its name, as a user does.
void choose(ui::JointMappingDialog& dialog, const char* roleName, const QString& joint) {
    QComboBox* combo = dialog.comboFor(role(roleName));
    ASSERT_TRUE(combo) << roleName;
    combo->setFocus();
    QTest::keyClicks(combo, joint);
    ASSERT_EQ(combo->currentText(), joint) << roleName;
}

TEST(JointMapping, RenamedJointsAreNamedAndMappedBackFromTheDialog) {
    const std::string file = renamedCapture("JointMappingRenamed");
    Program program;
    program.open(file);
    ASSERT_TRUE(program.doc.analysis()) << program.doc.analysisError().toStdString();
    // On this capture the skeleton's shape finds the renamed legs again; a mapping that leaves the hips and
    // knees without a joint (as one written for other names would) takes them out of the table.
    EXPECT_TRUE(program.panel.missingRoles().isHidden());
    core::JointRoleMap without = ui::currentRoles(program.doc);
    for (const char* r : {"left_hip", "left_knee", "right_hip", "right_knee"}) without.set(role(r), -1);
    ASSERT_EQ(ui::applyJointRoles(program.doc, without), QString());
    program.updater.waitForIdle();
    ASSERT_TRUE(program.doc.analysis()) << program.doc.analysisError().toStdString();
    // The hips and knees are out of the table, and the panel says which roles were not found.
    EXPECT_FALSE(program.hasJoint("hip", "left"));
    EXPECT_FALSE(program.hasJoint("knee", "right"));
    ASSERT_FALSE(program.panel.missingRoles().isHidden());
    const QString said = program.panel.missingRoles().findChild<QLabel*>(QStringLiteral("missingRolesText"))->text();
    for (const char* r : {"left_hip", "left_knee", "right_hip", "right_knee"})
        EXPECT_TRUE(said.contains(QLatin1String(r))) << r << " in " << said.toStdString();
    EXPECT_TRUE(program.panel.missingRoles().findChild<QPushButton*>(QStringLiteral("mapJointsButton")));

    // The dialog starts from what was found (the pelvis, the ankles) and leaves the renamed roles empty.
    ui::JointMappingDialog dialog(program.doc);
    dialog.show();
    EXPECT_EQ(dialog.comboFor(role("pelvis"))->currentText(), QStringLiteral("Hips"));
    EXPECT_EQ(dialog.comboFor(role("left_ankle"))->currentText(), QStringLiteral("LeftFoot"));
    EXPECT_EQ(dialog.comboFor(role("left_hip"))->currentData().toInt(), -1);
    choose(dialog, "left_hip", QStringLiteral("Thigh_A"));
    choose(dialog, "left_knee", QStringLiteral("Shin_A"));
    choose(dialog, "right_hip", QStringLiteral("Thigh_B"));
    choose(dialog, "right_knee", QStringLiteral("Shin_B"));
    const QString mapping = QString::fromStdString((test::scratchDir("JointMappingSaved") / "walk.mapping.json").string());
    ASSERT_EQ(dialog.saveTo(mapping), QString());
    EXPECT_EQ(ui::applyJointRoles(program.doc, dialog.roles(), dialog.savedPath()), QString());
    program.updater.waitForIdle();

    // Hips and knees are back, and the panel no longer names missing roles.
    ASSERT_TRUE(program.doc.analysis()) << program.doc.analysisError().toStdString();
    EXPECT_TRUE(program.hasJoint("hip", "left"));
    EXPECT_TRUE(program.hasJoint("knee", "left"));
    EXPECT_TRUE(program.hasJoint("hip", "right"));
    EXPECT_TRUE(program.hasJoint("knee", "right"));
    EXPECT_TRUE(program.panel.missingRoles().isHidden());

    // The saved file is what the command line reads: the same rows.
    const test::CliRun run = test::runKinema({"analyze", file, "--mapping", mapping.toStdString(), "--format", "json"});
    ASSERT_EQ(run.code, 0) << run.err;
    std::set<std::tuple<std::string, std::string, std::string>> cliRows;
    const nlohmann::json cli = nlohmann::json::parse(run.out);
    for (const auto& r : cli["rows"])
        cliRows.insert({r["joint"].get<std::string>(), r["side"].get<std::string>(), r["dof"].get<std::string>()});
    EXPECT_EQ(cliRows, program.rows());
}

}  // namespace
