// openEmulatedSuit: core::suit::SuitEmulator behind the transport interface. In real time the emulator's
// clock is the host's steady clock since opening (reports become readable when they are due, read() waits
// for them up to its timeout); otherwise time is simulated: a read with nothing pending moves the clock on
// to the next frame (or by the whole timeout when the suit is not streaming), so a test or a benchmark
// gets minutes of a suit in a fraction of a second, in the same order and with the same bytes.

#include <algorithm>
#include <chrono>
#include <cstring>
#include <deque>
#include <thread>

#include "core/Translate.h"
#include "io/SuitTransport.h"

namespace kinema::io::suit {
namespace {

namespace cs = core::suit;
constexpr std::int64_t kPollSliceUs = 500;  // real time: how often a waiting read() looks at the clock
constexpr double kMicrosecondsPerSecond = 1e6;

class EmulatedTransport final : public SuitTransport {
public:
    EmulatedTransport(cs::SuitEmulator emulator, bool realTime)
        : m_emulator(std::move(emulator)), m_realTime(realTime), m_start(std::chrono::steady_clock::now()) {
        // The serial number, for info() before the acquisition asks (reading DEVICE_INFO changes nothing).
        cs::Report out{};
        cs::DeviceInfo device;
        if (m_emulator.getFeature(static_cast<std::uint8_t>(cs::ReportId::DeviceInfo), out) > 0 &&
            cs::decodeDeviceInfo(out.data(), out.size(), device) == cs::DecodeError::None)
            m_serial = device.serial;
    }

    int read(std::uint8_t* buffer, std::size_t size, int timeoutMs) override {
        if (m_pending.empty() && m_connected) {
            if (m_realTime)
                waitRealTime(timeoutMs);
            else
                advanceSimulated(timeoutMs);
        }
        if (m_pending.empty()) {
            if (m_connected) return 0;
            m_error = core::format(
                core::translate("kinema::io::SuitEmulatedTransport", "the emulated suit %1 was unplugged"),
                {m_serial});
            return -1;
        }
        const cs::Report& r = m_pending.front();
        const std::size_t n = std::min(size, r.size());
        std::memcpy(buffer, r.data(), n);
        m_pending.pop_front();
        return static_cast<int>(n);
    }

    int getFeature(std::uint8_t id, std::uint8_t* buffer, std::size_t size) override {
        cs::Report out{};
        const int n = m_emulator.getFeature(id, out);
        if (n < 0) {
            m_error =
                core::format(core::translate("kinema::io::SuitEmulatedTransport",
                                             "the emulated suit stalled feature report %1 (Broken pipe)"),
                             {std::to_string(id)});
            return -1;
        }
        const std::size_t copied = std::min({size, out.size(), static_cast<std::size_t>(n)});
        std::memcpy(buffer, out.data(), copied);
        if (id == static_cast<std::uint8_t>(cs::ReportId::DeviceInfo)) {
            cs::DeviceInfo device;
            if (cs::decodeDeviceInfo(out.data(), out.size(), device) == cs::DecodeError::None) m_serial = device.serial;
        }
        return static_cast<int>(copied);
    }

    int sendFeature(const std::uint8_t* data, std::size_t size) override {
        const int n = m_emulator.setFeature(data, size);
        if (n < 0)
            m_error = core::translate("kinema::io::SuitEmulatedTransport",
                                      "the emulated suit stalled a feature report (Broken pipe)");
        return n;
    }

    int write(const std::uint8_t*, std::size_t) override {
        m_error = core::translate("kinema::io::SuitEmulatedTransport", "the suit has no output reports");
        return -1;
    }

    std::string lastError() const override { return m_error; }

    SuitDeviceInfo info() const override {
        SuitDeviceInfo i;
        i.kind = SuitDeviceInfo::Kind::Emulator;
        i.path = "emulator";
        i.serial = m_serial;
        i.manufacturer = "Kinema";
        i.product = "emulated inertial suit";
        i.vendorId = cs::kVendorId;
        i.productId = cs::kProductId;
        i.usagePage = cs::kUsagePage;
        i.usage = cs::kUsage;
        return i;
    }

private:
    void poll(std::uint64_t nowUs) {
        m_batch.clear();
        if (!m_emulator.poll(nowUs, m_batch)) m_connected = false;
        m_pending.insert(m_pending.end(), m_batch.begin(), m_batch.end());
    }

    void waitRealTime(int timeoutMs) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(std::max(timeoutMs, 0));
        for (;;) {
            const auto now = std::chrono::steady_clock::now();
            poll(static_cast<std::uint64_t>(
                std::chrono::duration_cast<std::chrono::microseconds>(now - m_start).count()));
            if (!m_pending.empty() || !m_connected || now >= deadline) return;
            std::this_thread::sleep_for(std::min<std::chrono::steady_clock::duration>(
                deadline - now, std::chrono::microseconds(kPollSliceUs)));
        }
    }

    void advanceSimulated(int timeoutMs) {
        const auto frameUs = static_cast<std::uint64_t>(kMicrosecondsPerSecond / std::max(m_emulator.rateHz(), 1));
        const std::uint64_t until = m_nowUs + static_cast<std::uint64_t>(std::max(timeoutMs, 1)) * 1000u;
        // Step frame by frame up to the timeout: the first step that brings a report ends the read.
        while (m_pending.empty() && m_connected && m_nowUs < until) {
            m_nowUs = std::min(until, m_nowUs + std::max<std::uint64_t>(frameUs, 1));
            poll(m_nowUs);
        }
    }

    cs::SuitEmulator m_emulator;
    bool m_realTime;
    std::chrono::steady_clock::time_point m_start;
    std::uint64_t m_nowUs = 0;  // simulated clock
    bool m_connected = true;
    std::deque<cs::Report> m_pending;
    std::vector<cs::Report> m_batch;
    std::string m_serial;
    std::string m_error;
};

}  // namespace

std::unique_ptr<SuitTransport> openEmulatedSuit(core::suit::SuitEmulator emulator, bool realTime) {
    return std::make_unique<EmulatedTransport>(std::move(emulator), realTime);
}

}  // namespace kinema::io::suit
