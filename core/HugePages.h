#pragma once
// Transparent huge pages for large buffers: a 100 MB array filled once then costs a few dozen page
// faults instead of tens of thousands (on this VM a 4 KiB fault costs a few microseconds, which added
// up to about a third of opening a 100 MB file). Only advice: failures are ignored.

#include <cstddef>
#include <vector>

namespace kinema::core {

/// Advises huge pages for the 2 MiB-aligned interior of [data, data + bytes); small buffers are left.
void adviseHugePages(void* data, std::size_t bytes);

/// A copy of `values` in a buffer advised for huge pages before it is touched.
std::vector<double> copyWithHugePages(const std::vector<double>& values);

}  // namespace kinema::core
