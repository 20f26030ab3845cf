// BVH writer: the skeleton as read (names, channel orders and counts), numbers in the shortest form
// that reads back to the same double (std::to_chars).

#include <charconv>
#include <string>

#include "io/AtomicFile.h"
#include "io/Bvh.h"

namespace kinema::io {
namespace {

void appendNumber(std::string& out, double v) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    out.append(buffer, result.ptr);
}

void appendIndent(std::string& out, int depth) {
    out.append(static_cast<std::size_t>(depth), '\t');
}

void writeJoint(std::string& out, const core::Skeleton& skeleton,
                const std::vector<std::vector<int>>& children, int index, int depth) {
    const core::Joint& j = skeleton.joint(index);
    appendIndent(out, depth);
    if (j.isEndSite) {
        out += "End Site\n";
    } else {
        out += j.parent < 0 ? "ROOT " : "JOINT ";
        out += j.name;
        out += '\n';
    }
    appendIndent(out, depth);
    out += "{\n";
    appendIndent(out, depth + 1);
    out += "OFFSET";
    for (int a = 0; a < 3; ++a) {
        out += ' ';
        appendNumber(out, j.offset[a]);
    }
    out += '\n';
    if (!j.isEndSite) {
        appendIndent(out, depth + 1);
        out += "CHANNELS ";
        out += std::to_string(j.channels.size());
        for (core::Channel c : j.channels) {
            out += ' ';
            out += core::toString(c);
        }
        out += '\n';
    }
    for (int child : children[static_cast<std::size_t>(index)])
        writeJoint(out, skeleton, children, child, depth + 1);
    appendIndent(out, depth);
    out += "}\n";
}

}  // namespace

std::string writeBvhText(const core::Skeleton& skeleton, const core::Motion& motion) {
    std::string out;
    const std::size_t frames = motion.frameCount();
    const std::size_t channels = motion.channelCount();
    out.reserve(4096 + frames * channels * 10);
    std::vector<std::vector<int>> children(static_cast<std::size_t>(skeleton.jointCount()));
    for (int i = 0; i < skeleton.jointCount(); ++i)
        if (skeleton.joint(i).parent >= 0)
            children[static_cast<std::size_t>(skeleton.joint(i).parent)].push_back(i);
    out += "HIERARCHY\n";
    for (int root : skeleton.roots()) writeJoint(out, skeleton, children, root, 0);
    out += "MOTION\nFrames: ";
    out += std::to_string(frames);
    out += "\nFrame Time: ";
    appendNumber(out, motion.frameTimeSeconds());
    out += '\n';
    for (std::size_t f = 0; f < frames; ++f) {
        const double* row = motion.frame(f);
        for (std::size_t c = 0; c < channels; ++c) {
            if (c) out += ' ';
            appendNumber(out, row[c]);
        }
        out += '\n';
    }
    return out;
}

void writeBvhFile(const std::filesystem::path& path, const core::Skeleton& skeleton,
                  const core::Motion& motion) {
    writeFileAtomically(path, writeBvhText(skeleton, motion));
}

}  // namespace kinema::io
