#pragma once
// The one gait analysis every front end calls (the command line's `kinema gait`, the desktop program's
// Gait panel, chart cycle view, timeline and 3D contact marks, and the report): events (detected, or the
// user's), cycles, every gait variable normalised to 0-100 % per cycle with mean and SD per side, the
// spatio-temporal parameters, the band chosen by walking speed and the scores against it (docs/gait.md).
// It starts from the clinical analysis (core/ClinicalAnalysis.h), so its angles are the table's.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/ClinicalAnalysis.h"
#include "core/Gait.h"
#include "core/GaitBand.h"
#include "core/GaitCycles.h"
#include "core/GaitEvents.h"
#include "core/GaitKinematics.h"
#include "core/GaitScores.h"
#include "core/Motion.h"
#include "core/Skeleton.h"

namespace kinema::core {

/// Per side (left, right), per variable: one normalised curve per cycle.
using GaitCurves = std::array<std::array<std::vector<CycleCurve>, kGaitVariableCount>, 2>;

/// What the gait analysis is asked to do.
struct GaitAnalysisOptions {
    /// Events to use instead of detecting them (the user's, read from the sidecar file or edited).
    std::optional<std::vector<GaitEvent>> events;
    /// The band to use by id (e.g. "schwartz2008-free"); default: the set's band nearest to the measured
    /// walking speed.
    std::optional<std::string> bandId;
};

/// Everything the gait analysis found. A value type, immutable once made.
struct GaitAnalysis {
    GaitEventDetection detection;  ///< its events are the user's when GaitAnalysisOptions::events was given
    bool userEvents = false;       ///< the events came from the user (not detected)
    std::vector<GaitCycle> cycles;
    GaitVariableSeries variables;  ///< every frame
    GaitCurves curves;
    std::array<std::array<CycleStatistics, kGaitVariableCount>, 2> statistics{};  ///< mean and SD per side
    std::vector<GaitParameter> parameters;
    double metresPerUnit = 0.0;
    /// Thigh + shank in metres (meanLegLength), which turns the walking speed into the bands' dimensionless
    /// speed; 0 when the unit or the legs are unknown.
    double legLengthMetres = 0.0;
    std::string scaling;              ///< e.g. "lengths in metres: standing height 1.72 m (centimetres)"
    std::optional<GaitBand> band;     ///< the band compared with
    std::string bandChoice;           ///< why this band, e.g. "nearest to the measured speed 1.21 m/s"
    GaitScores scores;
    std::vector<std::string> messages;  ///< the events' messages, then why scores were refused, ...

    /// Cycles of one side.
    std::size_t cycleCount(Side side) const;
    /// The cycle containing `frame` for `side`, or null.
    const GaitCycle* cycleAt(Side side, double frame) const;
    /// A parameter by id, or null.
    const GaitParameter* parameter(const std::string& id) const;
    /// True when there are cycles on at least one side.
    bool hasCycles() const { return !cycles.empty(); }
};

/// The gait analysis of a motion whose clinical analysis is `clinical` (same skeleton, motion and poses).
/// `bands` may be null (then no scores). Never throws for motion that does not walk: it says why in
/// `messages` and leaves the cycles empty.
GaitAnalysis analyseGait(const Skeleton& skeleton, const Motion& motion, const PoseCache& poses,
                         const ClinicalAnalysis& clinical, const GaitBandSet* bands,
                         const GaitAnalysisOptions& options = {});

/// Two sessions of one patient (before, after): the difference of every parameter and score.
struct GaitComparisonRow {
    std::string id, label, unit;
    double before = 0.0, after = 0.0, difference = 0.0;  ///< after - before
    bool beyondMcid = false;  ///< for scores: |difference| > kGpsMcidDeg
};
struct GaitComparison {
    std::vector<GaitComparisonRow> parameters;  ///< per side and both: id "<parameter>_<left|right|both>"
    std::vector<GaitComparisonRow> scores;      ///< GPS left, right, overall; each GVS per side
};
GaitComparison compareGait(const GaitAnalysis& before, const GaitAnalysis& after);

}  // namespace kinema::core
