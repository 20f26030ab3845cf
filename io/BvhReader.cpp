// BVH reader: hierarchy by a small recursive-descent parser, MOTION as a flat stream of numbers
// converted with fast_float (locale-independent). See docs/file-formats.md for what it accepts.

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <unordered_map>
#include <unordered_set>

#include <fast_float/fast_float.h>

#include "core/Error.h"
#include "core/HugePages.h"
#include "core/Platform.h"
#include "core/Translate.h"
#include "io/Bvh.h"
#include "io/BvhLexer.h"

namespace kinema::io {
namespace {

using core::Channel;
using core::Joint;
using detail::BvhLexer;
using detail::skipSeparators;

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) ==
                      std::tolower(static_cast<unsigned char>(y));
           });
}

// Parses one number at p: the plain-decimal fast path, else fast_float (an optional '+' is accepted).
// Returns the end, or nullptr when there is no number there or it is not followed by a separator.
inline const char* parseNumber(const char* p, const char* end, double& value) {
    if (const char* e = detail::parseSimpleDecimal(p, end, value)) return e;
    const char* start = p;
    if (p < end && *p == '+' && p + 1 < end &&
        (std::isdigit(static_cast<unsigned char>(p[1])) || p[1] == '.'))
        ++p;
    const auto result = fast_float::from_chars(p, end, value);
    if (result.ec != std::errc() || result.ptr == start) return nullptr;
    if (result.ptr < end && !BvhLexer::isSpace(*result.ptr)) return nullptr;
    return result.ptr;
}

// Deeper nesting than this is refused (real skeletons stay below 40 levels); it bounds the recursion.
constexpr int kMaxDepth = 256;
// Frame counts above 2^53 cannot be real and would not convert exactly.
constexpr double kMaxDeclaredFrames = 9007199254740992.0;

class Parser {
public:
    Parser(const char* begin, const char* end, const std::string& name, const BvhReadOptions& options,
           std::function<void(const char*)> consumed)
        : m_lex(begin, end, name), m_options(options), m_consumed(std::move(consumed)) {}

    BvhDocument parse() {
        if (m_lex.end() - m_lex.position() >= 3 && std::memcmp(m_lex.position(), "\xEF\xBB\xBF", 3) == 0)
            m_lex.advance(3);
        expectKeyword("HIERARCHY");
        m_lex.skipSpace();
        while (equalsIgnoreCase(m_lex.peekWord(), "ROOT")) {
            m_lex.word();
            parseJoint(-1, 0);
            m_lex.skipSpace();
        }
        if (m_joints.empty())
            m_lex.fail(core::translate("kinema::io::BvhReader", "expected %1, found %2"), "ROOT");
        expectKeyword("MOTION");
        m_doc.skeleton = core::Skeleton(std::move(m_joints));
        parseMotionHeader();
        parseFrames();
        return std::move(m_doc);
    }

private:
    void expectKeyword(std::string_view keyword) {
        m_lex.skipSpace();
        if (!equalsIgnoreCase(m_lex.peekWord(), keyword))
            m_lex.fail(core::translate("kinema::io::BvhReader", "expected %1, found %2"),
                       keyword == "{" ? "\"{\"" : std::string(keyword));
        m_lex.word();
    }

    static bool atLineEnd(const BvhLexer& lex) {
        return lex.atEnd() || *lex.position() == '\n' || *lex.position() == '\r';
    }

    // A number after optional separators; with `sameLine`, it must be on the current line. `message(finite,
    // found)` is the whole sentence of the error: a number was expected (finite: one was there but it was
    // not finite), `found` what stands there.
    template <class Message>
    double expectNumber(const Message& message, bool sameLine = false) {
        if (sameLine) {
            m_lex.skipBlanks();
            if (atLineEnd(m_lex)) m_lex.failMessage(message(false, m_lex.describeHere()));
        } else {
            m_lex.skipSpace();
        }
        double v = 0.0;
        const char* e = parseNumber(m_lex.position(), m_lex.end(), v);
        if (!e) m_lex.failMessage(message(false, m_lex.describeHere()));
        if (!std::isfinite(v)) m_lex.failMessage(message(true, m_lex.describeHere()));
        m_lex.setPosition(e);
        return v;
    }

    void warn(std::size_t line, const std::string& message) {
        m_doc.warnings.push_back(core::printableBytes(m_lex.file() + ":" + std::to_string(line) + ": " + message));
    }

