// The streaming BVH recorder (io/SuitRecorder.h).

#include "io/SuitRecorder.h"

#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "core/Error.h"
#include "core/Translate.h"
#include "io/AtomicFile.h"
#include "io/Bvh.h"

namespace kinema::io::suit {
namespace {

namespace cs = core::suit;
constexpr int kCountFieldWidth = 12;  // "Frames: " + the count padded with blanks: up to 10^12 - 1 rows
constexpr char kFramesLine[] = "\nFrames: 0\n";
constexpr double kMicrosecondsPerSecond = 1e6;

void appendNumber(std::string& out, double v) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    out.append(buffer, result.ptr);
}

std::string countField(std::size_t rows) {
    std::string s = std::to_string(rows);
    s.resize(static_cast<std::size_t>(kCountFieldWidth), ' ');
    return s;
}

void addToRanges(RowRanges& ranges, std::size_t row) {
    if (!ranges.empty() && ranges.back().second + 1 == row)
        ranges.back().second = row;
    else
        ranges.emplace_back(row, row);
}

nlohmann::json rangesJson(const RowRanges& ranges) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& [first, last] : ranges) a.push_back({first, last});
    return a;
}

}  // namespace

SuitRecorder::SuitRecorder(std::filesystem::path bvhPath, core::Skeleton skeleton, double frameTimeSeconds,
                           Solve solve, RecordingInfo info, RecorderOptions options)
    : m_path(std::move(bvhPath)),
      m_skeleton(std::move(skeleton)),
      m_frameTime(frameTimeSeconds),
      m_solve(std::move(solve)),
      m_info(std::move(info)),
      m_options(options) {
    if (!(m_frameTime > 0) || !std::isfinite(m_frameTime))
        throw Error(core::format(
            core::translate("kinema::io::SuitRecorder", "%1: the recording's frame time must be positive"),
            {m_path.string()}));
    m_channels = static_cast<std::size_t>(m_skeleton.channelCount());
    m_row.assign(m_channels, 0.0);
    m_lastRow.assign(m_channels, 0.0);
    m_gapRow.assign(m_channels, 0.0);
    m_patchEveryRows = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(m_options.patchEverySeconds / m_frameTime)));
    m_maxInterpolated = static_cast<std::size_t>(std::floor(m_options.maxInterpolatedGapSeconds / m_frameTime + 1e-9));

    std::string header = writeBvhText(m_skeleton, core::Motion(std::vector<double>{}, m_channels, m_frameTime));
    const std::size_t at = header.rfind(kFramesLine);
    if (at == std::string::npos)
        throw Error(core::format(
            core::translate("kinema::io::SuitRecorder", "%1: the BVH writer wrote no \"Frames:\" line"),
            {m_path.string()}));
    const std::size_t field = at + std::strlen("\nFrames: ");
    header.replace(field, 1, countField(0));
    m_countOffset = static_cast<long>(field);

    m_file = std::fopen(m_path.string().c_str(), "w+b");
    if (!m_file)
        failWrite([] {
            return core::translate("kinema::io::SuitRecorder", "%1: cannot create the recording: %2");
        });
    if (std::fwrite(header.data(), 1, header.size(), m_file) != header.size())
        failWrite(
            [] { return core::translate("kinema::io::SuitRecorder", "%1: cannot write the header: %2"); });
    if (std::fflush(m_file) != 0)
        failWrite(
            [] { return core::translate("kinema::io::SuitRecorder", "%1: cannot write the header: %2"); });
    if (m_options.rawLog) m_log = std::make_unique<SuitRawLogWriter>(rawLogPath());
    writeMetadata(false, nullptr);
}

SuitRecorder::~SuitRecorder() {
    if (m_finished) return;
    try {
        checkpoint();
    } catch (const std::exception&) {  // a destructor cannot report; the file keeps what was flushed
    }
    if (m_file) std::fclose(m_file);
}

