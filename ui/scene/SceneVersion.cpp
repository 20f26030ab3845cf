#include "ui/scene/SceneVersion.h"

#include <vtkVersion.h>

namespace kinema::ui {

QString vtkVersionText() { return QString::fromLatin1(vtkVersion::GetVTKVersion()); }

}  // namespace kinema::ui
