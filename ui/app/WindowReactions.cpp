#include "ui/app/WindowReactions.h"

#include <algorithm>

#include <QApplication>
#include <QDockWidget>
#include <QEvent>
#include <QMenu>
#include <QToolBar>

#include "ui/app/MainWindow.h"
#include "ui/chart/ChartView.h"
#include "ui/scene/SceneView.h"

namespace kinema::ui {

namespace {
/// The 3D view's line scale outside presentation mode (the view draws at 1: as on screen).
}  // namespace

QRect fittedGeometry(const QRect& window, const QRect& available) {
    if (available.isEmpty()) return window;
    QRect r(window.topLeft(), QSize(std::min(window.width(), available.width()), std::min(window.height(), available.height())));
    if (r.right() > available.right()) r.moveRight(available.right());
    if (r.bottom() > available.bottom()) r.moveBottom(available.bottom());
    if (r.left() < available.left()) r.moveLeft(available.left());
    if (r.top() < available.top()) r.moveTop(available.top());
    return r;
}

PresentationReaction::PresentationReaction(QAction* action, MainWindow& window) : Reaction(action), m_window(window) {
    action->setCheckable(true);
    updateEnabledState();
}

void PresentationReaction::updateEnabledState() {
    action()->setEnabled(true);
    action()->setChecked(m_on);
}

void PresentationReaction::onTriggered() {
    if (action()->isChecked() == m_on) return;
    if (action()->isChecked())
        enter();
    else
        leave();
    updateEnabledState();
}

void PresentationReaction::enter() {
    m_state = m_window.saveState();
    m_font = QApplication::font();
    m_chartLarge = m_window.chartView().isLarge();
    m_pixelScale = m_window.sceneView().scene().pixelScale();
    m_on = true;
    for (QDockWidget* d : m_window.findChildren<QDockWidget*>()) d->hide();
    for (QToolBar* t : m_window.findChildren<QToolBar*>()) t->hide();
    QFont big = m_font;
    if (big.pointSizeF() > 0)
        big.setPointSizeF(big.pointSizeF() * kPresentationFontScale);
    else
        big.setPixelSize(static_cast<int>(big.pixelSize() * kPresentationFontScale));
    QApplication::setFont(big);
    m_window.chartView().setLarge(true);
    m_window.sceneView().scene().setPixelScale(kPresentationPixelScale);
    m_window.sceneView().render();
}

void PresentationReaction::leave() {
    m_on = false;
    QApplication::setFont(m_font);
    m_window.restoreState(m_state);
    m_window.chartView().setLarge(m_chartLarge);
    m_window.sceneView().scene().setPixelScale(m_pixelScale);
    m_window.sceneView().render();
}

FullScreenReaction::FullScreenReaction(QAction* action, MainWindow& window) : Reaction(action), m_window(window) {
    action->setCheckable(true);
    window.installEventFilter(this);
    updateEnabledState();
}

void FullScreenReaction::updateEnabledState() {
    action()->setEnabled(true);
    action()->setChecked(m_window.isFullScreen());
}

void FullScreenReaction::onTriggered() {
    if (!m_window.isFullScreen()) {
        m_wasMaximised = m_window.isMaximized();
        m_window.showFullScreen();
    } else if (m_wasMaximised) {
        m_window.showMaximized();
    } else {
        m_window.showNormal();
    }
    updateEnabledState();
}

bool FullScreenReaction::eventFilter(QObject* watched, QEvent* event) {
    if (watched == &m_window && event->type() == QEvent::WindowStateChange) updateEnabledState();
    return Reaction::eventFilter(watched, event);
}

void populateWindowMenu(QMenu& menu, MainWindow& window) {
    auto* reset = new QAction(QObject::tr("Reset &layout"), &menu);
    reset->setObjectName(QStringLiteral("resetLayout"));
    reset->setToolTip(QObject::tr("Put the panels back where they were at the first start, at their first sizes"));
    reset->setStatusTip(reset->toolTip());
    menu.addAction(reset);
    new FunctionReaction(reset, [&window] { window.resetLayout(); }, {});
    QAction* present = addReaction<PresentationReaction>(&menu, QObject::tr("&Presentation"), window);
    present->setObjectName(QStringLiteral("presentation"));
    present->setShortcut(QKeySequence(Qt::Key_F5));
    present->setToolTip(QObject::tr("For a classroom projector: the 3D view and the timeline alone, larger text, thicker lines"));
    present->setStatusTip(present->toolTip());
    QAction* full = addReaction<FullScreenReaction>(&menu, QObject::tr("&Full screen"), window);
    full->setObjectName(QStringLiteral("fullScreen"));
    full->setShortcut(QKeySequence(Qt::Key_F11));
}

}  // namespace kinema::ui
