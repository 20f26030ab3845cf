// kinema positions FILE [--frames 0,10,-1] [--format csv|json]: world joint positions.

#include <CLI/CLI.hpp>
#include <charconv>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/Cli.h"
#include "app/cli/Translate.h"
#include "app/cli/FrameSelection.h"
#include "core/ForwardKinematics.h"
#include "core/SkeletonMetrics.h"
#include "io/Bvh.h"

namespace kinema::cli {
namespace {

void appendCsvNumber(std::string& out, double v) {
    char buf[32];
    out.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

}  // namespace

void addPositionsCommand(CLI::App& app, Commands& commands) {
    struct Options {
        std::string file, frames, format = "csv";
    };
    auto o = std::make_shared<Options>();
    CLI::App* sub = app.add_subcommand(
        "positions", "World position of every joint (End Sites included, named <parent>/End) in file units");
    sub->add_option("FILE", o->file, "BVH file")->required();
    sub->add_option("--frames", o->frames, "Frame rows, 0-based, negative from the end: 0,10,-1 or 5:20 (default all)");
    sub->add_option("--format", o->format, "csv (frame,joint,x,y,z) or json")->check(CLI::IsMember({"csv", "json"}));
    commands.actions.emplace_back(sub, [o](std::ostream& out, std::ostream& err) {
        const io::BvhDocument doc = io::readBvhFile(o->file);
        for (const std::string& w : doc.warnings) err << translate("kinema::cli", "warning: ") << w << "\n";
        const core::Skeleton& s = doc.skeleton;
        const std::vector<std::size_t> rows = parseFrameSelection(o->frames, doc.motion.frameCount());
        std::vector<glm::dvec3> pos(static_cast<std::size_t>(s.jointCount()));
        std::vector<glm::dquat> rot(pos.size());
        if (o->format == "csv") {
            std::string text = "frame,joint,x,y,z\n";
            for (std::size_t r : rows) {
                core::computeWorldPose(s, doc.motion.channelCount() ? doc.motion.frame(r) : nullptr, pos.data(), rot.data());
                for (int j = 0; j < s.jointCount(); ++j) {
                    text += std::to_string(r);
                    text += ',';
                    const std::string& name = s.joint(j).name;
                    if (name.find_first_of(",\"") != std::string::npos) {
                        text += '"';
                        for (char c : name) text += c == '"' ? std::string("\"\"") : std::string(1, c);
                        text += '"';
                    } else {
                        text += name;
                    }
                    for (int a = 0; a < 3; ++a) {
                        text += ',';
                        appendCsvNumber(text, pos[static_cast<std::size_t>(j)][a]);
                    }
                    text += '\n';
                }
                out << text;
                text.clear();
            }
            return kExitOk;
        }
        nlohmann::ordered_json j;
        j["file"] = o->file;
        j["units"] = core::estimateHeight(s, doc.motion).explanation;
        j["frame_time_s"] = doc.motion.frameTimeSeconds();
        nlohmann::ordered_json endSites = nlohmann::ordered_json::array();
        for (const core::Joint& joint : s.joints())
            if (joint.isEndSite) endSites.push_back(joint.name);
        j["end_sites"] = endSites;
        nlohmann::ordered_json frames = nlohmann::ordered_json::object();
        for (std::size_t r : rows) {
            core::computeWorldPose(s, doc.motion.channelCount() ? doc.motion.frame(r) : nullptr, pos.data(), rot.data());
            nlohmann::ordered_json f = nlohmann::ordered_json::object();
            for (int k = 0; k < s.jointCount(); ++k) {
                const glm::dvec3& p = pos[static_cast<std::size_t>(k)];
                f[s.joint(k).name] = {p.x, p.y, p.z};
            }
            frames[std::to_string(r)] = std::move(f);
        }
        j["frames"] = std::move(frames);
        out << j.dump(1) << "\n";
        return kExitOk;
    });
}

}  // namespace kinema::cli
