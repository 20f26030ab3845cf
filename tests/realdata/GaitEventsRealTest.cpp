// Gait events on the real walking captures against events marked by hand (tests/data/gait-events/*.json,
// each saying how it was marked), and bad input: no walking, a single step, no feet.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/ClinicalAnalysis.h"
#include "core/GaitCycles.h"
#include "core/GaitEvents.h"
#include "core/SkeletonMetrics.h"
#include "io/Bvh.h"
#include "support/TestData.h"

using namespace kinema;
using core::GaitEventKind;
using core::Side;

namespace {

struct Capture {
    io::BvhDocument doc;
    core::PoseCache poses;
    core::SegmentCalibration cal;
};

Capture load(const std::filesystem::path& path) {
    Capture c;
    c.doc = io::readBvhFile(path);
    c.poses = core::PoseCache(c.doc.skeleton, c.doc.motion);
    c.cal = core::calibrate(c.doc.skeleton, c.doc.motion, c.poses, core::findRoles(c.doc.skeleton, c.poses).roles);
    return c;
}

core::GaitEventDetection detect(const Capture& c) {
    core::GaitEventOptions o;
    o.frameTimeSeconds = c.doc.motion.frameTimeSeconds();
    return core::detectGaitEvents(c.doc.skeleton, c.poses, c.cal, o);
}

struct Marked {
    Side side;
    GaitEventKind kind;
    double frame;
};

struct HandMarks {
    std::vector<Marked> events;
    double cadence = 0.0, firstStrike = 0.0, lastStrike = 0.0;
    std::string how;
};

HandMarks readMarks(const std::string& capture) {
    std::ifstream in(test::sourceDir() / "tests/data/gait-events" / (capture + ".json"));
    const nlohmann::json j = nlohmann::json::parse(in);
    HandMarks m;
    m.how = j.at("how").get<std::string>();
    for (const auto& e : j.at("events"))
        m.events.push_back({e.at("side") == "left" ? Side::Left : Side::Right,
                            *core::gaitEventKindFromString(e.at("kind").get<std::string>()), e.at("frame").get<double>()});
    m.cadence = j.at("cadence").at("stepsPerMin").get<double>();
    m.firstStrike = j.at("cadence").at("firstStrikeFrame").get<double>();
    m.lastStrike = j.at("cadence").at("lastStrikeFrame").get<double>();
    return m;
}

std::string describe(const core::GaitEventDetection& d) {
    std::string s = std::string(core::toString(d.locomotion)) + ":";
    for (const auto& e : d.events) {
        char buf[64];
        std::snprintf(buf, sizeof buf, " %c%s@%.1f(%.2f)", core::toString(e.side)[0],
                      e.kind == GaitEventKind::FootStrike ? "FS" : "FO", e.frame, e.confidence);
        s += buf;
    }
    for (const auto& x : d.excluded) s += " [" + x.reason + " " + std::to_string(x.first) + "-" + std::to_string(x.last) + ")";
    for (const auto& m : d.messages) s += " | " + m;
    return s;
}

struct Accuracy {
    std::size_t matched = 0, marked = 0, spurious = 0;
    std::vector<double> errors;  // frames, detected - marked
};

// Each marked event matched to the nearest detected one of its side and kind within `tolerance` frames;
// detected events between the first and last marks (10 frames either side) that match no mark are spurious.
Accuracy compare(const HandMarks& marks, const core::GaitEventDetection& d, double tolerance) {
    Accuracy a;
    std::vector<bool> used(d.events.size(), false);
    double first = 1e300, last = -1e300;
    for (const Marked& m : marks.events) {
        first = std::min(first, m.frame);
        last = std::max(last, m.frame);
        ++a.marked;
        int best = -1;
        for (std::size_t i = 0; i < d.events.size(); ++i)
            if (!used[i] && d.events[i].side == m.side && d.events[i].kind == m.kind &&
                std::abs(d.events[i].frame - m.frame) <= tolerance &&
                (best < 0 || std::abs(d.events[i].frame - m.frame) < std::abs(d.events[static_cast<std::size_t>(best)].frame - m.frame)))
                best = static_cast<int>(i);
        if (best >= 0) {
            used[static_cast<std::size_t>(best)] = true;
            ++a.matched;
            a.errors.push_back(d.events[static_cast<std::size_t>(best)].frame - m.frame);
        }
    }
    for (std::size_t i = 0; i < d.events.size(); ++i)
        if (!used[i] && d.events[i].frame >= first - 10 && d.events[i].frame <= last + 10) ++a.spurious;
    return a;
}

double metresPerUnit(const Capture& c) {
    return core::estimateHeight(c.doc.skeleton, c.doc.motion).metresPerUnit;
}

// The issue asks for 90 % of the events within 2 frames at 120 Hz. The xia and figure-of-eight walks meet it
// (all their events); on the CMU walk
// (noisy toe heights, foot offs ambiguous by 4-6 frames) 8 of 10 are found within 2 frames today. The
// fraction each capture reaches is asserted so that a regression fails; the gap is in docs/gait.md.
void checkAgainstHandMarks(const std::string& capture, double requiredFraction) {
    SCOPED_TRACE(capture);
    const Capture c = load(test::sharedDataDir() / "bvh" / (capture + ".bvh"));
    const HandMarks marks = readMarks(capture);
    ASSERT_FALSE(marks.how.empty());
    const core::GaitEventDetection d = detect(c);
    EXPECT_EQ(d.locomotion, core::Locomotion::Walking) << describe(d);
    // 2 frames at 120 Hz, in this capture's frames.
    const double tolerance = (2.0 / 120.0) / c.doc.motion.frameTimeSeconds();
    const Accuracy a = compare(marks, d, tolerance);
    double sum = 0.0, worst = 0.0;
    for (double e : a.errors) {
        sum += std::abs(e);
        worst = std::max(worst, std::abs(e));
    }
    std::printf("%s: %zu of %zu marked events within %.1f frames (mean |error| %.2f, worst %.2f frames), %zu spurious\n",
                capture.c_str(), a.matched, a.marked, tolerance, a.errors.empty() ? 0.0 : sum / static_cast<double>(a.errors.size()),
                worst, a.spurious);
    EXPECT_GE(static_cast<double>(a.matched), requiredFraction * static_cast<double>(a.marked)) << describe(d);
    EXPECT_LE(a.spurious, 2u) << describe(d);
    // Cadence of the cycles found against the steps counted by hand.
    const auto cycles = core::cyclesFromEvents(d.events, d.excluded);
    ASSERT_FALSE(cycles.empty()) << describe(d);
    const auto params = core::spatioTemporalParameters(c.doc.skeleton, c.poses, c.cal, cycles,
                                                       c.doc.motion.frameTimeSeconds(), metresPerUnit(c));
    const auto cadence = std::find_if(params.begin(), params.end(), [](const auto& p) { return p.id == "cadence"; });
    ASSERT_NE(cadence, params.end());
    std::printf("%s: cadence %.1f steps/min (hand count %.1f), %zu cycles\n", capture.c_str(), cadence->both,
                marks.cadence, cycles.size());
    EXPECT_NEAR(cadence->both, marks.cadence, 0.03 * marks.cadence);
}

}  // namespace

