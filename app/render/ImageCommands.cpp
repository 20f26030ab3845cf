#include "app/render/ImageCommands.h"

#include <charconv>

#include <CLI/CLI.hpp>

#include "app/cli/Translate.h"
#include "core/Error.h"

namespace kinema::cli {
namespace {

bool parseInt(const std::string& s, int& value) {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), value);
    return r.ec == std::errc() && r.ptr == s.data() + s.size() && !s.empty();
}

}  // namespace

CLI::Validator sizeValidator() {
    return CLI::Validator(
        [](std::string& s) -> std::string {
            const std::size_t x = s.find_first_of("xX");
            int w = 0, h = 0;
            if (x == std::string::npos || !parseInt(s.substr(0, x), w) || !parseInt(s.substr(x + 1), h))
                return format(
                    translate("kinema::cli", "\"%1\" is not a size WIDTHxHEIGHT in pixels (e.g. 1920x1080)"),
                    {s});
            if (w < 16 || h < 16)
                return format(translate("kinema::cli", "size %1 is too small (at least 16x16)"), {s});
            return {};
        },
        "WxH");
}

QSize parseSize(const std::string& text) {
    const std::size_t x = text.find_first_of("xX");
    int w = 0, h = 0;
    if (x == std::string::npos || !parseInt(text.substr(0, x), w) || !parseInt(text.substr(x + 1), h))
        throw Error(format(translate("kinema::cli", "\"%1\" is not a size WIDTHxHEIGHT"), {text}));
    return {w, h};
}

ui::BodyModel parseBodyModel(const std::string& name) {
    if (name == "lines") return ui::BodyModel::Lines;
    if (name == "mesh") return ui::BodyModel::Mesh;
    return ui::BodyModel::Surfaces;
}

ui::CameraPreset parseCameraPreset(const std::string& name) {
    if (name == "front") return ui::CameraPreset::Front;
    if (name == "top") return ui::CameraPreset::Top;
    return ui::CameraPreset::Side;
}

void require3D(const std::string& command) {
    if (!RenderSession::can3D())
        throw Error(format(translate("kinema::cli", "cannot draw the 3D figure for %1: %2"),
                           {command, RenderSession::no3DReason()}));
}

}  // namespace kinema::cli
