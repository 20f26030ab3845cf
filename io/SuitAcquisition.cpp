// The acquisition thread (io/SuitAcquisition.h).

#include "io/SuitAcquisition.h"

#include <boost/lockfree/spsc_queue.hpp>
#include <chrono>

#include "core/Error.h"
#include "core/Translate.h"

namespace kinema::io::suit {

namespace cs = core::suit;

namespace {
constexpr std::uint64_t kRateWindowUs = 1000000;  // the measured rate: frames over about a second (1 s)
constexpr double kMicrosecondsPerSecond = 1e6;
}  // namespace

struct SuitAcquisition::Rings {
    Rings(std::size_t frames, std::size_t raw) : frames(frames), raw(raw) {}
    boost::lockfree::spsc_queue<AcquiredFrame> frames;
    boost::lockfree::spsc_queue<RawReport> raw;
};

std::string_view toString(AcquisitionState state) {
    switch (state) {
        case AcquisitionState::Idle: return "idle";
        case AcquisitionState::Connecting: return "connecting";
        case AcquisitionState::Streaming: return "streaming";
        case AcquisitionState::Disconnected: return "disconnected";
        case AcquisitionState::Ended: return "ended";
        case AcquisitionState::Stopped: return "stopped";
    }
    return "unknown";
}

std::uint64_t acquisitionClockUs() {
    return static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch())
            .count());
}

template <class Ring, class Item>
bool SuitAcquisition::pushTo(Ring& ring, const Item& item) {
    if (ring.push(item)) return true;
    if (!m_options.waitWhenFull) return false;
    while (!m_stop.load(std::memory_order_acquire)) {
        std::this_thread::yield();
        if (ring.push(item)) return true;
    }
    return false;
}

SuitAcquisition::SuitAcquisition(Opener opener, AcquisitionOptions options)
    : m_opener(std::move(opener)), m_options(options) {
    if (!m_opener)
        throw Error(core::translate("kinema::io::SuitAcquisition",
                                    "the suit acquisition needs a way to open the device"));
    if (m_options.frameRingCapacity < 2 || m_options.rawRingCapacity < 2)
        throw Error(core::translate("kinema::io::SuitAcquisition",
                                    "the suit acquisition's rings need room for at least two entries"));
    if (m_options.rateHz <= 0)
        throw Error(core::format(
            core::translate("kinema::io::SuitAcquisition", "the suit's rate must be positive, not %1"),
            {std::to_string(m_options.rateHz)}));
    m_rings = std::make_unique<Rings>(m_options.frameRingCapacity, m_options.rawRingCapacity);
    m_assembler = std::make_unique<cs::FrameAssembler>(
        [this](const cs::SuitFrame& frame) {
            AcquiredFrame f;
            f.frame = frame;
            f.readHostUs = m_currentReadUs;
            f.epoch = m_epoch.load(std::memory_order_relaxed);
            // Waiting for room ends without a push only when stop() was asked: not a frame the host lost.
            if (!pushTo(m_rings->frames, f) && !m_stop.load(std::memory_order_acquire))
                m_overflows.fetch_add(1, std::memory_order_relaxed);
            if (!m_rateWindowOpen || frame.timestampUs < m_rateWindowStartUs) {
                m_rateWindowOpen = true;
                m_rateWindowStartUs = frame.timestampUs;
                m_rateWindowFrames = 0;
            } else {
                ++m_rateWindowFrames;
                const std::uint64_t span = frame.timestampUs - m_rateWindowStartUs;
                if (span >= kRateWindowUs) {
                    m_rate.store(static_cast<double>(m_rateWindowFrames) * kMicrosecondsPerSecond /
                                     static_cast<double>(span),
                                 std::memory_order_relaxed);
                    m_rateWindowStartUs = frame.timestampUs;
                    m_rateWindowFrames = 0;
                }
            }
            if (m_state.load(std::memory_order_relaxed) == AcquisitionState::Connecting)
                m_state.store(AcquisitionState::Streaming, std::memory_order_release);
        },
        m_options.reorderWindowFrames);
}

SuitAcquisition::~SuitAcquisition() { stop(); }

void SuitAcquisition::start() {
    if (m_thread.joinable() || m_state.load() != AcquisitionState::Idle) return;
    m_state.store(AcquisitionState::Connecting, std::memory_order_release);
    m_thread = std::thread([this] { run(); });
}

void SuitAcquisition::stop() {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_stop.store(true, std::memory_order_release);
    }
    m_wake.notify_all();
    if (m_thread.joinable()) m_thread.join();
}

bool SuitAcquisition::popFrame(AcquiredFrame& out) { return m_rings->frames.pop(out); }
bool SuitAcquisition::popRawReport(RawReport& out) { return m_rings->raw.pop(out); }

