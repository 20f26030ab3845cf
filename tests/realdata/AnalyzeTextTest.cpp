// `kinema analyze` tables of every real capture print no "-0.0": a value that rounds to zero is zero.
// Regression: CMU 131_01's knee read "-0.0 ... 120.7" (a minimum of -0.04 degrees).

#include <gtest/gtest.h>

#include <cctype>
#include <string>

#include "support/CliRun.h"
#include "support/TestData.h"

namespace kinema {
namespace {

TEST(AnalyzeText, NoRealCaptureTablePrintsNegativeZero) {
    for (const auto& file : test::realBvhFiles()) {
        SCOPED_TRACE(file.filename().string());
        const test::CliRun run = test::runKinema({"analyze", file.string()});
        ASSERT_EQ(run.code, 0) << run.err;
        for (std::size_t at = run.out.find("-0.0"); at != std::string::npos; at = run.out.find("-0.0", at + 1)) {
            const std::size_t next = at + 4;
            EXPECT_TRUE(next < run.out.size() && std::isdigit(static_cast<unsigned char>(run.out[next])))
                << "negative zero in: " << run.out.substr(run.out.rfind('\n', at) + 1, 80);
        }
    }
}

}  // namespace
}  // namespace kinema