std::filesystem::path SuitRecorder::rawLogPath() const { return m_path.string() + ".suitlog"; }
std::filesystem::path SuitRecorder::metadataPath() const { return m_path.string() + ".recording.json"; }

void SuitRecorder::failWrite(std::string (*pattern)()) const {
    const int e = errno;  // before the look-up, which may set errno
    throw IoError(core::format(pattern(), {m_path.string(), std::strerror(e)}));
}

void SuitRecorder::writeRow(const double* row, RowFlag flag) {
    m_text.clear();
    for (std::size_t c = 0; c < m_channels; ++c) {
        if (c) m_text += ' ';
        appendNumber(m_text, row[c]);
    }
    m_text += '\n';
    if (std::fwrite(m_text.data(), 1, m_text.size(), m_file) != m_text.size())
        failWrite([] { return core::translate("kinema::io::SuitRecorder", "%1: cannot write a frame: %2"); });
    if (flag != RowFlag::Received) addToRanges(m_ranges[static_cast<std::size_t>(flag)], m_rows);
    ++m_rows;
    if (++m_rowsSincePatch >= m_patchEveryRows) checkpoint();
}

void SuitRecorder::fillGap(const cs::SuitFrame& next, std::size_t missing) {
    if (missing <= m_maxInterpolated) {
        cs::SuitFrame between = next;
        between.complete = false;
        for (std::size_t i = 1; i <= missing; ++i) {
            const double t = static_cast<double>(i) / static_cast<double>(missing + 1);
            for (std::size_t s = 0; s < cs::kSensorCount; ++s)
                between.orientation[s] = glm::slerp(m_last.orientation[s], next.orientation[s], t);
            between.sequence = m_last.sequence + i;
            between.timestampUs = m_last.timestampUs +
                                  static_cast<std::uint64_t>(std::llround(static_cast<double>(i) * m_frameTime * kMicrosecondsPerSecond));
            m_solve(between, m_gapRow.data());
            writeRow(m_gapRow.data(), RowFlag::Interpolated);
        }
    } else {
        for (std::size_t i = 0; i < missing; ++i) writeRow(m_lastRow.data(), RowFlag::Held);
    }
}

const double* SuitRecorder::addFrame(const cs::SuitFrame& frame, std::uint32_t epoch, std::uint64_t hostUs) {
    if (m_finished)
        throw Error(core::format(core::translate("kinema::io::SuitRecorder", "%1: the recording is finished"),
                                 {m_path.string()}));
    std::size_t missing = 0;
    if (!m_haveLast) {
        m_firstSequence = frame.sequence;
        m_epoch = epoch;
        m_epochFirstSequence = frame.sequence;
        m_epochFirstRow = 0;
        m_epochs.push_back({epoch, 0, frame.sequence});
    } else if (epoch != m_epoch) {
        // The device's sequence restarted: measure the gap by the host clock.
        const double gapSeconds = static_cast<double>(hostUs > m_lastHostUs ? hostUs - m_lastHostUs : 0) /
                                  kMicrosecondsPerSecond;
        const long frames = std::lround(gapSeconds / m_frameTime);
        missing = frames > 1 ? static_cast<std::size_t>(frames - 1) : 0;
        m_epoch = epoch;
        m_epochFirstSequence = frame.sequence;
        m_epochFirstRow = m_rows + missing;
        m_epochs.push_back({epoch, m_epochFirstRow, frame.sequence});
    } else {
        const std::uint64_t index = m_epochFirstRow + (frame.sequence - m_epochFirstSequence);
        if (frame.sequence < m_epochFirstSequence || index < m_rows) {
            ++m_dropped;
            return nullptr;
        }
        missing = static_cast<std::size_t>(index - m_rows);
    }
    if (missing > 0 && m_haveLast) fillGap(frame, missing);
    m_solve(frame, m_row.data());
    writeRow(m_row.data(), frame.complete ? RowFlag::Received : RowFlag::Incomplete);
    m_last = frame;
    m_lastRow = m_row;
    m_lastHostUs = hostUs;
    m_haveLast = true;
    return m_lastRow.data();
}

