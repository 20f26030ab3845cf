#include "io/CurveSetFile.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "core/CurveFit.h"
#include "core/Error.h"
#include "io/AtomicFile.h"
#include "support/TestData.h"

namespace kinema::io {
namespace {

using core::Curve;
using core::CurveEntry;
using core::CurveSet;
using core::HandleType;
using core::Key;

Curve randomCurve(std::mt19937& rng, std::size_t n, core::TimeBase base, core::HandleMode mode) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Key> keys(n);
    const HandleType types[6] = {HandleType::AutoClamped, HandleType::Auto,   HandleType::Aligned,
                                 HandleType::Free,        HandleType::Vector, HandleType::Flat};
    for (std::size_t i = 0; i < n; ++i) {
        keys[i].time = (static_cast<double>(i) + 0.1 + 0.8 * u(rng)) * 90.0 / static_cast<double>(n);
        keys[i].value = 120.0 * u(rng) - 40.0;
        keys[i].handleType = types[i % 6];
        keys[i].in = {-0.3 - u(rng), 3.0 * u(rng) - 1.5};
        keys[i].out = {0.3 + u(rng), 3.0 * u(rng) - 1.5};
        keys[i].interpolation = i % 7 == 5 ? core::Interpolation::Linear : core::Interpolation::Cubic;
    }
    return Curve(base, keys, mode);
}

CurveSet sampleSet() {
    std::mt19937 rng(61);
    CurveSet set;
    set.setDescription("Knee \"demo\" — ünïcode");
    set.setNormSet("Perry 2010 adults");
    set.setCursors(12.5, 62.5);
    set.setPhaseLock(true);
    std::vector<double> xs, ys;
    for (int i = 0; i <= 100; ++i) {
        xs.push_back(i);
        ys.push_back(30.0 + 25.0 * std::sin(i * 0.0628) + 8.0 * std::cos(i * 0.1884));
    }
    CurveEntry knee;
    knee.joint = "knee";
    knee.side = "left";
    knee.dof = "flexion";
    const core::FitResult fit = core::fitCurve(xs, ys, core::TimeBase::GaitCyclePercent);
    knee.curve = fit.curve;
    knee.fit = fit.statistics;
    knee.origin = {core::CurveOrigin::Kind::Fitted, "walk/subject 01.bvh", 0.5};
    set.set(knee);
    CurveEntry hip;
    hip.joint = "hip";
    hip.side = "right";
    hip.dof = "abduction";
    hip.edited = true;
    hip.curve = randomCurve(rng, 9, core::TimeBase::GaitCyclePercent, core::HandleMode::Weighted);
    set.set(hip);
    CurveEntry ankle;
    ankle.joint = "ankle";
    ankle.side = "both";
    ankle.dof = "flexion";
    ankle.curve = randomCurve(rng, 13, core::TimeBase::GaitCyclePercent, core::HandleMode::Hermite);
    set.set(ankle);
    return set;
}

template <typename E>
E parseError(const std::string& text) {
    try {
        parseCurveSet(text, "broken.cset");
    } catch (const E& e) {
        return e;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "wrong exception type: " << e.what();
        throw;
    }
    ADD_FAILURE() << "no exception for:\n" << text;
    throw std::runtime_error("no exception");
}

const char* const kMinimal = R"({
  "format": "kinema-cset",
  "version": 1,
  "description": "",
  "timeBase": "gaitCyclePercent",
  "normSet": "",
  "cursors": {"left": 0.0, "right": 50.0},
  "phaseLock": false,
  "curves": [
    {
      "joint": "knee",
      "side": "left",
      "dof": "flexion",
      "handleMode": "hermite",
      "origin": {"kind": "authored"},
      "edited": false,
      "keys": [
        {"id": 1, "time": 0.0, "value": 5.0, "handle": "autoClamped", "in": [-20.0, 0.0], "out": [5.0, 0.0], "interpolation": "cubic"},
        {"id": 2, "time": 15.0, "value": 18.0, "handle": "autoClamped", "in": [-5.0, 0.0], "out": [8.333333333333334, 0.0], "interpolation": "cubic"},
        {"id": 3, "time": 40.0, "value": 6.0, "handle": "free", "in": [-8.333333333333334, 0.1], "out": [20.0, 0.1], "interpolation": "linear"}
      ]
    }
  ]
}
)";

