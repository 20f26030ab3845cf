#include "ui/document/NormLibrary.h"

#include <QObject>

#include "io/NormSetFile.h"

namespace kinema::ui {

const std::vector<std::shared_ptr<const core::NormSet>>& normLibrary(QString* error) {
    static QString loadError;
    static const std::vector<std::shared_ptr<const core::NormSet>> sets = [] {
        std::vector<std::shared_ptr<const core::NormSet>> out;
        try {
            for (auto& n : io::builtInNormSets()) out.push_back(std::make_shared<const core::NormSet>(std::move(n)));
            // The gait norms after the ranges of motion: they judge each gait cycle against a band.
            for (auto& n : io::builtInGaitNormSets()) out.push_back(std::make_shared<const core::NormSet>(std::move(n)));
        } catch (const std::exception& e) {
            loadError = QString::fromStdString(e.what());
        }
        return out;
    }();
    if (error) *error = loadError;
    return sets;
}

std::shared_ptr<const core::NormSet> findNormSet(const QString& id) {
    const auto& sets = normLibrary();
    for (const auto& s : sets)
        if (QString::fromStdString(s->id) == id) return s;
    return sets.empty() ? nullptr : sets.front();
}

QString normSetCaveat(const core::NormSet& norms) {
    if (norms.id != "zhao2012") return {};
    return QObject::tr("Known flaws of this table: too permissive for hip flexion (145° against 120–125° in AAOS, "
                       "Merck and VA), too strict for hip and shoulder external rotation (30° against 45–90°).");
}

}  // namespace kinema::ui
