// Every panel readable at the scale factors of a classroom (needs OpenGL: run under xvfb-run -a): the main
// window at a laptop's logical 1280x760 (a 2560x1600 screen at QT_SCALE_FACTOR=2), the demo open and a knee
// selected (the joint editor shows its spin boxes), every tab of every dock raised in turn; each widget
// shown is at least its minimum size hint (spin boxes, line edits and combo boxes: their size hint; word-
// wrapped labels: the height their width needs). CTest runs this test at QT_SCALE_FACTOR 1 (the plain
// run), 1.5 and 2 (tests/CMakeLists.txt: ui.GlPanelReadability.scale1.5, .scale2). A panel in a scroll
// area passes when its content keeps its size and the area scrolls.
#include <QAbstractSpinBox>
#include <QAbstractItemView>
#include <QHeaderView>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QSettings>
#include <QTabBar>
#include <QTest>
#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "ui/app/MainWindow.h"
#include "ui/document/Document.h"
#include "ui/document/ViewState.h"
#include "ui/panels/JointEditor.h"

using namespace kinema;

namespace {

/// Parts another widget sizes itself: an item view's headers and cell editors, a spin box's line edit.
bool managedPart(const QWidget* w, const QWidget* top) {
    if (qobject_cast<const QHeaderView*>(w)) return true;
    for (const QWidget* p = w->parentWidget(); p && p != top; p = p->parentWidget())
        if (qobject_cast<const QAbstractItemView*>(p) || qobject_cast<const QAbstractSpinBox*>(p)) return true;
    return false;
}

/// The size `w` needs to be readable.
QSize neededSize(const QWidget* w) {
    if (qobject_cast<const QAbstractSpinBox*>(w) || qobject_cast<const QLineEdit*>(w) || qobject_cast<const QComboBox*>(w))
        return w->sizeHint();
    QSize need = w->minimumSizeHint();
    if (auto* label = qobject_cast<const QLabel*>(w); label && label->wordWrap()) need.setHeight(label->heightForWidth(label->width()));
    return need.expandedTo(w->minimumSize());
}

/// The widgets of `dock` that are shown smaller than they need, as "objectName (class): w x h < W x H".
std::vector<std::string> squashed(QDockWidget* dock) {
    std::vector<std::string> found;
    for (QWidget* w : dock->widget()->findChildren<QWidget*>()) {
        if (!w->isVisible() || managedPart(w, dock) || w->isWindow()) continue;
        if (qobject_cast<QTabBar*>(w) || w->size().isEmpty()) continue;
        const QSize need = neededSize(w);
        if (w->width() >= need.width() && w->height() >= need.height()) continue;
        found.push_back(dock->objectName().toStdString() + ": " + w->objectName().toStdString() + " (" + w->metaObject()->className() +
                        ") " + std::to_string(w->width()) + "x" + std::to_string(w->height()) + " < " +
                        std::to_string(need.width()) + "x" + std::to_string(need.height()));
    }
    return found;
}

}  // namespace

TEST(GlPanelReadabilityTest, EveryPanelsWidgetsAreAtLeastTheirSizeHints) {
    QSettings().remove(QStringLiteral("window/state"));
    QSettings().remove(QStringLiteral("window/geometry"));
    ui::MainWindow w;
    w.setGeometry(0, 0, 1280, 760);
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    w.openDemo();
    ASSERT_TRUE(test::waitUntil([&] { return !w.isBusy(); }, 60000));
    w.viewState().setPlaying(false);
    const int knee = w.document().skeleton().find("LeftLeg");
    ASSERT_GE(knee, 0);
    w.viewState().selectJoint(knee);
    QApplication::processEvents();
    ASSERT_FALSE(w.jointEditor().findChildren<QAbstractSpinBox*>().isEmpty());
    std::vector<std::string> problems;
    for (QDockWidget* dock : w.findChildren<QDockWidget*>()) {
        if (!dock->isVisibleTo(&w)) continue;
        dock->raise();
        QApplication::processEvents();
        ASSERT_TRUE(dock->widget()->isVisible()) << dock->objectName().toStdString();
        for (const std::string& p : squashed(dock)) problems.push_back(p);
    }
    const char* scale = qgetenv("QT_SCALE_FACTOR").isEmpty() ? "1" : qgetenv("QT_SCALE_FACTOR").constData();
    for (const std::string& p : problems) ADD_FAILURE() << "at scale " << scale << ": " << p;
}
