#pragma once
// One walking session read from a BVH file and analysed: the clinical analysis (core/ClinicalAnalysis.h)
// and the gait analysis (core/GaitAnalysis.h) with the events saved beside the capture when there are
// some. What `kinema gait` (and its --compare) and the program's "Compare with another session" both load.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/ClinicalAnalysis.h"
#include "core/ForwardKinematics.h"
#include "core/GaitAnalysis.h"
#include "io/Bvh.h"

namespace kinema::io {

struct GaitSessionOptions {
    /// Events file to use; empty: "<capture>.events.json" when it exists (unless `detect`).
    std::filesystem::path eventsFile;
    bool detect = false;              ///< detect the events even when the capture has saved ones
    std::filesystem::path mappingFile;  ///< joint mapping JSON completing the roles (empty: none)
    std::optional<std::size_t> referenceFrame;
    std::optional<std::string> bandId;  ///< the band by id; default: nearest to the walking speed
};

struct GaitSession {
    BvhDocument doc;
    core::PoseCache poses;
    core::ClinicalAnalysis clinical;
    core::GaitAnalysis gait;
    std::string eventsSource;           ///< "detected: ..." or "from walk.bvh.events.json"
    std::vector<std::string> warnings;  ///< the reader's, the analysis' notes, a saved file's mismatch
};

/// Reads and analyses `capture`. Throws kinema::Error for a bad file (BVH, events, mapping) or a reference
/// frame beyond the motion.
GaitSession loadGaitSession(const std::filesystem::path& capture, const core::GaitBandSet* bands,
                            const GaitSessionOptions& options = {});

}  // namespace kinema::io
