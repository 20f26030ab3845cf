#include "io/GaitBandFile.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <optional>

#include <nlohmann/json.hpp>

#include "core/Error.h"
#include "core/Translate.h"
#include "io/AtomicFile.h"
#include "io/JsonText.h"
#include "io/ResourcePaths.h"

namespace kinema::io {
namespace {

using nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::string join(const std::string& prefix, const std::string& key) {
    return prefix.empty() ? key : prefix + "." + key;
}

// Reads one file: every message names the file and the field.
struct Reader {
    const std::string& path;

    [[noreturn]] void fail(const std::string& field, const std::string& message) const {
        failJsonField(path, field, message);
    }
    std::string requireString(const json& j, const char* key, const std::string& prefix) const {
        const auto it = j.find(key);
        if (it == j.end())
            fail(join(prefix, key), core::translate("kinema::io::GaitBandFile", "missing field"));
        if (!it->is_string())
            fail(join(prefix, key), core::translate("kinema::io::GaitBandFile", "expected a string"));
        return it->get<std::string>();
    }
    std::optional<std::string> optionalString(const json& j, const char* key,
                                              const std::string& prefix) const {
        const auto it = j.find(key);
        if (it == j.end() || it->is_null()) return std::nullopt;
        if (!it->is_string())
            fail(join(prefix, key), core::translate("kinema::io::GaitBandFile", "expected a string"));
        return it->get<std::string>();
    }
    std::optional<double> optionalPositive(const json& j, const char* key, const std::string& prefix) const {
        const auto it = j.find(key);
        if (it == j.end() || it->is_null()) return std::nullopt;
        if (!it->is_number())
            fail(join(prefix, key), core::translate("kinema::io::GaitBandFile", "expected a number or null"));
        const double v = it->get<double>();
        if (!(v > 0.0) || !std::isfinite(v))
            fail(join(prefix, key), core::translate("kinema::io::GaitBandFile", "must be a positive number"));
        return v;
    }
    std::vector<double> numbers(const json& j, const std::string& field) const {
        if (!j.is_array())
            fail(field, core::translate("kinema::io::GaitBandFile", "expected an array of numbers"));
        std::vector<double> out;
        out.reserve(j.size());
        for (std::size_t i = 0; i < j.size(); ++i) {
            if (!j[i].is_number())
                fail(field + "[" + std::to_string(i) + "]",
                     core::translate("kinema::io::GaitBandFile", "expected a number"));
            const double v = j[i].get<double>();
            if (!std::isfinite(v))
                fail(field + "[" + std::to_string(i) + "]",
                     core::translate("kinema::io::GaitBandFile", "expected a finite number"));
            out.push_back(v);
        }
        return out;
    }
    std::vector<double> percents(const json& j, const std::string& field) const {
        std::vector<double> p = numbers(j, field);
        if (p.size() < 2)
            fail(field,
                 core::translate("kinema::io::GaitBandFile", "expected at least two points (0 and 100)"));
        if (p.front() != 0.0)
            fail(field + "[0]",
                 core::translate("kinema::io::GaitBandFile", "the first point must be 0 (% of the cycle)"));
        if (p.back() != 100.0)
            fail(field + "[" + std::to_string(p.size() - 1) + "]",
                 core::translate("kinema::io::GaitBandFile", "the last point must be 100 (% of the cycle)"));
        for (std::size_t i = 1; i < p.size(); ++i)
            if (!(p[i] > p[i - 1]))
                fail(field + "[" + std::to_string(i) + "]",
                     core::translate("kinema::io::GaitBandFile", "percents must increase"));
        return p;
    }

    core::GaitBandCurve curve(const json& j, const std::string& field,
                              const std::optional<std::vector<double>>& inherited) const {
        if (!j.is_object())
            fail(field, core::translate("kinema::io::GaitBandFile", "expected an object with mean and sd"));
        std::vector<double> percent;
        if (const auto it = j.find("percent"); it != j.end())
            percent = percents(*it, field + ".percent");
        else if (inherited)
            percent = *inherited;
        else
            fail(field + ".percent",
                 core::translate("kinema::io::GaitBandFile",
                                 "missing field (and no \"percent\" for the band or the file)"));
        const auto mean = j.find("mean"), sd = j.find("sd");
        if (mean == j.end())
            fail(field + ".mean", core::translate("kinema::io::GaitBandFile", "missing field"));
        if (sd == j.end()) fail(field + ".sd", core::translate("kinema::io::GaitBandFile", "missing field"));
        const std::vector<double> m = numbers(*mean, field + ".mean"), s = numbers(*sd, field + ".sd");
        for (const auto& [values, name] : {std::pair{&m, "mean"}, std::pair{&s, "sd"}})
            if (values->size() != percent.size())
                fail(field + "." + name,
                     core::format(
                         core::translate("kinema::io::GaitBandFile", "%1 values for %2 percent points"),
                         {std::to_string(values->size()), std::to_string(percent.size())}));
        for (std::size_t i = 0; i < s.size(); ++i)
            if (s[i] < 0.0)
                fail(field + ".sd[" + std::to_string(i) + "]",
                     core::translate("kinema::io::GaitBandFile", "must not be negative"));
        core::GaitBandCurve c;
        c.mean = core::resampleToCycle(percent, m);
        c.sd = core::resampleToCycle(percent, s);
        c.sourcePoints = static_cast<int>(percent.size());
        return c;
    }

