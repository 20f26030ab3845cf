// The suit session's consumer thread (io/SuitSession.h).

#include "io/SuitSession.h"

#include <algorithm>
#include <limits>
#include <chrono>

#include "core/Error.h"
#include "core/SuitSolver.h"
#include "core/Translate.h"

namespace kinema::io::suit {

namespace cs = core::suit;

namespace {
constexpr auto kIdleSleep = std::chrono::microseconds(500);  // nothing in the rings: look again after this
constexpr std::uint64_t kIdleCheckpointUs = 50000;  // no frame for this long (50 ms): flush the recording
constexpr std::uint64_t kLatencyBucketUs = 10;
}  // namespace

struct SuitSession::Command {
    enum Kind { Calibrate, ResetHeading, StartRecording, StopRecording } kind = Calibrate;
    CalibrationRequest calibration;
    RecordingRequest recording;
};

std::string_view toString(SessionState state) {
    switch (state) {
        case SessionState::Idle: return "idle";
        case SessionState::Connecting: return "connecting";
        case SessionState::Streaming: return "streaming";
        case SessionState::Calibrating: return "calibrating";
        case SessionState::Calibrated: return "calibrated";
        case SessionState::Recording: return "recording";
        case SessionState::Disconnected: return "disconnected";
        case SessionState::Ended: return "ended";
        case SessionState::Stopped: return "stopped";
    }
    return "unknown";
}

SuitSession::SuitSession(SuitAcquisition::Opener opener, SessionOptions options)
    : m_options(std::move(options)),
      m_skeleton(cs::makeSuitSkeleton(m_options.heightCm, m_options.lengths)),
      m_acquisition(std::move(opener), m_options.acquisition) {
    m_row.assign(static_cast<std::size_t>(m_skeleton.channelCount()), 0.0);
}

SuitSession::~SuitSession() { stop(); }

double SuitSession::frameTimeSeconds() const { return 1.0 / m_options.acquisition.rateHz; }

void SuitSession::start() {
    if (m_thread.joinable() || m_stop.load()) return;
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_status.state = SessionState::Connecting;
    }
    m_acquisition.start();
    m_thread = std::thread([this] { run(); });
}

void SuitSession::stop() {
    m_stop.store(true, std::memory_order_release);
    if (m_thread.joinable()) m_thread.join();
    m_acquisition.stop();
}

void SuitSession::calibrate(const CalibrationRequest& request) {
    std::lock_guard<std::mutex> lock(m_mutex);
    Command c;
    c.kind = Command::Calibrate;
    c.calibration = request;
    m_commands.push_back(c);
}

void SuitSession::resetHeading() {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_commands.push_back(Command{Command::ResetHeading, {}, {}});
}

void SuitSession::startRecording(const RecordingRequest& request) {
    std::lock_guard<std::mutex> lock(m_mutex);
    Command c;
    c.kind = Command::StartRecording;
    c.recording = request;
    m_commands.push_back(c);
}

void SuitSession::stopRecording() {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_commands.push_back(Command{Command::StopRecording, {}, {}});
}

LatestPose SuitSession::latestPose() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_latest;
}

SessionStatus SuitSession::status() const {
    SessionStatus s;
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        s = m_status;
    }
    // The acquisition's own state wins while it is not streaming (connecting, disconnected, ended).
    const AcquisitionState a = m_acquisition.state();
    if (a == AcquisitionState::Disconnected) s.state = SessionState::Disconnected;
    if (a == AcquisitionState::Connecting && s.state == SessionState::Streaming) s.state = SessionState::Connecting;
    if (s.message.empty()) s.message = m_acquisition.message();
    return s;
}

std::optional<cs::SuitCalibration> SuitSession::calibration() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_publishedCalibration;
}

LatencyStats SuitSession::latency() const {
    LatencyStats stats;
    std::array<std::uint64_t, kLatencyBuckets> counts{};
    for (std::size_t i = 0; i < kLatencyBuckets; ++i) {
        counts[i] = m_latency[i].load(std::memory_order_relaxed);
        stats.count += counts[i];
    }
    stats.maxUs = static_cast<double>(m_latencyMaxUs.load(std::memory_order_relaxed));
    if (stats.count == 0) return stats;
    const auto percentile = [&](double p) {
        const auto target = static_cast<std::uint64_t>(p * static_cast<double>(stats.count - 1)) + 1;
        std::uint64_t seen = 0;
        for (std::size_t i = 0; i < kLatencyBuckets; ++i) {
            seen += counts[i];
            if (seen >= target) return static_cast<double>((i + 1) * kLatencyBucketUs);  // the bucket's upper edge
        }
        return stats.maxUs;
    };
    stats.p50Us = percentile(0.50);
    stats.p99Us = std::min(percentile(0.99), std::max(stats.maxUs, 0.0) + static_cast<double>(kLatencyBucketUs));
    return stats;
}

