#pragma once
// Recording a suit session to BVH as it streams (docs/suit-protocol.md "Pipeline"), on the suit skeleton
// (core::suit::makeSuitSkeleton), with the raw report log `OUT.bvh.suitlog` (io/SuitRawLog.h) and the
// metadata `OUT.bvh.recording.json` beside it.
//
// Rows are indexed by device sequence, relative to the first frame recorded: row k is device frame
// first + k, whenever it arrived. A gap (frames the device sent none of, or lost on the way) never shifts
// later frames: up to maxInterpolatedGapSeconds (0.25 s) the missing frames are made by slerping every
// sensor between the frames on either side and solving them ("interpolated"); a longer gap repeats the last
// row ("held"), since half a second of invented movement would be read as movement. Frames that arrived
// with a stale sensor are kept and flagged "incomplete". After a reconnection (a new epoch, the device's
// sequence restarts) the gap is measured by the host clock instead and filled the same way.
//
// The header's "Frames:" value is a fixed-width field (the count, padded with blanks), rewritten in place
// whenever rows have been flushed (every patchEverySeconds of frames, when the session has nothing to do,
// and at finish), so an unplug or a crash leaves a BVH that io::readBvhFile opens: its declared count is
// then at most the rows present (never more), which the reader accepts with a warning ("declares Frames: N
// but has M complete frame rows; all M were loaded"); a row cut in half is dropped with a warning.
//
// Metadata (JSON, written when recording starts with "complete": false, and again by finish()):
// {"format": "kinema-suit-recording", "version": 1, "bvh", "raw_log", "complete", "device": {"serial",
// "kind"}, "rate_hz", "frame_time_s", "height_cm", "calibration": {"pose", "epoch", "calibrated_at_sequence",
// "neutral"}, "first_sequence", "frames", "flagged": {"interpolated": [[first, last], ...], "held", "incomplete"}
// (0-based rows, inclusive), "epochs": [{"epoch", "first_row", "first_sequence"}], "counters": {...}}.

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/Skeleton.h"
#include "core/SuitBody.h"
#include "core/SuitFrames.h"
#include "io/SuitAcquisition.h"
#include "io/SuitRawLog.h"

namespace kinema::io::suit {

/// What the metadata says about the session.
struct RecordingInfo {
    std::string deviceSerial;
    std::string deviceKind = "hid";  ///< "hid", "emulator", "replay"
    int rateHz = 120;
    double heightCm = 0;
    core::suit::CalibrationPose pose = core::suit::CalibrationPose::NPose;
    std::uint32_t calibrationEpoch = 0;
    std::uint64_t calibratedAtSequence = 0;
};

struct RecorderOptions {
    double maxInterpolatedGapSeconds = 0.25;  ///< longer gaps are held
    double patchEverySeconds = 0.5;           ///< of recorded frames: flush + rewrite the frame count
    bool rawLog = true;                       ///< write OUT.bvh.suitlog (addRawReport)
};

/// Why a row is flagged.
enum class RowFlag : std::uint8_t { Received, Incomplete, Interpolated, Held };

/// Inclusive row ranges.
using RowRanges = std::vector<std::pair<std::size_t, std::size_t>>;

class SuitRecorder {
public:
    /// Solves one frame into a row of the suit skeleton's channels (the session's SuitSolver).
    using Solve = std::function<void(const core::suit::SuitFrame& frame, double* row)>;

    /// Creates OUT.bvh (the header), OUT.bvh.suitlog and OUT.bvh.recording.json. Throws kinema::IoError
    /// naming the file that cannot be written.
    SuitRecorder(std::filesystem::path bvhPath, core::Skeleton skeleton, double frameTimeSeconds, Solve solve,
                 RecordingInfo info, RecorderOptions options = {});
    ~SuitRecorder();  ///< flushes what it can (finish() not called: "complete": false stays)
    SuitRecorder(const SuitRecorder&) = delete;
    SuitRecorder& operator=(const SuitRecorder&) = delete;

    /// Records one frame (after filling the gap before it). Returns the frame's solved row, or null when
    /// the frame is older than one recorded already (dropped). Throws kinema::IoError on a write error.
    const double* addFrame(const core::suit::SuitFrame& frame, std::uint32_t epoch, std::uint64_t hostUs);
    /// Appends a raw report to the log (when RecorderOptions::rawLog).
    void addRawReport(const RawReport& report);
    /// Flushes the rows and the log and rewrites the frame count (cheap when nothing is new).
    void checkpoint();
    /// Last checkpoint, the metadata with these counters and "complete": true; closes the files.
    void finish(const AcquisitionCounters& counters);
    bool finished() const { return m_finished; }
    /// What the metadata will say about the session (finish() writes it).
    const RecordingInfo& info() const { return m_info; }
    void setInfo(const RecordingInfo& info) { m_info = info; }

    std::size_t rows() const { return m_rows; }
    std::size_t rowsOnDisk() const { return m_patchedRows; }  ///< the frame count as last written
    const RowRanges& flagged(RowFlag flag) const { return m_ranges[static_cast<std::size_t>(flag)]; }
    std::size_t droppedFrames() const { return m_dropped; }
    const std::filesystem::path& bvhPath() const { return m_path; }
    std::filesystem::path rawLogPath() const;
    std::filesystem::path metadataPath() const;

private:
    void writeRow(const double* row, RowFlag flag);
    void fillGap(const core::suit::SuitFrame& next, std::size_t missing);
    void writeMetadata(bool complete, const AcquisitionCounters* counters);
    /// Throws IoError(pattern() with the path as %1 and strerror(errno) as %2); errno is read first, then
    /// pattern() looks the sentence up (core/Translate.h).
    [[noreturn]] void failWrite(std::string (*pattern)()) const;

    std::filesystem::path m_path;
    core::Skeleton m_skeleton;
    double m_frameTime;
    Solve m_solve;
    RecordingInfo m_info;
    RecorderOptions m_options;
    std::FILE* m_file = nullptr;
    std::unique_ptr<SuitRawLogWriter> m_log;
    long m_countOffset = 0;       // byte offset of the "Frames:" field
    std::size_t m_channels = 0;
    std::size_t m_rows = 0, m_patchedRows = 0, m_rowsSincePatch = 0, m_patchEveryRows = 1;
    std::size_t m_maxInterpolated = 0;
    std::size_t m_dropped = 0;
    bool m_haveLast = false;
    core::suit::SuitFrame m_last;
    std::vector<double> m_lastRow, m_row, m_gapRow;
    std::uint32_t m_epoch = 0;
    std::uint64_t m_epochFirstSequence = 0;
    std::size_t m_epochFirstRow = 0;
    std::uint64_t m_lastHostUs = 0;
    std::uint64_t m_firstSequence = 0;
    std::vector<std::array<std::uint64_t, 3>> m_epochs;  // epoch, first row, first sequence
    std::array<RowRanges, 4> m_ranges;
    std::string m_text;
    bool m_finished = false;
};

}  // namespace kinema::io::suit
