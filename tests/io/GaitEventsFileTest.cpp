// Gait events saved beside a capture (io/GaitEventsFile.h): round trip, and errors naming the file and field.
#include <filesystem>

#include <gtest/gtest.h>

#include "core/Error.h"
#include "io/AtomicFile.h"
#include "io/GaitEventsFile.h"
#include "support/TestData.h"

namespace kinema::io {
namespace {

GaitEventsFile sample() {
    GaitEventsFile f;
    f.capture = "walk.bvh";
    f.frameCount = 300;
    f.frameTimeSeconds = 1.0 / 120.0;
    f.events = {{core::Side::Left, core::GaitEventKind::FootStrike, 10.25, 0.9, false},
                {core::Side::Right, core::GaitEventKind::FootOff, 12.0, 1.0, true},
                {core::Side::Left, core::GaitEventKind::FootOff, 80.5, 0.7, false}};
    return f;
}

std::string errorOf(const std::string& text) {
    try {
        parseGaitEventsJson(text, "walk.bvh.events.json");
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

TEST(GaitEventsFile, RoundTripKeepsEveryEventExactly) {
    const GaitEventsFile f = sample();
    const GaitEventsFile back = parseGaitEventsJson(gaitEventsToJson(f), "x.json");
    EXPECT_EQ(back.capture, f.capture);
    EXPECT_EQ(back.frameCount, f.frameCount);
    EXPECT_DOUBLE_EQ(back.frameTimeSeconds, f.frameTimeSeconds);
    ASSERT_EQ(back.events.size(), f.events.size());
    for (std::size_t i = 0; i < f.events.size(); ++i) {
        EXPECT_EQ(back.events[i], f.events[i]) << i;
        EXPECT_DOUBLE_EQ(back.events[i].confidence, f.events[i].confidence);
    }
}

TEST(GaitEventsFile, EventsComeBackSortedByFrame) {
    GaitEventsFile f = sample();
    std::swap(f.events[0], f.events[2]);
    const GaitEventsFile back = parseGaitEventsJson(gaitEventsToJson(f), "x.json");
    for (std::size_t i = 1; i < back.events.size(); ++i) EXPECT_LE(back.events[i - 1].frame, back.events[i].frame);
}

TEST(GaitEventsFile, TheSidecarSitsBesideTheCapture) {
    EXPECT_EQ(gaitEventsPathFor("/data/p1/walk.bvh"), std::filesystem::path("/data/p1/walk.bvh.events.json"));
}

TEST(GaitEventsFile, WrittenAtomicallyAndReadBack) {
    const auto dir = test::scratchDir("gait-events-file");
    const auto path = dir / "walk.bvh.events.json";
    writeGaitEventsFile(path, sample());
    EXPECT_EQ(readGaitEventsFile(path).events.size(), 3u);
    EXPECT_THROW(readGaitEventsFile(dir / "missing.json"), IoError);
}

TEST(GaitEventsFile, BadFilesSayWhereAndWhat) {
    const std::string head = R"({"format": "kinema-gait-events", "version": 1, "frame_count": 100, "frame_time": 0.01, )";
    EXPECT_NE(errorOf(R"({"format": "x", "version": 1})").find("walk.bvh.events.json:1:12: format:"), std::string::npos);
    EXPECT_NE(errorOf(R"({"format": "kinema-gait-events", "version": 9})").find("version"), std::string::npos);
    EXPECT_NE(errorOf(head + R"("events": [{"side": "middle", "kind": "foot_off", "frame": 3}]})")
                  .find("events[0].side: expected \"left\" or \"right\""),
              std::string::npos);
    EXPECT_NE(errorOf(head + R"("events": [{"side": "left", "kind": "heel", "frame": 3}]})").find("events[0].kind"),
              std::string::npos);
    EXPECT_NE(errorOf(head + R"("events": [{"side": "left", "kind": "foot_off", "frame": 300}]})")
                  .find("events[0].frame: frame 300"),
              std::string::npos);
    EXPECT_NE(errorOf(head + R"("events": [{"side": "left", "kind": "foot_off"}]})").find("events[0].frame: missing field"),
              std::string::npos);
    EXPECT_NE(errorOf("{\n\"format\": \"kinema-gait-events\",,\n}").find("walk.bvh.events.json:2:"), std::string::npos);
}

}  // namespace
}  // namespace kinema::io