void SuitSession::noteLatency(std::uint64_t us) {
    const std::size_t bucket = std::min<std::size_t>(static_cast<std::size_t>(us / kLatencyBucketUs), kLatencyBuckets - 1);
    m_latency[bucket].fetch_add(1, std::memory_order_relaxed);
    std::uint64_t max = m_latencyMaxUs.load(std::memory_order_relaxed);
    while (us > max && !m_latencyMaxUs.compare_exchange_weak(max, us, std::memory_order_relaxed)) {
    }
}

void SuitSession::say(std::string message) {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_status.message = std::move(message);
}

void SuitSession::fail(const std::string& what) {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_status.error = what;
    m_status.message = what;
}

void SuitSession::applyCommands() {
    std::vector<Command> commands;
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        commands.swap(m_commands);
    }
    for (const Command& c : commands) {
        switch (c.kind) {
            case Command::Calibrate:
                m_collector = std::make_unique<cs::CalibrationCollector>(c.calibration.pose, c.calibration.seconds,
                                                                         c.calibration.maxMotionDeg,
                                                                         c.calibration.countdownSeconds);
                m_collector->setEpoch(m_acquisition.counters().epoch);
                break;
            case Command::ResetHeading: m_headingResetPending = true; break;
            case Command::StartRecording: {
                if (m_recorder) finishRecording();
                RecordingInfo info;
                info.deviceSerial = m_acquisition.serial();
                info.deviceKind = m_options.deviceKind;
                info.rateHz = m_options.acquisition.rateHz;
                info.heightCm = m_options.heightCm;
                if (m_calibration) {
                    info.pose = m_calibration->pose;
                    info.calibrationEpoch = m_calibration->epoch;
                    info.calibratedAtSequence = m_calibration->calibratedAtSequence;
                }
                m_recorder = std::make_unique<SuitRecorder>(
                    c.recording.bvhPath, m_skeleton, frameTimeSeconds(),
                    [this](const cs::SuitFrame& frame, double* row) { m_solver->solve(frame, row); }, info,
                    m_options.recorder);
                m_recordMaxFrames = c.recording.maxFrames;
                std::lock_guard<std::mutex> lock(m_mutex);
                m_status.recording = true;
                m_status.recordedFrames = 0;
                m_status.message = core::format(
                    m_calibration ? core::translate("kinema::io::SuitSession", "recording to %1")
                                  : core::translate("kinema::io::SuitSession",
                                                    "recording to %1 once the suit is calibrated"),
                    {c.recording.bvhPath.string()});
                break;
            }
            case Command::StopRecording: finishRecording(); break;
        }
    }
}

void SuitSession::finishRecording() {
    if (!m_recorder) return;
    std::unique_ptr<SuitRecorder> recorder = std::move(m_recorder);
    const std::size_t rows = recorder->rows();
    const std::string path = recorder->bvhPath().string();
    // What was not known when the recording was asked for (the serial, the calibration) is known now.
    RecordingInfo info = recorder->info();
    info.deviceSerial = m_acquisition.serial();
    if (m_calibration) {
        info.pose = m_calibration->pose;
        info.calibrationEpoch = m_calibration->epoch;
        info.calibratedAtSequence = m_calibration->calibratedAtSequence;
    }
    recorder->setInfo(info);
    recorder->finish(m_acquisition.counters());
    std::lock_guard<std::mutex> lock(m_mutex);
    m_status.recording = false;
    m_status.recordedFrames = rows;
    ++m_status.recordingsFinished;
    m_status.message = core::format(core::translate("kinema::io::SuitSession", "recorded %1 frames to %2"),
                                    {std::to_string(rows), path});
    if (m_status.state == SessionState::Recording) m_status.state = SessionState::Calibrated;
}

