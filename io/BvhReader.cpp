// BVH reader: hierarchy by a small recursive-descent parser, MOTION as a flat stream of numbers
// converted with fast_float (locale-independent). See docs/file-formats.md for what it accepts.

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <functional>

#include <fast_float/fast_float.h>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/Error.h"
#include "io/Bvh.h"
#include "io/BvhLexer.h"

namespace kinema::io {
namespace {

using detail::BvhLexer;
using core::Channel;
using core::Joint;

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
           });
}

// Parses one number at p (an optional '+' is accepted); returns the end or nullptr when there is none.
// The number must be followed by whitespace or the end of the text.
inline const char* parseNumber(const char* p, const char* end, double& value) {
    const char* start = p;
    if (p < end && *p == '+' && p + 1 < end && (std::isdigit(static_cast<unsigned char>(p[1])) || p[1] == '.')) ++p;
    const auto result = fast_float::from_chars(p, end, value);
    if (result.ec != std::errc() || result.ptr == start) return nullptr;
    if (result.ptr < end && !BvhLexer::isSpace(*result.ptr)) return nullptr;
    return result.ptr;
}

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
            parseJoint(-1);
            m_lex.skipSpace();
        }
        if (m_joints.empty()) m_lex.fail("ROOT");
        expectKeyword("MOTION");
        m_doc.skeleton = core::Skeleton(std::move(m_joints));
        parseMotionHeader();
        parseFrames();
        return std::move(m_doc);
    }

