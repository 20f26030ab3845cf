#pragma once
// The norm sets the user can choose from (the built-in ones, io/NormSetFile.h), loaded once.

#include <memory>
#include <vector>

#include <QString>

#include "core/ClinicalAnalysis.h"
#include "core/NormSet.h"

namespace kinema::ui {

/// The built-in norm sets, sorted by id; empty (with `error` set) when they cannot be read. Never throws.
const std::vector<std::shared_ptr<const core::NormSet>>& normLibrary(QString* error = nullptr);
/// The set with id `id`, else the first one, else null.
std::shared_ptr<const core::NormSet> findNormSet(const QString& id);
/// The default, as on the command line: AAOS (core::kDefaultNormSetId) when present.
inline std::shared_ptr<const core::NormSet> defaultNormSet() {
    return findNormSet(QString::fromLatin1(core::kDefaultNormSetId));
}
/// What the user should know about a set before trusting it, one sentence (empty when nothing): the source
/// paper's Zhao 2012 table is too permissive for hip flexion, too strict for hip and shoulder external rotation.
QString normSetCaveat(const core::NormSet& norms);

}  // namespace kinema::ui
