#include "io/CurveSetFile.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <nlohmann/json.hpp>

#include "core/Translate.h"
#include "io/AtomicFile.h"
#include "io/JsonText.h"

namespace kinema::io {

namespace {

using Json = nlohmann::ordered_json;
using core::Curve;
using core::CurveEntry;
using core::CurveSet;
using core::Key;

constexpr int kMaxDepth = 128;

std::string dumpScalar(const Json& v) {
    return v.dump(-1, ' ', false, Json::error_handler_t::replace);
}

bool isScalar(const Json& v) {
    return !v.is_structured();
}

/// Scalars, arrays of scalars, and objects/arrays whose members are those: printed on one line.
bool isSimple(const Json& v) {
    if (isScalar(v)) return true;
    for (const auto& e : v) {
        if (isScalar(e)) continue;
        if (e.is_array() && std::all_of(e.begin(), e.end(), isScalar)) continue;
        return false;
    }
    return true;
}

void emitCompact(const Json& v, std::string& out) {
    if (isScalar(v)) {
        out += dumpScalar(v);
    } else if (v.is_array()) {
        out += '[';
        bool first = true;
        for (const auto& e : v) {
            if (!first) out += ", ";
            first = false;
            emitCompact(e, out);
        }
        out += ']';
    } else {
        out += '{';
        bool first = true;
        for (auto it = v.begin(); it != v.end(); ++it) {
            if (!first) out += ", ";
            first = false;
            out += dumpScalar(Json(it.key()));
            out += ": ";
            emitCompact(it.value(), out);
        }
        out += '}';
    }
}

void emit(const Json& v, int indent, std::string& out) {
    if (isSimple(v) || v.empty()) {
        emitCompact(v, out);
        return;
    }
    const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
    out += v.is_array() ? "[\n" : "{\n";
    std::size_t i = 0;
    for (auto it = v.begin(); it != v.end(); ++it, ++i) {
        out += pad;
        if (v.is_object()) {
            out += dumpScalar(Json(it.key()));
            out += ": ";
        }
        emit(it.value(), indent + 2, out);
        out += i + 1 < v.size() ? ",\n" : "\n";
    }
    out += std::string(static_cast<std::size_t>(indent), ' ');
    out += v.is_array() ? ']' : '}';
}

std::string typeName(const Json& v) {
    std::string found = v.type_name();
    if (v.is_primitive() && !v.is_null()) found += " " + dumpScalar(v).substr(0, 40);
    return found;
}

/// Reads fields of one JSON object, naming the field path in errors.
class ObjectReader {
public:
    ObjectReader(const std::string& file, const Json& object, std::string path)
        : m_file(file), m_object(object), m_path(std::move(path)) {
        if (!m_object.is_object())
            fail(m_path.empty() ? "(root)" : m_path,
                 core::format(core::translate("kinema::io::CurveSetFile", "expected an object, found %1"),
                              {typeName(m_object)}));
    }

    [[noreturn]] void fail(const std::string& field, const std::string& message) const {
        throw CurveSetFormatError(m_file, field, message);
    }
    std::string fieldPath(const std::string& name) const {
        return m_path.empty() ? name : m_path + "." + name;
    }

