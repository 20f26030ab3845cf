#pragma once
// The raw report log kept beside a suit recording (`OUT.bvh.suitlog`): every report the suit sent, with the
// host time it was read, so a session can be replayed byte for byte (`kinema record --device replay:LOG`,
// io::suit::openReplay) and `kinema emulate` can write a suit's stream without a suit.
//
// Format (little-endian), version 1:
//   header, 24 bytes: magic "KSUITLOG" (8) | u16 version (1) | u16 report size (64) | u32 flags (0) |
//                     u64 wall-clock start, µs since 1970-01-01 UTC (0 when unknown)
//   then one record of 72 bytes per report: u64 host time in µs since the log's start (steady clock)
//                     | the 64 bytes of the report, report ID first.
// Input reports (IDs 0x01, 0x02) are what the suit streamed; feature reports (IDs 0x10 and above) are the
// answers to feature requests made while logging (DEVICE_INFO at connection), which a replay gives back.
// Only complete 64-byte reads are logged (a shorter read is refused by the decoder anyway). A log cut short
// by a crash or an unplugged disk ends in a partial record: the reader drops it and says so in a warning.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/SuitProtocol.h"

namespace kinema::io::suit {

inline constexpr char kRawLogMagic[8] = {'K', 'S', 'U', 'I', 'T', 'L', 'O', 'G'};
inline constexpr std::uint16_t kRawLogVersion = 1;
inline constexpr std::size_t kRawLogHeaderSize = 24;
inline constexpr std::size_t kRawLogRecordSize = 8 + core::suit::kReportSize;

/// One report as read from the device, with the host time of the read.
struct RawReport {
    std::uint64_t hostTimeUs = 0;  ///< host steady clock, µs (the log stores it relative to its start)
    core::suit::Report bytes{};
};

/// What a log holds.
struct RawLogContent {
    std::uint64_t startedUnixUs = 0;      ///< wall-clock time of the first record, 0 when unknown
    std::vector<RawReport> reports;       ///< host times relative to the log's start
    std::vector<std::string> warnings;    ///< "PATH: offset N: ..." for a tolerated cut-short tail
};

/// Reads a whole log. Throws kinema::IoError when it cannot be read and kinema::Error "PATH: offset N: ..."
/// when it is not a raw report log (wrong magic, unknown version, another report size).
RawLogContent readSuitRawLog(const std::filesystem::path& path);

/// Writes a log in one go, atomically (io/AtomicFile.h): `kinema emulate`. Host times are written as given.
void writeSuitRawLogFile(const std::filesystem::path& path, const std::vector<RawReport>& reports,
                         std::uint64_t startedUnixUs = 0);

/// Appends reports to a log while recording (not atomic: a crash leaves everything flushed so far, which
/// the reader opens). The first report's host time becomes the log's zero. Not thread-safe: one writer.
class SuitRawLogWriter {
public:
    /// Creates (or truncates) the file and writes the header. Throws kinema::IoError naming the path.
    explicit SuitRawLogWriter(std::filesystem::path path, std::uint64_t startedUnixUs = 0);
    ~SuitRawLogWriter();
    SuitRawLogWriter(const SuitRawLogWriter&) = delete;
    SuitRawLogWriter& operator=(const SuitRawLogWriter&) = delete;

    /// Buffers one record. Throws kinema::IoError on a write error.
    void append(const RawReport& report);
    /// Hands what is buffered to the operating system (survives a crash of the program).
    void flush();
    /// Flushes and closes; further appends throw.
    void close();

    std::uint64_t reportCount() const { return m_count; }
    const std::filesystem::path& path() const { return m_path; }

private:
    /// Throws IoError "PATH: cannot write the raw suit log: " + strerror(error).
    [[noreturn]] void failWrite(int error) const;

    std::filesystem::path m_path;
    std::FILE* m_file = nullptr;
    std::uint64_t m_count = 0;
    std::uint64_t m_firstHostUs = 0;
};

}  // namespace kinema::io::suit
