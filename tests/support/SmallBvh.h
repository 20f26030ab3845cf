#pragma once
// A small BVH file shared by the reader tests: two joints and an End Site, 9 channels, two rows (values
// 1..9 and 10..18). Line numbers: 1 HIERARCHY ... 5 root CHANNELS, 9 LeftKnee CHANNELS, 17 Frames,
// 18 Frame Time, 19-20 rows.

#include <string>

namespace kinema::test {

inline const std::string kSmallBvh =
    "HIERARCHY\n"
    "ROOT Hips\n"
    "{\n"
    "  OFFSET 1 2 3\n"
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "  JOINT LeftKnee\n"
    "  {\n"
    "    OFFSET 0 -10 0\n"
    "    CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "    End Site\n"
    "    {\n"
    "      OFFSET 0 -5 0\n"
    "    }\n"
    "  }\n"
    "}\n"
    "MOTION\n"
    "Frames: 2\n"
    "Frame Time: 0.01\n"
    "1 2 3 4 5 6 7 8 9\n"
    "10 11 12 13 14 15 16 17 18\n";

/// A trunk and arms but no legs (Hips, Spine2, both arms and forearms), two frames: the second bends the
/// left elbow.
inline const std::string kArmsOnlyBvh =
    "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation "
    "Xrotation Yrotation\n"
    " JOINT Spine2\n {\n  OFFSET 0 40 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "  JOINT LeftArm\n  {\n   OFFSET 15 0 0\n   CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "   JOINT LeftForeArm\n   {\n    OFFSET 28 0 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "    End Site\n    {\n     OFFSET 25 0 0\n    }\n   }\n  }\n"
    "  JOINT RightArm\n  {\n   OFFSET -15 0 0\n   CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "   JOINT RightForeArm\n   {\n    OFFSET -28 0 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "    End Site\n    {\n     OFFSET -25 0 0\n    }\n   }\n  }\n }\n}\n"
    "MOTION\nFrames: 2\nFrame Time: 0.1\n"
    "0 90 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n"
    "0 90 0 0 0 0 0 0 0 0 0 0 30 0 0 0 0 0 0 0 0\n";

}  // namespace kinema::test