TEST(CurveSetFileTest, RoundTripIsByteIdentical) {
    const std::string first = serializeCurveSet(sampleSet());
    const CurveSet loaded = parseCurveSet(first, "sample.cset");
    EXPECT_EQ(serializeCurveSet(loaded), first);
    EXPECT_EQ(serializeCurveSet(parseCurveSet(kMinimal, "minimal.cset")), kMinimal);
}

TEST(CurveSetFileTest, DocumentedExampleLoadsAndRoundTrips) {
    const std::string doc = readWholeFile(test::sourceDir() / "docs" / "curves.md");
    const std::size_t begin = doc.find("```json\n");
    ASSERT_NE(begin, std::string::npos);
    const std::size_t end = doc.find("```", begin + 8);
    const std::string example = doc.substr(begin + 8, end - begin - 8);
    const CurveSet set = parseCurveSet(example, "docs/curves.md");
    EXPECT_EQ(set.curves().size(), 2u);
    EXPECT_EQ(serializeCurveSet(set), example);
}

TEST(CurveSetFileTest, ValuesSurviveExactly) {
    const CurveSet original = sampleSet();
    const CurveSet loaded = parseCurveSet(serializeCurveSet(original), "sample.cset");
    ASSERT_EQ(loaded.curves().size(), original.curves().size());
    EXPECT_EQ(loaded.description(), original.description());
    EXPECT_EQ(loaded.normSet(), original.normSet());
    EXPECT_TRUE(loaded.phaseLock());
    EXPECT_EQ(loaded.cursorRight(), 62.5);
    for (std::size_t c = 0; c < loaded.curves().size(); ++c) {
        const CurveEntry& a = original.curves()[c];
        const CurveEntry& b = loaded.curves()[c];
        EXPECT_EQ(a.joint, b.joint);
        EXPECT_EQ(a.side, b.side);
        EXPECT_EQ(a.dof, b.dof);
        EXPECT_EQ(a.edited, b.edited);
        EXPECT_EQ(a.curve.handleMode(), b.curve.handleMode());
        ASSERT_EQ(a.curve.size(), b.curve.size());
        for (std::size_t k = 0; k < a.curve.size(); ++k) {
            EXPECT_EQ(a.curve.keys()[k].time, b.curve.keys()[k].time);
            EXPECT_EQ(a.curve.keys()[k].value, b.curve.keys()[k].value);
            EXPECT_EQ(a.curve.keys()[k].out.dy, b.curve.keys()[k].out.dy);
            EXPECT_EQ(a.curve.keys()[k].handleType, b.curve.keys()[k].handleType);
        }
        for (double x = 0; x < 100; x += 0.9) EXPECT_EQ(a.curve.evaluate(x), b.curve.evaluate(x));
    }
    const CurveEntry* knee = loaded.find("knee", "left", "flexion");
    ASSERT_NE(knee, nullptr);
    EXPECT_EQ(knee->origin.kind, core::CurveOrigin::Kind::Fitted);
    EXPECT_EQ(knee->origin.sourceFile, "walk/subject 01.bvh");
    ASSERT_TRUE(knee->fit.has_value());
    EXPECT_EQ(knee->fit->keyCount, knee->curve.size());
}

TEST(CurveSetFileTest, UnknownFieldsAreKept) {
    std::string text = kMinimal;
    text.replace(text.find("\"phaseLock\""), 0, "\"futureTop\": {\"a\": [1, 2.5, \"x\"]},\n  ");
    text.replace(text.find("\"keys\""), 0, "\"colour\": \"#ff0000\",\n      ");
    text.replace(text.find("\"interpolation\": \"linear\""), 0, "\"tension\": 0.25, ");
    const CurveSet set = parseCurveSet(text, "extra.cset");
    EXPECT_NE(set.extraJson().find("futureTop"), std::string::npos);
    const std::string saved = serializeCurveSet(set);
    EXPECT_NE(saved.find("\"futureTop\": {\"a\": [1, 2.5, \"x\"]}"), std::string::npos) << saved;
    EXPECT_NE(saved.find("\"colour\": \"#ff0000\""), std::string::npos) << saved;
    EXPECT_NE(saved.find("\"tension\": 0.25"), std::string::npos) << saved;
    EXPECT_EQ(serializeCurveSet(parseCurveSet(saved, "extra.cset")), saved);
}

