#include "core/Skeleton.h"

#include <array>
#include <cctype>

#include "core/Error.h"
#include "core/Translate.h"

namespace kinema::core {
namespace {

constexpr std::array<std::string_view, 6> kChannelNames = {"Xposition", "Yposition", "Zposition",
                                                            "Xrotation", "Yrotation", "Zrotation"};

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
            return false;
    return true;
}

}  // namespace

std::string_view toString(Channel channel) { return kChannelNames[static_cast<std::size_t>(channel)]; }

std::optional<Channel> channelFromString(std::string_view text) {
    for (std::size_t i = 0; i < kChannelNames.size(); ++i)
        if (equalsIgnoreCase(text, kChannelNames[i])) return static_cast<Channel>(i);
    return std::nullopt;
}

int Skeleton::realJointCount() const {
    int n = 0;
    for (const Joint& j : m_joints) n += j.isEndSite ? 0 : 1;
    return n;
}

int Skeleton::find(std::string_view name) const {
    for (std::size_t i = 0; i < m_joints.size(); ++i)
        if (m_joints[i].name == name) return static_cast<int>(i);
    return -1;
}

std::vector<int> Skeleton::children(int index) const {
    std::vector<int> out;
    for (std::size_t i = 0; i < m_joints.size(); ++i)
        if (m_joints[i].parent == index) out.push_back(static_cast<int>(i));
    return out;
}

std::vector<int> Skeleton::roots() const { return children(-1); }

void Skeleton::finalize() {
    int column = 0;
    for (std::size_t i = 0; i < m_joints.size(); ++i) {
        Joint& j = m_joints[i];
        if (j.parent >= static_cast<int>(i) || j.parent < -1)
            throw Error(core::format(
                core::translate("kinema::core::Skeleton",
                                "joint %1 has parent index %2: a parent must precede its children"),
                {j.name, std::to_string(j.parent)}));
        j.firstChannel = column;
        j.positionColumn = {-1, -1, -1};
        j.rotationColumn = {-1, -1, -1};
        j.rotationCount = 0;
        for (std::size_t c = 0; c < j.channels.size(); ++c) {
            const Channel ch = j.channels[c];
            const int col = column + static_cast<int>(c);
            if (isRotation(ch)) {
                if (j.rotationCount == 3)
                    throw Error(
                        core::format(core::translate("kinema::core::Skeleton",
                                                     "joint %1 has more than three rotation channels"),
                                     {j.name}));
                j.rotationAxes[static_cast<std::size_t>(j.rotationCount)] = axisOf(ch);
                j.rotationColumn[static_cast<std::size_t>(j.rotationCount)] = col;
                ++j.rotationCount;
            } else {
                j.positionColumn[static_cast<std::size_t>(axisOf(ch))] = col;
            }
        }
        j.rotationOrder.reset();
        if (j.rotationCount == 3)
            j.rotationOrder = rotationOrderFromAxes(j.rotationAxes[0], j.rotationAxes[1], j.rotationAxes[2]);
        column += static_cast<int>(j.channels.size());
    }
    m_channelCount = column;
}

bool Skeleton::operator==(const Skeleton& other) const {
    if (m_joints.size() != other.m_joints.size()) return false;
    for (std::size_t i = 0; i < m_joints.size(); ++i) {
        const Joint& a = m_joints[i];
        const Joint& b = other.m_joints[i];
        if (a.name != b.name || a.parent != b.parent || a.offset != b.offset || a.channels != b.channels ||
            a.isEndSite != b.isEndSite)
            return false;
    }
    return true;
}

}  // namespace kinema::core
