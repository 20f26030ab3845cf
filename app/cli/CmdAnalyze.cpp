// kinema analyze FILE [--norms NAME|FILE] [--from S --to S] [--format table|csv|json]: the deviation table of
// the clinical angles against a range-of-motion norm set (docs/angles.md, docs/file-formats.md).

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/AngleInput.h"
#include "app/cli/Cli.h"
#include "app/cli/Translate.h"
#include "core/DeviationAnalysis.h"
#include "core/Error.h"
#include "core/Rounding.h"
#include "io/Bvh.h"
#include "io/NormSetFile.h"

namespace kinema::cli {
namespace {

using Json = nlohmann::ordered_json;

Json optionalJson(const std::optional<double>& v) {
    return v ? Json(*v) : Json(nullptr);
}

std::string fmt(const std::optional<double>& v, int width = 8) {
    char buf[64];
    if (v)
        std::snprintf(buf, sizeof buf, "%*.1f", width, core::withoutNegativeZero(*v));
    else
        std::snprintf(buf, sizeof buf, "%*s", width, "-");
    return buf;
}

Json normsJson(const core::NormSet& n) {
    Json j;
    j["id"] = n.id;
    j["name"] = n.name;
    j["citation"] = n.citation;
    j["zero_tolerance_deg"] = n.zeroToleranceDeg;
    if (!n.published.empty()) {
        Json rows = Json::object();
        for (const core::PublishedNormValue& v : n.published) {
            Json values = Json::array();
            for (const auto& x : v.values) values.push_back(optionalJson(x));
            rows[v.joint][v.column] = values;
        }
        j["published"] = {{"columns", n.publishedColumns}, {"rows", rows}};
    }
    return j;
}

Json rowJson(const core::DeviationRow& r, double frameTime) {
    Json j;
    j["joint"] = std::string(core::toString(r.dof.joint));
    j["side"] = std::string(core::toString(r.dof.side));
    j["dof"] = std::string(core::dofName(r.dof.joint, r.dof.slot));
    j["min"] = r.minDeg;
    j["max"] = r.maxDeg;
    j["range"] = r.rangeDeg;
    j["normal_min"] = optionalJson(r.normal.minDeg);
    j["normal_max"] = optionalJson(r.normal.maxDeg);
    j["effective_min"] = optionalJson(r.effective.minDeg);
    j["effective_max"] = optionalJson(r.effective.maxDeg);
    j["frames_outside"] = r.framesOutside;
    j["frames_outside_pct"] = r.framesOutsidePct;
    j["worst_exceedance_deg"] = r.worstExceedanceDeg;
    j["worst_frame"] = r.worstExceedanceDeg > 0 ? Json(r.worstFrame) : Json(nullptr);
    j["worst_time_s"] = r.worstExceedanceDeg > 0 ? Json(r.worstTimeSeconds) : Json(nullptr);
    j["severity"] = std::string(core::toString(r.severity));
    Json eps = Json::array();
    for (const core::DeviationEpisode& e : r.episodes)
        eps.push_back({{"start_frame", e.startFrame},
                       {"end_frame", e.endFrame},
                       {"start_s", static_cast<double>(e.startFrame) * frameTime},
                       {"end_s", static_cast<double>(e.endFrame) * frameTime},
                       {"peak_frame", e.peakFrame},
                       {"peak_deg", e.peakValueDeg},
                       {"peak_exceedance_deg", e.peakExceedanceDeg}});
    j["episodes"] = eps;
    return j;
}

}  // namespace

void addAnalyzeCommand(CLI::App& app, Commands& commands) {
    struct Options {
        std::string file, norms = core::kDefaultNormSetId, format = "table", mapping;
        double from = -1.0, to = -1.0, margin = 5.0, tolerance = -1.0;
        long referenceFrame = -1;
        bool keepReference = false;
    };
    auto o = std::make_shared<Options>();
    CLI::App* sub =
        app.add_subcommand("analyze", "Deviation of the clinical angles from a range-of-motion norm set");
    sub->add_option("FILE", o->file, "BVH file")->required();
    sub->add_option("--norms", o->norms,
                    "Norm set: a built-in id (see 'kinema norms --list') or a JSON file (default aaos)");
    sub->add_option(
        "--from", o->from,
        "Start of the analysed range, seconds (default: first frame after any leading reference pose)");
    sub->add_option("--to", o->to, "End of the analysed range, seconds, inclusive (default: last frame)");
    sub->add_option("--format", o->format, "table, csv or json")
        ->check(CLI::IsMember({"table", "csv", "json"}));
    sub->add_option("--margin", o->margin,
                    "Borderline margin, degrees: outside by at most this is 'borderline' (default 5)")
        ->check(CLI::NonNegativeNumber);
    sub->add_option("--tolerance", o->tolerance,
                    "Tolerance for (0, 0) 'no motion expected' entries, degrees (default: the norm set's)")
        ->check(CLI::NonNegativeNumber);
    sub->add_option("--mapping", o->mapping, "Joint mapping JSON overriding the roles found from names");
    sub->add_option("--reference-frame", o->referenceFrame,
                    "Frame (0-based) taken as zero instead of the rest pose");
    sub->add_flag("--keep-reference-frames", o->keepReference,
                  "Analyse leading reference-pose (T-pose) frames too");
    commands.actions.emplace_back(sub, [o](std::ostream& out, std::ostream& err) {
        core::NormSet norms = io::loadNormSet(o->norms);
        if (o->tolerance >= 0.0) norms.zeroToleranceDeg = o->tolerance;
        core::ClinicalAnalysisOptions options;
        options.keepReferenceFrames = o->keepReference;
        options.borderlineMarginDeg = o->margin;
        if (o->from >= 0.0) options.fromSeconds = o->from;
        if (o->to >= 0.0) options.toSeconds = o->to;
        const detail::AngleInput in =
            detail::loadAngleInput(o->file, o->mapping, o->referenceFrame, &norms, options, err);
        const double ft = in.doc.motion.frameTimeSeconds();
        const std::size_t skipped = o->keepReference ? 0 : in.analysis.leadingReferenceFrames;
        const core::DeviationReport& rep = in.analysis.report;
        const std::string zero = in.analysis.neutralText();

        if (o->format == "json") {
            Json j;
            j["file"] = o->file;
            j["norms"] = normsJson(norms);
            j["frames"] = {{"first", rep.firstFrame},
                           {"last", rep.lastFrame - 1},
                           {"count", rep.lastFrame - rep.firstFrame},
                           {"from_s", static_cast<double>(rep.firstFrame) * ft},
                           {"to_s", static_cast<double>(rep.lastFrame - 1) * ft},
                           {"leading_reference_frames", skipped}};
            j["zero"] = zero;
            j["neutral"] = detail::neutralJson(in.calibration().neutral);
            j["checks"] = in.calibration().checks;
            j["sides_swapped"] = in.calibration().sidesSwapped;
            j["borderline_margin_deg"] = rep.borderlineMarginDeg;
            j["zero_tolerance_deg"] = rep.zeroToleranceDeg;
            Json rows = Json::array();
            for (const auto& r : rep.rows) rows.push_back(rowJson(r, ft));
            j["rows"] = rows;
            Json sums = Json::array();
            for (const auto& s : rep.summaries)
                sums.push_back({{"joint", std::string(core::toString(s.joint))},
                                {"side", std::string(core::toString(s.side))},
                                {"worst_dof", std::string(core::dofName(s.joint, s.worstSlot))},
                                {"severity", std::string(core::toString(s.severity))},
                                {"worst_exceedance_deg", s.worstExceedanceDeg},
                                {"frames_outside_pct", s.framesOutsidePct}});
            j["summaries"] = sums;
            Json asym = Json::array();
            for (const auto& a : rep.asymmetries)
                asym.push_back({{"joint", std::string(core::toString(a.joint))},
                                {"dof", std::string(core::dofName(a.joint, a.slot))},
                                {"range_left", a.rangeLeftDeg},
                                {"range_right", a.rangeRightDeg},
                                {"range_diff", a.rangeDiffDeg},
                                {"peak_left", a.peakLeftDeg},
                                {"peak_right", a.peakRightDeg},
                                {"peak_diff", a.peakDiffDeg}});
            j["asymmetry"] = asym;
            Json un = Json::array();
            for (const auto& r : rep.unassessed)
                un.push_back({{"joint", std::string(core::toString(r.dof.joint))},
                              {"side", std::string(core::toString(r.dof.side))},
                              {"dof", std::string(core::dofName(r.dof.joint, r.dof.slot))},
                              {"min", r.minDeg},
                              {"max", r.maxDeg}});
            j["unassessed"] = un;
            if (const auto& band = in.analysis.judgedBand)
                j["gait_band"] = {{"id", band->id},
                                  {"name", band->name},
                                  {"cycles", in.analysis.gaitCycles.size()},
                                  {"walking_speed_m_s", std::isfinite(in.analysis.walkingSpeedMetresPerSecond)
                                                            ? Json(in.analysis.walkingSpeedMetresPerSecond)
                                                            : Json(nullptr)}};
            j["messages"] = in.analysis.notes();
            out << j.dump(1) << "\n";
            return kExitOk;
        }
        if (o->format == "csv") {
            std::string text =
                "joint,side,dof,min,max,range,normal_min,normal_max,effective_min,effective_max,frames_"
                "outside,"
                "frames_outside_pct,worst_exceedance_deg,worst_frame,worst_time_s,episodes,severity\n";
            auto num = [](double v) {
                char buf[32];
                std::snprintf(buf, sizeof buf, "%.4f", v);
                return std::string(buf);
            };
            auto opt = [&num](const std::optional<double>& v) { return v ? num(*v) : std::string(); };
            for (const auto& r : rep.rows) {
                text +=
                    std::string(core::toString(r.dof.joint)) + "," + std::string(core::toString(r.dof.side)) +
                    "," + std::string(core::dofName(r.dof.joint, r.dof.slot)) + "," + num(r.minDeg) + "," +
                    num(r.maxDeg) + "," + num(r.rangeDeg) + "," + opt(r.normal.minDeg) + "," +
                    opt(r.normal.maxDeg) + "," + opt(r.effective.minDeg) + "," + opt(r.effective.maxDeg) +
                    "," + std::to_string(r.framesOutside) + "," + num(r.framesOutsidePct) + "," +
                    num(r.worstExceedanceDeg) + "," +
                    (r.worstExceedanceDeg > 0 ? std::to_string(r.worstFrame) : "") + "," +
                    (r.worstExceedanceDeg > 0 ? num(r.worstTimeSeconds) : "") + "," +
                    std::to_string(r.episodes.size()) + "," + std::string(core::toString(r.severity)) + "\n";
            }
            out << text;
            return kExitOk;
        }
        char line[512];
        out << padded(translate("kinema::cli", "file:"), 12) << o->file << "\n";
        out << padded(translate("kinema::cli", "norm set:"), 12) << norms.name << " [" << norms.id << "]\n";
        out << padded(translate("kinema::cli", "citation:"), 12) << norms.citation << "\n";
        if (const auto& band = in.analysis.judgedBand) {
            const double v = in.analysis.walkingSpeedMetresPerSecond;
            const std::string cycles = std::to_string(in.analysis.gaitCycles.size());
            out << padded(translate("kinema::cli", "gait band:"), 12)
                << (std::isfinite(v)
                        ? format(translate(
                                     "kinema::cli",
                                     "%1, nearest to the walking speed %2 m/s; judged: the frames of %3 gait "
                                     "cycles against mean +- 2 SD at each % of the cycle"),
                                 {band->name, printed("%.2f", v), cycles})
                        : format(translate(
                                     "kinema::cli",
                                     "%1, as the walking speed is not known; judged: the frames of %2 gait "
                                     "cycles against mean +- 2 SD at each % of the cycle"),
                                 {band->name, cycles}))
                << "\n";
        }
        out << padded(translate("kinema::cli", "frames:"), 12)
            << format(translate("kinema::cli", "%1-%2 (%3-%4 s), %5 leading reference frames excluded"),
                      {std::to_string(rep.firstFrame + 1),
                       std::to_string(rep.lastFrame),  // 1-based, as the program
                       printed("%.3f", static_cast<double>(rep.firstFrame) * ft),
                       printed("%.3f", static_cast<double>(rep.lastFrame - 1) * ft),
                       std::to_string(o->from >= 0.0 ? std::size_t{0} : skipped)})
            << "\n";
        out << padded(translate("kinema::cli", "zero:"), 12) << zero << "\n";
        out << padded(translate("kinema::cli", "tolerance:"), 12)
            << format(translate("kinema::cli", "%1 deg for (0, 0) entries; borderline margin %2 deg"),
                      {printed("%.1f", rep.zeroToleranceDeg), printed("%.1f", rep.borderlineMarginDeg)})
            << "\n\n";
        // The table's headers are words to read; its cells are ids and numbers (--format csv for scripts).
        out << padded(translate("kinema::cli::CmdAnalyze", "joint"), 9) << " "
            << padded(translate("kinema::cli::CmdAnalyze", "side"), 6) << " "
            << padded(translate("kinema::cli::CmdAnalyze", "dof"), 18) << " "
            << rightAligned(translate("kinema::cli::CmdAnalyze", "min"), 8) << " "
            << rightAligned(translate("kinema::cli::CmdAnalyze", "max"), 8) << " "
            << rightAligned(translate("kinema::cli::CmdAnalyze", "range"), 8) << " "
            << rightAligned(translate("kinema::cli::CmdAnalyze", "norm_min"), 8) << " "
            << rightAligned(translate("kinema::cli::CmdAnalyze", "norm_max"), 8) << " "
            << rightAligned(translate("kinema::cli::CmdAnalyze", "outside%"), 9) << " "
            << rightAligned(translate("kinema::cli::CmdAnalyze", "worst_deg"), 9) << " "
            << rightAligned(translate("kinema::cli::CmdAnalyze", "frame"), 7) << " "
            << rightAligned(translate("kinema::cli::CmdAnalyze", "time_s"), 9) << " "
            << rightAligned(translate("kinema::cli::CmdAnalyze", "eps"), 4) << "  "
            << translate("kinema::cli::CmdAnalyze", "severity") << "\n";
        const std::string zeroEntry = " " + translate("kinema::cli", "(0,0 +- tolerance)");
        for (const auto& r : rep.rows) {
            const bool any = r.worstExceedanceDeg > 0;
            std::snprintf(
                line, sizeof line, "%-9s %-6s %-18s %8.1f %8.1f %8.1f %s %s %9.1f %9.1f %7s %9s %4zu  %s%s\n",
                std::string(core::toString(r.dof.joint)).c_str(),
                std::string(core::toString(r.dof.side)).c_str(),
                std::string(core::dofName(r.dof.joint, r.dof.slot)).c_str(),
                core::withoutNegativeZero(r.minDeg), core::withoutNegativeZero(r.maxDeg),
                core::withoutNegativeZero(r.rangeDeg), fmt(r.normal.minDeg).c_str(),
                fmt(r.normal.maxDeg).c_str(), r.framesOutsidePct, r.worstExceedanceDeg,
                any ? std::to_string(r.worstFrame + 1).c_str() : "-",  // 1-based, as the program
                any ? fmt(r.worstTimeSeconds, 9).substr(0).c_str() : "-", r.episodes.size(),
                std::string(core::toString(r.severity)).c_str(), r.normal.isZero() ? zeroEntry.c_str() : "");
            out << line;
        }
        out << "\n" << translate("kinema::cli", "per joint (worst DOF):") << "\n";
        for (const auto& s : rep.summaries) {
            std::snprintf(
                line, sizeof line, "  %-9s %-6s %-10s ", std::string(core::toString(s.joint)).c_str(),
                std::string(core::toString(s.side)).c_str(), std::string(core::toString(s.severity)).c_str());
            out << line
                << format(translate("kinema::cli", "worst %1 %2 deg beyond, %3% of frames"),
                          {padded(std::string(core::dofName(s.joint, s.worstSlot)), 18),
                           printed("%6.1f", s.worstExceedanceDeg), printed("%5.1f", s.framesOutsidePct)})
                << "\n";
        }
        out << "\n" << translate("kinema::cli", "left-right asymmetry (left minus right):") << "\n";
        for (const auto& a : rep.asymmetries) {
            std::snprintf(line, sizeof line, "  %-9s %-18s ", std::string(core::toString(a.joint)).c_str(),
                          std::string(core::dofName(a.joint, a.slot)).c_str());
            out << line
                << format(translate("kinema::cli", "range %1 vs %2 (%3)  peak %4 vs %5 (%6)"),
                          {printed("%6.1f", core::withoutNegativeZero(a.rangeLeftDeg)),
                           printed("%6.1f", core::withoutNegativeZero(a.rangeRightDeg)),
                           printed("%+6.1f", core::withoutNegativeZero(a.rangeDiffDeg)),
                           printed("%6.1f", core::withoutNegativeZero(a.peakLeftDeg)),
                           printed("%6.1f", core::withoutNegativeZero(a.peakRightDeg)),
                           printed("%+6.1f", core::withoutNegativeZero(a.peakDiffDeg))})
                << "\n";
        }
        if (!rep.unassessed.empty()) {
            out << "\n" << translate("kinema::cli", "no norm in this set for:");
            for (const auto& r : rep.unassessed) out << " " << core::columnName(r.dof);
            out << "\n";
        }
        for (const std::string& m : in.analysis.notes()) out << translate("kinema::cli", "note: ") << m << "\n";
        return kExitOk;
    });
}

}  // namespace kinema::cli
