// openReplay: a raw report log (io/SuitRawLog.h) played back as a suit. Input reports come out of read() in
// the logged order, at their logged host times (realTime) or as fast as they are read; feature reports in
// the log (the DEVICE_INFO answered at connection) answer getFeature; sendFeature is accepted and ignored
// (the log plays what it holds). The end of the log reads as a disconnect ("the log ended").

#include <algorithm>
#include <chrono>
#include <cstring>
#include <map>
#include <thread>

#include "core/Error.h"
#include "core/Translate.h"
#include "io/SuitRawLog.h"
#include "io/SuitTransport.h"

namespace kinema::io::suit {
namespace {

constexpr std::uint8_t kFirstFeatureId = static_cast<std::uint8_t>(core::suit::ReportId::DeviceInfo);

class ReplayTransport final : public SuitTransport {
public:
    ReplayTransport(const std::filesystem::path& path, bool realTime) : m_path(path), m_realTime(realTime) {
        RawLogContent log = readSuitRawLog(path);
        m_warnings = std::move(log.warnings);
        for (RawReport& r : log.reports) {
            if (r.bytes[0] >= kFirstFeatureId) {
                m_features.emplace(r.bytes[0], r.bytes);
                if (r.bytes[0] == kFirstFeatureId) {
                    core::suit::DeviceInfo device;
                    if (core::suit::decodeDeviceInfo(r.bytes.data(), r.bytes.size(), device) ==
                        core::suit::DecodeError::None)
                        m_serial = device.serial;
                }
            } else {
                m_input.push_back(r);
            }
        }
        // A cut-short tail is said where a user of the transport looks for what went wrong.
        for (const std::string& w : m_warnings)
            m_error = m_error.empty() ? w
                                      : core::format(core::translate("kinema::io::SuitReplay", "%1; %2",
                                                                     "two messages, one after the other"),
                                                     {m_error, w});
        m_start = std::chrono::steady_clock::now();
    }

    int read(std::uint8_t* buffer, std::size_t size, int timeoutMs) override {
        if (m_next >= m_input.size()) {
            m_error =
                core::format(core::translate("kinema::io::SuitReplay", "%1: the log ended after %2 reports"),
                             {m_path.string(), std::to_string(m_input.size())});
            return -1;
        }
        const RawReport& r = m_input[m_next];
        if (m_realTime) {
            const auto due = m_start + std::chrono::microseconds(r.hostTimeUs - m_input.front().hostTimeUs);
            const auto now = std::chrono::steady_clock::now();
            if (due > now) {
                const auto wait = std::min<std::chrono::steady_clock::duration>(due - now,
                                                                                std::chrono::milliseconds(timeoutMs));
                std::this_thread::sleep_for(wait);
                if (due > std::chrono::steady_clock::now()) return 0;
            }
        }
        ++m_next;
        const std::size_t n = std::min(size, r.bytes.size());
        std::memcpy(buffer, r.bytes.data(), n);
        return static_cast<int>(n);
    }

    int getFeature(std::uint8_t id, std::uint8_t* buffer, std::size_t size) override {
        const auto it = m_features.find(id);
        if (it == m_features.end()) {
            m_error = core::format(
                core::translate("kinema::io::SuitReplay", "%1: the log holds no answer to feature report %2"),
                {m_path.string(), std::to_string(id)});
            return -1;
        }
        const std::size_t n = std::min(size, it->second.size());
        std::memcpy(buffer, it->second.data(), n);
        return static_cast<int>(n);
    }

    int sendFeature(const std::uint8_t*, std::size_t size) override { return static_cast<int>(size); }
    int write(const std::uint8_t*, std::size_t size) override { return static_cast<int>(size); }
    std::string lastError() const override { return m_error; }

    SuitDeviceInfo info() const override {
        SuitDeviceInfo i;
        i.kind = SuitDeviceInfo::Kind::Replay;
        i.path = m_path.string();
        i.serial = m_serial;
        i.product = "raw suit log";
        i.vendorId = core::suit::kVendorId;
        i.productId = core::suit::kProductId;
        i.usagePage = core::suit::kUsagePage;
        i.usage = core::suit::kUsage;
        return i;
    }

private:
    std::filesystem::path m_path;
    bool m_realTime;
    std::vector<RawReport> m_input;
    std::map<std::uint8_t, core::suit::Report> m_features;
    std::vector<std::string> m_warnings;
    std::string m_serial;
    std::string m_error;
    std::size_t m_next = 0;
    std::chrono::steady_clock::time_point m_start;
};

}  // namespace

std::unique_ptr<SuitTransport> openReplay(const std::filesystem::path& rawLog, bool realTime) {
    return std::make_unique<ReplayTransport>(rawLog, realTime);
}

}  // namespace kinema::io::suit
