#pragma once
// What the user chose for the clinical analysis (the Analysis menu): the frame read as zero and a joint
// mapping file. The same choices as `kinema analyze --reference-frame N --mapping FILE`; none by default.

#include <cstddef>
#include <optional>
#include <string>

namespace kinema::ui {

struct AnalysisChoices {
    /// Every joint reads zero at this frame (0-based, as --reference-frame); none: the neutral found
    /// from the motion (or Kinema's own skeleton's by construction).
    std::optional<std::size_t> referenceFrame;
    /// The joint mapping file chosen (its path, for captions and messages); empty: none.
    std::string mappingPath;
    /// That file's text, read once when it was chosen (docs/file-formats.md, "Joint mapping JSON").
    std::string mappingJson;

    bool hasMapping() const { return !mappingPath.empty(); }
    bool operator==(const AnalysisChoices& o) const {
        return referenceFrame == o.referenceFrame && mappingPath == o.mappingPath &&
               mappingJson == o.mappingJson;
    }
    bool operator!=(const AnalysisChoices& o) const { return !(*this == o); }
};

}  // namespace kinema::ui