TEST(CurveSetFileTest, LegacyCurvesWithoutSideDriveBothSides) {
    const std::string text = R"({"format": "kinema-cset", "version": 1, "curves": [
        {"joint": "hip", "keys": [{"id": 1, "time": 0, "value": 20}, {"id": 2, "time": 50, "value": -10}]},
        {"joint": "knee", "keys": [{"id": 1, "time": 10, "value": 60}]}]})";
    const CurveSet set = parseCurveSet(text, "paper.cset");
    ASSERT_EQ(set.curves().size(), 2u);
    EXPECT_TRUE(set.hasSharedSides());
    ASSERT_NE(set.find("hip", "right", "flexion"), nullptr);
    EXPECT_EQ(set.find("hip", "left", "flexion"), set.find("hip", "right", "flexion"));
    EXPECT_DOUBLE_EQ(set.find("hip", "left", "flexion")->curve.evaluate(50.0), -10.0);
}

TEST(CurveSetFileTest, BadJsonGivesLineAndColumn) {
    std::string text = kMinimal;
    text.replace(text.find("\"edited\": false,"), 16, "\"edited\": fals,");
    const kinema::ParseError e = parseError<kinema::ParseError>(text);
    EXPECT_EQ(e.file(), "broken.cset");
    EXPECT_EQ(e.line(), 16u);
    EXPECT_GE(e.column(), 17u);
    EXPECT_LE(e.column(), 22u);
    const kinema::ParseError empty = parseError<kinema::ParseError>("");
    EXPECT_EQ(empty.line(), 1u);
    const kinema::ParseError truncated = parseError<kinema::ParseError>(std::string(kMinimal).substr(0, 300));
    EXPECT_GT(truncated.line(), 5u);
}

TEST(CurveSetFileTest, WrongContentNamesTheField) {
    auto field = [](std::string text, const std::string& from, const std::string& to) {
        text.replace(text.find(from), from.size(), to);
        return parseError<CurveSetFormatError>(text).field();
    };
    EXPECT_EQ(field(kMinimal, "kinema-cset", "other"), "format");
    EXPECT_EQ(field(kMinimal, "\"version\": 1", "\"version\": 2"), "version");
    EXPECT_EQ(field(kMinimal, "\"time\": 15.0", "\"time\": \"15\""), "curves[0].keys[1].time");
    EXPECT_EQ(field(kMinimal, "\"time\": 15.0", "\"time\": 45.0"), "curves[0].keys");
    EXPECT_EQ(field(kMinimal, "\"time\": 40.0", "\"time\": 140.0"), "curves[0].keys");
    EXPECT_EQ(field(kMinimal, "\"handle\": \"free\"", "\"handle\": \"bouncy\""), "curves[0].keys[2].handle");
    EXPECT_EQ(field(kMinimal, "\"in\": [-5.0, 0.0]", "\"in\": [-5.0]"), "curves[0].keys[1].in");
    EXPECT_EQ(field(kMinimal, "\"id\": 2,", ""), "curves[0].keys[1].id");
    EXPECT_EQ(field(kMinimal, "\"id\": 2,", "\"id\": 1,"), "curves[0].keys");
    EXPECT_EQ(field(kMinimal, "\"joint\": \"knee\",", ""), "curves[0].joint");
    EXPECT_EQ(field(kMinimal, "gaitCyclePercent", "minutes"), "timeBase");
    EXPECT_EQ(field("[1, 2]", "1", "1"), "(root)");
    const CurveSetFormatError e = parseError<CurveSetFormatError>(
        std::string(kMinimal).replace(std::string(kMinimal).find("\"value\": 18.0"), 13, "\"value\": true"));
    // The message names the line and the column of the value, as the BVH reader's do.
    EXPECT_EQ(std::string(e.what()), "broken.cset:19:42: curves[0].keys[1].value: expected a number, found boolean true");
    EXPECT_EQ(e.line(), 19u);
    EXPECT_EQ(e.column(), 42u);
}