AcquisitionCounters SuitAcquisition::counters() const {
    AcquisitionCounters c;
    c.state = m_state.load(std::memory_order_acquire);
    c.reports = m_reports.load(std::memory_order_relaxed);
    c.frames = m_frames.load(std::memory_order_relaxed);
    c.completeFrames = m_complete.load(std::memory_order_relaxed);
    c.lostFrames = m_lost.load(std::memory_order_relaxed);
    c.crcErrors = m_crc.load(std::memory_order_relaxed);
    c.badReports = m_bad.load(std::memory_order_relaxed);
    c.staleSensors = m_stale.load(std::memory_order_relaxed);
    c.ringOverflows = m_overflows.load(std::memory_order_relaxed);
    c.rawOverflows = m_rawOverflows.load(std::memory_order_relaxed);
    c.reconnects = m_reconnects.load(std::memory_order_relaxed);
    c.epoch = m_epoch.load(std::memory_order_relaxed);
    c.rateHz = m_rate.load(std::memory_order_relaxed);
    return c;
}

std::string SuitAcquisition::message() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_message;
}

std::string SuitAcquisition::serial() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_serial;
}

std::optional<core::suit::StatusReport> SuitAcquisition::deviceStatus() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_deviceStatus;
}

void SuitAcquisition::setMessage(std::string message) {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_message = std::move(message);
}

void SuitAcquisition::publish(const cs::AssemblerCounters& c) {
    m_frames.store(c.frames, std::memory_order_relaxed);
    m_complete.store(c.completeFrames, std::memory_order_relaxed);
    m_lost.store(c.missingFrames, std::memory_order_relaxed);
    m_crc.store(c.crcErrors, std::memory_order_relaxed);
    m_bad.store(c.badReports, std::memory_order_relaxed);
    m_stale.store(c.staleSensorSamples, std::memory_order_relaxed);
}

void SuitAcquisition::waitReconnect() {
    std::unique_lock<std::mutex> lock(m_mutex);
    m_wake.wait_for(lock, std::chrono::milliseconds(m_options.reconnectEveryMs),
                    [this] { return m_stop.load(std::memory_order_acquire); });
}

bool SuitAcquisition::connect() {
    try {
        m_transport = m_opener();
    } catch (const std::exception& e) {
        m_transport.reset();
        setMessage(core::format(core::translate("kinema::io::SuitAcquisition", "cannot open the suit: %1"),
                                {e.what()}));
        return false;
    }
    if (!m_transport) {
        const std::string serial = this->serial();
        const std::string every = std::to_string(m_options.reconnectEveryMs);
        setMessage(
            serial.empty()
                ? core::format(core::translate("kinema::io::SuitAcquisition",
                                               "the suit is not connected; looking for it every %1 ms"),
                               {every})
                : core::format(core::translate("kinema::io::SuitAcquisition",
                                               "the suit %1 is not connected; looking for it every %2 ms"),
                               {serial, every}));
        return false;
    }
    std::string said;
    cs::Report info{};
    const std::uint8_t infoId = static_cast<std::uint8_t>(cs::ReportId::DeviceInfo);
    const int got = m_transport->getFeature(infoId, info.data(), info.size());
    cs::DeviceInfo device;
    const cs::DecodeError e =
        got > 0 ? cs::decodeDeviceInfo(info.data(), static_cast<std::size_t>(got), device) : cs::DecodeError::WrongLength;
    std::string serial = m_transport->info().serial;
    if (got > 0 && e == cs::DecodeError::None) {
        serial = device.serial;
        if (m_options.keepRawReports && static_cast<std::size_t>(got) == cs::kReportSize &&
            !pushTo(m_rings->raw, RawReport{acquisitionClockUs(), info}))
            m_rawOverflows.fetch_add(1, std::memory_order_relaxed);
    } else {
        said = got < 0
                   ? core::format(core::translate("kinema::io::SuitAcquisition",
                                                  "the suit did not answer DEVICE_INFO (%1); carrying on"),
                                  {m_transport->lastError()})
                   : core::format(core::translate("kinema::io::SuitAcquisition",
                                                  "the suit's DEVICE_INFO was refused: %1; carrying on"),
                                  {cs::toString(e)});
    }
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        if (!serial.empty()) m_serial = serial;
    }
    const cs::Report startReport = cs::encodeStreamControl({cs::StreamCommand::Start, m_options.rateHz, false});
    if (m_transport->sendFeature(startReport.data(), startReport.size()) < 0) {
        const std::string refused =
            core::format(core::translate("kinema::io::SuitAcquisition",
                                         "the suit refused STREAM_CONTROL start (%1); reading what it sends"),
                         {m_transport->lastError()});
        said = said.empty() ? refused
                            : core::format(core::translate("kinema::io::SuitAcquisition", "%1; %2",
                                                           "two messages, one after the other"),
                                           {said, refused});
    }
    m_deviceRate.store(m_options.rateHz, std::memory_order_relaxed);
    const std::string rate = std::to_string(m_options.rateHz);
    if (serial.empty())
        setMessage(said.empty() ? core::format(core::translate("kinema::io::SuitAcquisition",
                                                               "connected to the suit at %1 Hz"),
                                               {rate})
                                : core::format(core::translate("kinema::io::SuitAcquisition",
                                                               "connected to the suit: %1"),
                                               {said}));
    else
        setMessage(said.empty() ? core::format(core::translate("kinema::io::SuitAcquisition",
                                                               "connected to suit %1 at %2 Hz"),
                                               {serial, rate})
                                : core::format(core::translate("kinema::io::SuitAcquisition",
                                                               "connected to suit %1: %2"),
                                               {serial, said}));
    return true;
}

