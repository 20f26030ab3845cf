#pragma once
// A set of joint-angle curves keyed by (joint role, side, DOF), with the metadata a .cset file keeps.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/Curve.h"
#include "core/CurveFit.h"

namespace kinema::core {

/// Side value of a curve that drives both the left and the right joint (the paper's five curves).
inline constexpr const char* kSideBoth = "both";

/// Where a curve came from.
struct CurveOrigin {
    enum class Kind { Authored, Fitted };
    Kind kind = Kind::Authored;
    std::string sourceFile;     ///< fitted: the file the samples came from (e.g. a BVH path)
    double toleranceDeg = 0.0;  ///< fitted: the fit tolerance in degrees
};

/// One curve of a set and what is known about it.
struct CurveEntry {
    std::string joint;  ///< joint role, e.g. "knee"
    std::string side;   ///< "left", "right" or "both"
    std::string dof;    ///< degree of freedom, e.g. "flexion"
    Curve curve;
    CurveOrigin origin;
    std::optional<FitStatistics> fit;  ///< statistics of the fit (fitted curves)
    bool edited = false;               ///< changed by hand after fitting: never passes as measured
    /// Unknown JSON members of this curve's object, serialized as one JSON object ("" if none); io keeps
    /// them.
    std::string extraJson;
    /// Unknown JSON members per key, by key id, each a serialized JSON object.
    std::vector<std::pair<std::uint32_t, std::string>> keyExtraJson;
};

/// A curve set: curves plus time base, norm set, cursors, phase lock and description.
class CurveSet {
public:
    /// An empty gait-cycle set.
    CurveSet() = default;
    explicit CurveSet(TimeBase timeBase) : m_timeBase(timeBase) {}

    TimeBase timeBase() const { return m_timeBase; }
    void setTimeBase(TimeBase timeBase) { m_timeBase = timeBase; }

    const std::vector<CurveEntry>& curves() const { return m_curves; }
    /// The entry for (joint, side, dof); a "both" entry matches a "left" or "right" request. nullptr if none.
    const CurveEntry* find(const std::string& joint, const std::string& side, const std::string& dof) const;
    /// Adds an entry or replaces the one with the same (joint, side, dof). Throws kinema::Error when the
    /// curve's time base differs from the set's.
    void set(CurveEntry entry);
    /// Removes the entry for (joint, side, dof); returns whether one existed.
    bool remove(const std::string& joint, const std::string& side, const std::string& dof);

    /// Replaces each "both" entry by a "left" and a "right" entry; the right one is shifted in time by
    /// rightPhaseShift (%, wrapping; 0 keeps it identical, as the paper's shared curves with two cursors).
    CurveSet expandBothSides(double rightPhaseShift = 0.0) const;
    /// True when some entry drives both sides.
    bool hasSharedSides() const;

    const std::string& description() const { return m_description; }
    void setDescription(std::string text) { m_description = std::move(text); }
    /// Name of the ROM norm set the curves are judged against ("" if none).
    const std::string& normSet() const { return m_normSet; }
    void setNormSet(std::string name) { m_normSet = std::move(name); }
    /// Cursor positions (% or s) of the left and right cursor lines.
    double cursorLeft() const { return m_cursorLeft; }
    double cursorRight() const { return m_cursorRight; }
    void setCursors(double left, double right) {
        m_cursorLeft = left;
        m_cursorRight = right;
    }
    /// Phase lock: the right cursor follows the left one at + 50 % of the cycle.
    bool phaseLock() const { return m_phaseLock; }
    void setPhaseLock(bool locked) { m_phaseLock = locked; }
    /// Where the right cursor is under phase lock for a left cursor at `left` (% of cycle, wrapping).
    static double lockedRightCursor(double left);

    /// Unknown JSON members of the set's top-level object, serialized as one JSON object ("" if none).
    const std::string& extraJson() const { return m_extraJson; }
    void setExtraJson(std::string json) { m_extraJson = std::move(json); }

private:
    TimeBase m_timeBase = TimeBase::GaitCyclePercent;
    std::vector<CurveEntry> m_curves;
    std::string m_description;
    std::string m_normSet;
    double m_cursorLeft = 0.0;
    double m_cursorRight = 0.5 * kCyclePercent;
    bool m_phaseLock = false;
    std::string m_extraJson;
};

/// The paper's five joints, each a curve driving both sides: hip, knee, ankle, shoulder, elbow.
std::vector<std::string> paperJointRoles();

}  // namespace kinema::core