TEST(GaitEventsReal, XiaNeutralWalkMatchesHandMarks) { checkAgainstHandMarks("xia_style_neutral_01_000", 0.9); }

TEST(GaitEventsReal, CmuWalkMatchesHandMarks) { checkAgainstHandMarks("cmu_cgspeed_walk_motionbuilder_names", 0.8); }

// The figure-of-eight walk: its two walking stretches (the turns between are left out).
TEST(GaitEventsReal, FigureOfEightWalkMatchesHandMarks) { checkAgainstHandMarks("pymo_AV_8Walk_Meredith_xyz", 0.9); }

// The measure over every event marked by hand: 90 % within 2 frames at 120 Hz.
TEST(GaitEventsReal, NinetyPercentOfAllMarkedEventsWithinTwoFrames) {
    std::size_t matched = 0, marked = 0;
    for (const char* capture : {"xia_style_neutral_01_000", "cmu_cgspeed_walk_motionbuilder_names", "pymo_AV_8Walk_Meredith_xyz"}) {
        const Capture c = load(test::sharedDataDir() / "bvh" / (std::string(capture) + ".bvh"));
        const Accuracy a = compare(readMarks(capture), detect(c), (2.0 / 120.0) / c.doc.motion.frameTimeSeconds());
        matched += a.matched;
        marked += a.marked;
    }
    std::printf("all marked walks: %zu of %zu events within 2 frames\n", matched, marked);
    EXPECT_GE(static_cast<double>(matched), 0.9 * static_cast<double>(marked));
}

