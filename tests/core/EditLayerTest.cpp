// The edit layer (core/EditLayer.h): overrides per (frame, channel) and per span, merging, removal, regions
// for undo, the effective motion = captured + edits with the captured motion untouched; and FrameRanges.

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <utility>

#include "core/EditLayer.h"
#include "core/Error.h"
#include "core/FrameRanges.h"

using namespace kinema::core;

namespace {

Motion rampMotion(std::size_t frames, std::size_t channels) {
    Motion m(frames, channels, 0.01);
    for (std::size_t f = 0; f < frames; ++f)
        for (std::size_t c = 0; c < channels; ++c)
            m.value(f, c) = static_cast<double>(f) + 0.001 * static_cast<double>(c);
    return m;
}

std::vector<double> values(std::size_t count, double start) {
    std::vector<double> v(count);
    for (std::size_t i = 0; i < count; ++i) v[i] = start + static_cast<double>(i);
    return v;
}

}  // namespace

TEST(FrameRanges, MergesRangesThatOverlapOrTouch) {
    FrameRanges r;
    r.add(10, 12);
    r.add(20, 25);
    r.add(0, 0);
    ASSERT_EQ(r.ranges().size(), 3u);
    r.add(13, 13);  // touches 10..12
    EXPECT_EQ(r.ranges()[1], (FrameRange{10, 13}));
    r.add(15, 21);  // overlaps 20..25, not touching 10..13
    ASSERT_EQ(r.ranges().size(), 3u);
    EXPECT_EQ(r.ranges()[2], (FrameRange{15, 25}));
    r.add(14, 14);  // joins 10..13 and 15..25
    ASSERT_EQ(r.ranges().size(), 2u);
    EXPECT_EQ(r.ranges()[1], (FrameRange{10, 25}));
    r.add(30, 2);  // swapped; takes in 10..25; frame 0 stays apart (frame 1 is not in any)
    ASSERT_EQ(r.ranges().size(), 2u);
    EXPECT_EQ(r.ranges()[0], (FrameRange{0, 0}));
    EXPECT_EQ(r.ranges()[1], (FrameRange{2, 30}));
    EXPECT_EQ(r.frameCount(), 30u);
    EXPECT_TRUE(r.contains(0));
    EXPECT_FALSE(r.contains(1));
    EXPECT_TRUE(r.contains(30));
    EXPECT_EQ(r.bounds(), (FrameRange{0, 30}));
}

TEST(FrameRanges, FramesAddedOneByOneGiveOneRange) {
    FrameRanges r;
    for (std::size_t f = 500; f > 100; --f) r.add(f, f);
    ASSERT_EQ(r.ranges().size(), 1u);
    EXPECT_EQ(r.ranges()[0], (FrameRange{101, 500}));
}

TEST(EditLayer, SetOverrideAndRemoveSingleValues) {
    EditLayer layer;
    EXPECT_TRUE(layer.empty());
    layer.set(5, 2, 1.5);
    EXPECT_EQ(layer.find(5, 2), std::optional<double>(1.5));
    EXPECT_FALSE(layer.find(5, 1));
    EXPECT_FALSE(layer.find(4, 2));
    layer.set(5, 2, -3.0);  // override
    EXPECT_EQ(layer.find(5, 2), std::optional<double>(-3.0));
    EXPECT_EQ(layer.size(), 1u);
    layer.setFrame(7, {{0, 1.0}, {1, 2.0}, {2, 3.0}});
    EXPECT_EQ(layer.size(), 4u);
    EXPECT_EQ(layer.editedFrameCount(), 2u);
    layer.erase(5, 2);
    layer.erase(5, 2);  // absent: no-op
    EXPECT_FALSE(layer.find(5, 2));
    EXPECT_EQ(layer.size(), 3u);
    EXPECT_EQ(layer.editedFrameCount(), 1u);
    layer.clear();
    EXPECT_TRUE(layer.empty());
    EXPECT_EQ(layer.spanCount(), 0u);
}

