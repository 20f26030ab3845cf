#pragma once
// The version of VTK the 3D view runs on, for Help ▸ About: VTK stays inside the scene room, so the
// other rooms ask here.

#include <QString>

namespace kinema::ui {

/// "9.1.0": the VTK library the program is running with.
QString vtkVersionText();

}  // namespace kinema::ui
