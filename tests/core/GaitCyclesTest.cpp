// Cycles from events, normalisation to 0-100 %, statistics over cycles and the symmetry index.

#include <gtest/gtest.h>

#include <cmath>

#include "core/GaitCycles.h"

using namespace kinema::core;

namespace {

GaitEvent ev(Side side, GaitEventKind kind, double frame, double confidence = 1.0) {
    GaitEvent e;
    e.side = side;
    e.kind = kind;
    e.frame = frame;
    e.confidence = confidence;
    return e;
}

// Left strikes every 100 frames from 10, left off 60 after; right half a cycle later.
std::vector<GaitEvent> walk(int strides) {
    std::vector<GaitEvent> v;
    for (int k = 0; k <= strides; ++k) {
        v.push_back(ev(Side::Left, GaitEventKind::FootStrike, 10.0 + 100 * k));
        v.push_back(ev(Side::Right, GaitEventKind::FootOff, 20.0 + 100 * k));
        v.push_back(ev(Side::Right, GaitEventKind::FootStrike, 60.0 + 100 * k));
        v.push_back(ev(Side::Left, GaitEventKind::FootOff, 70.0 + 100 * k));
    }
    return v;
}

}  // namespace

TEST(GaitCycles, CyclesRunFromStrikeToStrikeWithTheOtherFootsEvents) {
    const auto cycles = cyclesFromEvents(walk(3), {});
    ASSERT_EQ(cycles.size(), 6u);  // 3 left + 3 right
    const GaitCycle& c = cycles.front();
    EXPECT_EQ(c.side, Side::Left);
    EXPECT_DOUBLE_EQ(c.start, 10.0);
    EXPECT_DOUBLE_EQ(c.end, 110.0);
    EXPECT_DOUBLE_EQ(c.footOff, 70.0);
    EXPECT_DOUBLE_EQ(c.footOffPercent(), 60.0);
    ASSERT_TRUE(c.oppositeFootOff && c.oppositeFootStrike);
    EXPECT_DOUBLE_EQ(*c.oppositeFootOff, 20.0);
    EXPECT_DOUBLE_EQ(*c.oppositeFootStrike, 60.0);
    for (std::size_t i = 1; i < cycles.size(); ++i) EXPECT_LE(cycles[i - 1].start, cycles[i].start);
}

TEST(GaitCycles, AMissingFootOffOrAnExcludedSpanDropsTheCycle) {
    auto events = walk(3);
    // Without the left foot off at 170, the left cycle 110-210 has none: dropped.
    events.erase(std::remove_if(events.begin(), events.end(),
                                [](const GaitEvent& e) { return e.side == Side::Left && e.frame == 170.0; }),
                 events.end());
    auto cycles = cyclesFromEvents(events, {});
    EXPECT_EQ(cycles.size(), 5u);
    for (const auto& c : cycles) EXPECT_FALSE(c.side == Side::Left && c.start == 110.0);
    // A turn over frames [200, 230) drops every cycle that overlaps it.
    cycles = cyclesFromEvents(walk(3), {GaitSpan{200, 230, "turning"}});
    for (const auto& c : cycles) EXPECT_TRUE(c.end < 200.0 || c.start >= 230.0) << c.start << "-" << c.end;
    EXPECT_EQ(cycles.size(), 3u);
}

TEST(GaitCycles, ConfidenceIsTheLowestOfItsEvents) {
    auto events = walk(1);
    for (auto& e : events)
        if (e.side == Side::Left && e.kind == GaitEventKind::FootOff && e.frame == 70.0) e.confidence = 0.4;
    const auto cycles = cyclesFromEvents(events, {});
    ASSERT_FALSE(cycles.empty());
    EXPECT_DOUBLE_EQ(cycles.front().confidence, 0.4);
}

TEST(GaitCycles, NormalisingALinearRampGivesExactPercents) {
    std::vector<double> values(300);
    for (std::size_t f = 0; f < values.size(); ++f) values[f] = 2.0 * static_cast<double>(f) + 1.0;
    GaitCycle c;
    c.start = 12.25;
    c.end = 112.25 + 37.5;
    const CycleCurve curve = normaliseCycle(values.data(), 1, values.size(), c);
    for (int p = 0; p < kCyclePoints; ++p) {
        const double frame = c.start + (c.end - c.start) * p / 100.0;
        EXPECT_NEAR(curve[static_cast<std::size_t>(p)], 2.0 * frame + 1.0, 1e-12) << p;
    }
    // A stride other than 1 reads every stride-th value; NaN stays NaN; beyond the frames is NaN.
    std::vector<double> two(600, 5.0);
    two[2 * 50] = NAN;
    const CycleCurve withNan = normaliseCycle(two.data(), 2, 300, GaitCycle{Side::Left, 0.0, 60.0, 100.0, {}, {}, 1.0});
    EXPECT_DOUBLE_EQ(withNan[0], 5.0);
    EXPECT_TRUE(std::isnan(withNan[50]));
    const CycleCurve beyond = normaliseCycle(two.data(), 2, 300, GaitCycle{Side::Left, 250.0, 300.0, 350.0, {}, {}, 1.0});
    EXPECT_TRUE(std::isnan(beyond[100]));
}

TEST(GaitCycles, StatisticsAreMeanAndSampleSd) {
    CycleCurve a{}, b{}, c{};
    a.fill(1.0);
    b.fill(2.0);
    c.fill(6.0);
    const CycleStatistics s = cycleStatistics({a, b, c});
    EXPECT_EQ(s.count, 3u);
    EXPECT_DOUBLE_EQ(s.mean[37], 3.0);
    EXPECT_DOUBLE_EQ(s.sd[37], std::sqrt((4.0 + 1.0 + 9.0) / 2.0));
    const CycleStatistics one = cycleStatistics({a});
    EXPECT_DOUBLE_EQ(one.sd[0], 0.0);
    EXPECT_EQ(cycleStatistics({}).count, 0u);
}

TEST(GaitCycles, SymmetryIndex) {
    GaitParameter p;
    p.left = 1.1;
    p.right = 0.9;
    EXPECT_NEAR(p.symmetryIndexPct(), 20.0, 1e-12);
    p.right = 1.1;
    EXPECT_DOUBLE_EQ(p.symmetryIndexPct(), 0.0);
    p.right = NAN;
    EXPECT_TRUE(std::isnan(p.symmetryIndexPct()));
}

TEST(GaitCycles, NamesRoundTrip) {
    for (GaitVariable v : kAllGaitVariables) {
        EXPECT_EQ(gaitVariableFromString(toString(v)), v);
        EXPECT_FALSE(gaitVariableLabel(v).empty());
        EXPECT_FALSE(gaitVariablePositive(v).empty());
    }
    EXPECT_EQ(gaitEventKindFromString("foot_off"), GaitEventKind::FootOff);
    EXPECT_EQ(gaitEventKindFromString("Foot Strike"), GaitEventKind::FootStrike);
    EXPECT_FALSE(gaitEventKindFromString("heel"));
    EXPECT_EQ(toString(Locomotion::Running), "running");
}
