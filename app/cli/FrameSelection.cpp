#include "app/cli/FrameSelection.h"

#include <charconv>

#include "app/cli/Translate.h"
#include "core/Error.h"

namespace kinema::cli {
namespace {

long long parseRow(const std::string& item, const std::string& text, std::size_t frameCount) {
    long long v = 0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size() || text.empty())
        throw Error(
            format(translate("kinema::cli", "--frames: \"%1\" is not a frame row (use e.g. 0,10,-1 or 5:20)"),
                   {item}));
    const long long n = static_cast<long long>(frameCount);
    if (v < 0) v += n;
    if (v < 0 || v >= n)
        throw Error(format(translate("kinema::cli", "--frames: row %1 is outside the %2 frames of the file"),
                           {text, std::to_string(frameCount)}));
    return v;
}

}  // namespace

std::vector<std::size_t> parseFrameSelection(const std::string& spec, std::size_t frameCount) {
    std::vector<std::size_t> rows;
    if (spec.empty()) {
        for (std::size_t i = 0; i < frameCount; ++i) rows.push_back(i);
        return rows;
    }
    std::size_t start = 0;
    while (start <= spec.size()) {
        std::size_t comma = spec.find(',', start);
        if (comma == std::string::npos) comma = spec.size();
        const std::string item = spec.substr(start, comma - start);
        const std::size_t colon = item.find(':');
        if (colon == std::string::npos) {
            rows.push_back(static_cast<std::size_t>(parseRow(item, item, frameCount)));
        } else {
            const long long a = parseRow(item, item.substr(0, colon), frameCount);
            const std::string endText = item.substr(colon + 1);
            // The end of a range is exclusive and may equal the frame count.
            const long long b = endText.empty() || endText == std::to_string(frameCount)
                                    ? static_cast<long long>(frameCount)
                                    : parseRow(item, endText, frameCount);
            for (long long r = a; r < b; ++r) rows.push_back(static_cast<std::size_t>(r));
        }
        start = comma + 1;
    }
    return rows;
}

}  // namespace kinema::cli
