#pragma once
// Motion data: a frame time and one contiguous frames x channels array.

#include <cstddef>
#include <vector>

namespace kinema::core {

/// Channel values, row-major: value(frame, column). Positions in file units, rotations in degrees.
class Motion {
public:
    Motion() = default;
    Motion(std::size_t frameCount, std::size_t channelCount, double frameTimeSeconds)
        : m_frameTimeSeconds(frameTimeSeconds),
          m_channelCount(channelCount),
          m_values(frameCount * channelCount, 0.0) {}
    Motion(std::vector<double> values, std::size_t channelCount, double frameTimeSeconds)
        : m_frameTimeSeconds(frameTimeSeconds), m_channelCount(channelCount), m_values(std::move(values)) {}

    double frameTimeSeconds() const { return m_frameTimeSeconds; }
    void setFrameTimeSeconds(double seconds) { m_frameTimeSeconds = seconds; }
    std::size_t channelCount() const { return m_channelCount; }
    std::size_t frameCount() const { return m_channelCount == 0 ? m_zeroChannelFrames : m_values.size() / m_channelCount; }
    /// Duration in seconds (frameCount * frameTime).
    double durationSeconds() const { return static_cast<double>(frameCount()) * m_frameTimeSeconds; }

    const double* frame(std::size_t index) const { return m_values.data() + index * m_channelCount; }
    double* frame(std::size_t index) { return m_values.data() + index * m_channelCount; }
    double value(std::size_t frame, std::size_t column) const { return m_values[frame * m_channelCount + column]; }
    double& value(std::size_t frame, std::size_t column) { return m_values[frame * m_channelCount + column]; }

    const std::vector<double>& values() const { return m_values; }
    std::vector<double>& values() { return m_values; }
    /// For skeletons without channels: the number of (empty) frames.
    void setZeroChannelFrames(std::size_t n) { m_zeroChannelFrames = n; }

    bool operator==(const Motion& o) const {
        return m_frameTimeSeconds == o.m_frameTimeSeconds && m_channelCount == o.m_channelCount &&
               m_values == o.m_values && frameCount() == o.frameCount();
    }
    bool operator!=(const Motion& o) const { return !(*this == o); }

private:
    double m_frameTimeSeconds = 1.0 / 30.0;
    std::size_t m_channelCount = 0;
    std::vector<double> m_values;
    std::size_t m_zeroChannelFrames = 0;
};

}  // namespace kinema::core