    // Adds a joint, keeping names unique for lookups: a repeated name is warned about; End Sites that
    // would collide get a numeric suffix.
    int addJoint(Joint joint) {
        if (joint.isEndSite && m_names.count(joint.name)) {
            const std::string base = joint.name;
            int& k = m_nextSuffix.try_emplace(base, 2).first->second;  // amortised O(1) per End Site
            for (; m_names.count(joint.name = base + "_" + std::to_string(k)); ++k) {
            }
            ++k;
        }
        m_names.insert(joint.name);
        m_joints.push_back(std::move(joint));
        return static_cast<int>(m_joints.size()) - 1;
    }

    // The joint a message names for joint `index`: its own name, or for an End Site its parent's.
    const std::string& jointNameOf(int index, bool endSite) const {
        const Joint& j = m_joints[static_cast<std::size_t>(index)];
        return endSite ? m_joints[static_cast<std::size_t>(j.parent)].name : j.name;
    }

    // The message of expectNumber for a value of OFFSET.
    auto offsetMessage(int index, bool endSite) const {
        return [this, index, endSite](bool finite, const std::string& found) {
            const std::string& joint = jointNameOf(index, endSite);
            if (endSite)
                return core::format(
                    finite
                        ? core::translate("kinema::io::BvhReader",
                                          "expected a finite number for OFFSET of the End Site of joint %1, "
                                          "found %2")
                        : core::translate(
                              "kinema::io::BvhReader",
                              "expected a number for OFFSET of the End Site of joint %1, found %2"),
                    {joint, found});
            return core::format(
                finite ? core::translate("kinema::io::BvhReader",
                                         "expected a finite number for OFFSET of joint %1, found %2")
                       : core::translate("kinema::io::BvhReader",
                                         "expected a number for OFFSET of joint %1, found %2"),
                {joint, found});
        };
    }

    // After ROOT/JOINT: name (the rest of the line, trimmed), then { OFFSET, CHANNELS, children }.
    void parseJoint(int parent, int depth) {
        if (depth >= kMaxDepth)
            m_lex.failMessage(core::format(
                core::translate("kinema::io::BvhReader", "the hierarchy is nested more than %1 joints deep"),
                {std::to_string(kMaxDepth)}));
        const std::size_t nameLine = m_lex.line();
        std::string name(m_lex.restOfLine());
        if (name.empty())
            m_lex.fail(core::translate("kinema::io::BvhReader", "expected a joint name, found %1"));
        if (m_names.count(name))
            warn(nameLine,
                 core::format(core::translate("kinema::io::BvhReader", "joint name \"%1\" is used twice"),
                              {name}));
        Joint joint;
        joint.name = std::move(name);
        joint.parent = parent;
        parseBody(addJoint(std::move(joint)), false, depth);
    }

    void parseBody(int index, bool endSite, int depth) {
        expectKeyword("{");
        bool haveOffset = false;
        for (;;) {
            m_lex.skipSpace();
            const std::string_view w = m_lex.peekWord();
            if (w == "}") {
                m_lex.word();
                break;
            }
            if (equalsIgnoreCase(w, "OFFSET")) {
                m_lex.word();
                glm::dvec3 o;
                for (int a = 0; a < 3; ++a) o[a] = expectNumber(offsetMessage(index, endSite));
                m_joints[static_cast<std::size_t>(index)].offset = o;
                haveOffset = true;
            } else if (!endSite && equalsIgnoreCase(w, "CHANNELS")) {
                m_lex.word();
                parseChannels(index);
            } else if (!endSite && equalsIgnoreCase(w, "JOINT")) {
                m_lex.word();
                parseJoint(index, depth + 1);
            } else if (!endSite && equalsIgnoreCase(w, "End")) {
                m_lex.word();
                m_lex.skipBlanks();
                if (!equalsIgnoreCase(m_lex.peekWord(), "Site"))
                    m_lex.fail(core::translate("kinema::io::BvhReader",
                                               "expected \"Site\" after \"End\", found %1"));
                m_lex.word();
                Joint site;
                site.parent = index;
                site.isEndSite = true;
                site.name = m_joints[static_cast<std::size_t>(index)].name + "/End";
                parseBody(addJoint(std::move(site)), true, depth + 1);
            } else if (endSite) {
                m_lex.fail(core::translate("kinema::io::BvhReader",
                                           "expected OFFSET or \"}\" in the End Site of joint %1, found %2"),
                           jointNameOf(index, endSite));
            } else {
                m_lex.fail(core::translate("kinema::io::BvhReader",
                                           "expected OFFSET, CHANNELS, JOINT, End Site or \"}\" in joint %1, "
                                           "found %2"),
                           jointNameOf(index, endSite));
            }
        }
        if (!haveOffset) {
            const std::string& joint = jointNameOf(index, endSite);
            warn(m_lex.line(),
                 endSite
                     ? core::format(core::translate("kinema::io::BvhReader",
                                                    "the End Site of joint %1 has no OFFSET; using 0 0 0"),
                                    {joint})
                     : core::format(
                           core::translate("kinema::io::BvhReader", "joint %1 has no OFFSET; using 0 0 0"),
                           {joint}));
        }
    }

