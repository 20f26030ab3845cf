#pragma once
// Kinema's version, from project(... VERSION ...) in the top-level CMakeLists.txt (the one place it is
// written): core/CMakeLists.txt passes it as KINEMA_VERSION to everything that links kinema_core.

namespace kinema::core {

/// "0.1.0".
inline constexpr const char* kVersion = KINEMA_VERSION;

}  // namespace kinema::core