    const Json* get(const std::string& name) {
        m_known.insert(name);
        const auto it = m_object.find(name);
        return it == m_object.end() ? nullptr : &*it;
    }
    const Json& require(const std::string& name) {
        const Json* v = get(name);
        if (!v) fail(fieldPath(name), core::translate("kinema::io::CurveSetFile", "missing"));
        return *v;
    }
    std::string string(const std::string& name, const std::string* fallback = nullptr) {
        const Json* v = fallback ? get(name) : &require(name);
        if (!v) return *fallback;
        if (!v->is_string())
            fail(fieldPath(name),
                 core::format(core::translate("kinema::io::CurveSetFile", "expected a string, found %1"),
                              {typeName(*v)}));
        return v->get<std::string>();
    }
    double number(const std::string& name, const double* fallback = nullptr) {
        const Json* v = fallback ? get(name) : &require(name);
        if (!v) return *fallback;
        return numberOf(*v, fieldPath(name));
    }
    double numberOf(const Json& v, const std::string& path) const {
        if (!v.is_number())
            fail(path,
                 core::format(core::translate("kinema::io::CurveSetFile", "expected a number, found %1"),
                              {typeName(v)}));
        const double d = v.get<double>();
        if (!std::isfinite(d)) fail(path, core::translate("kinema::io::CurveSetFile", "number out of range"));
        return d;
    }
    std::uint64_t unsignedInteger(const std::string& name, std::uint64_t max) {
        const Json& v = require(name);
        if (!v.is_number_unsigned() || v.get<std::uint64_t>() > max) {
            fail(fieldPath(name), core::format(core::translate("kinema::io::CurveSetFile",
                                                               "expected an integer in [0, %1], found %2"),
                                               {std::to_string(max), typeName(v)}));
        }
        return v.get<std::uint64_t>();
    }
    bool boolean(const std::string& name, bool fallback) {
        const Json* v = get(name);
        if (!v) return fallback;
        if (!v->is_boolean())
            fail(fieldPath(name),
                 core::format(core::translate("kinema::io::CurveSetFile", "expected true or false, found %1"),
                              {typeName(*v)}));
        return v->get<bool>();
    }
    /// The members not read so far, as a serialized JSON object ("" if none).
    std::string extras() const {
        Json extra = Json::object();
        for (auto it = m_object.begin(); it != m_object.end(); ++it) {
            if (!m_known.count(it.key())) extra[it.key()] = it.value();
        }
        return extra.empty() ? std::string() : extra.dump(-1, ' ', false, Json::error_handler_t::replace);
    }

private:
    const std::string& m_file;
    const Json& m_object;
    std::string m_path;
    std::set<std::string> m_known;
};

core::HandleOffset readHandle(ObjectReader& r, const std::string& name, core::HandleOffset fallback) {
    const Json* v = r.get(name);
    if (!v) return fallback;
    const std::string path = r.fieldPath(name);
    if (!v->is_array() || v->size() != 2)
        r.fail(path, core::format(core::translate("kinema::io::CurveSetFile", "expected [dx, dy], found %1"),
                                  {typeName(*v)}));
    return {r.numberOf((*v)[0], path + "[0]"), r.numberOf((*v)[1], path + "[1]")};
}

Key readKey(const std::string& file, const Json& j, const std::string& path, CurveEntry& entry) {
    ObjectReader r(file, j, path);
    Key k;
    k.id = static_cast<std::uint32_t>(r.unsignedInteger("id", 0xFFFFFFFFu));
    if (k.id == 0)
        r.fail(r.fieldPath("id"), core::translate("kinema::io::CurveSetFile", "key ids start at 1"));
    k.time = r.number("time");
    k.value = r.number("value");
    const std::string defaultHandle = core::toString(core::HandleType::AutoClamped);
    const std::string handle = r.string("handle", &defaultHandle);
    const auto type = core::handleTypeFromString(handle);
    if (!type)
        r.fail(r.fieldPath("handle"),
               core::format(core::translate("kinema::io::CurveSetFile", "unknown handle type \"%1\""),
                            {handle}));
    k.handleType = *type;
    k.in = readHandle(r, "in", {-1.0, 0.0});
    k.out = readHandle(r, "out", {1.0, 0.0});
    const std::string defaultInterp = core::toString(core::Interpolation::Cubic);
    const std::string interp = r.string("interpolation", &defaultInterp);
    const auto interpolation = core::interpolationFromString(interp);
    if (!interpolation)
        r.fail(r.fieldPath("interpolation"),
               core::format(core::translate("kinema::io::CurveSetFile", "unknown interpolation \"%1\""),
                            {interp}));
    k.interpolation = *interpolation;
    const std::string extra = r.extras();
    if (!extra.empty()) entry.keyExtraJson.emplace_back(k.id, extra);
    return k;
}

core::TimeBase readTimeBase(ObjectReader& r) {
    const std::string fallback = "gaitCyclePercent";
    const std::string name = r.string("timeBase", &fallback);
    if (name == "gaitCyclePercent") return core::TimeBase::GaitCyclePercent;
    if (name == "clipSeconds") return core::TimeBase::ClipSeconds;
    r.fail(r.fieldPath("timeBase"), core::format(core::translate("kinema::io::CurveSetFile",
                                                                 "expected \"%1\" or \"%2\", found \"%3\""),
                                                 {"gaitCyclePercent", "clipSeconds", name}));
}

CurveEntry readCurve(const std::string& file, const Json& j, const std::string& path, core::TimeBase timeBase,
                     std::vector<std::string>* warnings) {
    ObjectReader r(file, j, path);
    CurveEntry e;
    e.joint = r.string("joint");
    const std::string both = core::kSideBoth;
    e.side = r.string("side", &both);
    const std::string flexion = "flexion";
    e.dof = r.string("dof", &flexion);
    const std::string hermite = "hermite";
    const std::string mode = r.string("handleMode", &hermite);
    if (mode != "hermite" && mode != "weighted") {
        r.fail(r.fieldPath("handleMode"),
               core::format(
                   core::translate("kinema::io::CurveSetFile", "expected \"%1\" or \"%2\", found \"%3\""),
                   {"hermite", "weighted", mode}));
    }
    if (const Json* origin = r.get("origin")) {
        ObjectReader o(file, *origin, r.fieldPath("origin"));
        const std::string authored = "authored";
        const std::string kind = o.string("kind", &authored);
        if (kind == "fitted") {
            e.origin.kind = core::CurveOrigin::Kind::Fitted;
            const std::string none;
            e.origin.sourceFile = o.string("file", &none);
            const double zero = 0.0;
            e.origin.toleranceDeg = o.number("toleranceDeg", &zero);
        } else if (kind != "authored") {
            o.fail(o.fieldPath("kind"),
                   core::format(
                       core::translate("kinema::io::CurveSetFile", "expected \"%1\" or \"%2\", found \"%3\""),
                       {"authored", "fitted", kind}));
        }
    }
    e.edited = r.boolean("edited", false);
    if (const Json* fit = r.get("fit")) {
        ObjectReader f(file, *fit, r.fieldPath("fit"));
        core::FitStatistics s;
        s.rmsDeg = f.number("rmsDeg");
        s.maxErrorDeg = f.number("maxErrorDeg");
        const double zero = 0.0;
        s.maxErrorTime = f.number("maxErrorTime", &zero);
        s.keyCount = static_cast<std::size_t>(f.unsignedInteger("keyCount", 1u << 30));
        s.sampleCount = static_cast<std::size_t>(f.unsignedInteger("sampleCount", 1u << 30));
        e.fit = s;
    }
    const Json& keys = r.require("keys");
    const std::string keysPath = r.fieldPath("keys");
    if (!keys.is_array())
        r.fail(keysPath,
               core::format(core::translate("kinema::io::CurveSetFile", "expected an array, found %1"),
                            {typeName(keys)}));
    std::vector<Key> parsed;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        parsed.push_back(readKey(file, keys[i], keysPath + "[" + std::to_string(i) + "]", e));
    }
    e.extraJson = r.extras();
    try {
        e.curve = Curve(timeBase, std::move(parsed),
                        mode == "weighted" ? core::HandleMode::Weighted : core::HandleMode::Hermite);
    } catch (const kinema::Error& error) {
        r.fail(keysPath, error.what());
    }
    if (warnings) {
        for (const std::string& repair : e.curve.repairs()) {
            warnings->push_back(file + ": " + path + ": " + repair);
        }
    }
    return e;
}

Json handleJson(const core::HandleOffset& h) {
    return Json::array({h.dx, h.dy});
}

Json parseExtra(const std::string& text) {
    if (text.empty()) return Json::object();
    Json extra;
    try {
        extra = Json::parse(text);
    } catch (const Json::exception& e) {
        throw kinema::Error(core::format(
            core::translate("kinema::io::CurveSetFile", "curve set: extra fields are not valid JSON: %1"),
            {e.what()}));
    }
    if (!extra.is_object())
        throw kinema::Error(
            core::translate("kinema::io::CurveSetFile", "curve set: extra fields must be a JSON object"));
    return extra;
}

void appendExtra(Json& object, const std::string& text) {
    const Json extra = parseExtra(text);
    for (auto it = extra.begin(); it != extra.end(); ++it) {
        if (!object.contains(it.key())) object[it.key()] = it.value();
    }
}

Json curveJson(const CurveEntry& e) {
    Json c = Json::object();
    c["joint"] = e.joint;
    c["side"] = e.side;
    c["dof"] = e.dof;
    c["handleMode"] = e.curve.handleMode() == core::HandleMode::Weighted ? "weighted" : "hermite";
    Json origin = Json::object();
    if (e.origin.kind == core::CurveOrigin::Kind::Fitted) {
        origin["kind"] = "fitted";
        origin["file"] = e.origin.sourceFile;
        origin["toleranceDeg"] = e.origin.toleranceDeg;
    } else {
        origin["kind"] = "authored";
    }
    c["origin"] = origin;
    c["edited"] = e.edited;
    if (e.fit) {
        c["fit"] = Json::object({{"rmsDeg", e.fit->rmsDeg},
                                 {"maxErrorDeg", e.fit->maxErrorDeg},
                                 {"maxErrorTime", e.fit->maxErrorTime},
                                 {"keyCount", e.fit->keyCount},
                                 {"sampleCount", e.fit->sampleCount}});
    }
    Json keys = Json::array();
    for (const Key& k : e.curve.keys()) {
        Json key = Json::object();
        key["id"] = k.id;
        key["time"] = k.time;
        key["value"] = k.value;
        key["handle"] = core::toString(k.handleType);
        key["in"] = handleJson(k.in);
        key["out"] = handleJson(k.out);
        key["interpolation"] = core::toString(k.interpolation);
        for (const auto& [id, extra] : e.keyExtraJson) {
            if (id == k.id) appendExtra(key, extra);
        }
        keys.push_back(std::move(key));
    }
    c["keys"] = std::move(keys);
    appendExtra(c, e.extraJson);
    return c;
}

}  // namespace