    void parseChannels(int index) {
        Joint& joint = m_joints[static_cast<std::size_t>(index)];
        m_lex.skipSpace();
        const std::size_t line = m_lex.line();
        const std::size_t countColumn = m_lex.column();
        const std::string countText(m_lex.peekWord());
        const double count = expectNumber([&joint](bool finite, const std::string& found) {
            return core::format(
                finite ? core::translate("kinema::io::BvhReader",
                                         "expected a finite channel count for joint %1, found %2")
                       : core::translate("kinema::io::BvhReader",
                                         "expected a channel count for joint %1, found %2"),
                {joint.name, found});
        });
        if (count < 0 || count > 6 || count != std::floor(count)) {
            throw ParseError(
                m_lex.file(), line, countColumn,
                core::format(core::translate("kinema::io::BvhReader",
                                             "expected a channel count from 0 to 6 for joint %1, "
                                             "found \"%2\""),
                             {joint.name, countText}));
        }
        const int n = static_cast<int>(count);
        joint.channels.clear();
        for (int i = 0; i < n; ++i) {
            m_lex.skipBlanks();
            if (atLineEnd(m_lex))
                m_lex.failMessage(core::format(
                    core::translate("kinema::io::BvhReader",
                                    "expected %1 channel names for joint %2 (CHANNELS %1), found %3"),
                    {std::to_string(n), joint.name, std::to_string(i)}));
            const auto ch = core::channelFromString(m_lex.peekWord());
            if (!ch)
                m_lex.fail(core::translate(
                               "kinema::io::BvhReader",
                               "expected a channel name (Xposition ... Zrotation) for joint %1, found %2"),
                           joint.name);
            if (std::find(joint.channels.begin(), joint.channels.end(), *ch) != joint.channels.end())
                m_lex.failMessage(core::format(
                    core::translate("kinema::io::BvhReader", "channel %1 is listed twice for joint %2"),
                    {std::string(core::toString(*ch)), joint.name}));
            joint.channels.push_back(*ch);
            m_lex.word();
        }
        m_lex.skipBlanks();
        if (!atLineEnd(m_lex))
            m_lex.fail(core::translate("kinema::io::BvhReader",
                                       "expected the end of the line after %1 channel names for joint %2 "
                                       "(CHANNELS %1), found %3"),
                       std::to_string(n), joint.name);
    }

    // Accepts "Keyword:", "Keyword :" and "Keyword:value" (any case).
    void expectLabel(std::string_view label) {
        m_lex.skipBlanks();
        const std::string_view w = m_lex.peekWord();
        const std::string withColon = std::string(label) + ":";
        if (equalsIgnoreCase(w, withColon)) {
            m_lex.word();
        } else if (w.size() > withColon.size() &&
                   equalsIgnoreCase(w.substr(0, withColon.size()), withColon)) {
            m_lex.advance(withColon.size());
        } else if (equalsIgnoreCase(w, label)) {
            m_lex.word();
            m_lex.skipBlanks();
            if (m_lex.peekWord() != ":")
                m_lex.fail(core::translate("kinema::io::BvhReader", "expected %1, found %2"),
                           "\"" + withColon + "\"");
            m_lex.word();
        } else {
            m_lex.fail(core::translate("kinema::io::BvhReader", "expected %1, found %2"),
                       "\"" + withColon + "\"");
        }
    }