TEST(EditLayer, SpansOfOneChannelMergeWhenTheyOverlapOrTouch) {
    EditLayer layer;
    const auto a = values(10, 100.0);  // frames 10..19
    layer.setSpan(3, 10, a.data(), a.size());
    const auto b = values(5, 200.0);  // frames 20..24: touches
    layer.setSpan(3, 20, b.data(), b.size());
    EXPECT_EQ(layer.spanCount(), 1u);
    EXPECT_EQ(layer.size(), 15u);
    const auto c = values(4, 300.0);  // frames 8..11: overlaps the start, replaces 10 and 11
    layer.setSpan(3, 8, c.data(), c.size());
    EXPECT_EQ(layer.spanCount(), 1u);
    EXPECT_EQ(layer.size(), 17u);
    EXPECT_EQ(layer.find(8, 3), std::optional<double>(300.0));
    EXPECT_EQ(layer.find(11, 3), std::optional<double>(303.0));
    EXPECT_EQ(layer.find(12, 3), std::optional<double>(102.0));
    EXPECT_EQ(layer.find(24, 3), std::optional<double>(204.0));
    layer.set(26, 3, 1.0);  // a gap at 25: a second span
    EXPECT_EQ(layer.spanCount(), 2u);
    layer.set(25, 3, 2.0);  // fills the gap: one again
    EXPECT_EQ(layer.spanCount(), 1u);
    const std::vector<ChannelSpan> spans = layer.spans();
    ASSERT_EQ(spans.size(), 1u);
    EXPECT_EQ(spans[0].first, 8u);
    EXPECT_EQ(spans[0].last(), 26u);
    // Another channel's span never merges with this one.
    layer.setSpan(4, 27, b.data(), b.size());
    EXPECT_EQ(layer.spanCount(), 2u);
    EXPECT_EQ(layer.editedFrames().ranges().size(), 1u);  // frames 8..31 as one range
    EXPECT_EQ(layer.editedFrameCount(), 24u);
}

TEST(EditLayer, ErasingTheMiddleOfASpanSplitsIt) {
    EditLayer layer;
    const auto a = values(100, 0.0);
    layer.setSpan(1, 0, a.data(), a.size());
    layer.erase(1, 40, 59);
    EXPECT_EQ(layer.spanCount(), 2u);
    EXPECT_EQ(layer.size(), 80u);
    EXPECT_EQ(layer.find(39, 1), std::optional<double>(39.0));
    EXPECT_FALSE(layer.find(40, 1));
    EXPECT_FALSE(layer.find(59, 1));
    EXPECT_EQ(layer.find(60, 1), std::optional<double>(60.0));
    layer.erase(1, 0, 1000);
    EXPECT_TRUE(layer.empty());
}

TEST(EditLayer, TheFormDependsOnlyOnTheValuesNotOnTheOrderOfEdits) {
    EditLayer one, two;
    const auto a = values(30, 0.0);
    one.setSpan(2, 0, a.data(), 30);
    for (std::size_t f = 30; f-- > 0;) two.set(f, 2, a[f]);
    EXPECT_EQ(one, two);
    EXPECT_EQ(two.spanCount(), 1u);
}

// Random edits against a plain map of (frame, column) -> value: the effective motion is captured + edits.
TEST(EditLayer, EffectiveMotionEqualsCapturedPlusEditsAndCapturedIsUntouched) {
    const Motion captured = rampMotion(200, 6);
    const Motion original = captured;
    EditLayer layer;
    std::map<std::pair<std::size_t, int>, double> expected;
    std::mt19937 rng(7);
    for (int step = 0; step < 300; ++step) {
        const int column = static_cast<int>(rng() % 6);
        const std::size_t first = rng() % 200;
        const std::size_t count = std::min<std::size_t>(1 + rng() % 40, 200 - first);
        switch (rng() % 3) {
            case 0: {  // a span
                std::vector<double> v(count);
                for (std::size_t i = 0; i < count; ++i) v[i] = static_cast<double>(rng() % 1000) - 500.0;
                layer.setSpan(column, first, v.data(), count);
                for (std::size_t i = 0; i < count; ++i) expected[{first + i, column}] = v[i];
                break;
            }
            case 1:  // one value
                layer.set(first, column, static_cast<double>(step));
                expected[{first, column}] = static_cast<double>(step);
                break;
            default:  // removal
                layer.erase(column, first, first + count - 1);
                for (std::size_t i = 0; i < count; ++i) expected.erase({first + i, column});
        }
    }
    ASSERT_EQ(layer.size(), expected.size());
    Motion reference = captured;
    for (const auto& [key, v] : expected)
        reference.value(key.first, static_cast<std::size_t>(key.second)) = v;
    EXPECT_EQ(layer.effectiveMotion(captured), reference);
    for (std::size_t f = 0; f < 200; ++f)
        for (int c = 0; c < 6; ++c) {
            const auto it = expected.find({f, c});
            EXPECT_EQ(layer.find(f, c),
                      it == expected.end() ? std::nullopt : std::optional<double>(it->second));
        }
    // Applying ranges (whole rows, or some columns) into a stale copy gives the same.
    Motion effective = captured;
    layer.apply(captured, effective, 0, 99);
    layer.apply(captured, effective, {0, 1, 2, 3, 4, 5}, 100, 199);
    EXPECT_EQ(effective, reference);
    EXPECT_EQ(captured, original);  // never written
}

