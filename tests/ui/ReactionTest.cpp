// Menu actions as reactions (ui/app/Reaction.h): each one's enabled state follows the document, the undo stack
// or the view state (no OpenGL; File ▸ Save, which needs the window: GlMainWindowTest.cpp).

#include <QAction>
#include <QMenu>
#include <QUndoCommand>

#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "ui/app/AnalysisReactions.h"
#include "ui/document/Document.h"
#include "ui/app/Reactions.h"
#include "ui/app/ViewReactions.h"
#include "ui/document/ViewState.h"

using namespace kinema;

namespace {

/// An undo step that changes nothing.
class NoteCommand : public QUndoCommand {
public:
    explicit NoteCommand(const QString& text) : QUndoCommand(text) {}
    void undo() override {}
    void redo() override {}
};

/// A reaction that counts its calls.
class CountingReaction : public ui::Reaction {
public:
    CountingReaction(QAction* action, ui::Document& doc) : Reaction(action), m_doc(doc) {
        updateOn(&doc, &ui::Document::contentReset);
        updateEnabledState();
    }
    void updateEnabledState() override {
        ++updates;
        action()->setEnabled(m_doc.hasContent());
    }
    int updates = 0;
    int triggered = 0;

protected:
    void onTriggered() override { ++triggered; }

private:
    ui::Document& m_doc;
};

}  // namespace

TEST(ReactionTest, TheBaseCallsUpdateOnTheNamedSignalsAndOnTriggeredOnATrigger) {
    ui::Document doc;
    QAction action;
    auto* reaction = new CountingReaction(&action, doc);
    EXPECT_EQ(reaction->parent(), &action);  // the action owns it
    EXPECT_EQ(reaction->updates, 1);
    EXPECT_FALSE(action.isEnabled());
    doc.setContent(test::demoContent());
    EXPECT_EQ(reaction->updates, 2);
    EXPECT_TRUE(action.isEnabled());
    action.trigger();
    EXPECT_EQ(reaction->triggered, 1);
}

TEST(ReactionTest, UndoAndRedoFollowTheUndoStack) {
    ui::Document doc;
    doc.setContent(test::demoContent());
    QAction undo, redo;
    new ui::UndoRedoReaction(&undo, *doc.undoStack(), ui::UndoRedoReaction::Kind::Undo);
    new ui::UndoRedoReaction(&redo, *doc.undoStack(), ui::UndoRedoReaction::Kind::Redo);
    EXPECT_FALSE(undo.isEnabled());
    EXPECT_FALSE(redo.isEnabled());
    EXPECT_EQ(undo.text(), QStringLiteral("&Undo"));
    doc.undoStack()->push(new NoteCommand(QStringLiteral("Edit knee")));
    EXPECT_TRUE(undo.isEnabled());
    EXPECT_EQ(undo.text(), QStringLiteral("&Undo Edit knee"));
    EXPECT_FALSE(redo.isEnabled());
    undo.trigger();
    EXPECT_FALSE(doc.isModified());
    EXPECT_FALSE(undo.isEnabled());
    EXPECT_TRUE(redo.isEnabled());
    EXPECT_EQ(redo.text(), QStringLiteral("&Redo Edit knee"));
    redo.trigger();
    EXPECT_TRUE(doc.isModified());
    // A new motion clears the stack.
    doc.setContent(test::demoContent());
    EXPECT_FALSE(undo.isEnabled());
    EXPECT_FALSE(redo.isEnabled());
}

TEST(ReactionTest, AnalysisChoicesAreEnabledWhenTheyApply) {
    ui::Document doc;
    ui::ViewState state(&doc);
    QMenu menu;
    ui::populateAnalysisMenu(menu, state, nullptr);
    auto* zero = menu.findChild<QAction*>(QStringLiteral("useFrameAsZero"));
    auto* neutral = menu.findChild<QAction*>(QStringLiteral("neutralFromMotion"));
    auto* load = menu.findChild<QAction*>(QStringLiteral("loadJointMapping"));
    auto* clear = menu.findChild<QAction*>(QStringLiteral("clearJointMapping"));
    ASSERT_TRUE(zero && neutral && load && clear);
    for (QAction* a : {zero, neutral, load, clear}) EXPECT_FALSE(a->isEnabled()) << a->objectName().toStdString();
    doc.setContent(test::demoContent());
    EXPECT_TRUE(zero->isEnabled());
    EXPECT_TRUE(load->isEnabled());
    EXPECT_FALSE(neutral->isEnabled());  // no reference frame chosen
    EXPECT_FALSE(clear->isEnabled());    // no mapping chosen
    state.setFrame(40);
    zero->trigger();  // the view state's frame
    EXPECT_EQ(doc.analysisChoices().referenceFrame, std::optional<std::size_t>(40));
    EXPECT_TRUE(neutral->isEnabled());
    neutral->trigger();
    EXPECT_FALSE(doc.analysisChoices().referenceFrame.has_value());
    EXPECT_FALSE(neutral->isEnabled());
}

TEST(ReactionTest, PlayAndStepFollowTheViewState) {
    ui::Document doc;
    ui::ViewState state(&doc);
    QMenu menu;
    ui::populatePlaybackMenu(menu, state);
    auto* play = menu.findChild<QAction*>(QStringLiteral("playbackPlayPause"));
    auto* forward = menu.findChild<QAction*>(QStringLiteral("playbackStepForward"));
    auto* back = menu.findChild<QAction*>(QStringLiteral("playbackStepBack"));
    ASSERT_TRUE(play && forward && back);
    EXPECT_FALSE(play->isEnabled());
    EXPECT_FALSE(forward->isEnabled());
    EXPECT_FALSE(back->isEnabled());
    doc.setContent(test::demoContent());
    EXPECT_TRUE(play->isEnabled());
    EXPECT_TRUE(forward->isEnabled());
    EXPECT_FALSE(back->isEnabled());  // at the first frame
    play->trigger();
    EXPECT_TRUE(state.isPlaying());
    forward->trigger();
    EXPECT_FALSE(state.isPlaying());
    EXPECT_EQ(state.frame(), 1);
    EXPECT_TRUE(back->isEnabled());
    state.setFrame(doc.frameCount() - 1);
    EXPECT_FALSE(forward->isEnabled());  // at the last frame
    back->trigger();
    EXPECT_EQ(state.frame(), doc.frameCount() - 2);
    EXPECT_TRUE(forward->isEnabled());
}
