#include "ui/NormLibrary.h"

#include "io/NormSetFile.h"

namespace kinema::ui {

const std::vector<std::shared_ptr<const core::NormSet>>& normLibrary(QString* error) {
    static QString loadError;
    static const std::vector<std::shared_ptr<const core::NormSet>> sets = [] {
        std::vector<std::shared_ptr<const core::NormSet>> out;
        try {
            for (auto& n : io::builtInNormSets()) out.push_back(std::make_shared<const core::NormSet>(std::move(n)));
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

}  // namespace kinema::ui
