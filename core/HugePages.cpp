#include "core/HugePages.h"

#include "core/Platform.h"

namespace kinema::core {

void adviseHugePages(void* data, std::size_t bytes) {
    platform::adviseHugePages(data, bytes);
}

std::vector<double> copyWithHugePages(const std::vector<double>& values) {
    std::vector<double> copy;
    copy.reserve(values.size());
    adviseHugePages(copy.data(), copy.capacity() * sizeof(double));
    copy.assign(values.begin(), values.end());
    return copy;
}

}  // namespace kinema::core
