#pragma once
// The frame assembler (docs/suit-protocol.md "Assembler"): frame chunks in, whole frames of the 17 sensors
// out, in sequence order. The u16 frame sequence and the u32 device timestamp are unwrapped to 64 bits; a
// frame is emitted as soon as its three chunks are in and every older frame has gone; a frame still missing
// a chunk is emitted, those sensors held at their last orientation and marked stale, once a chunk of a
// frame `reorderWindowFrames` newer arrives (chunks reordered within that window are placed, later ones are
// counted and dropped); duplicates are counted and dropped; sequences with no chunk at all are counted as
// missing frames (never emitted). Single-threaded: the acquisition thread owns it. No allocation per chunk.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "core/SuitProtocol.h"

namespace kinema::core::suit {

/// One frame of all 17 sensors, sensor -> global.
struct SuitFrame {
    std::uint64_t sequence = 0;     ///< unwrapped 64-bit device sequence (starts at the epoch's first raw value)
    std::uint64_t timestampUs = 0;  ///< unwrapped 64-bit device time (starts at the epoch's first raw value)
    std::array<glm::dquat, kSensorCount> orientation{};
    std::array<std::uint8_t, kSensorCount> status{};  ///< status bits; kStale set for sensors of a missing chunk
    bool complete = false;                            ///< all chunks arrived
};

/// What the assembler has seen since it was made (reset() keeps them).
struct AssemblerCounters {
    std::uint64_t reports = 0;           ///< pushReport calls
    std::uint64_t statusReports = 0;     ///< valid 0x02 reports
    std::uint64_t chunks = 0;            ///< chunks pushed (valid ones, including duplicates and late ones)
    std::uint64_t frames = 0;            ///< frames emitted
    std::uint64_t completeFrames = 0;
    std::uint64_t incompleteFrames = 0;  ///< emitted with at least one chunk missing
    std::uint64_t missingFrames = 0;     ///< sequence gaps: frames of which no chunk arrived
    std::uint64_t duplicateChunks = 0;   ///< a chunk already received (dropped)
    std::uint64_t reorderedChunks = 0;   ///< placed although a newer chunk had already arrived
    std::uint64_t lateChunks = 0;        ///< too old: its frame was already emitted or skipped (dropped)
    std::uint64_t crcErrors = 0;         ///< reports refused for their CRC
    std::uint64_t badReports = 0;        ///< reports refused for any other reason (length, ID, version, layout)
    std::uint64_t staleSensorSamples = 0;  ///< sensors emitted with kStale (missing chunk or device-flagged)
    std::uint64_t epochs = 1;            ///< 1 + reset() calls
};

/// Assembles frames from chunks; see the file comment.
class FrameAssembler {
public:
    using Sink = std::function<void(const SuitFrame&)>;
    /// `sink` receives every frame, in sequence order, from inside push/pushReport/flush/reset. A chunk may
    /// arrive up to reorderWindowFrames - 1 frames behind the newest one and still be placed (at least 1;
    /// a one-chunk swap across two frames needs 2). Throws kinema::Error when the window is not 1..1024.
    explicit FrameAssembler(Sink sink, int reorderWindowFrames = 4);

    /// Places one decoded chunk; may emit 0..n frames.
    void push(const FrameChunk& chunk);
    /// Decodes one report and pushes it when it is a chunk; a status report is kept (lastStatus()); refused
    /// reports are counted (crcErrors, badReports) and otherwise ignored.
    void pushReport(const std::uint8_t* data, std::size_t size);
    /// Emits every pending frame (missing chunks stale), e.g. when streaming stops.
    void flush();
    /// A new epoch after a reconnect: flush(), then forget the sequence and timestamp, so that the next
    /// chunk starts the unwrapping afresh. Counters are kept (epochs + 1).
    void reset();

    const AssemblerCounters& counters() const { return m_counters; }
    /// The last valid status report pushed through pushReport, if any.
    const std::optional<StatusReport>& lastStatus() const { return m_lastStatus; }
    int reorderWindowFrames() const { return m_window; }

private:
    struct Pending {
        bool used = false;
        std::uint8_t chunkMask = 0;
        SuitFrame frame;
    };
    struct History {
        std::uint64_t sequence = ~std::uint64_t{0};
        std::uint8_t chunkMask = 0;
    };
    Pending& slot(std::uint64_t sequence);
    void finaliseUpTo(std::uint64_t lastSequence);  // emits every frame with sequence <= lastSequence
    void emitReady();                               // emits complete frames at the head
    void release(Pending& pending);
    void skipMissing();                             // nextEmit has no chunk: count it missing

    Sink m_sink;
    int m_window;
    std::vector<Pending> m_pending;                 // ring of m_window + 1 frames, by sequence
    std::vector<History> m_history;                 // chunks of recently emitted frames (duplicate vs late)
    std::size_t m_pendingCount = 0;
    bool m_started = false;
    std::uint64_t m_nextEmit = 0;                   // sequence of the next frame to emit
    std::uint64_t m_highest = 0;                    // newest sequence seen
    std::uint64_t m_highestKey = 0;                 // newest sequence * 3 + chunk seen
    std::int64_t m_highestTimestamp = 0;            // unwrapped timestamp of the newest frame
    std::uint16_t m_highestRaw = 0;
    std::uint32_t m_highestRawTimestamp = 0;
    std::array<glm::dquat, kSensorCount> m_lastOrientation{};
    std::array<std::uint8_t, kSensorCount> m_lastSensorStatus{};
    AssemblerCounters m_counters;
    std::optional<StatusReport> m_lastStatus;
};

}  // namespace kinema::core::suit
