#pragma once
// The command line's messages in the user's language, without Qt: kinema_cli links io and core only, so
// main() (which links Qt when the desktop program is built) hands it a function that looks the text up in
// the loaded translation (ui/document/Language.h). Without one, as in the tests, everything stays English.
// What scripts parse (csv, json, the ids in tables: joint, side, dof names) never goes through here.
// lupdate reads the calls to translate(): the context and the text must be string literals (docs/translation.md).

#include <cstddef>
#include <initializer_list>
#include <string>

namespace kinema::cli {

/// Looks `text` of `context` up ("%n" replaced by `n` when n >= 0) and returns it in UTF-8.
using TranslateHook = std::string (*)(const char* context, const char* text, const char* disambiguation, int n);

/// Installs the look-up (main() does, after loading the translation of the user's language); null: English.
void setTranslateHook(TranslateHook hook);
/// `text` in the user's language (UTF-8); the same signature as QCoreApplication::translate.
std::string translate(const char* context, const char* text, const char* disambiguation = nullptr, int n = -1);
/// `pattern` with %1, %2, ... replaced by `args` in order ("could not read %1").
std::string format(const std::string& pattern, std::initializer_list<std::string> args);
/// `text` followed by spaces up to `columns` terminal columns (a wide character of Chinese counts two), for
/// the labels of the text tables.
std::string padded(const std::string& text, std::size_t columns);

}  // namespace kinema::cli
