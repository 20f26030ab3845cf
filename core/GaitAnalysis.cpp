#include "core/GaitAnalysis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/GaitKinematics.h"
#include "core/SkeletonMetrics.h"
#include "core/Translate.h"

namespace kinema::core {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string formatNumber(double value, int decimals) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    return buffer;
}

std::string scalingText(const HeightEstimate& height) {
    if (height.metresPerUnit <= 0.0)
        return core::format(
            core::translate("kinema::core::GaitAnalysis",
                            "lengths in file units: the length unit could not be guessed (%1)"),
            {height.explanation});
    return core::format(
        core::translate("kinema::core::GaitAnalysis",
                        "lengths in metres: standing height %1 m in the motion (%2)"),
        {formatNumber(height.heightFileUnits * height.metresPerUnit, 2), unitName(height.unit)});
}

}  // namespace

std::size_t GaitAnalysis::cycleCount(Side side) const {
    return static_cast<std::size_t>(
        std::count_if(cycles.begin(), cycles.end(), [side](const GaitCycle& c) { return c.side == side; }));
}

const GaitCycle* GaitAnalysis::cycleAt(Side side, double frame) const {
    for (const GaitCycle& c : cycles)
        if (c.side == side && frame >= c.start && frame < c.end) return &c;
    return nullptr;
}

const GaitParameter* GaitAnalysis::parameter(const std::string& id) const {
    for (const GaitParameter& p : parameters)
        if (p.id == id) return &p;
    return nullptr;
}

GaitAnalysis analyseGait(const Skeleton& skeleton, const Motion& motion, const PoseCache& poses,
                         const ClinicalAnalysis& clinical, const GaitBandSet* bands,
                         const GaitAnalysisOptions& options) {
    GaitAnalysis out;
    const SegmentCalibration& calibration = clinical.calibration;
    const double frameTime = motion.frameTimeSeconds();

    if (clinical.gaitEvents) {
        out.detection = *clinical.gaitEvents;  // found with the clinical analysis, from the same motion
    } else {
        GaitEventOptions eventOptions;
        eventOptions.frameTimeSeconds = frameTime;
        out.detection = detectGaitEvents(skeleton, poses, calibration, eventOptions);
    }
    if (options.events) {
        // The user's events replace the detected ones; what the detection left out still holds.
        out.detection.events = *options.events;
        std::sort(out.detection.events.begin(), out.detection.events.end(),
                  [](const GaitEvent& a, const GaitEvent& b) { return a.frame < b.frame; });
        out.userEvents = true;
        out.detection.messages.clear();
    }
    out.messages = out.detection.messages;
    out.cycles = cyclesFromEvents(out.detection.events, out.detection.excluded);
    if (out.cycles.empty() && out.messages.empty())
        out.messages.push_back(
            out.detection.events.empty()
                ? core::translate("kinema::core::GaitAnalysis",
                                  "no gait cycles: no foot strikes or foot offs were found")
                : core::translate("kinema::core::GaitAnalysis",
                                  "no gait cycles: no foot has two foot strikes with a foot off between"));

    const HeightEstimate height = estimateHeight(skeleton, motion);
    out.metresPerUnit = height.metresPerUnit > 0.0 ? height.metresPerUnit : 1.0;
    out.scaling = scalingText(height);
    if (height.metresPerUnit > 0.0) out.legLengthMetres = meanLegLength(poses, calibration.roles) * height.metresPerUnit;

    out.variables = computeGaitVariables(clinical.angles, poses, calibration,
                                         walkingDirections(poses, calibration, frameTime));
    for (const GaitCycle& cycle : out.cycles) {
        const auto s = static_cast<std::size_t>(cycle.side);
        for (GaitVariable v : kAllGaitVariables)
            out.curves[s][static_cast<std::size_t>(v)].push_back(normaliseCycle(
                out.variables.column(v, cycle.side), kGaitColumnCount, out.variables.frameCount, cycle));
    }
    for (std::size_t s = 0; s < 2; ++s)
        for (std::size_t v = 0; v < static_cast<std::size_t>(kGaitVariableCount); ++v)
            out.statistics[s][v] = cycleStatistics(out.curves[s][v]);

    if (!out.cycles.empty())
        out.parameters = spatioTemporalParameters(skeleton, poses, calibration, out.cycles, frameTime,
                                                  out.metresPerUnit);

    if (bands && !bands->bands.empty()) {
        const GaitBand* band = nullptr;
        if (options.bandId) {
            for (const GaitBand& b : bands->bands)
                if (b.id == *options.bandId) band = &b;
            if (!band) {
                out.messages.push_back(core::format(
                    core::translate(
                        "kinema::core::GaitAnalysis",
                        "gait band '%1' is not in %2; using the band nearest to the walking speed"),
                    {*options.bandId, bands->name}));
            } else {
                out.bandChoice = core::translate("kinema::core::GaitAnalysis", "chosen by the user");
            }
        }
        if (!band) {
            const GaitParameter* speed = out.parameter("walking_speed");
            std::optional<double> metresPerSecond;
            if (speed && std::isfinite(speed->both) && height.metresPerUnit > 0.0) metresPerSecond = speed->both;
            const std::optional<double> leg =
                out.legLengthMetres > 0.0 ? std::optional<double>(out.legLengthMetres) : std::nullopt;
            band = bands->nearest(metresPerSecond, leg);
            out.bandChoice =
                metresPerSecond
                    ? core::format(core::translate("kinema::core::GaitAnalysis",
                                                   "nearest to the measured walking speed %1 m/s"),
                                   {formatNumber(*metresPerSecond, 2)})
                    : core::translate("kinema::core::GaitAnalysis", "as the walking speed is not known");
            if (metresPerSecond && leg && band && band->speedDimensionless && !band->speedMetresPerSecond)
                out.bandChoice = core::format(
                    core::translate("kinema::core::GaitAnalysis",
                                    "%1 (dimensionless %2 with a leg length of %3 m; the band's %4)"),
                    {out.bandChoice,
                     formatNumber(*metresPerSecond / std::sqrt(kGravityMetresPerSecond2 * *leg), 3),
                     formatNumber(*leg, 2), formatNumber(*band->speedDimensionless, 3)});
        }
        if (band) {
            out.band = *band;
            if (!out.cycles.empty()) {
                out.scores = computeGaitScores(out.curves, *band);
                if (out.scores.refused) out.messages.push_back(*out.scores.refused);
            }
        }
    }
    return out;
}

