#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "core/Rounding.h"

namespace kinema::core {
namespace {

std::string oneDecimal(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", withoutNegativeZero(v));
    return buf;
}

TEST(Rounding, TinyNegativesPrintAsZeroAndEverythingElseAsIs) {
    EXPECT_EQ(oneDecimal(-0.04), "0.0");
    EXPECT_EQ(oneDecimal(-1e-12), "0.0");
    EXPECT_EQ(oneDecimal(-0.0), "0.0");
    EXPECT_EQ(oneDecimal(0.04), "0.0");
    EXPECT_EQ(oneDecimal(-0.06), "-0.1");
    EXPECT_EQ(oneDecimal(-12.34), "-12.3");
    EXPECT_EQ(oneDecimal(7.25), "7.2");  // binary 7.25 is exact: printf rounds half to even
    EXPECT_DOUBLE_EQ(withoutNegativeZero(-0.004, 2), 0.0);
    EXPECT_DOUBLE_EQ(withoutNegativeZero(-0.006, 2), -0.006);
}

}  // namespace
}  // namespace kinema::core
