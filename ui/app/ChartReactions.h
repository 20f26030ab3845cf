#pragma once
// The Chart menu's actions as reactions (ui/app/Reaction.h) on the ChartView: frame all or the chosen
// range, zoom, edit the selected curve, delete, copy and paste keys, handle types and tangents, the
// gait-cycle cursor lines' lock, large text. Their shortcuts act while the chart has
// the keyboard focus (the chart handles the same keys itself; the menu makes them findable).

#include "ui/app/Reaction.h"

class QMenu;

namespace kinema::ui {

class ChartView;
class Document;
class ViewState;

/// Puts `chart`, as it is shown, on the clipboard as an image (Chart ▸ and Edit ▸ Copy chart as image).
void copyChartAsImage(ChartView& chart);

/// Fills the Chart menu.
void populateChartMenu(QMenu& menu, ChartView& chart, Document& document, ViewState& viewState);

}  // namespace kinema::ui
