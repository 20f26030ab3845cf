#pragma once
// The skeleton of a motion: joints in depth-first order with parent indices.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "core/Rotation.h"

namespace kinema::core {

/// One BVH channel.
enum class Channel : std::uint8_t { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

/// "Xposition", ... as written in BVH files.
std::string_view toString(Channel channel);
/// Parses a channel name (case-insensitive); nullopt when unknown.
std::optional<Channel> channelFromString(std::string_view text);
inline bool isRotation(Channel c) { return c >= Channel::Xrotation; }
/// The axis of a position or rotation channel.
inline Axis axisOf(Channel c) { return static_cast<Axis>(static_cast<int>(c) % 3); }

/// One joint (or End Site). Offsets are in file units, in the parent's frame.
struct Joint {
    std::string name;             ///< as written in the file ("End Site" leaves get "<parent>/End")
    int parent = -1;              ///< index of the parent joint, -1 for a root
    glm::dvec3 offset{0.0};       ///< rest translation from the parent, file units
    std::vector<Channel> channels;  ///< as listed in the file, any subset of the six, any order
    int firstChannel = 0;         ///< column of channels[0] in a Motion frame row
    bool isEndSite = false;       ///< an End Site: a leaf with an offset and no channels

    // Derived from `channels` by Skeleton::finalize():
    std::array<int, 3> positionColumn{-1, -1, -1};  ///< column of X/Y/Z position, -1 if absent
    int rotationCount = 0;                            ///< 0..3 rotation channels
    std::array<Axis, 3> rotationAxes{Axis::X, Axis::Y, Axis::Z};  ///< axes in listed order
    std::array<int, 3> rotationColumn{-1, -1, -1};  ///< column of each listed rotation
    /// The rotation order when the joint has exactly three distinct rotation axes.
    std::optional<RotationOrder> rotationOrder;
};

/// Joints in depth-first (file) order: a parent always precedes its children.
class Skeleton {
public:
    Skeleton() = default;
    explicit Skeleton(std::vector<Joint> joints) : m_joints(std::move(joints)) { finalize(); }

    const std::vector<Joint>& joints() const { return m_joints; }
    const Joint& joint(int index) const { return m_joints[static_cast<std::size_t>(index)]; }
    int jointCount() const { return static_cast<int>(m_joints.size()); }
    /// Number of joints that are not End Sites.
    int realJointCount() const;
    /// Total channels per frame row.
    int channelCount() const { return m_channelCount; }
    /// Index of the joint named `name` (exact match), or -1.
    int find(std::string_view name) const;
    /// Indices of the direct children of `index`.
    std::vector<int> children(int index) const;
    /// Indices of roots (parent == -1).
    std::vector<int> roots() const;

    /// Recomputes firstChannel and the derived fields of every joint; checks that parents precede
    /// children. Throws kinema::Error on a bad parent index. Called by the constructor.
    void finalize();

    bool operator==(const Skeleton& other) const;
    bool operator!=(const Skeleton& other) const { return !(*this == other); }

private:
    std::vector<Joint> m_joints;
    int m_channelCount = 0;
};

}  // namespace kinema::core
