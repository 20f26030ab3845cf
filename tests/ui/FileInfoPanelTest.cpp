// File info says what the window title's `*` and the close prompt say (one notion of modified: the undo
// stack's clean state), and counts in English plural forms.

#include <QTextDocument>

#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "ui/document/Document.h"
#include "ui/document/Language.h"
#include "ui/document/SetChannelValuesCommand.h"
#include "ui/panels/FileInfoPanel.h"

using namespace kinema;

namespace {

/// The demo, its File info, and English's plural forms installed (kinema_en.qm: "1 edit", "2 edits").
struct Edited {
    ui::Translations english;
    ui::Document doc;
    ui::FileInfoPanel panel;
    int column = -1;
    Edited() {
        english.load(QStringLiteral("en"));
        english.install();
        doc.setContent(test::demoContent());
        panel.showDocument(doc);
        column = doc.skeleton().joint(doc.skeleton().find("LeftLeg")).rotationColumn[0];
    }
    ~Edited() { english.uninstall(); }
    void edit(int frame, std::vector<ui::ChannelValue> values) {
        doc.undoStack()->push(new ui::SetChannelValuesCommand(&doc, frame, values, QStringLiteral("edit")));
    }
    std::string text() const { return panel.document()->toPlainText().toStdString(); }
};

}  // namespace

// Edit, save, undo: before, File info said "Edits: none" while the title kept `*` and closing asked to save.
TEST(FileInfoPanelTest, AfterUndoingPastASaveItSaysNotSavedAsTheTitleDoes) {
    Edited e;
    EXPECT_EQ(e.text().find("Saved"), std::string::npos);  // as read: nothing to save
    e.edit(10, {{e.column, 40.0}});
    EXPECT_TRUE(e.doc.isModified());
    EXPECT_EQ(e.doc.stepsFromSaved(), std::optional<int>(1));
    EXPECT_NE(e.text().find("no: 1 edit not saved yet"), std::string::npos) << e.text();
    e.doc.markSaved(QStringLiteral("/tmp/somewhere/edited.bvh"));
    EXPECT_FALSE(e.doc.isModified());
    EXPECT_NE(e.text().find("yes, as edited.bvh"), std::string::npos) << e.text();

    e.doc.undoStack()->undo();
    EXPECT_TRUE(e.doc.isModified());  // what the title's `*` and the close prompt read
    EXPECT_EQ(e.doc.stepsFromSaved(), std::optional<int>(-1));
    EXPECT_NE(e.text().find("none (captured data as read)"), std::string::npos) << e.text();
    EXPECT_NE(e.text().find("no: 1 edit undone since saved as edited.bvh"), std::string::npos) << e.text();

    e.doc.undoStack()->redo();
    EXPECT_FALSE(e.doc.isModified());
    EXPECT_NE(e.text().find("yes, as edited.bvh"), std::string::npos) << e.text();
    // Two more edits (not merged: other frames): counted from the save, after the undo stack moved.
    e.edit(20, {{e.column, 41.0}});
    e.edit(30, {{e.column, 42.0}});
    EXPECT_NE(e.text().find("no: 2 edits since saved as edited.bvh"), std::string::npos) << e.text();
    // Undo past the save, then a new edit: the saved state is out of reach.
    for (int i = 0; i < 3; ++i) e.doc.undoStack()->undo();
    e.edit(5, {{e.column, 43.0}});
    EXPECT_FALSE(e.doc.stepsFromSaved().has_value());
    EXPECT_TRUE(e.doc.isModified());
    EXPECT_NE(e.text().find("no: changed since saved as edited.bvh"), std::string::npos) << e.text();
}

// "3 values on 1 frames": counts through tr("%n value(s)", "", n) with English's plural forms.
TEST(FileInfoPanelTest, CountsUseEnglishPluralForms) {
    Edited e;
    e.edit(10, {{e.column, 40.0}});
    EXPECT_NE(e.text().find("1 value on 1 frame"), std::string::npos) << e.text();
    const int other = e.column + 1;
    e.edit(20, {{e.column, 41.0}, {other, 5.0}});
    EXPECT_NE(e.text().find("3 values on 2 frames"), std::string::npos) << e.text();
}