void SuitAcquisition::readLoop() {
    cs::Report buffer{};
    while (!m_stop.load(std::memory_order_acquire)) {
        const int n = m_transport->read(buffer.data(), buffer.size(), m_options.readTimeoutMs);
        if (n < 0) return;
        if (n == 0) continue;
        m_currentReadUs = acquisitionClockUs();
        m_reports.fetch_add(1, std::memory_order_relaxed);
        if (m_options.keepRawReports && static_cast<std::size_t>(n) == cs::kReportSize &&
            !pushTo(m_rings->raw, RawReport{m_currentReadUs, buffer}))
            m_rawOverflows.fetch_add(1, std::memory_order_relaxed);
        m_assembler->pushReport(buffer.data(), static_cast<std::size_t>(n));
        publish(m_assembler->counters());
        // A status report (1 Hz): battery, link and sensors for the display; the lock is taken once a second.
        if (buffer[0] == static_cast<std::uint8_t>(cs::ReportId::Status) && m_assembler->lastStatus()) {
            std::lock_guard<std::mutex> lock(m_mutex);
            m_deviceStatus = m_assembler->lastStatus();
        }
    }
}

void SuitAcquisition::run() noexcept {
    try {
        bool connectedBefore = false;
        while (!m_stop.load(std::memory_order_acquire)) {
            if (!connect()) {
                m_state.store(AcquisitionState::Disconnected, std::memory_order_release);
                waitReconnect();
                continue;
            }
            if (connectedBefore) {
                m_assembler->reset();
                m_rateWindowOpen = false;
                m_reconnects.fetch_add(1, std::memory_order_relaxed);
                setMessage(core::format(
                    core::translate(
                        "kinema::io::SuitAcquisition",
                        "%1; reconnected: epoch %2 (the sequence starts again; calibrate again if the "
                        "suit was switched off)"),
                    {message(), std::to_string(m_epoch.load() + 1)}));
            }
            connectedBefore = true;
            m_epoch.fetch_add(1, std::memory_order_relaxed);
            m_state.store(AcquisitionState::Connecting, std::memory_order_release);
            readLoop();
            if (m_stop.load(std::memory_order_acquire)) break;
            const std::string why = m_transport->lastError();
            const bool replay = m_transport->info().kind == SuitDeviceInfo::Kind::Replay;
            m_transport.reset();
            m_assembler->flush();
            publish(m_assembler->counters());
            if (replay) {
                setMessage(core::format(
                    core::translate("kinema::io::SuitAcquisition", "the replayed log ended: %1"), {why}));
                m_state.store(AcquisitionState::Ended, std::memory_order_release);
                return;
            }
            const std::string serial = this->serial();
            const std::string every = std::to_string(m_options.reconnectEveryMs);
            setMessage(
                serial.empty()
                    ? core::format(core::translate("kinema::io::SuitAcquisition",
                                                   "the suit was disconnected (%1); looking for it again "
                                                   "every %2 ms"),
                                   {why, every})
                    : core::format(
                          core::translate("kinema::io::SuitAcquisition",
                                          "suit %1 was disconnected (%2); looking for it again every "
                                          "%3 ms"),
                          {serial, why, every}));
            m_state.store(AcquisitionState::Disconnected, std::memory_order_release);
            waitReconnect();
        }
        if (m_transport) {
            const cs::Report stopReport = cs::encodeStreamControl({cs::StreamCommand::Stop, 0, false});
            if (m_transport->sendFeature(stopReport.data(), stopReport.size()) < 0)
                setMessage(core::format(
                    core::translate("kinema::io::SuitAcquisition",
                                    "%1; stopped, but the suit refused STREAM_CONTROL stop (%2)"),
                    {message(), m_transport->lastError()}));
            m_transport.reset();
        }
        m_assembler->flush();
        publish(m_assembler->counters());
        m_state.store(AcquisitionState::Stopped, std::memory_order_release);
    } catch (const std::exception& e) {
        m_transport.reset();
        setMessage(core::format(
            core::translate("kinema::io::SuitAcquisition", "the acquisition stopped on an error: %1"),
            {e.what()}));
        m_state.store(AcquisitionState::Stopped, std::memory_order_release);
    } catch (...) {
        m_transport.reset();
        setMessage(
            core::translate("kinema::io::SuitAcquisition", "the acquisition stopped on an unknown error"));
        m_state.store(AcquisitionState::Stopped, std::memory_order_release);
    }
}

}  // namespace kinema::io::suit