namespace {

void addRow(std::vector<GaitComparisonRow>& rows, std::string id, std::string label, std::string unit,
            double before, double after, bool isScore) {
    GaitComparisonRow row;
    row.id = std::move(id);
    row.label = std::move(label);
    row.unit = std::move(unit);
    row.before = before;
    row.after = after;
    row.difference = after - before;
    row.beyondMcid = isScore && std::isfinite(row.difference) && std::abs(row.difference) > kGpsMcidDeg;
    rows.push_back(std::move(row));
}

template <class Pick>
double scoreOrNaN(const GaitAnalysis& a, Pick pick) {
    if (!a.band || a.scores.refused || a.cycles.empty()) return kNaN;
    return pick(a.scores);
}

}  // namespace

GaitComparison compareGait(const GaitAnalysis& before, const GaitAnalysis& after) {
    GaitComparison out;
    for (const GaitParameter& p : before.parameters) {
        const GaitParameter* q = after.parameter(p.id);
        const double nan = kNaN;
        addRow(out.parameters, p.id + "_left", p.label + " (left)", p.unit, p.left, q ? q->left : nan, false);
        addRow(out.parameters, p.id + "_right", p.label + " (right)", p.unit, p.right, q ? q->right : nan, false);
        addRow(out.parameters, p.id + "_both", p.label, p.unit, p.both, q ? q->both : nan, false);
    }
    const char* sideNames[2] = {"left", "right"};
    for (std::size_t s = 0; s < 2; ++s)
        addRow(out.scores, std::string("gps_") + sideNames[s], std::string("GPS (") + sideNames[s] + ")", "deg",
               scoreOrNaN(before, [s](const GaitScores& g) { return g.sides[s].meanGps; }),
               scoreOrNaN(after, [s](const GaitScores& g) { return g.sides[s].meanGps; }), true);
    addRow(out.scores, "gps", "GPS", "deg", scoreOrNaN(before, [](const GaitScores& g) { return g.overallGps; }),
           scoreOrNaN(after, [](const GaitScores& g) { return g.overallGps; }), true);
    for (std::size_t s = 0; s < 2; ++s)
        for (std::size_t i = 0; i < kGpsVariables.size(); ++i) {
            const GaitVariable v = kGpsVariables[i];
            addRow(out.scores, "gvs_" + std::string(toString(v)) + "_" + sideNames[s],
                   "GVS " + std::string(gaitVariableLabel(v)) + " (" + sideNames[s] + ")", "deg",
                   scoreOrNaN(before, [s, i](const GaitScores& g) { return g.sides[s].meanGvs[i]; }),
                   scoreOrNaN(after, [s, i](const GaitScores& g) { return g.sides[s].meanGvs[i]; }), true);
        }
    return out;
}

}  // namespace kinema::core
