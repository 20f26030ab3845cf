#pragma once
// What a 3D scene draws of the document at a frame, the same for every Scene that shows one (the 3D view,
// the image exports): the pose, the joints coloured by their deviation state at that frame, and the marks
// under the feet in contact with the floor (from the gait events).

#include <vector>

#include "ui/scene/Scene.h"

namespace kinema::ui {

class Document;
class GaitModel;

/// The feet on the floor at `frame` by `gait`'s events (at most one mark per side, under the middle of the
/// foot, in the side's colour); none without a gait model or an analysis, or outside the analysed cycles.
std::vector<Scene::ContactMark> contactMarksAt(const Document& document, const GaitModel* gait, int frame);

/// Shows `frame` of `document` in `scene`, which must show the document's skeleton and poses
/// (Scene::setSkeleton): the pose, the joints' deviation states there (not analysed without an analysis)
/// and the contact marks (`gait` may be null). Does not render.
void showDocumentFrame(Scene& scene, const Document& document, const GaitModel* gait, int frame);

}  // namespace kinema::ui
