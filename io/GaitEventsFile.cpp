#include "io/GaitEventsFile.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "core/Error.h"
#include "core/Translate.h"
#include "io/AtomicFile.h"
#include "io/JsonText.h"

namespace kinema::io {

namespace {

constexpr const char* kFormat = "kinema-gait-events";
constexpr int kVersion = 1;

const nlohmann::json& require(const nlohmann::json& j, const char* key, const std::string& path,
                              const std::string& field) {
    const auto it = j.find(key);
    if (it == j.end())
        failJsonField(path, field, core::translate("kinema::io::GaitEventsFile", "missing field"));
    return *it;
}

}  // namespace

std::filesystem::path gaitEventsPathFor(const std::filesystem::path& capture) {
    return std::filesystem::path(capture.string() + ".events.json");
}

namespace {

// The content of the file; its errors get their positions in parseGaitEventsJson().
GaitEventsFile gaitEventsContent(const std::string& text, const std::string& path) {
    const nlohmann::json j = parseJsonText(text, path);
    if (!j.is_object())
        failJsonField(path, "(top level)",
                      core::translate("kinema::io::GaitEventsFile", "expected an object"));
    const auto& format = require(j, "format", path, "format");
    if (!format.is_string() || format.get<std::string>() != kFormat)
        failJsonField(
            path, "format",
            core::format(core::translate("kinema::io::GaitEventsFile", "expected \"%1\""), {kFormat}));
    const auto& version = require(j, "version", path, "version");
    if (!version.is_number_integer() || version.get<int>() > kVersion)
        failJsonField(path, "version",
                      core::format(core::translate("kinema::io::GaitEventsFile", "expected %1 or lower"),
                                   {std::to_string(kVersion)}));

    GaitEventsFile out;
    if (const auto it = j.find("capture"); it != j.end()) {
        if (!it->is_string())
            failJsonField(path, "capture",
                          core::translate("kinema::io::GaitEventsFile", "expected the capture's file name"));
        out.capture = it->get<std::string>();
    }
    const auto& frames = require(j, "frame_count", path, "frame_count");
    if (!frames.is_number_unsigned())
        failJsonField(path, "frame_count",
                      core::translate("kinema::io::GaitEventsFile", "expected a whole number of frames"));
    out.frameCount = frames.get<std::size_t>();
    const auto& frameTime = require(j, "frame_time", path, "frame_time");
    if (!frameTime.is_number() || frameTime.get<double>() <= 0.0)
        failJsonField(path, "frame_time",
                      core::translate("kinema::io::GaitEventsFile", "expected seconds per frame (> 0)"));
    out.frameTimeSeconds = frameTime.get<double>();

    const auto& events = require(j, "events", path, "events");
    if (!events.is_array())
        failJsonField(path, "events", core::translate("kinema::io::GaitEventsFile", "expected an array"));
    for (std::size_t i = 0; i < events.size(); ++i) {
        const std::string field = "events[" + std::to_string(i) + "]";
        const auto& e = events[i];
        if (!e.is_object())
            failJsonField(path, field, core::translate("kinema::io::GaitEventsFile", "expected an object"));
        core::GaitEvent event;
        const auto& side = require(e, "side", path, field + ".side");
        if (side == "left")
            event.side = core::Side::Left;
        else if (side == "right")
            event.side = core::Side::Right;
        else
            failJsonField(path, field + ".side",
                          core::translate("kinema::io::GaitEventsFile", "expected \"left\" or \"right\""));
        const auto& kind = require(e, "kind", path, field + ".kind");
        const auto parsedKind =
            kind.is_string() ? core::gaitEventKindFromString(kind.get<std::string>()) : std::nullopt;
        if (!parsedKind)
            failJsonField(
                path, field + ".kind",
                core::translate("kinema::io::GaitEventsFile", "expected \"foot_strike\" or \"foot_off\""));
        event.kind = *parsedKind;
        const auto& frame = require(e, "frame", path, field + ".frame");
        if (!frame.is_number())
            failJsonField(path, field + ".frame",
                          core::translate("kinema::io::GaitEventsFile", "expected a frame number (0-based)"));
        event.frame = frame.get<double>();
        if (event.frame < 0.0 || event.frame > static_cast<double>(out.frameCount))
            failJsonField(path, field + ".frame",
                          core::format(core::translate("kinema::io::GaitEventsFile",
                                                       "frame %1 is outside the capture's %2 frames"),
                                       {nlohmann::json(event.frame).dump(), std::to_string(out.frameCount)}));
        if (const auto m = e.find("manual"); m != e.end()) {
            if (!m->is_boolean())
                failJsonField(path, field + ".manual",
                              core::translate("kinema::io::GaitEventsFile", "expected true or false"));
            event.manual = m->get<bool>();
        }
        if (const auto c = e.find("confidence"); c != e.end()) {
            if (!c->is_number() || c->get<double>() < 0.0 || c->get<double>() > 1.0)
                failJsonField(path, field + ".confidence",
                              core::translate("kinema::io::GaitEventsFile", "expected a number from 0 to 1"));
            event.confidence = c->get<double>();
        }
        out.events.push_back(event);
    }
    std::stable_sort(out.events.begin(), out.events.end(),
                     [](const core::GaitEvent& a, const core::GaitEvent& b) { return a.frame < b.frame; });
    return out;
}

}  // namespace

GaitEventsFile parseGaitEventsJson(const std::string& text, const std::string& path) {
    return readJsonContent(text, path, [&] { return gaitEventsContent(text, path); });
}

std::string gaitEventsToJson(const GaitEventsFile& file) {
    nlohmann::ordered_json j;
    j["format"] = kFormat;
    j["version"] = kVersion;
    j["capture"] = file.capture;
    j["frame_count"] = file.frameCount;
    j["frame_time"] = file.frameTimeSeconds;
    nlohmann::ordered_json events = nlohmann::ordered_json::array();
    for (const core::GaitEvent& e : file.events) {
        nlohmann::ordered_json o;
        o["side"] = std::string(core::toString(e.side));
        o["kind"] = std::string(core::toString(e.kind));
        o["frame"] = e.frame;
        o["manual"] = e.manual;
        o["confidence"] = e.confidence;
        events.push_back(std::move(o));
    }
    j["events"] = std::move(events);
    return j.dump(2) + "\n";
}

GaitEventsFile readGaitEventsFile(const std::filesystem::path& path) {
    return parseGaitEventsJson(readWholeFile(path), path.string());
}

void writeGaitEventsFile(const std::filesystem::path& path, const GaitEventsFile& file) {
    writeFileAtomically(path, gaitEventsToJson(file));
}

}  // namespace kinema::io
