#include "ui/app/ChartReactions.h"

#include <functional>

#include <QClipboard>
#include <QGuiApplication>
#include <QMenu>
#include <QUndoStack>

#include "ui/chart/ChartView.h"
#include "ui/document/Document.h"
#include "ui/document/ViewState.h"

namespace kinema::ui {
namespace {

/// One chart action: `run` when triggered, enabled while `applies` (checked while `checked`, if given).
class ChartReaction : public Reaction {
public:
    ChartReaction(QAction* action, ChartView& chart, Document& document, ViewState& viewState,
                  std::function<void()> run, std::function<bool()> applies, std::function<bool()> checked = {})
        : Reaction(action), m_run(std::move(run)), m_applies(std::move(applies)), m_checked(std::move(checked)) {
        if (m_checked) action->setCheckable(true);
        updateOn(&document, &Document::contentReset);
        updateOn(&document, &Document::analysisChanged);
        updateOn(&viewState, &ViewState::selectionChanged);
        updateOn(&chart, &ChartView::messageChanged);
        updateOn(&chart, &ChartView::editingChanged);
        updateOn(document.undoStack(), &QUndoStack::indexChanged);
        updateEnabledState();
    }
    void updateEnabledState() override {
        action()->setEnabled(m_applies());
        if (m_checked) action()->setChecked(m_checked());
    }

protected:
    void onTriggered() override {
        m_run();
        updateEnabledState();
    }

private:
    std::function<void()> m_run;
    std::function<bool()> m_applies;
    std::function<bool()> m_checked;
};

}  // namespace

void populateChartMenu(QMenu& menu, ChartView& chart, Document& document, ViewState& viewState) {
    auto add = [&](const QString& text, const QKeySequence& key, const QString& tip, std::function<void()> run,
                   std::function<bool()> applies, std::function<bool()> checked = {}) {
        auto* a = new QAction(text, &menu);
        a->setShortcut(key);
        a->setShortcutContext(Qt::WidgetWithChildrenShortcut);  // while the chart has the focus
        a->setToolTip(tip);
        a->setStatusTip(tip);
        menu.addAction(a);
        chart.addAction(a);
        new ChartReaction(a, chart, document, viewState, std::move(run), std::move(applies), std::move(checked));
        return a;
    };
    auto open = [&document] { return document.hasContent(); };
    add(QObject::tr("Frame &all"), Qt::Key_Home, QObject::tr("Show the whole clip and every lane's whole angle range"),
        [&chart] { chart.frameAll(); }, open);
    add(QObject::tr("&Frame chosen range"), Qt::Key_F, QObject::tr("Show the range of frames chosen on the timeline"),
        [&chart] { chart.frameSelection(); }, open);
    add(QObject::tr("Zoom &in"), Qt::Key_Plus, QObject::tr("Show a shorter time span"),
        [&chart] { chart.zoomTime(0.8, 0.5 * (chart.viewStart() + chart.viewEnd())); }, open);
    add(QObject::tr("Zoom &out"), Qt::Key_Minus, QObject::tr("Show a longer time span"),
        [&chart] { chart.zoomTime(1.25, 0.5 * (chart.viewStart() + chart.viewEnd())); }, open);
    menu.addSeparator();
    add(QObject::tr("&Edit curve"), Qt::Key_E,
        QObject::tr("Fit Bézier keys to the selected joint's curve over the frames in view and edit them"),
        [&chart] { chart.isEditing() ? chart.stopEditing() : void(chart.startEditing()); },
        [&document, &viewState] { return document.analysis() && viewState.selection().clinical; },
        [&chart] { return chart.isEditing(); });
    add(QObject::tr("&Delete selected keys"), Qt::Key_Delete, QObject::tr("Remove the selected keys of the edited curve"),
        [&chart] { chart.deleteSelectedKeys(); }, [&chart] { return chart.isEditing() && !chart.selectedKeys().empty(); });
    add(QObject::tr("&Copy chart as image"), QKeySequence(), QObject::tr("Put the chart as it is shown on the clipboard"),
        [&chart] { QGuiApplication::clipboard()->setImage(chart.grab().toImage()); }, open);
    menu.addSeparator();
    add(QObject::tr("&Large text and lines"), QKeySequence(), QObject::tr("For a classroom projector"),
        [&chart] { chart.setLarge(!chart.isLarge()); }, [] { return true; }, [&chart] { return chart.isLarge(); });
}

}  // namespace kinema::ui
