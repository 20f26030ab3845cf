#include "io/GaitSession.h"

#include "core/Error.h"
#include "core/Translate.h"
#include "io/GaitEventsFile.h"
#include "io/JointMappingFile.h"

namespace kinema::io {

GaitSession loadGaitSession(const std::filesystem::path& capture, const core::GaitBandSet* bands,
                            const GaitSessionOptions& options) {
    GaitSession s;
    s.doc = readBvhFile(capture);
    s.warnings = s.doc.warnings;
    const core::Skeleton& skeleton = s.doc.skeleton;
    const core::Motion& motion = s.doc.motion;
    if (options.referenceFrame && *options.referenceFrame >= motion.frameCount())
        throw Error(
            core::format(core::translate("kinema::io::GaitSession",
                                         "reference frame %1 is beyond the last frame (%2 frames)"),
                         {std::to_string(*options.referenceFrame), std::to_string(motion.frameCount())}));
    s.poses = core::PoseCache(skeleton, motion);
    core::JointRoleSearch roles = core::findRoles(skeleton, s.poses);
    if (!options.mappingFile.empty()) applyJointMappingFile(options.mappingFile, skeleton, roles.roles);
    core::ClinicalAnalysisOptions clinicalOptions;
    clinicalOptions.referenceFrame = options.referenceFrame;
    s.clinical = core::analyseClinically(skeleton, motion, s.poses, roles, nullptr, clinicalOptions);
    for (const std::string& note : s.clinical.notes()) s.warnings.push_back(note);

    core::GaitAnalysisOptions gaitOptions;
    gaitOptions.bandId = options.bandId;
    const std::filesystem::path sidecar = options.eventsFile.empty() ? gaitEventsPathFor(capture) : options.eventsFile;
    std::error_code ec;
    if (!options.detect && (!options.eventsFile.empty() || std::filesystem::is_regular_file(sidecar, ec))) {
        const GaitEventsFile saved = readGaitEventsFile(sidecar);
        if (saved.frameCount != motion.frameCount())
            s.warnings.push_back(core::format(
                core::translate("kinema::io::GaitSession", "%1 was saved for %2 frames; the capture has %3"),
                {sidecar.string(), std::to_string(saved.frameCount), std::to_string(motion.frameCount())}));
        gaitOptions.events = saved.events;
        s.eventsSource = "from " + sidecar.filename().string();
    }
    s.gait = core::analyseGait(skeleton, motion, s.poses, s.clinical, bands, gaitOptions);
    if (!s.gait.userEvents) s.eventsSource = "detected: " + s.gait.detection.method;
    return s;
}

}  // namespace kinema::io