    void parseMotionHeader() {
        m_lex.skipSpace();
        expectLabel("Frames");
        m_lex.skipBlanks();
        m_framesLine = m_lex.line();
        const std::size_t framesColumn = m_lex.column();
        const std::string framesText(m_lex.peekWord());
        const double frames = expectNumber(
            [](bool finite, const std::string& found) {
                return core::format(
                    finite
                        ? core::translate("kinema::io::BvhReader",
                                          "expected a finite number for the frame count after \"Frames:\", "
                                          "found %1")
                        : core::translate("kinema::io::BvhReader",
                                          "expected the frame count after \"Frames:\", found %1"),
                    {found});
            },
            true);
        if (frames < 0 || frames != std::floor(frames) || frames > kMaxDeclaredFrames)
            throw ParseError(
                m_lex.file(), m_framesLine, framesColumn,
                core::format(core::translate("kinema::io::BvhReader",
                                             "expected a whole number of frames after \"Frames:\", "
                                             "found \"%1\""),
                             {framesText}));
        m_doc.declaredFrames = static_cast<std::size_t>(frames);
        expectKeyword("Frame");
        expectLabel("Time");
        m_lex.skipBlanks();
        const std::size_t line = m_lex.line();
        const std::size_t column = m_lex.column();
        const std::string text(m_lex.peekWord());
        const double frameTime = expectNumber(
            [](bool finite, const std::string& found) {
                return core::format(
                    finite
                        ? core::translate("kinema::io::BvhReader",
                                          "expected a finite number for the frame time in seconds, found %1")
                        : core::translate("kinema::io::BvhReader",
                                          "expected the frame time in seconds, found %1"),
                    {found});
            },
            true);
        if (!(frameTime > 0.0))
            throw ParseError(
                m_lex.file(), line, column,
                core::format(core::translate("kinema::io::BvhReader",
                                             "expected a positive frame time in seconds, found \"%1\""),
                             {text}));
        m_doc.motion.setFrameTimeSeconds(frameTime);
    }

    // A bad value in column `column` of a frame row: the message names its joint and channel (or, for a
    // column beyond them, its number); `parsed`: a number was there but it was not finite.
    [[noreturn]] void failValue(const char* p, std::size_t line, const char* lineStart, std::size_t column,
                                bool parsed) {
        m_lex.setPosition(p);
        const std::string found = m_lex.describeHere();
        std::string message;
        for (const Joint& j : m_doc.skeleton.joints()) {
            const auto first = static_cast<std::size_t>(j.firstChannel);
            if (column >= first && column < first + j.channels.size()) {
                message = core::format(
                    parsed ? core::translate("kinema::io::BvhReader",
                                             "expected a finite number for channel %1 of joint %2, found %3")
                           : core::translate("kinema::io::BvhReader",
                                             "expected a number for channel %1 of joint %2, found %3"),
                    {std::string(core::toString(j.channels[column - first])), j.name, found});
                break;
            }
        }
        if (message.empty())
            message = core::format(
                parsed
                    ? core::translate("kinema::io::BvhReader",
                                      "expected a finite number for column %1, found %2")
                    : core::translate("kinema::io::BvhReader", "expected a number for column %1, found %2"),
                {std::to_string(column + 1), found});
        throw ParseError(m_lex.file(), line, static_cast<std::size_t>(p - lineStart) + 1, message);
    }

    // The hot loop: a flat stream of numbers read row by row (a row may wrap over lines), line ends
    // counted for messages. Returns the complete rows; `column` is left at the values of a short last row.
    template <bool kKeep>
    std::size_t readRows(const char*& p, std::size_t& line, const char*& lineStart, std::size_t& column,
                         std::size_t& rowLine, std::vector<double>& values) {
        const std::size_t channels = static_cast<std::size_t>(m_doc.skeleton.channelCount());
        const char* const end = m_lex.end();
        const char* nextReport = p + kReportBytes;
        std::size_t rows = 0;
        double v = 0.0;
        for (;;) {
            p = skipSeparators(p, end, line, lineStart);
            if (p >= end) return rows;
            if (p >= nextReport) {
                nextReport = p + kReportBytes;
                report(p);
            }
            rowLine = line;
            for (column = 0; column < channels; ++column) {
                if (column > 0) {
                    // One space then a non-separator (every byte above ' ') is the common case.
                    if (end - p >= 2 && p[0] == ' ' && static_cast<unsigned char>(p[1]) > ' ') {
                        ++p;
                    } else {
                        p = skipSeparators(p, end, line, lineStart);
                        if (p >= end) return rows;
                    }
                }
                const char* e =
                    end - p >= detail::kShortDecimalReadBytes ? detail::parseShortDecimal(p, v) : nullptr;
                if (!e) {
                    e = parseNumber(p, end, v);
                    if (!e || !std::isfinite(v)) failValue(p, line, lineStart, column, e != nullptr);
                }
                p = e;
                if (kKeep) values.push_back(v);
            }
            column = 0;
            ++rows;
        }
    }

