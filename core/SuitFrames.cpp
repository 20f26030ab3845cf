#include "core/SuitFrames.h"

#include <algorithm>
#include <string>
#include <utility>

#include "core/Error.h"
#include "core/Translate.h"

namespace kinema::core::suit {
namespace {

constexpr int kMaxReorderWindow = 1024;
constexpr std::uint8_t kAllChunks = (1u << kChunksPerFrame) - 1u;
// Emitted frames whose chunks are remembered beyond the window, to tell a duplicate from a late chunk.
constexpr std::size_t kHistoryFrames = 256;

}  // namespace

FrameAssembler::FrameAssembler(Sink sink, int reorderWindowFrames)
    : m_sink(std::move(sink)), m_window(reorderWindowFrames) {
    if (reorderWindowFrames < 1 || reorderWindowFrames > kMaxReorderWindow)
        throw Error(core::format(core::translate("kinema::core::SuitFrames",
                                                 "the reorder window of %1 frames is not between 1 and %2"),
                                 {std::to_string(reorderWindowFrames), std::to_string(kMaxReorderWindow)}));
    m_pending.resize(static_cast<std::size_t>(m_window) + 1);
    m_history.resize(kHistoryFrames + static_cast<std::size_t>(m_window));
    m_lastOrientation.fill(glm::dquat(1, 0, 0, 0));
}

FrameAssembler::Pending& FrameAssembler::slot(std::uint64_t sequence) {
    return m_pending[static_cast<std::size_t>(sequence % m_pending.size())];
}

void FrameAssembler::push(const FrameChunk& chunk) {
    ++m_counters.chunks;
    if (chunk.chunkIndex < 0 || chunk.chunkIndex >= kChunksPerFrame) {
        ++m_counters.badReports;
        return;
    }
    const auto index = static_cast<unsigned>(chunk.chunkIndex);
    const auto bit = static_cast<std::uint8_t>(1u << index);
    if (!m_started) {  // the first chunk of an epoch: the unwrapping starts at its raw values
        m_started = true;
        m_highest = m_nextEmit = chunk.sequence;
        m_highestRaw = chunk.sequence;
        m_highestTimestamp = chunk.timestampUs;
        m_highestRawTimestamp = chunk.timestampUs;
        m_highestKey = m_highest * kChunksPerFrame + index;
    }
    // Unwrap against the newest frame: the nearest 64-bit value with these low 16 (32) bits.
    const auto delta = static_cast<std::int16_t>(static_cast<std::uint16_t>(chunk.sequence - m_highestRaw));
    const std::int64_t sequence = static_cast<std::int64_t>(m_highest) + delta;
    const auto timeDelta =
        static_cast<std::int32_t>(static_cast<std::uint32_t>(chunk.timestampUs - m_highestRawTimestamp));
    const std::int64_t timestamp = std::max<std::int64_t>(0, m_highestTimestamp + timeDelta);

    if (sequence < static_cast<std::int64_t>(m_nextEmit)) {  // its frame has gone (or was skipped)
        const auto seq = static_cast<std::uint64_t>(std::max<std::int64_t>(0, sequence));
        const History& h = m_history[static_cast<std::size_t>(seq % m_history.size())];
        if (sequence >= 0 && h.sequence == seq && (h.chunkMask & bit) != 0)
            ++m_counters.duplicateChunks;
        else
            ++m_counters.lateChunks;
        return;
    }
    const auto seq = static_cast<std::uint64_t>(sequence);
    if (seq > m_highest) {
        m_highest = seq;
        m_highestRaw = chunk.sequence;
        m_highestTimestamp = timestamp;
        m_highestRawTimestamp = chunk.timestampUs;
        const auto window = static_cast<std::uint64_t>(m_window);
        if (seq >= window) finaliseUpTo(seq - window);  // frames this far behind cannot be completed any more
    }
    Pending& p = slot(seq);
    if (!p.used) {
        p.used = true;
        p.chunkMask = 0;
        p.frame.sequence = seq;
        p.frame.timestampUs = static_cast<std::uint64_t>(timestamp);
        ++m_pendingCount;
    }
    if ((p.chunkMask & bit) != 0) {
        ++m_counters.duplicateChunks;
        return;
    }
    const std::uint64_t key = seq * kChunksPerFrame + index;
    if (key < m_highestKey)
        ++m_counters.reorderedChunks;
    else
        m_highestKey = key;
    for (int k = 0; k < kSensorsPerChunk; ++k) {
        const int sensor = chunk.chunkIndex * kSensorsPerChunk + k;
        if (sensor >= kSensorCount) break;
        p.frame.orientation[static_cast<std::size_t>(sensor)] = chunk.samples[static_cast<std::size_t>(k)].orientation;
        p.frame.status[static_cast<std::size_t>(sensor)] = chunk.samples[static_cast<std::size_t>(k)].status;
    }
    p.chunkMask = static_cast<std::uint8_t>(p.chunkMask | bit);
    emitReady();
}

void FrameAssembler::pushReport(const std::uint8_t* data, std::size_t size) {
    ++m_counters.reports;
    const auto refused = [this](DecodeError e) {
        if (e == DecodeError::BadCrc)
            ++m_counters.crcErrors;
        else
            ++m_counters.badReports;
    };
    if (data == nullptr || size == 0) {
        ++m_counters.badReports;
        return;
    }
    if (data[0] == static_cast<std::uint8_t>(ReportId::FrameChunk)) {
        FrameChunk chunk;
        const DecodeError e = decodeChunk(data, size, chunk);
        if (e != DecodeError::None) return refused(e);
        push(chunk);
    } else if (data[0] == static_cast<std::uint8_t>(ReportId::Status)) {
        StatusReport status;
        const DecodeError e = decodeStatus(data, size, status);
        if (e != DecodeError::None) return refused(e);
        ++m_counters.statusReports;
        m_lastStatus = status;
    } else {
        ++m_counters.badReports;  // a feature report or garbage on the input pipe
    }
}

void FrameAssembler::finaliseUpTo(std::uint64_t lastSequence) {
    while (m_nextEmit <= lastSequence) {
        if (m_pendingCount == 0) {  // a gap with nothing pending: skip it at once
            m_counters.missingFrames += lastSequence - m_nextEmit + 1;
            m_nextEmit = lastSequence + 1;
            return;
        }
        Pending& p = slot(m_nextEmit);
        if (p.used && p.frame.sequence == m_nextEmit)
            release(p);
        else
            skipMissing();
        ++m_nextEmit;
    }
}

void FrameAssembler::emitReady() {
    while (m_pendingCount > 0) {
        Pending& p = slot(m_nextEmit);
        if (!p.used || p.frame.sequence != m_nextEmit || p.chunkMask != kAllChunks) return;
        release(p);
        ++m_nextEmit;
    }
}

void FrameAssembler::skipMissing() {
    ++m_counters.missingFrames;
    History& h = m_history[static_cast<std::size_t>(m_nextEmit % m_history.size())];
    h.sequence = m_nextEmit;
    h.chunkMask = 0;
}

void FrameAssembler::release(Pending& p) {
    SuitFrame& f = p.frame;
    for (int c = 0; c < kChunksPerFrame; ++c) {
        const bool arrived = (p.chunkMask & (1u << static_cast<unsigned>(c))) != 0;
        for (int k = 0; k < kSensorsPerChunk; ++k) {
            const auto s = static_cast<std::size_t>(c * kSensorsPerChunk + k);
            if (s >= static_cast<std::size_t>(kSensorCount)) break;
            if (!arrived) {  // hold the last orientation, flagged stale
                f.orientation[s] = m_lastOrientation[s];
                f.status[s] = static_cast<std::uint8_t>(m_lastSensorStatus[s] | status::kStale);
            }
            m_lastOrientation[s] = f.orientation[s];
            m_lastSensorStatus[s] = f.status[s];
            if ((f.status[s] & status::kStale) != 0) ++m_counters.staleSensorSamples;
        }
    }
    f.complete = p.chunkMask == kAllChunks;
    ++m_counters.frames;
    ++(f.complete ? m_counters.completeFrames : m_counters.incompleteFrames);
    History& h = m_history[static_cast<std::size_t>(f.sequence % m_history.size())];
    h.sequence = f.sequence;
    h.chunkMask = p.chunkMask;
    p.used = false;
    --m_pendingCount;
    if (m_sink) m_sink(f);
}

void FrameAssembler::flush() {
    if (m_started) finaliseUpTo(m_highest);
}

void FrameAssembler::reset() {
    flush();
    m_started = false;
    for (Pending& p : m_pending) p.used = false;
    m_pendingCount = 0;
    for (History& h : m_history) h = History{};
    m_lastOrientation.fill(glm::dquat(1, 0, 0, 0));
    m_lastSensorStatus.fill(0);
    ++m_counters.epochs;
}

}  // namespace kinema::core::suit
