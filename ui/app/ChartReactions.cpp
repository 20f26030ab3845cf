#include "ui/app/ChartReactions.h"

#include <functional>

#include <QClipboard>
#include <QGuiApplication>
#include <QInputDialog>
#include <QMenu>
#include <QUndoStack>

#include "ui/chart/ChartView.h"
#include "ui/document/Document.h"
#include "ui/document/ViewState.h"

namespace kinema::ui {
namespace {

/// One chart action, updated when the document, the selection, the chart or the undo stack change.
FunctionReaction* chartReaction(QAction* action, ChartView& chart, Document& document, ViewState& viewState,
                                std::function<void()> run, std::function<bool()> applies,
                                std::function<bool()> checked = {}) {
    auto* r = new FunctionReaction(action, std::move(run), std::move(applies), std::move(checked));
    r->updateWhen(&document, &Document::contentReset)
        .updateWhen(&document, &Document::analysisChanged)
        .updateWhen(&viewState, &ViewState::selectionChanged)
        .updateWhen(&chart, &ChartView::messageChanged)
        .updateWhen(&chart, &ChartView::editingChanged)
        .updateWhen(&chart, &ChartView::cursorsChanged)
        .updateWhen(document.undoStack(), &QUndoStack::indexChanged);
    return r;
}

}  // namespace

void copyChartAsImage(ChartView& chart) { QGuiApplication::clipboard()->setImage(chart.grab().toImage()); }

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
        chartReaction(a, chart, document, viewState, std::move(run), std::move(applies), std::move(checked));
        return a;
    };
    auto open = [&document] { return document.hasContent(); };
    add(QObject::tr("Frame &all"), Qt::Key_Home, QObject::tr("Show the whole clip and every lane's whole angle range"),
        [&chart] { chart.frameAll(); }, open);
    add(QObject::tr("&Frame chosen range"), Qt::Key_F, QObject::tr("Show the range of frames chosen on the timeline"),
        [&chart] { chart.frameSelection(); }, open);
    add(QObject::tr("Time in % of the gait &cycle"), Qt::Key_C,
        QObject::tr("Show one gait cycle, 0-100 %, following the current frame (a curve set's cycle, or a capture's left "
                    "foot cycles); zooming or Home go back to seconds"),
        [&chart] { chart.setCyclePercent(!chart.showsCyclePercent()); }, open, [&chart] { return chart.showsCyclePercent(); });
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
        [&chart] { copyChartAsImage(chart); }, open);
    const auto someKeys = [&chart] { return chart.isEditing() && !chart.selectedKeys().empty(); };
    add(QObject::tr("Cop&y keys"), QKeySequence::Copy, QObject::tr("Remember the selected keys, to paste them at another time"),
        [&chart] { chart.copySelectedKeys(); }, someKeys);
    add(QObject::tr("&Paste keys"), QKeySequence::Paste,
        QObject::tr("Add the copied keys to the edited curve, the first at the current time (one undo step)"),
        [&chart] { chart.pasteKeys(); }, [&chart] { return chart.canPasteKeys(); });
    add(QObject::tr("&Unify tangents"), Qt::Key_U,
        QObject::tr("Make the selected keys' broken tangents (Alt-drag on a handle) one again: handle type Aligned"),
        [&chart] { chart.unifySelectedTangents(); }, someKeys);
    const auto oneKey = [&chart] { return chart.isEditing() && chart.selectedKeys().size() == 1; };
    add(QObject::tr("&Key time and value…"), Qt::Key_N, QObject::tr("Type the selected key's time and angle"),
        [&chart, &menu] {
            const core::Curve* curve = chart.editedCurve();
            if (!curve || chart.selectedKeys().size() != 1) return;
            const core::Key key = curve->keys()[*chart.selectedKeys().begin()];
            const bool cycle = chart.editsGaitCycle();
            bool ok = false;
            const double t = QInputDialog::getDouble(menu.parentWidget(), QObject::tr("Key time"),
                                                     cycle ? QObject::tr("Time (% of the gait cycle):") : QObject::tr("Time (s):"),
                                                     key.time, cycle ? 0.0 : -1e9, cycle ? 99.999 : 1e9, 3, &ok);
            if (!ok) return;
            const double v = QInputDialog::getDouble(menu.parentWidget(), QObject::tr("Key value"), QObject::tr("Angle (°):"),
                                                     key.value, -360.0, 360.0, 2, &ok);
            if (ok) chart.setSelectedKey(t, v);
        },
        oneKey);
    add(QObject::tr("Copy left to &right (half a cycle later)"), QKeySequence(),
        QObject::tr("The right side's curve becomes the left's, shifted by 50 % of the gait cycle"),
        [&chart] { chart.copyLeftToRight(); }, [&chart] { return chart.canCopyLeftToRight(); });
    QMenu* types = menu.addMenu(QObject::tr("Key &handle type"));
    for (auto [type, text] : {std::pair{core::HandleType::AutoClamped, QObject::tr("Auto-clamped (no overshoot)")},
                              std::pair{core::HandleType::Auto, QObject::tr("Auto")},
                              std::pair{core::HandleType::Aligned, QObject::tr("Aligned")},
                              std::pair{core::HandleType::Free, QObject::tr("Free (broken tangent)")},
                              std::pair{core::HandleType::Vector, QObject::tr("Vector (towards the neighbours)")},
                              std::pair{core::HandleType::Flat, QObject::tr("Flat")}}) {
        auto* a = new QAction(text, types);
        types->addAction(a);
        chartReaction(a, chart, document, viewState, [&chart, type = type] { chart.setSelectedHandleType(type); },
                      [&chart] { return chart.isEditing() && !chart.selectedKeys().empty(); });
    }
    menu.addSeparator();
    const auto cursors = [&chart] { return chart.showsCycleCursors(); };
    add(QObject::tr("Lock right cursor to left + &50 %"), QKeySequence(),
        QObject::tr("On a gait curve set: keep the right cursor line half a cycle after the left while either is dragged"),
        [&chart] { chart.setCursorsLocked(!chart.cursorsLocked()); }, [] { return true; },
        [&chart] { return chart.cursorsLocked(); });
    add(QObject::tr("Right cursor line 1 % earlier"), Qt::Key_BracketLeft,
        QObject::tr("Move the right cursor line back by 1 % of the gait cycle (locked: the frame moves with it)"),
        [&chart] { chart.moveRightCursor(-1.0); }, cursors);
    add(QObject::tr("Right cursor line 1 % la&ter"), Qt::Key_BracketRight,
        QObject::tr("Move the right cursor line on by 1 % of the gait cycle (locked: the frame moves with it)"),
        [&chart] { chart.moveRightCursor(1.0); }, cursors);
    menu.addSeparator();
    add(QObject::tr("&Large text and lines"), QKeySequence(), QObject::tr("For a classroom projector"),
        [&chart] { chart.setLarge(!chart.isLarge()); }, [] { return true; }, [&chart] { return chart.isLarge(); });
}

}  // namespace kinema::ui