private:
    void expectKeyword(std::string_view keyword) {
        m_lex.skipSpace();
        if (!equalsIgnoreCase(m_lex.peekWord(), keyword)) m_lex.fail(std::string(keyword));
        m_lex.word();
    }

    double expectNumber(const std::string& what) {
        m_lex.skipSpace();
        double v = 0.0;
        const char* e = parseNumber(m_lex.position(), m_lex.end(), v);
        if (!e) m_lex.fail(what);
        if (!std::isfinite(v)) m_lex.failMessage("expected a finite number for " + what + ", found " + m_lex.describeHere());
        m_lex.setPosition(e);
        return v;
    }

    std::string uniqueName(std::string name) {
        if (std::none_of(m_joints.begin(), m_joints.end(), [&](const Joint& j) { return j.name == name; }))
            return name;
        for (int k = 2;; ++k) {
            std::string candidate = name + "_" + std::to_string(k);
            if (std::none_of(m_joints.begin(), m_joints.end(), [&](const Joint& j) { return j.name == candidate; }))
                return candidate;
        }
    }

    // After ROOT/JOINT: name, then { OFFSET, CHANNELS, children }.
    void parseJoint(int parent) {
        const std::size_t nameLine = m_lex.line();
        std::string name(m_lex.restOfLine());
        if (name.empty()) m_lex.fail("a joint name");
        if (m_lex.line() != nameLine) m_lex.fail("a joint name");
        if (std::any_of(m_joints.begin(), m_joints.end(), [&](const Joint& j) { return j.name == name; }))
            m_doc.warnings.push_back(m_lex.file() + ":" + std::to_string(nameLine) + ": joint name \"" + name +
                                     "\" is used twice");
        Joint joint;
        joint.name = name;
        joint.parent = parent;
        const int index = static_cast<int>(m_joints.size());
        m_joints.push_back(joint);
        parseBody(index, false);
    }

    void parseBody(int index, bool endSite) {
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
                for (int a = 0; a < 3; ++a) o[a] = expectNumber("a number for OFFSET of " + describeJoint(index, endSite));
                m_joints[static_cast<std::size_t>(index)].offset = o;
                haveOffset = true;
            } else if (equalsIgnoreCase(w, "CHANNELS")) {
                if (endSite) m_lex.fail("OFFSET or \"}\" in an End Site");
                m_lex.word();
                parseChannels(index);
            } else if (equalsIgnoreCase(w, "JOINT")) {
                if (endSite) m_lex.fail("OFFSET or \"}\" in an End Site");
                m_lex.word();
                parseJoint(index);
            } else if (equalsIgnoreCase(w, "End")) {
                if (endSite) m_lex.fail("OFFSET or \"}\" in an End Site");
                m_lex.word();
                if (!equalsIgnoreCase(m_lex.word(), "Site")) m_lex.fail("\"Site\" after \"End\"");
                Joint site;
                site.parent = index;
                site.isEndSite = true;
                site.name = uniqueName(m_joints[static_cast<std::size_t>(index)].name + "/End");
                const int siteIndex = static_cast<int>(m_joints.size());
                m_joints.push_back(site);
                parseBody(siteIndex, true);
            } else {
                m_lex.fail(endSite ? "OFFSET or \"}\"" : "OFFSET, CHANNELS, JOINT, End Site or \"}\"");
            }
        }
        if (!haveOffset)
            m_doc.warnings.push_back(m_lex.file() + ":" + std::to_string(m_lex.line()) + ": " +
                                     describeJoint(index, endSite) + " has no OFFSET; using 0 0 0");
    }

    std::string describeJoint(int index, bool endSite) const {
        const Joint& j = m_joints[static_cast<std::size_t>(index)];
        return endSite ? "the End Site of joint " + m_joints[static_cast<std::size_t>(j.parent)].name
                       : "joint " + j.name;
    }

    void parseChannels(int index) {
        Joint& joint = m_joints[static_cast<std::size_t>(index)];
        m_lex.skipSpace();
        const std::size_t line = m_lex.line();
        const double count = expectNumber("a channel count");
        if (count < 0 || count > 6 || count != std::floor(count)) {
            m_lex.failMessage("expected a channel count from 0 to 6 for joint " + joint.name + ", found " +
                              std::to_string(count));
        }
        joint.channels.clear();
        for (int i = 0; i < static_cast<int>(count); ++i) {
            m_lex.skipBlanks();
            if (m_lex.line() != line || m_lex.atEnd() || *m_lex.position() == '\n' || *m_lex.position() == '\r')
                m_lex.failMessage("expected " + std::to_string(static_cast<int>(count)) + " channel names for joint " +
                                  joint.name + ", found " + std::to_string(i) + " before the end of the line");
            const auto ch = core::channelFromString(m_lex.peekWord());
            if (!ch) m_lex.fail("a channel name (Xposition ... Zrotation) for joint " + joint.name);
            if (std::find(joint.channels.begin(), joint.channels.end(), *ch) != joint.channels.end())
                m_lex.failMessage("channel " + std::string(core::toString(*ch)) + " is listed twice for joint " + joint.name);
            joint.channels.push_back(*ch);
            m_lex.word();
        }
        m_lex.skipBlanks();
        if (!m_lex.atEnd() && *m_lex.position() != '\n' && *m_lex.position() != '\r' &&
            core::channelFromString(m_lex.peekWord()))
            m_lex.failMessage("CHANNELS " + std::to_string(static_cast<int>(count)) + " of joint " + joint.name +
                              " is followed by more channel names: the count does not match the names");
    }

    void parseMotionHeader() {
        m_lex.skipSpace();
        std::string_view w = m_lex.word();
        if (equalsIgnoreCase(w, "Frames")) {
            m_lex.skipBlanks();
            if (m_lex.peekWord() != ":") m_lex.fail("\"Frames:\"");
            m_lex.word();
        } else if (!equalsIgnoreCase(w, "Frames:")) {
            if (w.size() > 7 && equalsIgnoreCase(w.substr(0, 7), "Frames:")) {
                m_lex.setPosition(m_lex.position() - (w.size() - 7));
            } else {
                m_lex.setPosition(m_lex.position() - w.size());
                m_lex.fail("\"Frames:\"");
            }
        }
        m_lex.skipBlanks();
        m_framesLine = m_lex.line();
        const double frames = expectNumber("the frame count after \"Frames:\"");
        if (frames < 0 || frames != std::floor(frames))
            m_lex.failMessage("expected a whole number of frames, found " + std::to_string(frames));
        m_doc.declaredFrames = static_cast<std::size_t>(frames);
        expectKeyword("Frame");
        m_lex.skipBlanks();
        w = m_lex.peekWord();
        if (equalsIgnoreCase(w, "Time:")) {
            m_lex.word();
        } else if (w.size() > 5 && equalsIgnoreCase(w.substr(0, 5), "Time:")) {
            m_lex.advance(5);
        } else if (equalsIgnoreCase(w, "Time")) {
            m_lex.word();
            m_lex.skipBlanks();
            if (m_lex.peekWord() != ":") m_lex.fail("\"Time:\"");
            m_lex.word();
        } else {
            m_lex.fail("\"Time:\"");
        }
        m_lex.skipBlanks();
        const char* at = m_lex.position();
        const std::size_t col = m_lex.column();
        const double frameTime = expectNumber("the frame time in seconds");
        if (!(frameTime > 0.0)) {
            throw ParseError(m_lex.file(), m_lex.line(), col,
                             "expected a positive frame time, found \"" +
                                 std::string(at, static_cast<std::size_t>(m_lex.position() - at)) + "\"");
        }
        m_doc.motion.setFrameTimeSeconds(frameTime);
    }

    // Column c of a frame row: which joint and channel it is, for messages.
    std::string describeColumn(std::size_t column) const {
        for (const Joint& j : m_doc.skeleton.joints()) {
            const auto first = static_cast<std::size_t>(j.firstChannel);
            if (column >= first && column < first + j.channels.size())
                return "channel " + std::string(core::toString(j.channels[column - first])) + " of joint " + j.name;
        }
        return "column " + std::to_string(column);
    }

    void parseFrames() {
        const std::size_t channels = static_cast<std::size_t>(m_doc.skeleton.channelCount());
        const char* p = m_lex.position();
        const char* const end = m_lex.end();
        std::vector<double>& values = m_doc.motion.values();
        const std::size_t bytesLeft = static_cast<std::size_t>(end - p);
        if (channels > 0 && !m_options.hierarchyOnly) {
            // Reserved but untouched capacity costs no memory; a number takes at least two bytes.
            const std::size_t byDeclared = (m_doc.declaredFrames + 64) * channels;
            values.reserve(std::min(bytesLeft / 2 + channels, byDeclared));
        }
        std::size_t line = m_lex.line();
        const char* lineStart = p - (m_lex.column() - 1);
        std::size_t count = 0;     // numbers read
        std::size_t rowsDone = 0;  // complete rows (hierarchyOnly)
        std::size_t lastRowLine = line;
        const char* nextReport = p + kReportBytes;
        double v = 0.0;
        for (;;) {
            // Skip whitespace, counting lines.
            while (p < end) {
                const char c = *p;
                if (c == ' ' || c == '\t') {
                    ++p;
                } else if (c == '\n') {
                    ++p;
                    ++line;
                    lineStart = p;
                } else if (c == '\r') {
                    ++p;
                    if (p < end && *p == '\n') ++p;
                    ++line;
                    lineStart = p;
                } else if (c == '\f' || c == '\v') {
                    ++p;
                } else {
                    break;
                }
            }
            if (p >= end) break;
            if (channels == 0) {
                throw ParseError(m_lex.file(), line, static_cast<std::size_t>(p - lineStart) + 1,
                                 "expected the end of the file (the skeleton has no channels), found a value");
            }
            const char* e = parseNumber(p, end, v);
            if (!e || !std::isfinite(v)) {
                const std::size_t column = count % channels;
                m_lex.setPosition(p);
                const std::string what = (e ? "a finite number for " : "a number for ") + describeColumn(column);
                throw ParseError(m_lex.file(), line, static_cast<std::size_t>(p - lineStart) + 1,
                                 "expected " + what + " in frame row " + std::to_string(count / channels) +
                                     ", found " + m_lex.describeHere());
            }
            p = e;
            if (m_options.hierarchyOnly) {
                if (++count == channels) {
                    count = 0;
                    ++rowsDone;
                    lastRowLine = line;
                }
            } else {
                values.push_back(v);
                ++count;
                if (count % channels == 0) lastRowLine = line;
            }
            if (p >= nextReport) {
                nextReport = p + kReportBytes;
                report(p);
            }
        }
        report(end);
        std::size_t rows = m_options.hierarchyOnly ? rowsDone : count / channels;
        const std::size_t leftover = m_options.hierarchyOnly ? count : (channels ? count % channels : 0);
        if (channels == 0) rows = m_doc.declaredFrames;
        if (leftover > 0) {
            if (!m_options.hierarchyOnly) values.resize(rows * channels);
            m_doc.warnings.push_back(m_lex.file() + ":" + std::to_string(lastRowLine + 1) + ": the last frame row has " +
                                     std::to_string(leftover) + " of " + std::to_string(channels) +
                                     " values; it was dropped");
        }
        if (rows != m_doc.declaredFrames) {
            m_doc.warnings.push_back(m_lex.file() + ":" + std::to_string(m_framesLine) + ": declares Frames: " +
                                     std::to_string(m_doc.declaredFrames) + " but has " + std::to_string(rows) +
                                     " complete frame rows; all " + std::to_string(rows) + " were loaded");
        }
        if (m_options.hierarchyOnly) {
            m_doc.motion = core::Motion(std::vector<double>(), channels, m_doc.motion.frameTimeSeconds());
            m_doc.motion.setZeroChannelFrames(rows);
        } else {
            m_doc.motion = core::Motion(std::move(values), channels, m_doc.motion.frameTimeSeconds());
            if (channels == 0) m_doc.motion.setZeroChannelFrames(rows);
        }
    }

    void report(const char* p) {
        if (m_consumed) m_consumed(p);
        if (m_options.progress) {
            const double total = static_cast<double>(m_lex.end() - m_lex.begin());
            const double fraction = total > 0 ? static_cast<double>(p - m_lex.begin()) / total : 1.0;
            if (!m_options.progress(fraction)) throw CancelledError();
        }
    }

    static constexpr std::ptrdiff_t kReportBytes = 4 << 20;

    BvhLexer m_lex;
    const BvhReadOptions& m_options;
    std::function<void(const char*)> m_consumed;
    std::vector<Joint> m_joints;
    BvhDocument m_doc;
    std::size_t m_framesLine = 0;
};