void SuitRecorder::addRawReport(const RawReport& report) {
    if (m_log && !m_finished) m_log->append(report);
}

void SuitRecorder::checkpoint() {
    if (!m_file) return;
    if (m_log) m_log->flush();
    if (m_rows == m_patchedRows) return;
    if (std::fflush(m_file) != 0)
        failWrite(
            [] { return core::translate("kinema::io::SuitRecorder", "%1: cannot write the frames: %2"); });
    const std::string field = countField(m_rows);
    if (std::fseek(m_file, m_countOffset, SEEK_SET) != 0 ||
        std::fwrite(field.data(), 1, field.size(), m_file) != field.size() || std::fflush(m_file) != 0 ||
        std::fseek(m_file, 0, SEEK_END) != 0)
        failWrite([] {
            return core::translate("kinema::io::SuitRecorder", "%1: cannot update the frame count: %2");
        });
    m_patchedRows = m_rows;
    m_rowsSincePatch = 0;
}

void SuitRecorder::finish(const AcquisitionCounters& counters) {
    if (m_finished) return;
    checkpoint();
    const int closed = std::fclose(m_file);
    m_file = nullptr;
    if (closed != 0)
        failWrite(
            [] { return core::translate("kinema::io::SuitRecorder", "%1: cannot close the recording: %2"); });
    if (m_log) m_log->close();
    m_finished = true;
    writeMetadata(true, &counters);
}

void SuitRecorder::writeMetadata(bool complete, const AcquisitionCounters* counters) {
    nlohmann::json j;
    j["format"] = "kinema-suit-recording";
    j["version"] = 1;
    j["bvh"] = m_path.filename().string();
    j["raw_log"] = m_log ? nlohmann::json(rawLogPath().filename().string()) : nlohmann::json(nullptr);
    j["complete"] = complete;
    j["device"] = {{"serial", m_info.deviceSerial}, {"kind", m_info.deviceKind}};
    j["rate_hz"] = m_info.rateHz;
    j["frame_time_s"] = m_frameTime;
    j["height_cm"] = m_info.heightCm;
    j["calibration"] = {{"pose", std::string(cs::toString(m_info.pose))},
                        {"epoch", m_info.calibrationEpoch},
                        {"calibrated_at_sequence", m_info.calibratedAtSequence},
                        {"neutral", "the calibration pose (" + std::string(cs::toString(m_info.pose)) +
                                        ") is the recording's neutral: every joint angle is zero in it"}};
    j["first_sequence"] = m_firstSequence;
    j["frames"] = m_rows;
    j["flagged"] = {{"interpolated", rangesJson(flagged(RowFlag::Interpolated))},
                    {"held", rangesJson(flagged(RowFlag::Held))},
                    {"incomplete", rangesJson(flagged(RowFlag::Incomplete))}};
    j["max_interpolated_gap_s"] = m_options.maxInterpolatedGapSeconds;
    nlohmann::json epochs = nlohmann::json::array();
    for (const auto& e : m_epochs) epochs.push_back({{"epoch", e[0]}, {"first_row", e[1]}, {"first_sequence", e[2]}});
    j["epochs"] = epochs;
    j["dropped_old_frames"] = m_dropped;
    if (counters) {
        j["counters"] = {{"reports", counters->reports},
                         {"frames", counters->frames},
                         {"complete_frames", counters->completeFrames},
                         {"lost_frames", counters->lostFrames},
                         {"crc_errors", counters->crcErrors},
                         {"bad_reports", counters->badReports},
                         {"stale_sensor_samples", counters->staleSensors},
                         {"ring_overflows", counters->ringOverflows},
                         {"raw_log_overflows", counters->rawOverflows},
                         {"reconnects", counters->reconnects},
                         {"rate_hz", counters->rateHz}};
    }
    writeFileAtomically(metadataPath(), j.dump(2) + "\n");
}

}  // namespace kinema::io::suit
