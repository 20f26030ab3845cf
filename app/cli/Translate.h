#pragma once
// The command line's messages in the user's language, without Qt: the look-up is core's
// (core/Translate.h), which main() points at the loaded translation; here only what the text tables add.
// What scripts parse (csv, json, the ids in tables: joint, side, dof names) never goes through here.

#include <cstddef>
#include <string>

#include "core/Translate.h"

namespace kinema::cli {

using core::format;
using core::translate;

/// `text` followed by spaces up to `columns` terminal columns (a wide character of Chinese counts two), for
/// the labels of the text tables.
std::string padded(const std::string& text, std::size_t columns);
/// Spaces up to `columns` terminal columns followed by `text`: a right-aligned table header (as printf's
/// "%8s" for ASCII).
std::string rightAligned(const std::string& text, std::size_t columns);

/// `v` as `out << v` writes it on a stream of the C locale (6 significant digits: "0.5", "1.1", "120"), for
/// the arguments of a pattern whose English wrote the number on the stream itself.
std::string numberText(double v);
/// `v` as printf's conversion `spec` writes it ("%.1f", "%6.1f", "%+6.1f": one conversion of a double).
std::string printed(const char* spec, double v);
/// `v` with `decimals` decimals, as a stream of the C locale writes it with std::fixed.
std::string fixedText(double v, int decimals);

}  // namespace kinema::cli
