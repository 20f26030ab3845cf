// Exact decimation for the chart: every pixel column's min and max are the samples' true min and max.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/ColumnRanges.h"

namespace kinema::core {
namespace {

// 100 000 frames of a gait-like curve with noise and isolated one-frame spikes (the peaks a decimation
// that skips samples would miss), checked column by column against a plain scan.
TEST(ColumnRanges, EveryColumnHoldsTheTrueMinAndMaxOfALongCurve) {
    const std::size_t n = 100000;
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 0.3);
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = 30.0 * std::sin(static_cast<double>(i) * 0.01) + noise(rng);
    for (std::size_t i = 997; i < n; i += 4099) v[i] += (i % 2 ? 40.0 : -40.0);  // one-frame spikes
    const double dx = 1.0 / 120.0;
    for (int columns : {1, 7, 640, 1000, 1920}) {
        const double start = 0.0, end = static_cast<double>(n) * dx;
        const std::vector<ColumnRange> got = columnRanges(v.data(), 1, n, 0.0, dx, start, end, columns);
        ASSERT_EQ(got.size(), static_cast<std::size_t>(columns));
        std::vector<double> lo(got.size(), std::numeric_limits<double>::infinity());
        std::vector<double> hi(got.size(), -std::numeric_limits<double>::infinity());
        std::vector<std::size_t> counts(got.size(), 0);
        for (std::size_t i = 0; i < n; ++i) {
            const double x = static_cast<double>(i) * dx;
            const auto c = static_cast<std::size_t>(
                std::min(columns - 1, static_cast<int>((x - start) / ((end - start) / columns))));
            lo[c] = std::min(lo[c], v[i]);
            hi[c] = std::max(hi[c], v[i]);
            ++counts[c];
        }
        std::size_t total = 0;
        for (std::size_t c = 0; c < got.size(); ++c) {
            EXPECT_EQ(got[c].count, counts[c]) << columns << " columns, column " << c;
            EXPECT_EQ(got[c].min, lo[c]) << columns << " columns, column " << c;
            EXPECT_EQ(got[c].max, hi[c]) << columns << " columns, column " << c;
            total += got[c].count;
        }
        EXPECT_EQ(total, n);
    }
}

TEST(ColumnRanges, AZoomedViewCountsOnlyItsSamplesAndKeepsTheirOrder) {
    // Samples 0..99 at x = 10 + i; the view [30, 40) in 5 columns holds samples 20..29, two a column.
    std::vector<double> v(200);
    for (std::size_t i = 0; i < 100; ++i) v[2 * i] = static_cast<double>(i);  // stride 2: an interleaved column
    const auto got = columnRanges(v.data(), 2, 100, 10.0, 1.0, 30.0, 40.0, 5);
    ASSERT_EQ(got.size(), 5u);
    for (std::size_t c = 0; c < 5; ++c) {
        EXPECT_EQ(got[c].count, 2u);
        EXPECT_EQ(got[c].first, 20.0 + 2.0 * static_cast<double>(c));
        EXPECT_EQ(got[c].last, 21.0 + 2.0 * static_cast<double>(c));
        EXPECT_EQ(got[c].min, got[c].first);
        EXPECT_EQ(got[c].max, got[c].last);
    }
}

TEST(ColumnRanges, SeveralInterleavedSeriesInOnePassEqualEachAlone) {
    // Rows of 5 values, three series at offsets 4, 0 and 2.
    const std::size_t n = 5000, stride = 5;
    std::vector<double> rows(n * stride);
    for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = std::sin(static_cast<double>(i) * 0.37) * 50.0;
    rows[17 * stride + 2] = std::nan("");
    const std::vector<std::size_t> offsets = {4, 0, 2};
    const auto together = columnRanges(rows.data(), stride, n, offsets, 0.5, 0.01, 3.0, 41.0, 333);
    ASSERT_EQ(together.size(), offsets.size());
    for (std::size_t k = 0; k < offsets.size(); ++k) {
        const auto alone = columnRanges(rows.data() + offsets[k], stride, n, 0.5, 0.01, 3.0, 41.0, 333);
        ASSERT_EQ(together[k].size(), alone.size());
        for (std::size_t c = 0; c < alone.size(); ++c) {
            EXPECT_EQ(together[k][c].count, alone[c].count);
            EXPECT_EQ(together[k][c].min, alone[c].min);
            EXPECT_EQ(together[k][c].max, alone[c].max);
            EXPECT_EQ(together[k][c].first, alone[c].first);
            EXPECT_EQ(together[k][c].last, alone[c].last);
        }
    }
}

TEST(ColumnRanges, NanSamplesAndEmptyViewsAreSkipped) {
    const std::vector<double> v = {1.0, std::nan(""), 3.0, std::nan("")};
    const auto got = columnRanges(v.data(), 1, v.size(), 0.0, 1.0, 0.0, 4.0, 4);
    ASSERT_EQ(got.size(), 4u);
    EXPECT_EQ(got[0].count, 1u);
    EXPECT_EQ(got[1].count, 0u);
    EXPECT_EQ(got[2].count, 1u);
    EXPECT_EQ(got[3].count, 0u);
    EXPECT_TRUE(columnRanges(v.data(), 1, v.size(), 0.0, 1.0, 2.0, 2.0, 4).empty());
    EXPECT_TRUE(columnRanges(v.data(), 1, v.size(), 0.0, 1.0, 0.0, 4.0, 0).empty());
    // A view wholly after the samples: columns, none filled.
    const auto after = columnRanges(v.data(), 1, v.size(), 0.0, 1.0, 10.0, 20.0, 3);
    ASSERT_EQ(after.size(), 3u);
    for (const auto& c : after) EXPECT_EQ(c.count, 0u);
}

}  // namespace
}  // namespace kinema::core