TEST(CurveSetFileTest, RandomDamageNeverCrashes) {
    const std::string good = serializeCurveSet(sampleSet());
    std::mt19937 rng(62);
    const std::string alphabet = "{}[],:\"0123456789.-eE ntfx\\\n";
    int errors = 0;
    for (int i = 0; i < 3000; ++i) {
        std::string text = good;
        const int edits = 1 + static_cast<int>(rng() % 4);
        for (int e = 0; e < edits; ++e) {
            const std::size_t pos = rng() % text.size();
            switch (rng() % 3) {
                case 0:
                    text[pos] = alphabet[rng() % alphabet.size()];
                    break;
                case 1:
                    text.erase(pos, 1 + rng() % 20);
                    break;
                default:
                    text.insert(pos, 1, alphabet[rng() % alphabet.size()]);
                    break;
            }
        }
        try {
            const CurveSet set = parseCurveSet(text, "fuzz.cset");
            serializeCurveSet(set);
        } catch (const kinema::Error&) {
            ++errors;
        }
    }
    EXPECT_GT(errors, 1000);
}

TEST(CurveSetFileTest, WeightedRepairOnLoadWarns) {
    const std::string text = R"({"format": "kinema-cset", "version": 1, "timeBase": "clipSeconds", "curves": [
        {"joint": "knee", "side": "left", "dof": "flexion", "handleMode": "weighted", "keys": [
          {"id": 1, "time": 0, "value": 0, "handle": "free", "in": [-1, 0], "out": [9, 5]},
          {"id": 2, "time": 1, "value": 5, "handle": "free", "in": [-9, 0], "out": [1, 0]}]}]})";
    std::vector<std::string> warnings;
    const CurveSet set = parseCurveSet(text, "weighted.cset", &warnings);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("weighted.cset"), std::string::npos);
    EXPECT_LT(set.curves()[0].curve.keys()[0].out.dx, 1.0);
}

TEST(CurveSetFileTest, AtomicSaveAndLoad) {
    const std::filesystem::path dir = test::scratchDir("CurveSetFileTest");
    const std::filesystem::path path = dir / "set.cset";
    const CurveSet set = sampleSet();
    writeCurveSet(path, set);
    writeCurveSet(path, set);
    EXPECT_EQ(readWholeFile(path), serializeCurveSet(set));
    EXPECT_EQ(serializeCurveSet(readCurveSet(path)), serializeCurveSet(set));
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        files += entry.is_regular_file() ? 1 : 0;
    EXPECT_EQ(files, 1u);  // no temporary left behind
    EXPECT_THROW(readCurveSet(dir / "missing.cset"), kinema::IoError);
    EXPECT_THROW(writeCurveSet(dir / "no-such-dir" / "x.cset", set), kinema::IoError);
}

/// The message of the IoError that writing `set` to `path` throws.
std::string saveError(const std::filesystem::path& path) {
    try {
        writeCurveSet(path, sampleSet());
    } catch (const kinema::IoError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no error writing " << path;
    return {};
}

// Saving where the file cannot be made names the folder or the file the user chose and says why, never
// the temporary file written beside it (".x.cset.tmp123456").
TEST(CurveSetFileTest, ASaveThatCannotBeMadeNamesTheUsersFileNotTheTemporaryOne) {
    EXPECT_EQ(saveError("/nonexistent/dir/x.cset"), "cannot write /nonexistent/dir/x.cset: the folder /nonexistent/dir does not exist");
    const std::filesystem::path dir = test::scratchDir("CurveSetFileSaveErrors");
    EXPECT_EQ(saveError(dir), "cannot write " + dir.string() + ": it is a folder; give a file name");
    // /proc takes no new files, even from root (a read-only folder would not stop root).
    const std::string proc = saveError("/proc/x.cset");
    EXPECT_EQ(proc.rfind("cannot create /proc/x.cset: ", 0), 0u) << proc;
    EXPECT_EQ(proc.find(".tmp"), std::string::npos) << proc;
}

}  // namespace
}  // namespace kinema::io