TEST(EditLayer, ARegionRestoresWhatItHeld) {
    EditLayer layer;
    const auto a = values(50, 0.0);
    layer.setSpan(0, 10, a.data(), a.size());  // 10..59
    layer.set(30, 1, 7.0);
    layer.set(70, 0, 8.0);
    const EditLayer before = layer;
    const EditRegion held = layer.region({1, 0, 1}, 20, 65);  // columns sorted, made distinct
    EXPECT_EQ(held.columns, (std::vector<int>{0, 1}));
    ASSERT_EQ(held.spans.size(), 2u);
    EXPECT_EQ(held.spans[0].first, 20u);  // clipped to the region
    EXPECT_EQ(held.spans[0].last(), 59u);
    EXPECT_EQ(held.spans[1].first, 30u);

    // An edit of the region, then its undo: the layer is as before.
    const auto b = values(46, 500.0);
    layer.restore(spanEdit(20, 46, {ChannelSpan{0, 0, b}, ChannelSpan{1, 0, b}}));
    EXPECT_EQ(layer.find(65, 1), std::optional<double>(545.0));
    EXPECT_EQ(layer.find(19, 0), std::optional<double>(9.0));  // outside: unchanged
    EXPECT_EQ(layer.find(70, 0), std::optional<double>(8.0));
    layer.restore(held);
    EXPECT_EQ(layer, before);
    layer.restore(layer.region({0, 1}, 0, 100));  // no change
    EXPECT_EQ(layer, before);
}

TEST(EditLayer, StepsOfOneGestureCombine) {
    EditLayer layer;
    layer.set(5, 0, 1.0);
    const EditRegion before1 = layer.region({0}, 0, 9);
    const EditRegion after1 = spanEdit(0, 10, {ChannelSpan{0, 0, values(10, 10.0)}});
    layer.restore(after1);
    const EditRegion before2 = layer.region({0}, 8, 14);
    const EditRegion after2 = spanEdit(8, 7, {ChannelSpan{0, 0, values(7, 20.0)}});
    layer.restore(after2);
    ASSERT_TRUE(canCombine(after1, after2));
    const EditRegion after = overlay(after1, after2);
    const EditRegion before = overlay(before2, before1);
    EXPECT_EQ(after.first, 0u);
    EXPECT_EQ(after.last, 14u);
    EXPECT_EQ(after, layer.region({0}, 0, 14));  // the state after both steps
    layer.restore(before);
    EXPECT_EQ(layer.size(), 1u);  // the state before the first step
    EXPECT_EQ(layer.find(5, 0), std::optional<double>(1.0));
    // Other channels, or frames apart, do not combine.
    EXPECT_FALSE(canCombine(after1, spanEdit(11, 2, {ChannelSpan{0, 0, values(2, 0.0)}})));
    EXPECT_FALSE(canCombine(after1, spanEdit(0, 2, {ChannelSpan{1, 0, values(2, 0.0)}})));
    EXPECT_THROW(overlay(after1, spanEdit(20, 2, {ChannelSpan{0, 0, values(2, 0.0)}})), kinema::Error);
}

TEST(EditLayer, FrameEditTakesTheLastValueOfAColumnNamedTwice) {
    const EditRegion r = frameEdit(3, {{2, 1.0}, {0, 5.0}, {2, 4.0}});
    EXPECT_EQ(r.columns, (std::vector<int>{0, 2}));
    ASSERT_EQ(r.spans.size(), 2u);
    EXPECT_EQ(r.spans[1].values, (std::vector<double>{4.0}));
    EXPECT_THROW(spanEdit(0, 3, {ChannelSpan{0, 0, values(2, 0.0)}}), kinema::Error);
}