    void parseFrames() {
        const std::size_t channels = static_cast<std::size_t>(m_doc.skeleton.channelCount());
        const bool keep = !m_options.hierarchyOnly;
        const char* p = m_lex.position();
        const char* const end = m_lex.end();
        std::vector<double> values;
        if (channels > 0 && keep) {
            // Untouched capacity costs no memory; a value takes at least two bytes. A little slack above
            // the declared count avoids a reallocation when Frames: is one short (Boxing_Toes.bvh).
            const std::size_t byBytes = static_cast<std::size_t>(end - p) / 2 + 1;
            const std::size_t declaredRows = std::min(m_doc.declaredFrames, byBytes / channels + 1);
            const std::size_t byDeclared = (declaredRows + declaredRows / 64 + 16) * channels;
            values.reserve(std::min(byBytes, byDeclared));
            core::adviseHugePages(values.data(), values.capacity() * sizeof(double));
        }
        std::size_t line = m_lex.line();
        const char* lineStart = p - (m_lex.column() - 1);
        std::size_t column = 0;
        std::size_t rowLine = line;
        std::size_t rows = 0;
        if (channels == 0) {
            p = skipSeparators(p, end, line, lineStart);
            if (p < end) {
                m_lex.setPosition(p);
                throw ParseError(
                    m_lex.file(), line, static_cast<std::size_t>(p - lineStart) + 1,
                    core::format(
                        core::translate("kinema::io::BvhReader",
                                        "expected the end of the file (the skeleton has no channels), "
                                        "found %1"),
                        {m_lex.describeHere()}));
            }
            rows = m_doc.declaredFrames;
        } else if (keep) {
            rows = readRows<true>(p, line, lineStart, column, rowLine, values);
        } else {
            rows = readRows<false>(p, line, lineStart, column, rowLine, values);
        }
        report(end);
        if (column > 0) {
            if (keep) values.resize(rows * channels);
            warn(rowLine,
                 core::format(core::translate("kinema::io::BvhReader",
                                              "the last frame row has %1 of %2 values; it was dropped"),
                              {std::to_string(column), std::to_string(channels)}));
        }
        if (rows != m_doc.declaredFrames) {
            warn(m_framesLine,
                 core::format(core::translate(
                                  "kinema::io::BvhReader",
                                  "declares Frames: %1 but has %2 complete frame rows; all %2 were loaded"),
                              {std::to_string(m_doc.declaredFrames), std::to_string(rows)}));
        }
        const double frameTime = m_doc.motion.frameTimeSeconds();
        // hierarchyOnly keeps no values: a Motion without channels whose frameCount() is the rows present.
        m_doc.motion = core::Motion(std::move(values), keep ? channels : 0, frameTime);
        if (channels == 0 || !keep) m_doc.motion.setZeroChannelFrames(rows);
    }

    void report(const char* p) {
        if (m_consumed) m_consumed(p);
        if (m_options.progress) {
            const double total = static_cast<double>(m_lex.end() - m_lex.begin());
            const double fraction = total > 0 ? static_cast<double>(p - m_lex.begin()) / total : 1.0;
            if (!m_options.progress(fraction)) throw CancelledError();
        }
    }

    static constexpr std::ptrdiff_t kReportBytes = 1 << 20;

    BvhLexer m_lex;
    const BvhReadOptions& m_options;
    std::function<void(const char*)> m_consumed;
    std::vector<Joint> m_joints;
    std::unordered_set<std::string> m_names;
    std::unordered_map<std::string, int> m_nextSuffix;  // next "_k" to try for a repeated End Site name
    BvhDocument m_doc;
    std::size_t m_framesLine = 0;
};

}  // namespace

BvhDocument readBvhText(std::string_view text, const std::string& name, const BvhReadOptions& options) {
    return Parser(text.data(), text.data() + text.size(), name, options, {}).parse();
}

BvhDocument readBvhFile(const std::filesystem::path& path, const BvhReadOptions& options) {
    core::platform::MappedFile file(path);
    const std::string name = path.string();
    return Parser(file.data(), file.data() + file.size(), name, options,
                  [&file](const char* p) { file.consumed(p); })
        .parse();
}

}  // namespace kinema::io
