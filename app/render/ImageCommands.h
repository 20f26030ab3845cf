#pragma once
// What `kinema snapshot` and `kinema animate` share: their option words (size, body model, view) and the
// check for a display.

#include <ostream>
#include <string>

#include <QSize>

#include "app/render/RenderSession.h"
#include "ui/scene/Scene.h"

namespace CLI {
class Validator;
}

namespace kinema::cli {

/// The --size validator: "WIDTHxHEIGHT" (a usage error, exit 2, otherwise).
CLI::Validator sizeValidator();
/// "1920x1080" as a size (the validator's format: call after it accepted).
QSize parseSize(const std::string& text);
/// "lines", "surfaces", "mesh" / "front", "side", "top" (IsMember-checked options).
ui::BodyModel parseBodyModel(const std::string& name);
ui::CameraPreset parseCameraPreset(const std::string& name);

/// Throws kinema::Error with RenderSession::no3DReason() when the 3D figure cannot be drawn.
void require3D(const std::string& command);

}  // namespace kinema::cli
