// The document, its edit layer and undo; the loader; the joint editor (no OpenGL). The timeline and
// playback: ViewStateTest.cpp.

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QSignalSpy>
#include <fstream>

#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "core/JointRoles.h"
#include "support/TestData.h"
#include "ui/document/FileLoader.h"
#include "ui/panels/JointEditor.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/SetChannelValuesCommand.h"

using namespace kinema;

TEST(DocumentTest, EditChangesEffectiveMotionAndUndoRestoresIt) {
    ui::Document doc;
    doc.setContent(test::demoContent());
    ASSERT_TRUE(doc.hasContent());
    const int knee = doc.skeleton().find("LeftLeg");
    ASSERT_GE(knee, 0);
    const int column = doc.skeleton().joint(knee).rotationColumn[0];
    const double captured = doc.capturedMotion().value(10, static_cast<std::size_t>(column));
    const glm::dvec3 footBefore = doc.poses().position(10, doc.skeleton().find("LeftFoot"));
    QSignalSpy modified(&doc, &ui::Document::modifiedChanged);

    doc.undoStack()->push(new ui::SetChannelValuesCommand(&doc, 10, {{column, captured + 40.0}}, "edit"));
    EXPECT_DOUBLE_EQ(doc.motion().value(10, static_cast<std::size_t>(column)), captured + 40.0);
    EXPECT_DOUBLE_EQ(doc.capturedMotion().value(10, static_cast<std::size_t>(column)), captured);  // never changed
    EXPECT_GT(glm::length(doc.poses().position(10, doc.skeleton().find("LeftFoot")) - footBefore), 1.0);
    EXPECT_TRUE(doc.isModified());
    EXPECT_EQ(doc.edits().size(), 1u);

    doc.undoStack()->undo();
    EXPECT_DOUBLE_EQ(doc.motion().value(10, static_cast<std::size_t>(column)), captured);
    EXPECT_LT(glm::length(doc.poses().position(10, doc.skeleton().find("LeftFoot")) - footBefore), 1e-9);
    EXPECT_TRUE(doc.edits().empty());
    EXPECT_FALSE(doc.isModified());
    EXPECT_GE(modified.count(), 2);
}

// A window closed with unsaved edits (Discard) destroys its document with an unclean undo stack; the stack's
// destructor used to reach the document's observers through modifiedChanged while the window that owns them
// was being destroyed (UBSan: a member call on a MainWindow already reduced to a QWidget).
TEST(DocumentTest, ADocumentDestroyedWithUnsavedEditsSaysNothingMore) {
    bool saidModified = false;
    {
        ui::Document doc;
        doc.setContent(test::demoContent());
        const int column = doc.skeleton().joint(1).rotationColumn[0];
        doc.undoStack()->push(new ui::SetChannelValuesCommand(&doc, 10, {{column, 40.0}}, "edit"));
        ASSERT_TRUE(doc.isModified());
        QObject::connect(&doc, &ui::Document::modifiedChanged, [&] { saidModified = true; });
    }
    EXPECT_FALSE(saidModified);
}

TEST(DocumentTest, EditsOfOneGestureMergeIntoOneUndoStep) {
    ui::Document doc;
    doc.setContent(test::demoContent());
    const int column = doc.skeleton().joint(doc.skeleton().find("LeftLeg")).rotationColumn[0];
    const double captured = doc.capturedMotion().value(5, static_cast<std::size_t>(column));
    for (int i = 1; i <= 5; ++i)
        doc.undoStack()->push(new ui::SetChannelValuesCommand(&doc, 5, {{column, captured + i}}, "wheel", 7));
    EXPECT_EQ(doc.undoStack()->count(), 1);
    EXPECT_DOUBLE_EQ(doc.motion().value(5, static_cast<std::size_t>(column)), captured + 5);
    doc.undoStack()->undo();
    EXPECT_DOUBLE_EQ(doc.motion().value(5, static_cast<std::size_t>(column)), captured);
}

