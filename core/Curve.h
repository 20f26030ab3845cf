#pragma once
// A piecewise cubic Bézier curve of one joint angle over time (see docs/curves.md).

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace kinema::core {

/// Length of the periodic gait cycle, in percent.
inline constexpr double kCyclePercent = 100.0;

/// How a key's handles are set. The automatic types are recomputed from the neighbouring keys.
enum class HandleType {
    AutoClamped,  ///< Fritsch-Carlson: slope 0 at a local extremum, else centred slope ≤ 3× smaller secant
    Auto,         ///< centred slope (y_{i+1} − y_{i−1}) / (x_{i+1} − x_{i−1})
    Aligned,      ///< user slope, in and out handles collinear
    Free,         ///< user handles, broken tangent
    Vector,       ///< each handle points at its neighbouring key (the "Linear" handle)
    Flat,         ///< slope 0 on both sides
};

/// Interpolation of the segment that leaves a key.
enum class Interpolation { Cubic, Linear, Constant };

/// Time axis of a curve.
enum class TimeBase {
    GaitCyclePercent,  ///< periodic over [0, 100) %: the last segment wraps to the first key + 100 %
    ClipSeconds,  ///< a whole clip in seconds, constant extrapolation before the first/after the last key
};

/// How handle lengths are treated.
enum class HandleMode {
    Hermite,   ///< handle time offsets are exactly 1/3 of the segment: y(x) is exact without root solving
    Weighted,  ///< free-length handles; time monotonicity is enforced by shortening handles
};

/// A handle's offset from its key: dx in time units (% or s), dy in value units (degrees).
struct HandleOffset {
    double dx = 0.0;
    double dy = 0.0;
};

/// One key of a curve. `in` has dx ≤ 0, `out` has dx ≥ 0.
struct Key {
    std::uint32_t id = 0;  ///< stable identity across edits; 0 asks the Curve to assign one
    double time = 0.0;     ///< % of cycle or seconds
    double value = 0.0;    ///< degrees
    HandleType handleType = HandleType::AutoClamped;
    HandleOffset in{};   ///< offset of the incoming handle (ignored and recomputed for automatic types)
    HandleOffset out{};  ///< offset of the outgoing handle
    Interpolation interpolation = Interpolation::Cubic;  ///< of the segment that leaves this key
};

/// A local extremum of the curve.
struct Extremum {
    double time = 0.0;   ///< % or s
    double value = 0.0;  ///< degrees
    bool isMaximum = false;
};

/// An episode where the curve is outside a band [lo, hi].
struct Excursion {
    bool above = false;       ///< true: above hi, false: below lo
    double entryTime = 0.0;   ///< where the curve leaves the band (% in [0, 100) or s)
    double exitTime = 0.0;    ///< where it comes back; periodic episodes that wrap have exitTime > 100
    double duration = 0.0;    ///< exitTime − entryTime
    double peakExcess = 0.0;  ///< signed: y − hi (> 0) above, y − lo (< 0) below, in degrees
    double peakTime = 0.0;    ///< where the peak excess occurs (% in [0, 100) or s)
};

/// Absolute control points of one segment (x in time units, y in degrees).
struct BezierSegment {
    std::array<double, 4> x{};
    std::array<double, 4> y{};
    Interpolation interpolation = Interpolation::Cubic;
};

/// A piecewise cubic curve y(x). Immutable: edits (core/CurveEdit.h) return new curves.
/// Construction normalises the keys: automatic handles are computed, Hermite handle lengths set to 1/3
/// of the segment, Aligned handles made collinear and, in Weighted mode, handles that would let time
/// run backwards are shortened (each repair is described in repairs()).
class Curve {
public:
    /// An empty periodic curve (evaluates to 0).
    Curve() = default;
    /// Throws kinema::Error when times are not finite and strictly increasing, when a periodic curve has
    /// a time outside [0, 100), or when two keys share an id. Keys with id 0 get fresh ids.
    explicit Curve(TimeBase timeBase, std::vector<Key> keys = {}, HandleMode mode = HandleMode::Hermite);

    TimeBase timeBase() const { return m_timeBase; }
    HandleMode handleMode() const { return m_mode; }
    bool periodic() const { return m_timeBase == TimeBase::GaitCyclePercent; }
    const std::vector<Key>& keys() const { return m_keys; }
    std::size_t size() const { return m_keys.size(); }
    bool empty() const { return m_keys.empty(); }
    /// Human-readable notes on handles repaired during construction (Weighted mode), for load warnings.
    const std::vector<std::string>& repairs() const { return m_repairs; }

    /// Index of the key with this id, if any.
    std::optional<std::size_t> indexOfId(std::uint32_t id) const;
    /// An id not used by any key.
    std::uint32_t nextKeyId() const;
    /// The evaluated domain: [0, 100] when periodic, [first key, last key] for a clip (degenerate when
    /// fewer than two keys).
    std::pair<double, double> domain() const;

    /// Value at time x (degrees). Periodic curves wrap x; clips extrapolate constantly. 0 when empty.
    /// Throws kinema::Error only if the Weighted-mode t(x) solver fails (non-finite data).
    double evaluate(double x) const;
    /// dy/dx at time x (degrees per % or per s); right derivative at keys.
    double derivative(double x) const;
    /// n values at equally spaced times over domain() including both ends.
    std::vector<double> sample(std::size_t n) const;
    /// n values at equally spaced times over [x0, x1] including both ends.
    std::vector<double> sample(std::size_t n, double x0, double x1) const;

    /// Local extrema of the curve, sorted by time (clip ends are not reported).
    std::vector<Extremum> extrema() const;
    /// Exact episodes outside [lo, hi] (degrees), sorted by entry time. Crossings are roots of the
    /// per-segment cubic y(s) − limit, bracketed between its critical points and solved.
    std::vector<Excursion> excursions(double lo, double hi) const;

    /// Number of segments: size() when periodic, size() − 1 for a clip.
    std::size_t segmentCount() const { return m_segments.size(); }
    /// Control points of segment i (from key i to key i+1; periodic last segment ends at key 0 + 100).
    BezierSegment segment(std::size_t i) const;
    /// Effective incoming and outgoing slopes at key i (degrees per time unit).
    std::pair<double, double> keySlopes(std::size_t i) const;

private:
    struct Segment {
        double x0 = 0.0;
        double x3 = 0.0;
        double invDelta = 0.0;
        std::array<double, 4> xControl{};
        std::array<double, 4> yPower{};
        bool linearTime = true;
        Interpolation interpolation = Interpolation::Cubic;
    };

    void validateAndAssignIds();
    void computeHandles();
    void repairMonotonicity();
    void buildSegments();
    std::size_t segmentIndex(double xWrapped) const;
    double wrapTime(double x) const;
    double segmentParameter(const Segment& s, double x) const;
    std::vector<double> criticalTimes() const;

    TimeBase m_timeBase = TimeBase::GaitCyclePercent;
    HandleMode m_mode = HandleMode::Hermite;
    std::vector<Key> m_keys;
    std::vector<Segment> m_segments;
    std::vector<std::string> m_repairs;
};

/// Parses/prints enum names used in files and the UI ("autoClamped", "cubic", …).
const char* toString(HandleType type);
const char* toString(Interpolation interpolation);
std::optional<HandleType> handleTypeFromString(const std::string& name);
std::optional<Interpolation> interpolationFromString(const std::string& name);

}  // namespace kinema::core
