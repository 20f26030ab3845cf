#include "io/NormSetFile.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "core/Error.h"
#include "core/Translate.h"
#include "io/AtomicFile.h"
#include "io/GaitBandFile.h"
#include "io/JsonText.h"
#include "io/ResourcePaths.h"

namespace kinema::io {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& path, const std::string& field, const std::string& message) {
    failJsonField(path, field, message);
}

std::string requireString(const json& j, const char* key, const std::string& path,
                          const std::string& prefix = {}) {
    const auto it = j.find(key);
    if (it == j.end()) fail(path, prefix + key, core::translate("kinema::io::NormSetFile", "missing field"));
    if (!it->is_string())
        fail(path, prefix + key, core::translate("kinema::io::NormSetFile", "expected a string"));
    return it->get<std::string>();
}

std::optional<double> optionalNumber(const json& j, const char* key, const std::string& path,
                                     const std::string& field) {
    const auto it = j.find(key);
    if (it == j.end() || it->is_null()) return std::nullopt;
    if (!it->is_number())
        fail(path, field + "." + key,
             core::translate("kinema::io::NormSetFile", "expected a number (degrees)"));
    return it->get<double>();
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

}  // namespace

namespace {

// The content of the file; its errors get their positions in parseNormSetJson().
core::NormSet normSetContent(const std::string& text, const std::string& path) {
    const json j = parseJsonText(text, path);
    if (!j.is_object())
        fail(path, "(top level)", core::translate("kinema::io::NormSetFile", "expected an object"));
    core::NormSet n;
    n.name = requireString(j, "name", path);
    n.citation = requireString(j, "citation", path);
    n.id = j.contains("id") ? requireString(j, "id", path) : std::filesystem::path(path).stem().string();
    if (j.contains("notes")) n.notes = requireString(j, "notes", path);
    if (const auto t = optionalNumber(j, "zero_tolerance_deg", path, "(top level)")) n.zeroToleranceDeg = *t;
    if (n.zeroToleranceDeg < 0.0)
        fail(path, "zero_tolerance_deg", core::translate("kinema::io::NormSetFile", "must not be negative"));
    const auto limits = j.find("limits");
    if (limits == j.end()) fail(path, "limits", core::translate("kinema::io::NormSetFile", "missing field"));
    if (!limits->is_object())
        fail(path, "limits", core::translate("kinema::io::NormSetFile", "expected an object of joints"));
    for (const auto& [jointName, dofs] : limits->items()) {
        const std::string field = "limits." + jointName;
        const auto joint = core::clinicalJointFromString(jointName);
        if (!joint)
            fail(path, field,
                 core::translate("kinema::io::NormSetFile",
                                 "unknown joint (expected hip, knee, ankle, shoulder or elbow)"));
        if (!dofs.is_object())
            fail(path, field, core::translate("kinema::io::NormSetFile", "expected an object of DOFs"));
        for (const auto& [dofName, limit] : dofs.items()) {
            const std::string dofField = field + "." + dofName;
            const auto slot = core::dofSlotFromName(*joint, dofName);
            if (!slot) {
                std::string known;
                for (int k = 0; k < 3; ++k) known += (k ? ", " : "") + std::string(core::dofName(*joint, k));
                fail(path, dofField,
                     core::format(core::translate("kinema::io::NormSetFile", "unknown DOF (expected %1)"),
                                  {known}));
            }
            if (!limit.is_object())
                fail(path, dofField,
                     core::translate("kinema::io::NormSetFile", "expected an object with min and/or max"));
            core::NormLimit l;
            l.minDeg = optionalNumber(limit, "min", path, dofField);
            l.maxDeg = optionalNumber(limit, "max", path, dofField);
            if (l.empty())
                fail(path, dofField,
                     core::translate(
                         "kinema::io::NormSetFile",
                         "missing field: min or max (leave the DOF out when the source has none)"));
            if (l.minDeg && l.maxDeg && *l.minDeg > *l.maxDeg)
                fail(path, dofField,
                     core::format(core::translate("kinema::io::NormSetFile", "min %1 > max %2"),
                                  {json(*l.minDeg).dump(), json(*l.maxDeg).dump()}));
            n.setLimit(*joint, *slot, l);
        }
    }
    if (const auto pub = j.find("published"); pub != j.end()) {
        if (!pub->is_object())
            fail(path, "published", core::translate("kinema::io::NormSetFile", "expected an object"));
        if (pub->contains("columns")) n.publishedColumns = requireString(*pub, "columns", path, "published.");
        if (const auto rows = pub->find("rows"); rows != pub->end()) {
            if (!rows->is_object())
                fail(path, "published.rows",
                     core::translate("kinema::io::NormSetFile", "expected an object of joints"));
            for (const auto& [jointName, cols] : rows->items()) {
                if (!cols.is_object())
                    fail(path, "published.rows." + jointName,
                         core::translate("kinema::io::NormSetFile", "expected an object"));
                for (const auto& [colName, values] : cols.items()) {
                    const std::string f = "published.rows." + jointName + "." + colName;
                    if (!values.is_array())
                        fail(path, f,
                             core::translate("kinema::io::NormSetFile",
                                             "expected an array of numbers or nulls"));
                    core::PublishedNormValue v{jointName, colName, {}};
                    for (const auto& x : values) {
                        if (x.is_null())
                            v.values.emplace_back();
                        else if (x.is_number())
                            v.values.emplace_back(x.get<double>());
                        else
                            fail(path, f,
                                 core::translate("kinema::io::NormSetFile", "expected numbers or nulls"));
                    }
                    n.published.push_back(std::move(v));
                }
            }
        }
    }
    n.validate();
    return n;
}

}  // namespace

