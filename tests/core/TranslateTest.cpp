// core's look-up of the sentences people read (core/Translate.h): English without a hook, the hook's text
// with one, and the pattern's arguments filled in after the look-up.

#include <gtest/gtest.h>

#include <string>

#include "core/Translate.h"

using namespace kinema;

namespace {

/// A translation that marks what it was asked: "[context|text]" with %n filled in.
std::string bracketed(const char* context, const char* text, const char*, int n) {
    std::string out = std::string("[") + context + "|" + text + "]";
    if (n >= 0) out += "#" + std::to_string(n);
    return out;
}

/// Uninstalls the hook when the test ends, so that the other tests stay English.
struct HookGuard {
    explicit HookGuard(core::TranslateHook hook) { core::setTranslateHook(hook); }
    ~HookGuard() { core::setTranslateHook(nullptr); }
};

}  // namespace

TEST(TranslateTest, WithoutAHookTheTextIsEnglishWithItsCountFilledIn) {
    EXPECT_EQ(core::translate("kinema::io::BvhReader", "expected a number"), "expected a number");
    EXPECT_EQ(core::translate("kinema::core", "%n frame(s) of %n", nullptr, 3), "3 frame(s) of 3");
}

TEST(TranslateTest, TheHookAnswersForEveryLookUp) {
    HookGuard guard(&bracketed);
    EXPECT_EQ(core::translate("ctx", "text"), "[ctx|text]");
    EXPECT_EQ(core::translate("ctx", "%n frames", nullptr, 2), "[ctx|%n frames]#2");
}

TEST(TranslateTest, FormatFillsEachMarkerOnceAndNotInsideAnArgument) {
    EXPECT_EQ(core::format("could not read %1: %2", {"a.bvh", "no such file"}), "could not read a.bvh: no such file");
    // A translation may put the arguments in another order and use one twice.
    EXPECT_EQ(core::format("%2 (%1), %2", {"x", "y"}), "y (x), y");
    // A file named "%2.bvh" stays as it is named.
    EXPECT_EQ(core::format("%1: %2", {"%2.bvh", "bad"}), "%2.bvh: bad");
    // A marker without its argument is left for the reader to see.
    EXPECT_EQ(core::format("%1 and %3", {"one"}), "one and %3");
}
