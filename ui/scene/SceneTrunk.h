#pragma once
// Internal to ui/scene: the head and the torso of the figure, one shape each (SceneTrunk.cpp). The head is a
// sphere sized from the head segment (head joint to its End Site) or, without one, from the figure's height,
// carried by the head joint; the torso one lofted tube of ellipses from below the hips to the shoulders,
// through the spine joints, turned with the hip line at the bottom and the shoulder line at the top. The
// lines model draws the head only; surfaces and mesh draw both and leave out the spheres, capsules and
// parts the torso covers.

#include <vector>

#include <vtkNew.h>

#include "core/JointRoles.h"
#include "ui/scene/SceneBodies.h"

class vtkRenderer;

namespace kinema::ui::detail {

class Trunk {
public:
    /// `positions0`, `rotations0`: the first frame (world); `withTorso`: false for the lines model.
    Trunk(const core::Skeleton& skeleton, const FigureSizes& sizes, const glm::dvec3* positions0,
          const glm::dquat* rotations0, bool withTorso);

    bool hasHead() const { return m_head >= 0; }
    bool hasTorso() const { return !m_rings.empty(); }
    /// The joint the head is carried by (-1: no head).
    int headJoint() const { return m_head; }
    /// Whether the body leaves out `joint`'s sphere (inside the torso).
    bool coversJoint(int joint) const;
    /// Whether the body leaves out the bone or part from `from` to `to` (inside the torso or the head).
    bool coversBone(int from, int to) const;

    /// A user's part on the head joint replaces the head (mesh model): not drawn while `replaced`.
    void setHeadReplaced(bool replaced) { m_headReplaced = replaced; }

    void addTo(vtkRenderer* renderer);
    void removeFrom(vtkRenderer* renderer);
    void setVisible(bool visible, bool shadow);
    void update(const glm::dvec3* positions, const glm::dquat* rotations);
    /// One colour per joint: the head takes its joint's, each torso ring the colour of the joint it is at.
    void setColours(const std::vector<Rgb>& jointColours);

    PosedMesh head;   ///< one sphere
    PosedMesh torso;  ///< one closed tube
    ShadowMesh shadow;

private:
    struct Ring {
        int joint = -1;      ///< whose position centres it (-1: between the hips, or the shoulders)
        int colourJoint = 0;  ///< whose state colours it
        double s = 0.0;      ///< fraction of the way from the hips' middle to the shoulders' middle
        double halfWidth = 0.0, halfDepth = 0.0;  ///< file units
        double lift = 0.0;   ///< along the trunk's up from its centre, file units
    };
    void buildHead(const core::Skeleton& skeleton, const FigureSizes& sizes, const glm::dvec3* p0, const glm::dquat* r0);
    void buildTorso(const core::Skeleton& skeleton, const FigureSizes& sizes, const glm::dvec3* p0);

    int m_head = -1;
    bool m_headReplaced = false;
    glm::dvec3 m_headCentreLocal{0.0};  ///< in the head joint's frame
    double m_headRadius = 0.0;
    TriangleShape m_sphere;
    int m_hips[2] = {-1, -1}, m_shoulders[2] = {-1, -1};
    std::vector<Ring> m_rings;  ///< bottom to top
    std::vector<bool> m_covered;
    std::vector<int> m_girdleEnds;  ///< hips and clavicles (or shoulders): bones from covered joints to them are covered
    double m_capBelow = 0.0, m_capAbove = 0.0;
    double m_floorY = 0.0;
};

}  // namespace kinema::ui::detail