core::NormSet parseNormSetJson(const std::string& text, const std::string& path) {
    return readJsonContent(text, path, [&] { return normSetContent(text, path); });
}

core::NormSet readNormSetFile(const std::filesystem::path& path) {
    return parseNormSetJson(readWholeFile(path), path.string());
}

std::string normSetToJson(const core::NormSet& n) {
    nlohmann::ordered_json j;
    j["id"] = n.id;
    j["name"] = n.name;
    j["citation"] = n.citation;
    if (!n.notes.empty()) j["notes"] = n.notes;
    j["zero_tolerance_deg"] = n.zeroToleranceDeg;
    nlohmann::ordered_json limits = nlohmann::ordered_json::object();
    for (core::ClinicalJoint joint : core::kAllClinicalJoints)
        for (int k = 0; k < 3; ++k) {
            const core::NormLimit& l = n.limit(joint, k);
            if (l.empty()) continue;
            nlohmann::ordered_json e = nlohmann::ordered_json::object();
            if (l.minDeg) e["min"] = *l.minDeg;
            if (l.maxDeg) e["max"] = *l.maxDeg;
            limits[std::string(core::toString(joint))][std::string(core::dofName(joint, k))] = e;
        }
    j["limits"] = limits;
    return j.dump(2) + "\n";
}

std::filesystem::path builtInNormDir() {
    return resourceSubdir("norms", "KINEMA_NORMS_DIR");
}

std::vector<core::NormSet> builtInNormSets() {
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(builtInNormDir(), ec))
        if (entry.path().extension() == ".json") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    std::vector<core::NormSet> sets;
    for (const auto& f : files) sets.push_back(readNormSetFile(f));
    return sets;
}

std::vector<core::NormSet> builtInGaitNormSets() {
    std::vector<core::NormSet> out;
    for (core::GaitBandSet& bands : builtInGaitBandSets())
        out.push_back(core::gaitBandNormSet(std::make_shared<const core::GaitBandSet>(std::move(bands))));
    return out;
}

core::NormSet loadNormSet(const std::string& nameOrPath) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(nameOrPath, ec)) return readNormSetFile(nameOrPath);
    const std::vector<core::NormSet> sets = builtInNormSets();
    for (const core::NormSet& s : sets)
        if (lower(s.id) == lower(nameOrPath) || lower(s.name) == lower(nameOrPath)) return s;
    const std::vector<core::NormSet> gait = builtInGaitNormSets();
    for (const core::NormSet& s : gait)
        if (lower(s.id) == lower(nameOrPath) || lower(s.name) == lower(nameOrPath)) return s;
    std::string known;
    for (const core::NormSet& s : sets) known += (known.empty() ? "" : ", ") + s.id;
    for (const core::NormSet& s : gait)
        known +=
            (known.empty() ? "" : ", ") +
            core::format(core::translate("kinema::io::NormSetFile", "%1 (gait)", "a gait norm's id"), {s.id});
    throw Error(core::format(
        core::translate("kinema::io::NormSetFile",
                        "unknown norm set '%1' (not a file; built-in sets in %2: %3)"),
        {nameOrPath, builtInNormDir().string(),
         known.empty() ? core::translate("kinema::io::NormSetFile", "none", "no built-in norm set")
                       : known}));
}

}  // namespace kinema::io
