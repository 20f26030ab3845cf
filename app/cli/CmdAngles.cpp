// kinema angles FILE [--joints hip,knee] [--format csv|json] [--mapping FILE] [--reference-frame N] [--raw]
// [--shoulder-isb]:
// per-frame clinical joint angles (docs/angles.md, docs/file-formats.md).

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <tuple>

#include "app/cli/AngleInput.h"
#include "app/cli/Cli.h"
#include "app/cli/Translate.h"
#include "core/ClinicalAngles.h"
#include "core/Error.h"
#include "core/ShoulderIsb.h"
#include "io/Bvh.h"
#include "io/JointMappingFile.h"

namespace kinema::cli {
namespace detail {

AngleInput loadAngleInput(const std::string& file, const std::string& mapping, long referenceFrame,
                          const core::NormSet* norms, core::ClinicalAnalysisOptions options, std::ostream& err) {
    AngleInput in;
    in.doc = io::readBvhFile(file);
    for (const std::string& w : in.doc.warnings) err << translate("kinema::cli", "warning: ") << w << "\n";
    const core::Skeleton& s = in.doc.skeleton;
    const core::Motion& m = in.doc.motion;
    if (referenceFrame >= 0) {
        if (static_cast<std::size_t>(referenceFrame) >= m.frameCount())
            throw Error(
                format(translate("kinema::cli", "--reference-frame %1 is beyond the last frame (%2 frames)"),
                       {std::to_string(referenceFrame), std::to_string(m.frameCount())}));
        options.referenceFrame = static_cast<std::size_t>(referenceFrame);
    }
    in.poses = core::PoseCache(s, m);
    core::JointRoleSearch roles = core::findRoles(s, in.poses);
    if (!mapping.empty()) io::applyJointMappingFile(mapping, s, roles.roles);
    in.analysis = core::analyseClinically(s, m, in.poses, roles, norms, options);
    for (const std::string& note : in.analysis.notes()) err << translate("kinema::cli", "warning: ") << note << "\n";
    return in;
}

nlohmann::ordered_json neutralJson(const core::Neutral& n) {
    nlohmann::ordered_json j;
    j["kind"] = std::string(core::toString(n.kind));
    j["description"] = n.description;
    j["reference_frame"] = n.referenceFrame ? nlohmann::ordered_json(*n.referenceFrame) : nlohmann::ordered_json(nullptr);
    if (n.kind == core::Neutral::Kind::Motion || n.kind == core::Neutral::Kind::ReferenceFrame) {
        j["bent_knee_frames"] = {n.bentKneeFrames[0], n.bentKneeFrames[1]};
        j["bent_elbow_frames"] = {n.bentElbowFrames[0], n.bentElbowFrames[1]};
        j["flat_foot_frames"] = {n.flatFootFrames[0], n.flatFootFrames[1]};
        j["sampled_frames"] = n.sampledFrames;
        j["vertical"] = {n.vertical.x, n.vertical.y, n.vertical.z};
    }
    return j;
}

void appendNumber(std::string& out, double v) {
    char buf[32];
    out.append(buf, std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 4).ptr);
}

}  // namespace detail

