// World joint positions agree with Blender 3.4.1's own BVH importer (../shared/data/reference) for
// every joint of every real capture, at frames 0, middle and last, within 1e-5 x the skeleton's extent.
// Blender drops End Sites and writes spaces in names as underscores.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "core/ForwardKinematics.h"
#include "core/SkeletonMetrics.h"
#include "io/Bvh.h"
#include "support/TestData.h"

namespace kinema {
namespace {

std::string blenderName(std::string name) {
    std::replace(name.begin(), name.end(), ' ', '_');
    return name;
}

TEST(BlenderReference, WorldPositionsOfEveryJointAgree) {
    const auto files = test::realBvhFiles();
    ASSERT_FALSE(files.empty());
    for (const auto& path : files) {
        SCOPED_TRACE(path.filename().string());
        const auto referencePath =
            test::sharedDataDir() / "reference" / (path.stem().string() + ".blender.json");
        std::ifstream in(referencePath);
        ASSERT_TRUE(in) << referencePath;
        const nlohmann::json reference = nlohmann::json::parse(in);
        const io::BvhDocument doc = io::readBvhFile(path);
        const core::Skeleton& s = doc.skeleton;
        const double tolerance = 1e-5 * core::restPoseBounds(s).extent();
        ASSERT_GT(tolerance, 0.0);
        std::map<std::string, int> byName;
        for (int i = 0; i < s.jointCount(); ++i)
            if (!s.joint(i).isEndSite) byName[blenderName(s.joint(i).name)] = i;

        const auto& frames = reference.at("frames");
        ASSERT_EQ(frames.size(), 3u);
        const std::size_t last = doc.motion.frameCount() - 1;
        // Blender imports the declared number of frames (Boxing_Toes declares one fewer than it has).
        const std::size_t blenderFrames = std::min(doc.declaredFrames, doc.motion.frameCount());
        for (const std::size_t expectedRow : {std::size_t{0}, blenderFrames / 2, blenderFrames - 1})
            EXPECT_TRUE(frames.contains(std::to_string(expectedRow))) << "row " << expectedRow;

        std::vector<glm::dvec3> positions(static_cast<std::size_t>(s.jointCount()));
        std::vector<glm::dquat> rotations(positions.size());
        for (const auto& [row, joints] : frames.items()) {
            const std::size_t f = std::stoul(row);
            ASSERT_LT(f, doc.motion.frameCount());
            core::computeWorldPose(s, doc.motion.frame(f), positions.data(), rotations.data());
            EXPECT_EQ(joints.size(), byName.size()) << "row " << row;  // every real joint, no End Sites
            double worst = 0.0;
            for (const auto& [name, xyz] : joints.items()) {
                const auto it = byName.find(name);
                ASSERT_NE(it, byName.end()) << name;
                const glm::dvec3 expected(xyz.at(0).get<double>(), xyz.at(1).get<double>(),
                                          xyz.at(2).get<double>());
                const double error = glm::length(positions[static_cast<std::size_t>(it->second)] - expected);
                worst = std::max(worst, error);
                EXPECT_LE(error, tolerance) << name << " at row " << row;
            }
            char ratio[32];
            std::snprintf(ratio, sizeof ratio, "%.3g", worst / (tolerance / 1e-5));
            RecordProperty(path.stem().string() + "_row" + row + "_worst_over_extent", ratio);
        }
        // The PoseCache gives the same numbers as computeWorldPose.
        const core::PoseCache cache(s, doc.motion);
        core::computeWorldPose(s, doc.motion.frame(last), positions.data(), rotations.data());
        for (int j = 0; j < s.jointCount(); ++j)
            EXPECT_EQ(cache.position(last, j), positions[static_cast<std::size_t>(j)]);
    }
}

}  // namespace
}  // namespace kinema
