// The raw report log (format in io/SuitRawLog.h).

#include "io/SuitRawLog.h"

#include <cerrno>
#include <cstring>

#include "core/Error.h"
#include "core/Translate.h"
#include "io/AtomicFile.h"

namespace kinema::io::suit {
namespace {

constexpr std::size_t kMagicSize = sizeof kRawLogMagic;
constexpr std::size_t kVersionOffset = 8;
constexpr std::size_t kReportSizeOffset = 10;
constexpr std::size_t kStartOffset = 16;

void putU16(std::string& out, std::uint16_t v) {
    out.push_back(static_cast<char>(v & 0xFFu));
    out.push_back(static_cast<char>(v >> 8));
}

void putU32(std::string& out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
}

void putU64(std::string& out, std::uint64_t v) {
    for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
}

std::uint64_t getLe(const unsigned char* p, int bytes) {
    std::uint64_t v = 0;
    for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | p[i];
    return v;
}

std::string header(std::uint64_t startedUnixUs) {
    std::string out(kRawLogMagic, kMagicSize);
    putU16(out, kRawLogVersion);
    putU16(out, static_cast<std::uint16_t>(core::suit::kReportSize));
    putU32(out, 0);
    putU64(out, startedUnixUs);
    return out;
}

void appendRecord(std::string& out, std::uint64_t timeUs, const core::suit::Report& bytes) {
    putU64(out, timeUs);
    out.append(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

// "FILE: offset N: what" (where in the file, then what is wrong there).
std::string atOffset(const std::filesystem::path& path, std::size_t offset, const std::string& what) {
    return core::format(core::translate("kinema::io::SuitRawLog", "%1: offset %2: %3"),
                        {path.string(), std::to_string(offset), what});
}

[[noreturn]] void failAt(const std::filesystem::path& path, std::size_t offset, const std::string& what) {
    throw Error(atOffset(path, offset, what));
}

}  // namespace

RawLogContent readSuitRawLog(const std::filesystem::path& path) {
    const std::string data = readWholeFile(path);
    const auto* p = reinterpret_cast<const unsigned char*>(data.data());
    if (data.size() < kRawLogHeaderSize || std::memcmp(p, kRawLogMagic, kMagicSize) != 0)
        failAt(path, 0,
               core::translate(
                   "kinema::io::SuitRawLog",
                   "not a Kinema raw suit log (it does not begin with \"KSUITLOG\" and a 24-byte header)"));
    const auto version = static_cast<std::uint16_t>(getLe(p + kVersionOffset, 2));
    if (version != kRawLogVersion)
        failAt(path, kVersionOffset,
               core::format(
                   core::translate("kinema::io::SuitRawLog",
                                   "raw log version %1 is not supported (this Kinema reads version %2)"),
                   {std::to_string(version), std::to_string(kRawLogVersion)}));
    const auto reportSize = static_cast<std::size_t>(getLe(p + kReportSizeOffset, 2));
    if (reportSize != core::suit::kReportSize)
        failAt(
            path, kReportSizeOffset,
            core::format(core::translate("kinema::io::SuitRawLog", "reports of %1 bytes; the suit's are %2"),
                         {std::to_string(reportSize), std::to_string(core::suit::kReportSize)}));
    RawLogContent content;
    content.startedUnixUs = getLe(p + kStartOffset, 8);
    const std::size_t body = data.size() - kRawLogHeaderSize;
    const std::size_t records = body / kRawLogRecordSize;
    content.reports.resize(records);
    for (std::size_t i = 0; i < records; ++i) {
        const unsigned char* r = p + kRawLogHeaderSize + i * kRawLogRecordSize;
        content.reports[i].hostTimeUs = getLe(r, 8);
        std::memcpy(content.reports[i].bytes.data(), r + 8, core::suit::kReportSize);
    }
    if (const std::size_t tail = body % kRawLogRecordSize; tail != 0) {
        const std::size_t offset = kRawLogHeaderSize + records * kRawLogRecordSize;
        content.warnings.push_back(atOffset(
            path, offset,
            core::format(
                core::translate("kinema::io::SuitRawLog",
                                "the last record has %1 of %2 bytes (the log was cut short, e.g. by a "
                                "crash); it was dropped, %3 complete reports were read"),
                {std::to_string(tail), std::to_string(kRawLogRecordSize), std::to_string(records)})));
    }
    return content;
}

void writeSuitRawLogFile(const std::filesystem::path& path, const std::vector<RawReport>& reports,
                         std::uint64_t startedUnixUs) {
    std::string out = header(startedUnixUs);
    out.reserve(out.size() + reports.size() * kRawLogRecordSize);
    for (const RawReport& r : reports) appendRecord(out, r.hostTimeUs, r.bytes);
    writeFileAtomically(path, out);
}

SuitRawLogWriter::SuitRawLogWriter(std::filesystem::path path, std::uint64_t startedUnixUs)
    : m_path(std::move(path)) {
    m_file = std::fopen(m_path.string().c_str(), "wb");
    if (!m_file) {
        const int e = errno;  // before the look-up, which may set errno
        throw IoError(
            core::format(core::translate("kinema::io::SuitRawLog", "%1: cannot create the raw suit log: %2"),
                         {m_path.string(), std::strerror(e)}));
    }
    const std::string h = header(startedUnixUs);
    if (std::fwrite(h.data(), 1, h.size(), m_file) != h.size()) {
        const int e = errno;
        std::fclose(m_file);
        m_file = nullptr;
        failWrite(e);
    }
}

SuitRawLogWriter::~SuitRawLogWriter() {
    if (m_file) std::fclose(m_file);
}

void SuitRawLogWriter::append(const RawReport& report) {
    if (!m_file)
        throw IoError(core::format(
            core::translate("kinema::io::SuitRawLog", "%1: the raw suit log is closed"), {m_path.string()}));
    if (m_count == 0) m_firstHostUs = report.hostTimeUs;
    std::string record;
    record.reserve(kRawLogRecordSize);
    appendRecord(record, report.hostTimeUs >= m_firstHostUs ? report.hostTimeUs - m_firstHostUs : 0, report.bytes);
    if (std::fwrite(record.data(), 1, record.size(), m_file) != record.size()) {
        const int e = errno;  // before the look-up, which may set errno
        throw IoError(core::format(
            core::translate("kinema::io::SuitRawLog", "%1: offset %2: cannot write the raw suit log: %3"),
            {m_path.string(), std::to_string(kRawLogHeaderSize + m_count * kRawLogRecordSize),
             std::strerror(e)}));
    }
    ++m_count;
}

void SuitRawLogWriter::flush() {
    if (m_file && std::fflush(m_file) != 0) failWrite(errno);
}

void SuitRawLogWriter::close() {
    if (!m_file) return;
    const int flushed = std::fflush(m_file);
    const int closed = std::fclose(m_file);
    m_file = nullptr;
    if (flushed != 0 || closed != 0) failWrite(errno);
}

void SuitRawLogWriter::failWrite(int error) const {
    throw IoError(
        core::format(core::translate("kinema::io::SuitRawLog", "%1: cannot write the raw suit log: %2"),
                     {m_path.string(), std::strerror(error)}));
}

}  // namespace kinema::io::suit