    std::optional<std::vector<double>> optionalPercents(const json& j, const std::string& prefix) const {
        const auto it = j.find("percent");
        if (it == j.end()) return std::nullopt;
        return percents(*it, join(prefix, "percent"));
    }

    core::GaitBand band(const json& j, const std::string& field, const core::GaitBandSet& set,
                        const std::optional<std::vector<double>>& setPercent) const {
        if (!j.is_object()) fail(field, core::translate("kinema::io::GaitBandFile", "expected an object"));
        core::GaitBand b;
        b.speed = requireString(j, "speed", field);
        b.id = optionalString(j, "id", field).value_or(set.id + "-" + lower(b.speed));
        b.name = optionalString(j, "name", field).value_or(set.name + ", " + b.speed);
        b.population = optionalString(j, "population", field).value_or(set.population);
        b.citation = optionalString(j, "citation", field).value_or(set.citation);
        b.licence = optionalString(j, "licence", field).value_or(set.licence);
        b.conventions = optionalString(j, "conventions", field).value_or(set.conventions);
        b.speedMetresPerSecond = optionalPositive(j, "speed_m_per_s", field);
        b.speedDimensionless = optionalPositive(j, "speed_dimensionless", field);
        const auto own = optionalPercents(j, field);
        const auto& percent = own ? own : setPercent;
        const auto curves = j.find("curves");
        if (curves == j.end())
            fail(field + ".curves", core::translate("kinema::io::GaitBandFile", "missing field"));
        if (!curves->is_object() || curves->empty())
            fail(field + ".curves", core::translate("kinema::io::GaitBandFile",
                                                    "expected an object of gait variables with mean and sd"));
        for (const auto& [name, c] : curves->items()) {
            const std::string f = field + ".curves." + name;
            const auto v = core::gaitVariableFromString(name);
            if (!v) {
                std::string known;
                for (core::GaitVariable g : core::kAllGaitVariables)
                    known += (known.empty() ? "" : ", ") + std::string(core::toString(g));
                fail(f, core::format(core::translate("kinema::io::GaitBandFile",
                                                     "unknown gait variable (expected %1)"),
                                     {known}));
            }
            b.curves[static_cast<std::size_t>(*v)] = curve(c, f, percent);
        }
        return b;
    }
};

// The points a curve is written at: its own when they were every (100 / (n - 1)) % with n - 1 dividing
// 100 (so the resampled 1 % curve holds them exactly), else every 1 %.
int writtenPoints(const core::GaitBandCurve& c) {
    const int n = c.sourcePoints;
    return n >= 2 && n <= core::kCyclePoints && 100 % (n - 1) == 0 ? n : core::kCyclePoints;
}

OrderedJson percentArray(int points) {
    OrderedJson a = OrderedJson::array();
    const int step = 100 / (points - 1);
    for (int i = 0; i < points; ++i) a.push_back(i * step);
    return a;
}

OrderedJson curveArray(const core::CycleCurve& values, int points) {
    OrderedJson a = OrderedJson::array();
    const int step = 100 / (points - 1);
    for (int i = 0; i < points; ++i) a.push_back(values[static_cast<std::size_t>(i * step)]);
    return a;
}

}  // namespace

namespace {

// The content of the file; its errors get their positions in parseGaitBandSetJson().
core::GaitBandSet gaitBandSetContent(const std::string& text, const std::string& path) {
    const json j = parseJsonText(text, path, 64);
    const Reader r{path};
    if (!j.is_object())
        r.fail("(top level)", core::translate("kinema::io::GaitBandFile", "expected an object"));
    const std::string format = r.requireString(j, "format", "");
    if (format != kGaitBandFormat)
        r.fail("format",
               core::format(core::translate("kinema::io::GaitBandFile", "expected \"%1\", found \"%2\""),
                            {kGaitBandFormat, format}));
    if (const auto v = j.find("version"); v != j.end()) {
        if (!v->is_number_integer())
            r.fail("version", core::translate("kinema::io::GaitBandFile", "expected an integer"));
        if (v->get<int>() > kGaitBandFormatVersion)
            r.fail("version",
                   core::format(core::translate("kinema::io::GaitBandFile",
                                                "version %1 is newer than this Kinema reads (%2)"),
                                {std::to_string(v->get<int>()), std::to_string(kGaitBandFormatVersion)}));
    }
    core::GaitBandSet set;
    set.name = r.requireString(j, "name", "");
    set.citation = r.requireString(j, "citation", "");
    set.id = r.optionalString(j, "id", "").value_or(std::filesystem::path(path).stem().string());
    set.licence = r.optionalString(j, "licence", "").value_or("");
    set.population = r.optionalString(j, "population", "").value_or("");
    set.conventions = r.optionalString(j, "conventions", "").value_or("");
    set.source = r.optionalString(j, "source", "").value_or("");
    const auto setPercent = r.optionalPercents(j, "");
    const auto bands = j.find("bands");
    if (bands == j.end()) r.fail("bands", core::translate("kinema::io::GaitBandFile", "missing field"));
    if (!bands->is_array() || bands->empty())
        r.fail("bands", core::translate("kinema::io::GaitBandFile", "expected a non-empty array of bands"));
    for (std::size_t i = 0; i < bands->size(); ++i) {
        core::GaitBand b = r.band((*bands)[i], "bands[" + std::to_string(i) + "]", set, setPercent);
        for (const core::GaitBand& other : set.bands)
            if (lower(other.id) == lower(b.id))
                r.fail("bands[" + std::to_string(i) + "].id",
                       core::format(
                           core::translate("kinema::io::GaitBandFile", "\"%1\" is used by another band"),
                           {b.id}));
        set.bands.push_back(std::move(b));
    }
    return set;
}

}  // namespace

core::GaitBandSet parseGaitBandSetJson(const std::string& text, const std::string& path) {
    return readJsonContent(text, path, [&] { return gaitBandSetContent(text, path); });
}

core::GaitBandSet readGaitBandSet(const std::filesystem::path& path) {
    return parseGaitBandSetJson(readWholeFile(path), path.string());
}

std::string gaitBandSetToJson(const core::GaitBandSet& set) {
    OrderedJson j;
    j["format"] = kGaitBandFormat;
    j["version"] = kGaitBandFormatVersion;
    j["id"] = set.id;
    j["name"] = set.name;
    j["citation"] = set.citation;
    j["licence"] = set.licence;
    j["population"] = set.population;
    j["conventions"] = set.conventions;
    if (!set.source.empty()) j["source"] = set.source;
    // The file's points: those of its first curve.
    std::optional<int> setPoints;
    for (const core::GaitBand& b : set.bands)
        for (const auto& c : b.curves)
            if (c && !setPoints) setPoints = writtenPoints(*c);
    if (setPoints) j["percent"] = percentArray(*setPoints);
    OrderedJson bands = OrderedJson::array();
    for (const core::GaitBand& b : set.bands) {
        OrderedJson e;
        e["id"] = b.id;
        e["name"] = b.name;
        e["speed"] = b.speed;
        e["speed_m_per_s"] = b.speedMetresPerSecond ? OrderedJson(*b.speedMetresPerSecond) : OrderedJson();
        e["speed_dimensionless"] = b.speedDimensionless ? OrderedJson(*b.speedDimensionless) : OrderedJson();
        if (b.population != set.population) e["population"] = b.population;
        if (b.citation != set.citation) e["citation"] = b.citation;
        if (b.licence != set.licence) e["licence"] = b.licence;
        if (b.conventions != set.conventions) e["conventions"] = b.conventions;
        OrderedJson curves = OrderedJson::object();
        for (core::GaitVariable v : core::kAllGaitVariables) {
            const core::GaitBandCurve* c = b.curve(v);
            if (!c) continue;
            const int points = writtenPoints(*c);
            OrderedJson cj;
            if (points != setPoints) cj["percent"] = percentArray(points);
            cj["mean"] = curveArray(c->mean, points);
            cj["sd"] = curveArray(c->sd, points);
            curves[std::string(core::toString(v))] = cj;
        }
        e["curves"] = curves;
        bands.push_back(e);
    }
    j["bands"] = bands;
    return j.dump(1) + "\n";
}

void writeGaitBandSet(const std::filesystem::path& path, const core::GaitBandSet& set) {
    writeFileAtomically(path, gaitBandSetToJson(set));
}

std::filesystem::path builtInGaitBandDir() {
    return resourceSubdir("gait", "KINEMA_GAIT_DIR");
}

std::vector<core::GaitBandSet> builtInGaitBandSets() {
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(builtInGaitBandDir(), ec))
        if (entry.path().extension() == ".json") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    std::vector<core::GaitBandSet> sets;
    for (const auto& f : files) sets.push_back(readGaitBandSet(f));
    std::sort(sets.begin(), sets.end(),
              [](const core::GaitBandSet& a, const core::GaitBandSet& b) { return a.id < b.id; });
    return sets;
}

core::GaitBandSet loadGaitBandSet(const std::string& nameOrPath) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(nameOrPath, ec)) return readGaitBandSet(nameOrPath);
    const std::vector<core::GaitBandSet> sets = builtInGaitBandSets();
    for (const core::GaitBandSet& s : sets)
        if (lower(s.id) == lower(nameOrPath) || lower(s.name) == lower(nameOrPath)) return s;
    std::string known;
    for (const core::GaitBandSet& s : sets) known += (known.empty() ? "" : ", ") + s.id;
    throw Error(core::format(
        core::translate("kinema::io::GaitBandFile",
                        "unknown gait band set '%1' (not a file; built-in sets in %2: %3)"),
        {nameOrPath, builtInGaitBandDir().string(),
         known.empty() ? core::translate("kinema::io::GaitBandFile", "none", "no built-in gait band set")
                       : known}));
}

}  // namespace kinema::io
