// kinema info FILE: what a BVH file holds.

#include <CLI/CLI.hpp>
#include <map>
#include <memory>

#include "app/cli/Cli.h"
#include "app/cli/Translate.h"
#include "core/SkeletonMetrics.h"
#include "io/Bvh.h"

namespace kinema::cli {
namespace {

/// The width of the labels of `kinema info` ("file:", "joints:" ...), in terminal columns.
constexpr std::size_t kLabelColumns = 16;

std::string label(const std::string& text) { return padded(text, kLabelColumns); }

}  // namespace

void addInfoCommand(CLI::App& app, Commands& commands) {
    auto file = std::make_shared<std::string>();
    auto joints = std::make_shared<bool>(false);
    CLI::App* sub = app.add_subcommand("info", "Joints, channels, rotation orders, frames, rate, units and warnings of a BVH file");
    sub->add_option("FILE", *file, "BVH file")->required();
    sub->add_flag("--joints", *joints, "List every joint with its channels");
    commands.actions.emplace_back(sub, [file, joints](std::ostream& out, std::ostream&) {
        const io::BvhDocument doc = io::readBvhFile(*file);
        const core::Skeleton& s = doc.skeleton;
        const core::Motion& m = doc.motion;
        int endSites = 0;
        std::map<std::string, int> orders;
        std::map<int, int> channelCounts;
        for (const core::Joint& j : s.joints()) {
            if (j.isEndSite) {
                ++endSites;
                continue;
            }
            ++channelCounts[static_cast<int>(j.channels.size())];
            if (j.rotationOrder) ++orders[std::string(core::toString(*j.rotationOrder))];
            else if (j.rotationCount > 0) ++orders["partial"];
        }
        out << label(translate("kinema::cli", "file:")) << *file << "\n";
        out << label(translate("kinema::cli", "joints:"))
            << format(translate("kinema::cli", "%1 (+%2 End Sites, %3 in all)"),
                      {std::to_string(s.realJointCount()), std::to_string(endSites), std::to_string(s.jointCount())})
            << "\n";
        out << label(translate("kinema::cli", "roots:")) << s.roots().size() << "\n";
        out << label(translate("kinema::cli", "channels:"))
            << format(translate("kinema::cli", "%1 per frame"), {std::to_string(s.channelCount())}) << " (";
        bool first = true;
        for (const auto& [n, count] : channelCounts) {
            out << (first ? "" : ", ")
                << format(translate("kinema::cli", "%1 joints with %2"), {std::to_string(count), std::to_string(n)});
            first = false;
        }
        out << ")\n";
        out << padded(translate("kinema::cli", "rotation order:"), kLabelColumns - 1);
        for (const auto& [name, count] : orders) out << " " << name << " x" << count;
        out << "\n";
        out << label(translate("kinema::cli", "frames:"))
            << format(translate("kinema::cli", "%1 present, %2 declared"),
                      {std::to_string(m.frameCount()), std::to_string(doc.declaredFrames)})
            << "\n";
        const double rate = 1.0 / m.frameTimeSeconds();
        out << label(translate("kinema::cli", "frame time:"))
            << format(translate("kinema::cli", "%1 s (%2 fps exact, nearest common rate %3 fps)"),
                      {printed("%.9g", m.frameTimeSeconds()), printed("%.6g", rate),
                       printed("%g", core::nearestCommonFrameRate(m.frameTimeSeconds()))})
            << "\n";
        out << label(translate("kinema::cli", "duration:"))
            << format(translate("kinema::cli", "%1 s"), {printed("%.3f", m.durationSeconds())}) << "\n";
        const core::HeightEstimate h = core::estimateHeight(s, m);
        out << label(translate("kinema::cli", "units:")) << h.explanation << "\n";
        out << label(translate("kinema::cli", "warnings:")) << doc.warnings.size() << "\n";
        for (const std::string& w : doc.warnings) out << "  " << w << "\n";
        if (*joints) {
            out << translate("kinema::cli", "joint list (index parent name: channels):") << "\n";
            for (int i = 0; i < s.jointCount(); ++i) {
                const core::Joint& j = s.joint(i);
                out << "  " << i << " " << j.parent << " " << j.name << (j.isEndSite ? " [End Site]" : "") << ":";
                for (core::Channel c : j.channels) out << " " << core::toString(c);
                out << "\n";
            }
        }
        return kExitOk;
    });
}

}  // namespace kinema::cli