TEST(FileLoaderTest, BrokenFileReportsTheReadersLocation) {
    const auto file = test::scratchDir("ui-broken") / "broken.bvh";
    {
        std::ofstream out(file);
        out << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 zero\n}\n";
    }
    std::atomic<bool> cancel{false};
    const ui::LoadOutcome outcome = ui::FileLoader::loadNow(QString::fromStdString(file.string()), cancel);
    EXPECT_FALSE(outcome.content);
    EXPECT_FALSE(outcome.cancelled);
    EXPECT_TRUE(outcome.error.contains(QStringLiteral("broken.bvh:4:"))) << outcome.error.toStdString();
}

TEST(FileLoaderTest, CancelStopsALongLoad) {
    const QString big = test::bigBvhFile();
    ui::FileLoader loader;
    QSignalSpy loaded(&loader, &ui::FileLoader::loaded);
    QSignalSpy cancelled(&loader, &ui::FileLoader::cancelled);
    QSignalSpy progress(&loader, &ui::FileLoader::progressChanged);
    loader.loadFile(big);
    ASSERT_TRUE(test::waitUntil([&] { return progress.count() > 0 || !loader.isRunning(); }));
    loader.cancel();
    ASSERT_TRUE(test::waitUntil([&] { return cancelled.count() + loaded.count() > 0; }));
    EXPECT_EQ(cancelled.count(), 1);
    EXPECT_EQ(loaded.count(), 0);
}

TEST(FileLoaderTest, LoadsAFileInTheBackground) {
    ui::FileLoader loader;
    QSignalSpy loaded(&loader, &ui::FileLoader::loaded);
    loader.loadFile(QString::fromStdString(test::realWalkingFiles().front().string()));
    ASSERT_TRUE(test::waitUntil([&] { return loaded.count() > 0; }));
    auto content = loader.takeContent();
    ASSERT_TRUE(content);
    EXPECT_GT(content->poses->frameCount(), 10u);
    EXPECT_EQ(*content->effective, content->bvh.motion);
}

TEST(JointEditorTest, EditingAFieldPosesTheBodyAndUndoRestoresIt) {
    ui::Document doc;
    doc.setContent(test::demoContent());
    ASSERT_TRUE(doc.analysis());
    ui::JointEditor editor(&doc);
    const int knee = doc.analysis()->jointOf(core::ClinicalJoint::Knee, core::Side::Left);
    ASSERT_GE(knee, 0);
    editor.setFrame(20);
    editor.setJoint(knee);
    ASSERT_TRUE(editor.isClinical());
    ASSERT_EQ(editor.fieldCount(), 3);
    const int ankle = doc.skeleton().find("LeftFoot");
    const glm::dvec3 before = doc.poses().position(20, ankle);
    const double flexion = editor.field(0)->value();

    editor.field(0)->setValue(flexion + 30.0);  // as typing + Enter does
    EXPECT_GT(glm::length(doc.poses().position(20, ankle) - before), 1.0);
    EXPECT_NEAR(editor.field(0)->value(), flexion + 30.0, 0.05);  // the solved pose reads back the typed angle
    EXPECT_EQ(doc.undoStack()->count(), 1);

    doc.undoStack()->undo();
    EXPECT_LT(glm::length(doc.poses().position(20, ankle) - before), 1e-9);
    EXPECT_NEAR(editor.field(0)->value(), flexion, 0.05);
}

TEST(JointEditorTest, ValuesStayWithinTheNormUnlessAllowed) {
    ui::Document doc;
    doc.setContent(test::demoContent());
    ui::JointEditor editor(&doc);
    editor.setJoint(doc.analysis()->jointOf(core::ClinicalJoint::Knee, core::Side::Left));
    const double maxNorm = *doc.analysis()->norms().effectiveLimit(core::ClinicalJoint::Knee, 0).maxDeg;
    editor.field(0)->setValue(maxNorm + 50.0);
    EXPECT_LE(editor.field(0)->value(), maxNorm + 1e-9);
    editor.beyondToggle()->setChecked(true);
    editor.field(0)->setValue(maxNorm + 20.0);
    EXPECT_NEAR(editor.field(0)->value(), maxNorm + 20.0, 0.05);
}
