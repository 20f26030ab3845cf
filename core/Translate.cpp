#include "core/Translate.h"

#include <atomic>
#include <vector>

namespace kinema::core {
namespace {

// Atomic: a test installs a hook while a suit session's or an analysis' worker may be looking a text up.
std::atomic<TranslateHook> g_hook{nullptr};

}  // namespace

void setTranslateHook(TranslateHook hook) { g_hook.store(hook); }

std::string translate(const char* context, const char* text, const char* disambiguation, int n) {
    if (const TranslateHook hook = g_hook.load(std::memory_order_acquire)) return hook(context, text, disambiguation, n);
    std::string out(text);
    if (n >= 0)
        for (std::size_t at = out.find("%n"); at != std::string::npos; at = out.find("%n", at))
            out.replace(at, 2, std::to_string(n));
    return out;
}

std::string format(const std::string& pattern, std::initializer_list<std::string> args) {
    const std::vector<std::string> values(args);
    std::string out;
    out.reserve(pattern.size());
    // One pass over the pattern, so that an argument holding "%2" (a file name) is not replaced in turn.
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] == '%' && i + 1 < pattern.size() && pattern[i + 1] >= '1' && pattern[i + 1] <= '9') {
            const auto index = static_cast<std::size_t>(pattern[i + 1] - '1');
            if (index < values.size()) {
                out += values[index];
                ++i;
                continue;
            }
        }
        out += pattern[i];
    }
    return out;
}

}  // namespace kinema::core
