// kinema gait FILE [--band SET|FILE] [--speed NAME] [--format table|csv|json] [--compare OTHER]
// [--events FILE] [--detect] [--save-events]: gait events, cycles, spatio-temporal parameters and the
// Gait Profile Score of a walk against a normative band (docs/gait.md).

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/cli/Cli.h"
#include "app/cli/Translate.h"
#include "core/Error.h"
#include "core/GaitAnalysis.h"
#include "core/Rounding.h"
#include "io/GaitBandFile.h"
#include "io/GaitEventsFile.h"
#include "io/GaitSession.h"

namespace kinema::cli {
namespace {

using Json = nlohmann::ordered_json;

struct GaitOptions {
    std::string file, compare, band = "schwartz2008", speed = "auto", format = "table", events, mapping;
    bool detect = false, saveEvents = false;
    long referenceFrame = -1;
};

Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

/// A table cell of 9 characters: 3 decimals, "-" when there is no value.
std::string cell(double v) {
    char b[32];
    if (std::isfinite(v))
        std::snprintf(b, sizeof b, "%9.3f", core::withoutNegativeZero(v));
    else
        std::snprintf(b, sizeof b, "%9s", "-");
    return b;
}

io::GaitSession loadGait(const std::string& file, const GaitOptions& o, const core::GaitBandSet* bands,
                         const std::string& eventsFile, std::ostream& err) {
    io::GaitSessionOptions options;
    options.eventsFile = eventsFile;
    options.detect = o.detect;
    options.mappingFile = o.mapping;
    if (o.referenceFrame >= 0) options.referenceFrame = static_cast<std::size_t>(o.referenceFrame);
    if (o.speed != "auto") options.bandId = o.speed;
    io::GaitSession session = io::loadGaitSession(file, bands, options);
    for (const std::string& w : session.warnings) err << translate("kinema::cli", "warning: ") << w << "\n";
    return session;
}

/// The band option as a set: a built-in id, or a file.
core::GaitBandSet loadBands(const GaitOptions& o) {
    core::GaitBandSet set = io::loadGaitBandSet(o.band);
    if (o.speed != "auto") {
        bool found = false;
        std::string known;
        for (const core::GaitBand& b : set.bands) {
            known += (known.empty() ? "" : ", ") + b.id + " (" + b.speed + ")";
            found = found || b.id == o.speed || b.speed == o.speed;
        }
        if (!found)
            throw Error(format(translate("kinema::cli", "--speed %1: no such band in %2 (%3)"),
                               {o.speed, set.name, known}));
    }
    return set;
}

/// The --speed option may name the band's speed ("Free") instead of its id.
std::string bandIdForSpeed(const core::GaitBandSet& set, const std::string& speed) {
    for (const core::GaitBand& b : set.bands)
        if (b.speed == speed) return b.id;
    return speed;
}

Json curveJson(const core::CycleCurve& c) {
    Json a = Json::array();
    for (double v : c) a.push_back(number(v));
    return a;
}

Json gaitJson(const io::GaitSession& in, const std::string& file) {
    const core::GaitAnalysis& g = in.gait;
    const double ft = in.doc.motion.frameTimeSeconds();
    Json j;
    j["file"] = file;
    j["locomotion"] = std::string(core::toString(g.detection.locomotion));
    j["events_source"] = in.eventsSource;
    j["scaling"] = g.scaling;
    j["metres_per_unit"] = g.metresPerUnit;
    Json events = Json::array();
    for (const core::GaitEvent& e : g.detection.events)
        events.push_back({{"side", std::string(core::toString(e.side))},
                          {"kind", std::string(core::toString(e.kind))},
                          {"frame", e.frame},
                          {"time_s", e.frame * ft},
                          {"confidence", e.confidence},
                          {"manual", e.manual}});
    j["events"] = events;
    Json excluded = Json::array();
    for (const core::GaitSpan& s : g.detection.excluded)
        excluded.push_back({{"first_frame", s.first}, {"last_frame", s.last}, {"reason", s.reason}});
    j["excluded"] = excluded;
    Json cycles = Json::array();
    for (const core::GaitCycle& c : g.cycles)
        cycles.push_back({{"side", std::string(core::toString(c.side))},
                          {"start_frame", c.start},
                          {"foot_off_frame", c.footOff},
                          {"end_frame", c.end},
                          {"duration_s", (c.end - c.start) * ft},
                          {"foot_off_pct", c.footOffPercent()},
                          {"confidence", c.confidence}});
    j["cycles"] = cycles;
    Json params = Json::array();
    for (const core::GaitParameter& p : g.parameters)
        params.push_back({{"id", p.id},
                          {"label", p.label},
                          {"unit", p.unit},
                          {"left", number(p.left)},
                          {"right", number(p.right)},
                          {"both", number(p.both)},
                          {"symmetry_index_pct", number(p.symmetryIndexPct())}});
    j["parameters"] = params;
    Json kinematics = Json::object();
    for (core::GaitVariable v : core::kAllGaitVariables)
        for (core::Side side : core::kBothSides) {
            const core::CycleStatistics& st = g.statistics[static_cast<std::size_t>(side)][static_cast<std::size_t>(v)];
            if (st.count == 0) continue;
            kinematics[std::string(core::toString(v)) + "_" + std::string(core::toString(side))] = {
                {"cycles", st.count}, {"mean", curveJson(st.mean)}, {"sd", curveJson(st.sd)}};
        }
    j["kinematics"] = kinematics;
    if (g.band) {
        j["band"] = {{"id", g.band->id}, {"name", g.band->name}, {"choice", g.bandChoice},
                     {"citation", g.band->citation}};
        if (!g.scores.refused && g.hasCycles()) {
            Json scores;
            scores["points"] = g.scores.points;
            scores["mcid_deg"] = core::kGpsMcidDeg;
            scores["gps"] = number(g.scores.overallGps);
            for (core::Side side : core::kBothSides) {
                const core::SideScores& s = g.scores.sides[static_cast<std::size_t>(side)];
                Json gvs = Json::object();
                for (std::size_t i = 0; i < core::kGpsVariables.size(); ++i)
                    gvs[std::string(core::toString(core::kGpsVariables[i]))] = number(s.meanGvs[i]);
                Json perCycle = Json::array();
                for (double v : s.cycleGps) perCycle.push_back(number(v));
                scores[std::string(core::toString(side))] = {
                    {"gps", number(s.meanGps)}, {"gvs", gvs}, {"cycle_gps", perCycle}};
            }
            j["scores"] = scores;
        }
    }
    j["messages"] = g.messages;
    return j;
}

void printTable(std::ostream& out, const io::GaitSession& in, const std::string& file) {
    const core::GaitAnalysis& g = in.gait;
    const double ft = in.doc.motion.frameTimeSeconds();
    char line[512];
    // The labels and the tables' headers are words to read; the cells are ids (left, walking) and numbers.
    out << padded(translate("kinema::cli", "file:"), 12) << file << "\n";
    out << padded(translate("kinema::cli", "gait:"), 12)
        << format(translate("kinema::cli", "%1, %2 cycles (%3 left, %4 right)"),
                  {std::string(core::toString(g.detection.locomotion)), std::to_string(g.cycles.size()),
                   std::to_string(g.cycleCount(core::Side::Left)),
                   std::to_string(g.cycleCount(core::Side::Right))})
        << "\n";
    out << padded(translate("kinema::cli", "events:"), 12) << in.eventsSource << "\n";
    for (const core::GaitSpan& s : g.detection.excluded)
        out << padded(translate("kinema::cli", "left out:"), 12)
            << format(translate("kinema::cli", "frames %1-%2 (%3-%4 s): %5"),
                      {std::to_string(s.first + 1),  // 1-based
                       std::to_string(s.last > s.first ? s.last : s.first + 1),
                       printed("%.2f", static_cast<double>(s.first) * ft),
                       printed("%.2f", static_cast<double>(s.last) * ft), s.reason})
            << "\n";
    out << padded(translate("kinema::cli", "scaling:"), 12) << g.scaling << "\n";
    if (g.band)
        out << padded(translate("kinema::cli", "band:"), 12) << g.band->name << " [" << g.band->id << "], "
            << g.bandChoice << "\n";
    for (const std::string& m : g.messages) out << padded(translate("kinema::cli", "note:"), 12) << m << "\n";
    if (!g.hasCycles()) return;

    out << "\n" << translate("kinema::cli", "cycles:") << "\n";
    out << "  " << padded(translate("kinema::cli::CmdGait", "side"), 6) << " "
        << rightAligned(translate("kinema::cli::CmdGait", "start"), 9) << " "
        << rightAligned(translate("kinema::cli::CmdGait", "foot_off"), 9) << " "
        << rightAligned(translate("kinema::cli::CmdGait", "end"), 9) << " "
        << rightAligned(translate("kinema::cli::CmdGait", "duration_s"), 10) << " "
        << rightAligned(translate("kinema::cli::CmdGait", "foot_off%"), 9) << " "
        << rightAligned(translate("kinema::cli::CmdGait", "confidence"), 10) << "\n";
    for (const core::GaitCycle& c : g.cycles) {
        std::snprintf(line, sizeof line, "  %-6s %9.1f %9.1f %9.1f %10.3f %9.1f %10.2f\n",
                      std::string(core::toString(c.side)).c_str(), c.start + 1.0, c.footOff + 1.0, c.end + 1.0,  // 1-based
                      (c.end - c.start) * ft,
                      c.footOffPercent(), c.confidence);
        out << line;
    }
    out << "\n"
        << format(translate("kinema::cli", "spatio-temporal parameters (means over cycles; %1):"),
                  {g.scaling})
        << "\n";
    out << "  " << padded(translate("kinema::cli::CmdGait", "parameter"), 22) << " "
        << padded(translate("kinema::cli::CmdGait", "unit"), 10) << " "
        << rightAligned(translate("kinema::cli::CmdGait", "left"), 9) << " "
        << rightAligned(translate("kinema::cli::CmdGait", "right"), 9) << " "
        << rightAligned(translate("kinema::cli::CmdGait", "both"), 9) << " "
        << rightAligned(translate("kinema::cli::CmdGait", "SI%"), 9) << "\n";
    for (const core::GaitParameter& p : g.parameters) {
        std::snprintf(line, sizeof line, "  %-22s %-10s %s %s %s %s\n", p.label.c_str(), p.unit.c_str(),
                      cell(p.left).c_str(), cell(p.right).c_str(), cell(p.both).c_str(),
                      cell(p.symmetryIndexPct()).c_str());
        out << line;
    }
    if (g.band && !g.scores.refused) {
        out << "\n"
            << format(translate("kinema::cli",
                                "scores against %1 (Baker 2009: RMS difference from the band's mean over "
                                "%2 points of the cycle, degrees; MCID %3):"),
                      {g.band->id, std::to_string(g.scores.points), printed("%.1f", core::kGpsMcidDeg)})
            << "\n";
        out << "  " << padded(translate("kinema::cli::CmdGait", "variable (GVS)"), 22) << " "
            << rightAligned(translate("kinema::cli::CmdGait", "left"), 9) << " "
            << rightAligned(translate("kinema::cli::CmdGait", "right"), 9) << "\n";
        for (std::size_t i = 0; i < core::kGpsVariables.size(); ++i) {
            std::snprintf(line, sizeof line, "  %-22s %s %s\n",
                          std::string(core::gaitVariableLabel(core::kGpsVariables[i])).c_str(),
                          cell(g.scores.sides[0].meanGvs[i]).c_str(), cell(g.scores.sides[1].meanGvs[i]).c_str());
            out << line;
        }
        out << "  " << padded(translate("kinema::cli::CmdGait", "GPS (side)"), 22) << " "
            << cell(g.scores.sides[0].meanGps) << " " << cell(g.scores.sides[1].meanGps) << "\n";
        out << "  " << padded(translate("kinema::cli::CmdGait", "GPS (overall)"), 22) << " "
            << cell(g.scores.overallGps) << "\n";
    }
}

void printComparison(std::ostream& out, const core::GaitComparison& c, const std::string& before,
                     const std::string& after) {
    char line[512];
    out << "\n"
        << format(
               translate("kinema::cli",
                         "comparison: before %1, after %2 (after minus before; * beyond the MCID of %3 deg)"),
               {before, after, numberText(core::kGpsMcidDeg)})
        << "\n";
    out << "  " << padded("", 34) << " " << padded(translate("kinema::cli::CmdGait", "unit"), 10) << " "
        << rightAligned(translate("kinema::cli::CmdGait", "before"), 9) << " "
        << rightAligned(translate("kinema::cli::CmdGait", "after"), 9) << " "
        << rightAligned(translate("kinema::cli::CmdGait", "change"), 9) << "\n";
    for (const auto* rows : {&c.parameters, &c.scores})
        for (const core::GaitComparisonRow& r : *rows) {
            std::snprintf(line, sizeof line, "  %-34s %-10s %s %s %s%s\n", r.label.c_str(), r.unit.c_str(),
                          cell(r.before).c_str(), cell(r.after).c_str(), cell(r.difference).c_str(),
                          r.beyondMcid ? " *" : "");
            out << line;
        }
}

Json comparisonJson(const core::GaitComparison& c) {
    Json j = Json::object();
    for (const auto& [name, rows] : {std::pair{"parameters", &c.parameters}, std::pair{"scores", &c.scores}}) {
        Json a = Json::array();
        for (const core::GaitComparisonRow& r : *rows)
            a.push_back({{"id", r.id},
                         {"unit", r.unit},
                         {"before", number(r.before)},
                         {"after", number(r.after)},
                         {"difference", number(r.difference)},
                         {"beyond_mcid", r.beyondMcid}});
        j[name] = a;
    }
    return j;
}

void printCsv(std::ostream& out, const io::GaitSession& in) {
    out << "parameter,unit,left,right,both,symmetry_index_pct\n";
    auto num = [](double v) {
        char b[32];
        if (!std::isfinite(v)) return std::string();
        std::snprintf(b, sizeof b, "%.4f", v);
        return std::string(b);
    };
    for (const core::GaitParameter& p : in.gait.parameters)
        out << p.id << "," << p.unit << "," << num(p.left) << "," << num(p.right) << "," << num(p.both) << ","
            << num(p.symmetryIndexPct()) << "\n";
    const core::GaitAnalysis& g = in.gait;
    if (g.band && !g.scores.refused && g.hasCycles()) {
        for (std::size_t i = 0; i < core::kGpsVariables.size(); ++i)
            out << "gvs_" << core::toString(core::kGpsVariables[i]) << ",deg," << num(g.scores.sides[0].meanGvs[i])
                << "," << num(g.scores.sides[1].meanGvs[i]) << ",,\n";
        out << "gps,deg," << num(g.scores.sides[0].meanGps) << "," << num(g.scores.sides[1].meanGps) << ","
            << num(g.scores.overallGps) << ",\n";
    }
}

}  // namespace

void addGaitCommand(CLI::App& app, Commands& commands) {
    auto o = std::make_shared<GaitOptions>();
    CLI::App* sub = app.add_subcommand(
        "gait", "Gait events, cycles, spatio-temporal parameters and Gait Profile Score of a walk");
    sub->add_option("FILE", o->file, "BVH file of a walk")->required()->check(CLI::ExistingFile);
    sub->add_option("--band", o->band,
                    "Normative gait bands: a built-in set id (schwartz2008) or a band JSON file (default schwartz2008)");
    sub->add_option("--speed", o->speed,
                    "Band of the set to compare with: its id or speed name (e.g. Free); default auto: the band "
                    "nearest to the measured walking speed");
    sub->add_option("--format", o->format, "table, csv or json")->check(CLI::IsMember({"table", "csv", "json"}));
    sub->add_option("--compare", o->compare, "A second session of the same patient (after therapy) to compare with")
        ->check(CLI::ExistingFile);
    sub->add_option("--events", o->events,
                    "Gait events JSON to use instead of FILE.events.json (docs/file-formats.md)")
        ->check(CLI::ExistingFile);
    sub->add_flag("--detect", o->detect, "Detect the events even when FILE.events.json exists");
    sub->add_flag("--save-events", o->saveEvents,
                  "Write the events used to FILE.events.json (atomically; the BVH file is never changed)");
    sub->add_option("--mapping", o->mapping, "Joint mapping JSON overriding the roles found from names");
    sub->add_option("--reference-frame", o->referenceFrame, "Frame (0-based) taken as zero instead of the neutral");
    commands.actions.emplace_back(sub, [o](std::ostream& out, std::ostream& err) {
        const core::GaitBandSet bands = loadBands(*o);
        GaitOptions opts = *o;
        if (opts.speed != "auto") opts.speed = bandIdForSpeed(bands, opts.speed);
        const io::GaitSession in = loadGait(opts.file, opts, &bands, opts.events, err);
        if (o->saveEvents) {
            io::GaitEventsFile saved;
            saved.capture = std::filesystem::path(opts.file).filename().string();
            saved.frameCount = in.doc.motion.frameCount();
            saved.frameTimeSeconds = in.doc.motion.frameTimeSeconds();
            saved.events = in.gait.detection.events;
            const auto path = io::gaitEventsPathFor(opts.file);
            io::writeGaitEventsFile(path, saved);
            err << format(translate("kinema::cli", "events written to %1"), {path.string()}) << "\n";
        }
        std::optional<io::GaitSession> other;
        if (!opts.compare.empty()) other = loadGait(opts.compare, opts, &bands, {}, err);
        if (opts.format == "json") {
            Json j = gaitJson(in, opts.file);
            if (other) {
                j["compare"] = gaitJson(*other, opts.compare);
                j["comparison"] = comparisonJson(core::compareGait(in.gait, other->gait));
            }
            out << j.dump(1) << "\n";
        } else if (opts.format == "csv") {
            printCsv(out, in);
        } else {
            printTable(out, in, opts.file);
            if (other) {
                out << "\n";
                printTable(out, *other, opts.compare);
                printComparison(out, core::compareGait(in.gait, other->gait), opts.file, opts.compare);
            }
        }
        return kExitOk;
    });
}

}  // namespace kinema::cli
