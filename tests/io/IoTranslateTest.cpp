// io's sentences in the user's language: with a translation hook installed (as main() installs one), an
// error or warning of a reader is built from the looked-up pattern with its arguments filled in, and the
// location prefix ("file:line:column: ") stays as it is. Without a hook (every other test) they are English.

#include <gtest/gtest.h>

#include "support/SmallBvh.h"

#include <filesystem>
#include <set>
#include <string>

#include "core/Error.h"
#include "core/Translate.h"
#include "io/AtomicFile.h"
#include "io/Bvh.h"
#include "io/JsonText.h"
#include "io/NormSetFile.h"

namespace kinema::io {
namespace {

/// The contexts the hook was asked for.
std::set<std::string>& askedContexts() {
    static std::set<std::string> contexts;
    return contexts;
}

/// A translation that marks what it was asked: "[text]".
std::string bracketed(const char* context, const char* text, const char*, int) {
    askedContexts().insert(context);
    return std::string("[") + text + "]";
}

/// Installs the hook for one test and uninstalls it when the test ends, even when it fails.
struct HookGuard {
    explicit HookGuard(core::TranslateHook hook) {
        askedContexts().clear();
        core::setTranslateHook(hook);
    }
    ~HookGuard() { core::setTranslateHook(nullptr); }
};

std::string replaced(const std::string& from, const std::string& to,
                     std::string s = kinema::test::kSmallBvh) {
    const std::size_t at = s.find(from);
    if (at == std::string::npos) throw std::logic_error("test text has no " + from);
    return s.replace(at, from.size(), to);
}

/// What() of the kinema::Error that `run` throws ("" when it throws none).
template <class Run>
std::string errorOf(Run&& run) {
    try {
        run();
    } catch (const Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "no kinema::Error";
    return {};
}

TEST(IoTranslate, MessagesAreBuiltFromTheLookedUpPatternWithTheirArguments) {
    const HookGuard guard(&bracketed);

    // A BVH error: the pattern's %1 %2 %3 filled with the channel, the joint and the file's bytes.
    EXPECT_EQ(errorOf([] { readBvhText(replaced("1 2 3 4", "1 2 3 x"), "walk.bvh"); }),
              "walk.bvh:19:7: [expected a number for channel Zrotation of joint Hips, found \"x\"]");
    // What was found is itself a phrase in the user's language.
    EXPECT_EQ(errorOf([] { readBvhText(replaced("ROOT Hips", "ROOT"), "walk.bvh"); }),
              "walk.bvh:2:5: [expected a joint name, found [the end of the line]]");
    // A reader warning, one argument used twice.
    const BvhDocument doc = readBvhText(replaced("Frames: 2", "Frames: 3"), "walk.bvh");
    ASSERT_EQ(doc.warnings.size(), 1u);
    EXPECT_EQ(doc.warnings[0],
              "walk.bvh:17: [declares Frames: 3 but has 2 complete frame rows; all 2 were loaded]");

    // JSON: the position stays Kinema's, the sentence is looked up.
    EXPECT_EQ(errorOf([] { parseJsonText("{\"a\": 1e400}", "x.json"); }),
              "x.json:1:7: [expected a number within \u00b11.8e308, found 1e400]");
    // A norm set's wrong value: the field path stays as it is named in the file.
    const std::string norms =
        "{\"name\": \"n\", \"citation\": \"c\", \"limits\": {\"knee\": {\"flexion\": {\"min\": 10, \"max\": "
        "5}}}}";
    EXPECT_EQ(errorOf([&norms] { parseNormSetJson(norms, "my.json"); }),
              "my.json:1:63: limits.knee.flexion: [min 10.0 > max 5.0]");

    // A file that cannot be written: both paths filled in.
    const std::filesystem::path missing = std::filesystem::path("/nonexistent-kinema-folder") / "out.cset";
    EXPECT_EQ(
        errorOf([&missing] { writeFileAtomically(missing, "x"); }),
        "[cannot write " + missing.string() + ": the folder /nonexistent-kinema-folder does not exist]");

    EXPECT_EQ(askedContexts(), (std::set<std::string>{"kinema::io::AtomicFile", "kinema::io::BvhLexer",
                                                      "kinema::io::BvhReader", "kinema::io::JsonText",
                                                      "kinema::io::NormSetFile"}));
}

}  // namespace
}  // namespace kinema::io
