#pragma once
// What the chart's sources share (ChartView.cpp: the view, its geometry and its events; ChartEditing.cpp:
// Bézier editing; ChartPainting.cpp: drawing): constants, small helpers, the layout of a lane and the two
// private structs of ChartView. Not part of the room's interface.

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <QColor>
#include <QFontMetricsF>
#include <QString>

#include "core/ColumnRanges.h"
#include "core/CurveEdit.h"
#include "core/EditLayer.h"
#include "core/Rounding.h"
#include "ui/chart/ChartView.h"
#include "ui/document/ViewStyle.h"

namespace kinema::ui {
namespace chart {

inline constexpr core::ClinicalJoint kPaperJoints[] = {core::ClinicalJoint::Hip, core::ClinicalJoint::Knee,
                                                core::ClinicalJoint::Ankle, core::ClinicalJoint::Shoulder,
                                                core::ClinicalJoint::Elbow};
/// At most this many frames are fitted for editing (a few seconds of fitting at most).
inline constexpr int kMaxEditFrames = 20000;
inline constexpr double kPickPixels = 6.0;

/// Margins and rows of the chart (chart::Layout, ChartView.h), from its font.
inline Layout layoutFor(const QFontMetricsF& fm) {
    Layout l;
    l.legend = fm.height() * 1.6;
    l.axis = fm.height() * 1.8;
    l.left = fm.horizontalAdvance(QStringLiteral("-180°")) + 10.0;
    l.right = fm.horizontalAdvance(QStringLiteral("R -180.0°")) + 12.0;
    l.title = fm.height() * 1.2;
    l.gap = fm.height() * 0.4;
    return l;
}

/// `curve` with the keys `selected` moved by (dt, dv); moving right, the rightmost goes first so that no
/// key is held back by a neighbour that moves too.
inline core::Curve movedKeys(core::Curve curve, const std::set<std::size_t>& selected, double dt, double dv) {
    std::vector<std::size_t> order(selected.begin(), selected.end());
    if (dt > 0.0) std::reverse(order.begin(), order.end());
    for (std::size_t i : order) {
        if (i >= curve.size()) continue;
        const core::Key& k = curve.keys()[i];
        curve = core::moveKey(curve, i, k.time + dt, k.value + dv);
    }
    return curve;
}

}  // namespace chart

/// The column ranges of the lanes' curves for one view (see denseColumns).
struct ChartView::CurveCache {
    std::uint64_t analysis = ~std::uint64_t{0};  ///< the analysis generation (see m_analysisGeneration)
    double viewStart = 0.0, viewEnd = 0.0;
    int columns = 0;
    std::vector<std::size_t> offsets;
    std::vector<std::vector<core::ColumnRange>> ranges;
};

/// The curve being edited: a DOF over frames [first, last], its keys in seconds.
struct ChartView::EditState {
    core::DofId dof;
    int first = 0;
    int last = 0;
    core::Curve curve;
    core::Curve atPress;                       ///< the curve when the drag began (Esc goes back to it)
    std::optional<core::EditRegion> before;    ///< the edit layer there before a live drag's first step
    std::pair<int, int> dirty{0, -1};          ///< the frames a live drag has changed so far (empty: none)
    std::vector<double> ghost;                 ///< the DOF's angles at frames [first, last] when editing began
    std::vector<double> fitted;                ///< the fitted curve at those frames (what the keys were fitted to)
    bool ghostIsCaptured = false;              ///< no edit had touched its joint then: the ghost is as captured
    // A gait made from a curve set (a demo, a .cset): the set's curve is edited, over the gait cycle in %,
    // and the whole gait is baked again; its keys show in every cycle.
    bool setMode = false;
    std::string setJoint, setSide, setDof;     ///< the set's entry (side "both": it drives both sides)
    double phasePercent = 0.0;                 ///< where the edited side reads the curve (right of "both": 50)
    double cycleSeconds = 1.0;
    core::Curve startCurve;                    ///< the set's curve when editing began (the ghost)
    std::shared_ptr<const core::CurveSet> setBefore;  ///< the set before a live drag's first step
    /// The ghost's lowest and highest angle (the lane's angle range includes it).
    std::pair<double, double> ghostRange{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
};

}  // namespace kinema::ui
