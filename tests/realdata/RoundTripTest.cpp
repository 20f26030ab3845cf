// read(write(x)) == x exactly (skeleton and every double of the motion) for every real capture.

#include <gtest/gtest.h>

#include "io/Bvh.h"
#include "support/TestData.h"

namespace kinema {
namespace {

TEST(RoundTrip, EveryRealFileWritesAndReadsBackExactly) {
    const auto dir = test::scratchDir("RoundTrip");
    for (const auto& path : test::realBvhFiles()) {
        SCOPED_TRACE(path.filename().string());
        const io::BvhDocument doc = io::readBvhFile(path);
        const auto out = dir / path.filename();
        io::writeBvhFile(out, doc.skeleton, doc.motion);
        const io::BvhDocument again = io::readBvhFile(out);
        EXPECT_EQ(again.skeleton, doc.skeleton);
        EXPECT_EQ(again.motion, doc.motion);  // exact double equality of every value and the frame time
        EXPECT_EQ(again.motion.frameCount(), doc.motion.frameCount());
        EXPECT_EQ(again.declaredFrames, doc.motion.frameCount());  // the writer declares the rows it writes
        EXPECT_TRUE(again.warnings.empty());
        // Names, orders and channel counts are kept joint by joint.
        for (int j = 0; j < doc.skeleton.jointCount(); ++j) {
            EXPECT_EQ(again.skeleton.joint(j).name, doc.skeleton.joint(j).name);
            EXPECT_EQ(again.skeleton.joint(j).channels, doc.skeleton.joint(j).channels);
        }
    }
}

}  // namespace
}  // namespace kinema