namespace {

// The content of the file; its errors get their positions in parseCurveSet().
core::CurveSet curveSetContent(std::string_view text, const std::string& fileName,
                               std::vector<std::string>* warnings) {
    const Json doc = parseJsonText(text, fileName, kMaxDepth);

    ObjectReader r(fileName, doc, "");
    const std::string format = r.string("format");
    if (format != kCurveSetFormat) {
        r.fail("format",
               core::format(core::translate("kinema::io::CurveSetFile", "expected \"%1\", found \"%2\""),
                            {kCurveSetFormat, format}));
    }
    const std::uint64_t version = r.unsignedInteger("version", 1000000);
    if (version != static_cast<std::uint64_t>(kCurveSetVersion)) {
        r.fail("version",
               core::format(core::translate("kinema::io::CurveSetFile",
                                            "version %1 is not supported (this Kinema reads version %2)"),
                            {std::to_string(version), std::to_string(kCurveSetVersion)}));
    }
    CurveSet set(readTimeBase(r));
    const std::string empty;
    set.setDescription(r.string("description", &empty));
    set.setNormSet(r.string("normSet", &empty));
    if (const Json* cursors = r.get("cursors")) {
        ObjectReader c(fileName, *cursors, "cursors");
        const double left = 0.0;
        const double right = 0.5 * core::kCyclePercent;
        const double l = c.number("left", &left);
        set.setCursors(l, c.number("right", &right));
    }
    set.setPhaseLock(r.boolean("phaseLock", false));
    const Json& curves = r.require("curves");
    if (!curves.is_array())
        r.fail("curves",
               core::format(core::translate("kinema::io::CurveSetFile", "expected an array, found %1"),
                            {typeName(curves)}));
    for (std::size_t i = 0; i < curves.size(); ++i) {
        const std::string path = "curves[" + std::to_string(i) + "]";
        CurveEntry entry = readCurve(fileName, curves[i], path, set.timeBase(), warnings);
        if (set.find(entry.joint, entry.side, entry.dof) &&
            set.find(entry.joint, entry.side, entry.dof)->side == entry.side) {
            r.fail(path,
                   core::format(core::translate("kinema::io::CurveSetFile", "a second curve for %1/%2/%3"),
                                {entry.joint, entry.side, entry.dof}));
        }
        set.set(std::move(entry));
    }
    set.setExtraJson(r.extras());
    return set;
}

}  // namespace

