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

}  // namespace kinema::cli