TEST(GaitEventsReal, StartWalkStopHasItsStandingExcluded) {
    const Capture c = load(test::sharedDataDir() / "bvh" / "cmu_cgspeed_131_01_startwalkstop.bvh");
    const core::GaitEventDetection d = detect(c);
    std::printf("131_01: %s\n", describe(d).c_str());
    // It stands still for its first second and its last 1.5 s (the plots of tools/mark_gait_events.py).
    const auto standingAt = [&](std::size_t frame) {
        return std::any_of(d.excluded.begin(), d.excluded.end(), [&](const core::GaitSpan& s) {
            return s.first <= frame && frame < s.last && s.reason == "standing";
        });
    };
    EXPECT_TRUE(standingAt(60)) << describe(d);
    EXPECT_TRUE(standingAt(900)) << describe(d);
    for (const core::GaitEvent& e : d.events) {
        EXPECT_GT(e.frame, 120.0);
        EXPECT_LT(e.frame, 820.0);
    }
}

TEST(GaitEventsReal, NoWalkingInJumpingJacksOrADance) {
    for (const char* name : {"cmu_mixed_rotorder_jumping_jacks.bvh", "rokoko_jesse_dance_100fps.bvh"}) {
        SCOPED_TRACE(name);
        const Capture c = load(test::sharedDataDir() / "bvh" / name);
        core::GaitEventDetection d;
        ASSERT_NO_THROW(d = detect(c));
        EXPECT_TRUE(core::cyclesFromEvents(d.events, d.excluded).empty()) << describe(d);
        EXPECT_EQ(d.locomotion, core::Locomotion::None) << describe(d);
        ASSERT_FALSE(d.messages.empty());
        EXPECT_NE(d.messages.front().find("no "), std::string::npos) << d.messages.front();
    }
}

TEST(GaitEventsReal, ASingleStepGivesNoCycleAndSaysWhy) {
    // The Xia walk cut to its first 0.9 s: one left foot strike, one right foot off.
    Capture c = load(test::sharedDataDir() / "bvh" / "xia_style_neutral_01_000.bvh");
    const std::size_t keep = 130, ch = c.doc.motion.channelCount();
    core::Motion cut(keep, ch, c.doc.motion.frameTimeSeconds());
    std::copy(c.doc.motion.frame(0), c.doc.motion.frame(0) + keep * ch, cut.frame(0));
    const core::PoseCache poses(c.doc.skeleton, cut);
    core::GaitEventOptions o;
    o.frameTimeSeconds = cut.frameTimeSeconds();
    const core::GaitEventDetection d = core::detectGaitEvents(c.doc.skeleton, poses, c.cal, o);
    EXPECT_TRUE(core::cyclesFromEvents(d.events, d.excluded).empty()) << describe(d);
    ASSERT_FALSE(d.messages.empty());
    EXPECT_NE(d.messages.front().find("no "), std::string::npos) << describe(d);
}

TEST(GaitEventsReal, ACaptureWithoutFeetSaysSo) {
    Capture c = load(test::sharedDataDir() / "bvh" / "xia_style_neutral_01_000.bvh");
    for (Side side : core::kBothSides) {
        c.cal.roles.set({core::Role::Ankle, side}, -1);
        c.cal.roles.set({core::Role::Toe, side}, -1);
    }
    core::GaitEventDetection d;
    ASSERT_NO_THROW(d = detect(c));
    EXPECT_TRUE(d.events.empty());
    EXPECT_EQ(d.locomotion, core::Locomotion::None);
    ASSERT_EQ(d.messages.size(), 1u);
    EXPECT_NE(d.messages[0].find("no feet"), std::string::npos) << d.messages[0];
}
