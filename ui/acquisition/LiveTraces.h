#pragma once
// The live angle traces of the Acquisition panel (biofeedback): the last seconds of the clinical angles of
// the suit's pose, one lane per DOF, left red and solid, right blue and dashed (colour is never the only
// cue), against the chosen norm set's range shaded behind each lane. A value outside the range is drawn in
// the table's severity colour and the lane's current value gets its text mark, so the patient and the
// therapist see at once when a joint leaves its normal range.

#include <array>
#include <deque>
#include <memory>
#include <vector>

#include <QWidget>

#include "core/ClinicalAngles.h"
#include "core/NormSet.h"

namespace kinema::ui {

class LiveTraces : public QWidget {
    Q_OBJECT
public:
    explicit LiveTraces(QWidget* parent = nullptr);

    /// The DOFs shown, one lane each (both sides of each). Default: hip, knee and ankle sagittal.
    void setLanes(std::vector<std::pair<core::ClinicalJoint, int>> lanes);
    const std::vector<std::pair<core::ClinicalJoint, int>>& lanes() const { return m_lanes; }
    /// The norm set whose ranges are shaded (null: none).
    void setNormSet(std::shared_ptr<const core::NormSet> norms);
    /// Seconds of history shown (default 10).
    void setWindowSeconds(double seconds);
    double windowSeconds() const { return m_window; }

    /// Appends one frame: `timeSeconds` (increasing; a smaller time starts again) and kAngleColumnCount
    /// clinical angles (NaN where a joint has none).
    void push(double timeSeconds, const double* angles);
    void clear();
    /// Samples held (for tests).
    std::size_t sampleCount() const { return m_samples.size(); }
    /// The newest value of a column (NaN when none).
    double latest(int column) const;

    QSize sizeHint() const override { return {420, 300}; }
    QSize minimumSizeHint() const override { return {220, 150}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    struct Sample {
        double time = 0.0;
        std::array<float, core::kAngleColumnCount> angles{};
    };
    std::vector<std::pair<core::ClinicalJoint, int>> m_lanes;
    std::shared_ptr<const core::NormSet> m_norms;
    std::deque<Sample> m_samples;
    double m_window = 10.0;
};

}  // namespace kinema::ui
