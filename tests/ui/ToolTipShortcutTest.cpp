// Tooltips name the shortcut (ui/app/Reaction.h, showShortcutInToolTip): every toolbar button of the main
// window, and an action whose shortcut, text or tooltip is set after it was made.
#include <QAction>
#include <QToolBar>
#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "ui/app/MainWindow.h"
#include "ui/app/Reaction.h"

using namespace kinema;

namespace {
QString native(const QKeySequence& key) { return key.toString(QKeySequence::NativeText); }
}  // namespace

TEST(ToolTipShortcutTest, EveryToolbarActionWithAShortcutNamesItInItsTooltip) {
    ui::MainWindow w;
    int withShortcut = 0;
    for (QToolBar* bar : w.findChildren<QToolBar*>()) {
        for (QAction* a : bar->actions()) {
            if (a->isSeparator() || a->shortcut().isEmpty()) continue;
            ++withShortcut;
            EXPECT_TRUE(a->toolTip().endsWith(QStringLiteral("(%1)").arg(native(a->shortcut()))))
                << a->text().toStdString() << ": " << a->toolTip().toStdString();
        }
    }
    EXPECT_GE(withShortcut, 4);  // Open, Save, Undo, Redo at least
    auto* undo = w.findChild<QAction*>(QStringLiteral("undo"));
    ASSERT_NE(undo, nullptr);
    EXPECT_EQ(undo->toolTip(), QStringLiteral("Undo (%1)").arg(native(QKeySequence::Undo)));
}

TEST(ToolTipShortcutTest, ATooltipFollowsAShortcutTextOrTooltipSetLater) {
    QAction action(QStringLiteral("&Open…"));
    ui::FunctionReaction reaction(&action, [] {}, {});
    EXPECT_EQ(action.toolTip(), QStringLiteral("Open"));  // no shortcut yet: the text without the ellipsis
    action.setShortcut(QKeySequence(QStringLiteral("Ctrl+O")));
    EXPECT_EQ(action.toolTip(), QStringLiteral("Open (%1)").arg(native(action.shortcut())));
    action.setText(QStringLiteral("Open a &motion…"));
    EXPECT_EQ(action.toolTip(), QStringLiteral("Open a motion (%1)").arg(native(action.shortcut())));
    action.setToolTip(QStringLiteral("Open a BVH file"));
    EXPECT_EQ(action.toolTip(), QStringLiteral("Open a BVH file (%1)").arg(native(action.shortcut())));
    action.setShortcut(QKeySequence(Qt::Key_F3));
    EXPECT_EQ(action.toolTip(), QStringLiteral("Open a BVH file (%1)").arg(native(QKeySequence(Qt::Key_F3))));
    action.setShortcut(QKeySequence());
    EXPECT_EQ(action.toolTip(), QStringLiteral("Open a BVH file"));
}