core::CurveSet parseCurveSet(std::string_view text, const std::string& fileName,
                             std::vector<std::string>* warnings) {
    try {
        return curveSetContent(text, fileName, warnings);
    } catch (const CurveSetFormatError& e) {
        if (e.line() > 0) throw;
        const TextPosition at = locateJsonField(text, e.field());
        throw CurveSetFormatError(e.file(), e.field(), e.message(), at.line, at.column);
    } catch (const Json::exception& e) {
        failJsonLibrary(fileName, e);
    }
}

std::string serializeCurveSet(const core::CurveSet& set) {
    Json doc = Json::object();
    doc["format"] = kCurveSetFormat;
    doc["version"] = kCurveSetVersion;
    doc["description"] = set.description();
    doc["timeBase"] = set.timeBase() == core::TimeBase::GaitCyclePercent ? "gaitCyclePercent" : "clipSeconds";
    doc["normSet"] = set.normSet();
    doc["cursors"] = Json::object({{"left", set.cursorLeft()}, {"right", set.cursorRight()}});
    doc["phaseLock"] = set.phaseLock();
    Json curves = Json::array();
    for (const CurveEntry& e : set.curves()) curves.push_back(curveJson(e));
    doc["curves"] = std::move(curves);
    appendExtra(doc, set.extraJson());
    std::string out;
    emit(doc, 0, out);
    out += '\n';
    return out;
}

core::CurveSet readCurveSet(const std::filesystem::path& path, std::vector<std::string>* warnings) {
    return parseCurveSet(readWholeFile(path), path.string(), warnings);
}

void writeCurveSet(const std::filesystem::path& path, const core::CurveSet& set) {
    writeFileAtomically(path, serializeCurveSet(set));
}

}  // namespace kinema::io