// A read-only mapping of a whole file; pages already parsed are released early so that the
// text and all the numbers are not resident at once.
class MappedFile {
public:
    explicit MappedFile(const std::filesystem::path& path) {
        m_fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
        if (m_fd < 0) throw IoError("cannot open " + path.string() + ": " + std::strerror(errno));
        struct stat st {};
        if (::fstat(m_fd, &st) != 0 || !S_ISREG(st.st_mode)) {
            ::close(m_fd);
            throw IoError("cannot read " + path.string() + ": not a regular file");
        }
        m_size = static_cast<std::size_t>(st.st_size);
        if (m_size > 0) {
            void* m = ::mmap(nullptr, m_size, PROT_READ, MAP_PRIVATE, m_fd, 0);
            if (m == MAP_FAILED) {
                ::close(m_fd);
                throw IoError("cannot map " + path.string() + ": " + std::strerror(errno));
            }
            m_data = static_cast<const char*>(m);
            ::madvise(m, m_size, MADV_SEQUENTIAL);
        }
    }
    ~MappedFile() {
        if (m_data) ::munmap(const_cast<char*>(m_data), m_size);
        if (m_fd >= 0) ::close(m_fd);
    }
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;

    const char* data() const { return m_data ? m_data : ""; }
    std::size_t size() const { return m_size; }
    /// Drops the pages before `upTo` from this process (they stay in the page cache).
    void release(const char* upTo) {
        if (!m_data) return;
        const std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
        const std::size_t done = static_cast<std::size_t>(upTo - m_data) / page * page;
        if (done > m_released) {
            ::madvise(const_cast<char*>(m_data) + m_released, done - m_released, MADV_DONTNEED);
            m_released = done;
        }
    }

private:
    int m_fd = -1;
    const char* m_data = nullptr;
    std::size_t m_size = 0;
    std::size_t m_released = 0;
};

}  // namespace

BvhDocument readBvhText(std::string_view text, const std::string& name, const BvhReadOptions& options) {
    return Parser(text.data(), text.data() + text.size(), name, options, {}).parse();
}

BvhDocument readBvhFile(const std::filesystem::path& path, const BvhReadOptions& options) {
    MappedFile file(path);
    const std::string name = path.string();
    return Parser(file.data(), file.data() + file.size(), name, options, [&file](const char* p) { file.release(p); })
        .parse();
}

}  // namespace kinema::io