void addAnglesCommand(CLI::App& app, Commands& commands) {
    struct Options {
        std::string file, joints, format = "csv", mapping;
        long referenceFrame = -1;
        bool raw = false, shoulderIsb = false;
    };
    auto o = std::make_shared<Options>();
    CLI::App* sub = app.add_subcommand("angles", "Clinical joint angles per frame (degrees; docs/angles.md)");
    sub->add_option("FILE", o->file, "BVH file")->required();
    sub->add_option("--joints", o->joints,
                    "Joints to print: hip,knee,ankle,shoulder,elbow (default all found)");
    sub->add_option("--format", o->format, "csv (one row per frame) or json")
        ->check(CLI::IsMember({"csv", "json"}));
    sub->add_option("--mapping", o->mapping, "Joint mapping JSON overriding the roles found from names");
    sub->add_option("--reference-frame", o->referenceFrame,
                    "Frame (0-based) taken as zero instead of the rest pose");
    sub->add_flag("--raw", o->raw, "Also print the raw BVH rotation channels of the joints used");
    sub->add_flag("--shoulder-isb", o->shoulderIsb,
                  "Also print the ISB Y-X-Y shoulder angles (plane of elevation, elevation, axial rotation), "
                  "free of the Z-X-Y lock at 90 deg abduction");
    commands.actions.emplace_back(sub, [o](std::ostream& out, std::ostream& err) {
        const detail::AngleInput in = detail::loadAngleInput(o->file, o->mapping, o->referenceFrame, nullptr, {}, err);
        std::vector<bool> wanted(core::kClinicalJointCount, o->joints.empty());
        if (!o->joints.empty()) {
            std::size_t start = 0;
            while (start <= o->joints.size()) {
                const std::size_t comma = std::min(o->joints.find(',', start), o->joints.size());
                const std::string name = o->joints.substr(start, comma - start);
                const auto j = core::clinicalJointFromString(name);
                if (!j)
                    throw Error(format(
                        translate(
                            "kinema::cli",
                            "--joints: unknown joint '%1' (expected hip, knee, ankle, shoulder, elbow)"),
                        {name}));
                wanted[static_cast<std::size_t>(*j)] = true;
                start = comma + 1;
            }
        }
        std::vector<int> columns;
        for (int c = 0; c < core::kAngleColumnCount; ++c) {
            const core::DofId d = core::dofOfColumn(c);
            if (wanted[static_cast<std::size_t>(d.joint)] && in.series().available(d.joint, d.side))
                columns.push_back(c);
        }
        const core::Skeleton& s = in.doc.skeleton;
        std::vector<std::pair<std::string, int>> rawColumns;  // name, motion column
        if (o->raw)
            for (core::ClinicalJoint j : core::kAllClinicalJoints)
                for (core::Side side : core::kBothSides) {
                    const int cj = core::channelJoint(in.calibration(), j, side);
                    if (cj < 0 || !wanted[static_cast<std::size_t>(j)]) continue;
                    const core::Joint& joint = s.joint(cj);
                    for (int k = 0; k < joint.rotationCount; ++k)
                        rawColumns.emplace_back(
                            "raw_" + joint.name + "_" +
                                std::string(core::toString(core::Channel(
                                    3 + static_cast<int>(joint.rotationAxes[static_cast<std::size_t>(k)])))),
                            joint.rotationColumn[static_cast<std::size_t>(k)]);
                }
        const core::Motion& m = in.doc.motion;
        const std::size_t frames = in.series().frameCount();
        // ISB shoulder columns: (name, side, slot), computed per frame from the pose cache.
        std::vector<std::tuple<std::string, core::Side, int>> isbColumns;
        if (o->shoulderIsb && wanted[static_cast<std::size_t>(core::ClinicalJoint::Shoulder)])
            for (core::Side side : core::kBothSides)
                if (in.series().available(core::ClinicalJoint::Shoulder, side)) {
                    const std::string prefix = "shoulder_" + std::string(core::toString(side)) + "_";
                    int slot = 0;
                    for (const char* dof : {"plane_of_elevation", "elevation", "isb_axial_rotation"})
                        isbColumns.emplace_back(prefix + dof, side, slot++);
                }
        auto isbValue = [&](std::size_t f, const std::tuple<std::string, core::Side, int>& c) {
            return core::isbShoulderAngles(in.calibration(), in.poses.rotations(f),
                                           std::get<1>(c))[std::get<2>(c)];
        };
        if (o->format == "csv") {
            std::string text = "frame,time_s";
            for (int c : columns) text += "," + core::columnName(core::dofOfColumn(c));
            for (const auto& rc : rawColumns) text += "," + rc.first;
            for (const auto& ic : isbColumns) text += "," + std::get<0>(ic);
            text += "\n";
            for (std::size_t f = 0; f < frames; ++f) {
                text += std::to_string(f);
                text += ',';
                detail::appendNumber(text, static_cast<double>(f) * m.frameTimeSeconds());
                for (int c : columns) {
                    text += ',';
                    detail::appendNumber(text, in.series().value(f, c));
                }
                for (const auto& rc : rawColumns) {
                    text += ',';
                    detail::appendNumber(text, m.value(f, static_cast<std::size_t>(rc.second)));
                }
                for (const auto& ic : isbColumns) {
                    text += ',';
                    detail::appendNumber(text, isbValue(f, ic));
                }
                text += '\n';
                if (text.size() > (1u << 16)) {
                    out << text;
                    text.clear();
                }
            }
            out << text;
            return kExitOk;
        }
        nlohmann::ordered_json j;
        j["file"] = o->file;
        j["frame_time_s"] = m.frameTimeSeconds();
        j["frame_count"] = frames;
        j["zero"] = in.analysis.neutralText();
        j["neutral"] = detail::neutralJson(in.calibration().neutral);
        nlohmann::ordered_json roles = nlohmann::ordered_json::object();
        for (const core::RoleKey& k : core::allRoleKeys()) {
            const int idx = in.calibration().roles.joint(k);
            roles[core::roleKeyName(k)] =
                idx >= 0 ? nlohmann::ordered_json(s.joint(idx).name) : nlohmann::ordered_json(nullptr);
        }
        j["roles"] = roles;
        j["messages"] = in.analysis.notes();
        j["checks"] = in.calibration().checks;
        j["sides_swapped"] = in.calibration().sidesSwapped;
        nlohmann::ordered_json angles = nlohmann::ordered_json::object();
        for (int c : columns) {
            std::vector<double> v(frames);
            for (std::size_t f = 0; f < frames; ++f) v[f] = in.series().value(f, c);
            angles[core::columnName(core::dofOfColumn(c))] = std::move(v);
        }
        if (!isbColumns.empty()) {
            nlohmann::ordered_json isb = nlohmann::ordered_json::object();
            for (const auto& ic : isbColumns) {
                std::vector<double> v(frames);
                for (std::size_t f = 0; f < frames; ++f) v[f] = isbValue(f, ic);
                isb[std::get<0>(ic)] = std::move(v);
            }
            angles.update(isb);
        }
        j["angles"] = std::move(angles);
        if (!rawColumns.empty()) {
            nlohmann::ordered_json raw = nlohmann::ordered_json::object();
            for (const auto& rc : rawColumns) {
                std::vector<double> v(frames);
                for (std::size_t f = 0; f < frames; ++f)
                    v[f] = m.value(f, static_cast<std::size_t>(rc.second));
                raw[rc.first] = std::move(v);
            }
            j["raw"] = std::move(raw);
        }
        out << j.dump() << "\n";
        return kExitOk;
    });
}

}  // namespace kinema::cli