void SuitSession::process(const AcquiredFrame& f) {
    if (m_headingResetPending && m_calibration) {
        m_headingResetPending = false;
        try {
            m_calibration = cs::headingReset(*m_calibration, f.frame);
            if (m_solver) m_solver->setCalibration(*m_calibration);
            {
                std::lock_guard<std::mutex> lock(m_mutex);
                m_publishedCalibration = m_calibration;
            }
            say(core::translate("kinema::io::SuitSession",
                                "heading reset: forward is where the subject faces now"));
        } catch (const cs::CalibrationError& e) {
            say(core::format(core::translate("kinema::io::SuitSession", "the heading could not be reset: %1"),
                             {e.what()}));
        }
    }
    SessionState state = m_recorder && m_solver ? SessionState::Recording
                         : m_solver            ? SessionState::Calibrated
                                               : SessionState::Streaming;
    double progress = 0;
    std::string calibrationMessage;
    if (m_collector) {
        const cs::CalibrationCollector::State s = m_collector->push(f.frame);
        calibrationMessage = m_collector->message();
        progress = m_collector->progress();
        if (s == cs::CalibrationCollector::State::Done) {
            m_calibration = m_collector->result();
            m_calibration->epoch = f.epoch;
            m_collector.reset();
            if (m_solver)
                m_solver->setCalibration(*m_calibration);  // a recalibration: continuity and travel carry on
            else
                m_solver = std::make_unique<cs::SuitSolver>(m_skeleton, *m_calibration);
            progress = 1;
            state = m_recorder ? SessionState::Recording : SessionState::Calibrated;
            std::lock_guard<std::mutex> lock(m_mutex);
            m_publishedCalibration = m_calibration;
        } else if (!m_solver || !m_recorder) {
            state = SessionState::Calibrating;
        }
    }
    const double* row = nullptr;
    if (m_solver) {
        if (m_recorder) {
            row = m_recorder->addFrame(f.frame, f.epoch, f.readHostUs);
            m_checkpointed = false;
        } else {
            m_solver->solve(f.frame, m_row.data());
            row = m_row.data();
        }
        if (row) noteLatency(acquisitionClockUs() - std::min(f.readHostUs, acquisitionClockUs()));
    }
    const std::uint64_t recorded = m_recorder ? m_recorder->rows() : 0;
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        if (row) {
            m_latest.valid = true;
            m_latest.row.assign(row, row + m_skeleton.channelCount());
            m_latest.sequence = f.frame.sequence;
            m_latest.epoch = f.epoch;
            m_latest.counters = m_acquisition.counters();
        }
        // The sensors' state is shown before a calibration too (which sensors answer, which are stale).
        m_latest.status = f.frame.status;
        m_latest.complete = f.frame.complete;
        m_status.state = state;
        ++m_status.framesTaken;
        m_status.calibrationProgress = progress;
        m_status.calibrated = m_calibration.has_value();
        m_status.calibrationEpoch = m_calibration ? m_calibration->epoch : 0;
        if (m_recorder) m_status.recordedFrames = recorded;
        if (!calibrationMessage.empty()) m_status.message = calibrationMessage;
    }
    m_lastFrameHostUs = f.readHostUs;
    if (m_recorder && m_recordMaxFrames > 0 && recorded >= m_recordMaxFrames) finishRecording();
}

void SuitSession::run() noexcept {
    AcquiredFrame frame;
    RawReport raw;
    const auto drainRaw = [&] {
        bool any = false;
        while (m_acquisition.popRawReport(raw)) {
            any = true;
            if (m_recorder) m_recorder->addRawReport(raw);
        }
        return any;
    };
    // At most `limit` frames a pass, so that stop() and new requests are heard even when a producer that
    // never lets the ring empty (an emulator read as fast as it is taken) keeps it full.
    const auto drain = [&](std::size_t limit) {
        bool any = drainRaw();
        for (std::size_t taken = 0; taken < limit && m_acquisition.popFrame(frame); ++taken) {
            any = true;
            // A frame's reports enter the raw ring before the frame enters its ring: log them first, so a
            // recording that ends with this frame has all of its bytes in the log.
            drainRaw();
            process(frame);
        }
        return any;
    };
    try {
        while (!m_stop.load(std::memory_order_acquire)) {
            applyCommands();
            if (drain(m_options.acquisition.frameRingCapacity)) continue;
            const AcquisitionState a = m_acquisition.state();
            if (a == AcquisitionState::Ended || a == AcquisitionState::Stopped) {
                // A replayed log has played out: nothing more will come.
                if (drain(m_options.acquisition.frameRingCapacity)) continue;
                finishRecording();
                std::lock_guard<std::mutex> lock(m_mutex);
                m_status.state = SessionState::Ended;
                m_status.message = m_acquisition.message();
                break;
            }
            if (m_recorder && !m_checkpointed &&
                (a != AcquisitionState::Streaming || acquisitionClockUs() - m_lastFrameHostUs > kIdleCheckpointUs)) {
                m_recorder->checkpoint();
                m_checkpointed = true;
            }
            std::this_thread::sleep_for(kIdleSleep);
        }
        m_acquisition.stop();
        applyCommands();
        drain(std::numeric_limits<std::size_t>::max());  // the producer has stopped: the ring only empties
        finishRecording();
        std::lock_guard<std::mutex> lock(m_mutex);
        if (m_status.state != SessionState::Ended) m_status.state = SessionState::Stopped;
    } catch (const std::exception& e) {
        fail(core::format(core::translate("kinema::io::SuitSession", "the suit session stopped: %1"),
                          {e.what()}));
        try {
            if (m_recorder) m_recorder->checkpoint();
        } catch (const std::exception&) {  // the first error is the one said
        }
        m_recorder.reset();
        m_acquisition.stop();
        std::lock_guard<std::mutex> lock(m_mutex);
        m_status.state = SessionState::Stopped;
        m_status.recording = false;
    }
}

}  // namespace kinema::io::suit
