#pragma once
// Sentences a person reads, in the user's language, without Qt: core and io build error messages, reader
// warnings, analysis notes and the suit session's messages, and kinema_core links no Qt. main() (which
// links Qt when the desktop program is built) hands core a function that looks the text up in the loaded
// translation (ui/document/Language.h); without one, as in the tests, everything stays English.
// What scripts parse (csv, json, the ids in tables: joint, side, dof names) never goes through here.
// lupdate reads the calls to translate(): the context and the text must be string literals, and the
// pattern's arguments are filled in afterwards with format() (docs/translation.md).

#include <initializer_list>
#include <string>

namespace kinema::core {

/// Looks `text` of `context` up ("%n" replaced by `n` when n >= 0) and returns it in UTF-8.
using TranslateHook = std::string (*)(const char* context, const char* text, const char* disambiguation, int n);

/// Installs the look-up (main() does, before anything is read); null: English. May be called while other
/// threads look texts up.
void setTranslateHook(TranslateHook hook);
/// `text` in the user's language (UTF-8); the same signature as QCoreApplication::translate.
std::string translate(const char* context, const char* text, const char* disambiguation = nullptr, int n = -1);
/// `pattern` with %1, %2, ... replaced by `args` in order ("could not read %1"); an argument's own "%2" is
/// left as it is.
std::string format(const std::string& pattern, std::initializer_list<std::string> args);

}  // namespace kinema::core
