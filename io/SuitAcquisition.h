#pragma once
// The suit's acquisition thread (docs/suit-protocol.md "Pipeline"). One thread owns the transport (hidapi
// wants every call on a device from one thread, hidraw keeps only 64 reports queued): it does nothing but
// read with a short timeout, decode and assemble (core::suit::FrameAssembler) and push each frame into a
// lock-free single-producer/single-consumer ring (boost::lockfree::spsc_queue), and each raw report into a
// second ring for the log. Nothing it does waits on the consumer: a full ring drops (counted), never blocks.
//
// On connection it reads DEVICE_INFO and starts streaming at the rate asked for (a stalled or failed
// feature request is said in the message and the thread carries on reading); on stop it sends STOP. When
// the device goes (read() = −1) it closes it and calls the Opener again every reconnectEveryMs until the
// suit (found by its serial number) is back, then resets the assembler: a new epoch (counted, said, and
// carried by every frame after it), since the device's sequence and clock may restart. A replayed log that
// ends is not reopened: the state becomes Ended. No exception leaves the thread: errors become the state
// and the message.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

#include "core/SuitFrames.h"
#include "io/SuitRawLog.h"
#include "io/SuitTransport.h"

namespace kinema::io::suit {

enum class AcquisitionState : std::uint8_t {
    Idle,          ///< not started
    Connecting,    ///< opening the device / configuring it / waiting for its first frame
    Streaming,     ///< frames arrive
    Disconnected,  ///< the device went (or could not be opened): looking for it again
    Ended,         ///< a replayed log played to its end
    Stopped        ///< stop() was called
};
std::string_view toString(AcquisitionState state);  ///< "connecting", "streaming", ...

struct AcquisitionOptions {
    int rateHz = 120;              ///< asked of the device at connection (STREAM_CONTROL start)
    int readTimeoutMs = 5;         ///< read() timeout: how long stop() may wait for the thread
    int reconnectEveryMs = 500;    ///< how often the Opener is called again after a disconnect
    std::size_t frameRingCapacity = 4096;     ///< frames (34 s at 120 Hz)
    std::size_t rawRingCapacity = 16384;      ///< raw reports (45 s of 3 chunks at 120 Hz)
    bool keepRawReports = true;    ///< push raw reports into the second ring (for the raw log)
    int reorderWindowFrames = 4;   ///< the assembler's window
    /// Wait for room instead of dropping when a ring is full. Only for transports that are not a device
    /// (an emulator read as fast as it goes, a log replayed at once), whose reader would otherwise outrun
    /// any consumer: a real suit must never wait (hidraw drops what is not read).
    bool waitWhenFull = false;
};

/// A frame as the consumer receives it.
struct AcquiredFrame {
    core::suit::SuitFrame frame;
    std::uint64_t readHostUs = 0;  ///< host steady clock (µs, AcquisitionClock) of the read that completed it
    std::uint32_t epoch = 1;       ///< 1 for the first connection, +1 per reconnection
};

/// A snapshot of the counters (each read from its own atomic: consistent enough for a display).
struct AcquisitionCounters {
    AcquisitionState state = AcquisitionState::Idle;
    std::uint64_t reports = 0;        ///< reports read
    std::uint64_t frames = 0;         ///< frames assembled (pushed or dropped)
    std::uint64_t completeFrames = 0;
    std::uint64_t lostFrames = 0;     ///< sequence gaps: frames the device sent none of (lost on the way)
    std::uint64_t crcErrors = 0;
    std::uint64_t badReports = 0;     ///< refused for a reason other than the CRC
    std::uint64_t staleSensors = 0;   ///< sensor samples marked stale
    std::uint64_t ringOverflows = 0;  ///< frames the consumer did not take in time (lost by the host)
    std::uint64_t rawOverflows = 0;   ///< raw reports dropped from the log's ring
    std::uint64_t reconnects = 0;
    std::uint32_t epoch = 0;          ///< 0 before the first connection
    double rateHz = 0;                ///< frames per second of device time, over the last second or so
};

/// The host clock the acquisition stamps reads with: steady clock, µs.
std::uint64_t acquisitionClockUs();

class SuitAcquisition {
public:
    /// Opens the device (again, after a disconnect: it should find it by serial number); null when it is
    /// not there. It may throw; the message is kept and it is called again later.
    using Opener = std::function<std::unique_ptr<SuitTransport>()>;

    SuitAcquisition(Opener opener, AcquisitionOptions options = {});
    ~SuitAcquisition();  ///< stop()
    SuitAcquisition(const SuitAcquisition&) = delete;
    SuitAcquisition& operator=(const SuitAcquisition&) = delete;

    /// Starts the thread (once).
    void start();
    /// Stops streaming (STOP to the device), flushes the assembler into the ring and joins the thread.
    void stop();
    bool running() const { return m_thread.joinable(); }

    /// Consumer side (one consumer thread): the oldest frame not taken yet.
    bool popFrame(AcquiredFrame& out);
    /// Consumer side (one consumer thread, may be the same): the oldest raw report not taken yet.
    bool popRawReport(RawReport& out);

    AcquisitionCounters counters() const;
    AcquisitionState state() const { return m_state.load(std::memory_order_acquire); }
    /// The last thing worth telling the user ("connected to KEMU-0001 ...", "disconnected: ...").
    std::string message() const;
    /// The connected device as it described itself (DEVICE_INFO), when it answered.
    std::string serial() const;
    /// The suit's newest status report (battery, link, sensors present), once one arrived.
    std::optional<core::suit::StatusReport> deviceStatus() const;
    int deviceRateHz() const { return m_deviceRate.load(std::memory_order_relaxed); }

private:
    struct Rings;
    void run() noexcept;
    bool connect();
    void readLoop();
    void publish(const core::suit::AssemblerCounters& c);
    void setMessage(std::string message);
    void waitReconnect();
    template <class Ring, class Item>
    bool pushTo(Ring& ring, const Item& item);

    Opener m_opener;
    AcquisitionOptions m_options;
    std::unique_ptr<Rings> m_rings;
    std::unique_ptr<SuitTransport> m_transport;        // acquisition thread only
    std::unique_ptr<core::suit::FrameAssembler> m_assembler;  // acquisition thread only
    std::uint64_t m_currentReadUs = 0;                 // acquisition thread only
    std::uint64_t m_rateWindowStartUs = 0, m_rateWindowFrames = 0;  // acquisition thread only (device µs)
    bool m_rateWindowOpen = false;
    std::thread m_thread;
    std::atomic<bool> m_stop{false};
    std::atomic<AcquisitionState> m_state{AcquisitionState::Idle};
    std::atomic<std::uint64_t> m_reports{0}, m_frames{0}, m_complete{0}, m_lost{0}, m_crc{0}, m_bad{0},
        m_stale{0}, m_overflows{0}, m_rawOverflows{0}, m_reconnects{0};
    std::atomic<std::uint32_t> m_epoch{0};
    std::atomic<double> m_rate{0};
    std::atomic<int> m_deviceRate{0};
    mutable std::mutex m_mutex;  // message, serial, the reconnect wait
    std::condition_variable m_wake;
    std::string m_message;
    std::string m_serial;
    std::optional<core::suit::StatusReport> m_deviceStatus;
};

}  // namespace kinema::io::suit
