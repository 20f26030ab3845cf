#include "ui/EditLayer.h"

#include <algorithm>

namespace kinema::ui {

std::optional<double> EditLayer::find(int frame, int column) const {
    auto it = m_values.find({frame, column});
    if (it == m_values.end()) return std::nullopt;
    return it->second;
}

std::size_t EditLayer::editedFrameCount() const {
    std::size_t count = 0;
    int last = -1;
    for (const auto& [key, value] : m_values) {
        if (key.first != last) ++count;
        last = key.first;
    }
    return count;
}

void EditLayer::applyToFrame(const core::Motion& captured, core::Motion& effective, int frame) const {
    const auto f = static_cast<std::size_t>(frame);
    std::copy_n(captured.frame(f), captured.channelCount(), effective.frame(f));
    for (auto it = m_values.lower_bound({frame, 0}); it != m_values.end() && it->first.first == frame; ++it)
        effective.value(f, static_cast<std::size_t>(it->first.second)) = it->second;
}

}  // namespace kinema::ui
