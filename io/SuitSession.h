#pragma once
// A suit session: the acquisition thread (io/SuitAcquisition.h) and one consumer thread that takes its
// frames and turns them into poses: calibration (core::suit::CalibrationCollector) -> solver
// (core::suit::SuitSolver, rows of the suit skeleton) -> recorder (io/SuitRecorder.h, BVH + raw log +
// metadata). Used by `kinema record` and by the program's Acquisition panel, which polls latestPose() on a
// 60 Hz timer: the newest solved row and the counters of its frame, never one signal per report.
//
// Requests (calibrate, resetHeading, startRecording, stopRecording) may be made at any time from any one
// controlling thread, also before start(): they are applied by the consumer before the next frame it takes,
// in the order made. Requests made before start() therefore act on the very first frame, so a scripted
// session (calibrate, then record N frames) does the same on the same stream every time: a replayed log
// gives the same BVH as the recording it was logged beside. A recording asked for before a calibration
// exists waits for it: its raw log starts at once (so the log holds the calibration too), its rows start at
// the first frame solved. After a reconnection (a new epoch) the solver keeps the calibration (the sensors
// stay on their straps) and the message says to calibrate again if the suit was switched off.
// No exception leaves the consumer thread: an error ends the recording (what was written stays valid) and
// becomes the message.

#include <array>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/Skeleton.h"
#include "core/SuitBody.h"
#include "core/SuitCalibration.h"
#include "io/SuitAcquisition.h"
#include "io/SuitRecorder.h"

namespace kinema::core::suit {
class SuitSolver;
}

namespace kinema::io::suit {

struct SessionOptions {
    AcquisitionOptions acquisition;
    double heightCm = 175.0;                  ///< the suit skeleton (core::suit::makeSuitSkeleton)
    core::suit::SegmentLengths lengths;
    RecorderOptions recorder;
    std::string deviceKind = "hid";           ///< for the metadata: "hid", "emulator", "replay"
};

struct CalibrationRequest {
    core::suit::CalibrationPose pose = core::suit::CalibrationPose::NPose;
    double seconds = 3.0;           ///< of standing still
    double countdownSeconds = 0.0;  ///< device time before collecting starts
    double maxMotionDeg = 3.0;      ///< the stillness check
};

struct RecordingRequest {
    std::filesystem::path bvhPath;
    std::uint64_t maxFrames = 0;    ///< stop by itself after this many rows (0: at stopRecording / stop)
};

enum class SessionState : std::uint8_t {
    Idle, Connecting, Streaming, Calibrating, Calibrated, Recording, Disconnected, Ended, Stopped
};
std::string_view toString(SessionState state);

/// Read-to-pose latency: from the host read that completed a frame to its solved row being available.
struct LatencyStats {
    std::uint64_t count = 0;
    double p50Us = 0, p99Us = 0, maxUs = 0;
};

/// What latestPose() gives the GUI.
struct LatestPose {
    bool valid = false;             ///< a solved row exists
    std::vector<double> row;        ///< the suit skeleton's channels
    std::uint64_t sequence = 0;     ///< device sequence of the frame
    std::uint32_t epoch = 0;
    /// Per-sensor status bits of the newest frame taken, solved or not (so also before a calibration).
    std::array<std::uint8_t, core::suit::kSensorCount> status{};
    bool complete = false;          ///< the newest frame taken had all its chunks
    AcquisitionCounters counters;   ///< as the frame was taken
};

/// The session's state for a status line.
struct SessionStatus {
    SessionState state = SessionState::Idle;
    std::string message;             ///< the latest thing worth saying (acquisition, calibration, recording)
    double calibrationProgress = 0;  ///< 0..1 while calibrating
    bool calibrated = false;
    std::uint32_t calibrationEpoch = 0;
    bool recording = false;
    std::uint64_t recordedFrames = 0;
    std::uint64_t recordingsFinished = 0;
    std::uint64_t framesTaken = 0;   ///< frames the consumer took from the ring
    std::string error;               ///< set when the consumer hit an error (e.g. a full disk)
};

class SuitSession {
public:
    SuitSession(SuitAcquisition::Opener opener, SessionOptions options = {});
    ~SuitSession();  ///< stop()
    SuitSession(const SuitSession&) = delete;
    SuitSession& operator=(const SuitSession&) = delete;

    void start();
    /// Stops the acquisition, takes the frames still in the ring, finishes a recording, joins.
    void stop();

    void calibrate(const CalibrationRequest& request);
    void resetHeading();
    void startRecording(const RecordingRequest& request);
    void stopRecording();

    LatestPose latestPose() const;
    SessionStatus status() const;
    AcquisitionCounters counters() const { return m_acquisition.counters(); }
    /// The suit's newest status report (battery, link, sensors present), once one arrived.
    std::optional<core::suit::StatusReport> deviceStatus() const { return m_acquisition.deviceStatus(); }
    LatencyStats latency() const;
    /// The calibration in use, when there is one.
    std::optional<core::suit::SuitCalibration> calibration() const;
    const core::Skeleton& skeleton() const { return m_skeleton; }
    double frameTimeSeconds() const;

private:
    struct Command;
    void run() noexcept;
    void applyCommands();
    void process(const AcquiredFrame& f);
    void finishRecording();
    void noteLatency(std::uint64_t us);
    void say(std::string message);
    void fail(const std::string& what);

    SessionOptions m_options;
    core::Skeleton m_skeleton;
    SuitAcquisition m_acquisition;
    std::thread m_thread;
    std::atomic<bool> m_stop{false};

    // Consumer thread only.
    std::unique_ptr<core::suit::CalibrationCollector> m_collector;
    std::optional<core::suit::SuitCalibration> m_calibration;
    std::unique_ptr<core::suit::SuitSolver> m_solver;
    std::unique_ptr<SuitRecorder> m_recorder;
    std::uint64_t m_recordMaxFrames = 0;
    bool m_headingResetPending = false;
    std::vector<double> m_row;
    std::uint64_t m_lastFrameHostUs = 0;
    bool m_checkpointed = true;

    mutable std::mutex m_mutex;  // the requests, the latest pose, the status
    std::vector<Command> m_commands;
    LatestPose m_latest;
    SessionStatus m_status;
    std::optional<core::suit::SuitCalibration> m_publishedCalibration;

    static constexpr std::size_t kLatencyBuckets = 10000;  // 10 µs each: up to 100 ms
    std::array<std::atomic<std::uint64_t>, kLatencyBuckets> m_latency{};
    std::atomic<std::uint64_t> m_latencyMaxUs{0};
};

}  // namespace kinema::io::suit
