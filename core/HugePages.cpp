#include "core/HugePages.h"

#include <cstdint>

#include <sys/mman.h>

namespace kinema::core {

void adviseHugePages(void* data, std::size_t bytes) {
    constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
    if (bytes < 2 * kHuge) return;
    const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
    const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
    if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

std::vector<double> copyWithHugePages(const std::vector<double>& values) {
    std::vector<double> copy;
    copy.reserve(values.size());
    adviseHugePages(copy.data(), copy.capacity() * sizeof(double));
    copy.assign(values.begin(), values.end());
    return copy;
}

}  // namespace kinema::core
