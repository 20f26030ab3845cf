#pragma once
// A menu or toolbar action as an object that knows when it applies (ParaView's pqReaction): a Reaction is
// a child of its QAction, runs onTriggered() when the user triggers it, and keeps the action's enabled
// state (and its checked state or text, where it has one) in updateEnabledState(), which it calls on the
// signals of the document, the view state or the undo stack that it names with updateOn(). Subclasses call
// updateEnabledState() at the end of their constructor (a base constructor cannot call the override).
// onTriggered() never throws: errors are shown in a dialog there.

#include <functional>
#include <utility>

#include <QAction>
#include <QObject>
#include <QWidget>


namespace kinema::ui {

class Reaction : public QObject {
    Q_OBJECT
public:
    /// Binds to `action`, which owns the reaction.
    explicit Reaction(QAction* action);
    QAction* action() const { return m_action; }
    /// Enables the action when it applies (and sets its checked state, text); the base enables it.
    virtual void updateEnabledState();

protected:
    /// The user triggered the action (for a checkable one, action()->isChecked() is the new state).
    virtual void onTriggered() = 0;
    /// Calls updateEnabledState() whenever `sender` emits `signal` (its arguments are ignored).
    template <typename Sender, typename Signal>
    void updateOn(const Sender* sender, Signal signal) {
        connect(sender, signal, this, [this] { updateEnabledState(); });
    }

private:
    QAction* m_action;
};

/// A reaction made of functions: `run` when triggered, enabled while `applies`, checkable and checked while
/// `checked` when given. Its state is updated on the signals named with updateWhen().
class FunctionReaction : public Reaction {
public:
    FunctionReaction(QAction* action, std::function<void()> run, std::function<bool()> applies,
                     std::function<bool()> checked = {});
    /// Updates the enabled (and checked) state whenever `sender` emits `signal`.
    template <typename Sender, typename Signal>
    FunctionReaction& updateWhen(const Sender* sender, Signal signal) {
        updateOn(sender, signal);
        return *this;
    }
    void updateEnabledState() override;

protected:
    void onTriggered() override;

private:
    std::function<void()> m_run;
    std::function<bool()> m_applies;
    std::function<bool()> m_checked;
};

/// Makes `action`'s tooltip end with its shortcut in the platform's words ("Play / pause (Space)") and keeps
/// it so when the shortcut, the text or the tooltip is set later. Idempotent. Every Reaction does it for
/// its action; the window does it for any other action on its toolbars.
void showShortcutInToolTip(QAction& action);

/// A new action with `text`, added to `menu` (a QMenu or QToolBar), bound to a new R(action, args...).
template <typename R, typename... Args>
QAction* addReaction(QWidget* menu, const QString& text, Args&&... args) {
    auto* action = new QAction(text, menu);
    menu->addAction(action);
    new R(action, std::forward<Args>(args)...);
    return action;
}

}  // namespace kinema::ui
