#pragma once
// The norm sets the user can choose from (the built-in ones, io/NormSetFile.h), loaded once.

#include <memory>
#include <vector>

#include <QString>

#include "core/NormSet.h"

namespace kinema::ui {

/// The built-in norm sets, sorted by id; empty (with `error` set) when they cannot be read. Never throws.
const std::vector<std::shared_ptr<const core::NormSet>>& normLibrary(QString* error = nullptr);
/// The set with id `id`, else the first one, else null.
std::shared_ptr<const core::NormSet> findNormSet(const QString& id);
/// The default: the source paper's set ("zhao2012") when present.
inline std::shared_ptr<const core::NormSet> defaultNormSet() { return findNormSet(QStringLiteral("zhao2012")); }

}  // namespace kinema::ui
