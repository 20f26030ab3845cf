// Joint roles from the names of common skeleton flavours.

#include <gtest/gtest.h>

#include "core/JointRoles.h"

using namespace kinema::core;

namespace {

// A chain skeleton: each entry (name, parent name); parents must come first.
Skeleton chain(const std::vector<std::pair<std::string, std::string>>& names) {
    std::vector<Joint> js;
    for (const auto& [name, parent] : names) {
        Joint j;
        j.name = name;
        for (std::size_t i = 0; i < js.size(); ++i)
            if (js[i].name == parent) j.parent = static_cast<int>(i);
        j.offset = {0, -1, 0};
        js.push_back(j);
    }
    return Skeleton(std::move(js));
}

// Root, trunk, and for each side the listed chain (with {S} replaced by the side token).
Skeleton flavour(const std::string& root, const std::vector<std::string>& trunk,
                 const std::vector<std::string>& leg, const std::vector<std::string>& arm,
                 const std::string& left, const std::string& right) {
    std::vector<std::pair<std::string, std::string>> n{{root, ""}};
    std::string parent = root;
    for (const auto& t : trunk) n.push_back({t, parent}), parent = t;
    const std::string chest = parent;
    for (const std::string& side : {left, right}) {
        auto sub = [&side](std::string s) {
            const auto p = s.find("{S}");
            return p == std::string::npos ? s : s.replace(p, 3, side);
        };
        std::string p = root;
        for (const auto& l : leg) n.push_back({sub(l), p}), p = sub(l);
        p = chest;
        for (const auto& a : arm) n.push_back({sub(a), p}), p = sub(a);
    }
    return chain(n);
}

void expectRoles(const Skeleton& s, const std::map<std::string, std::string>& expected) {
    const JointRoleMap m = findJointRoles(s);
    for (const auto& [role, joint] : expected) {
        const auto key = roleKeyFromName(role);
        ASSERT_TRUE(key) << role;
        const int j = m.joint(*key);
        EXPECT_EQ(j >= 0 ? s.joint(j).name : std::string("(none)"), joint) << role;
    }
}

}  // namespace

TEST(JointRoles, CmuCgspeedLeftShoulderIsTheHumerus) {
    expectRoles(flavour("Hips", {"lowerback", "Chest", "Chest2"},
                        {"{S}HipJoint", "{S}Hip", "{S}Knee", "{S}Ankle", "{S}Toe"},
                        {"{S}Collar", "{S}Shoulder", "{S}Elbow", "{S}Wrist"}, "Left", "Right"),
                {{"pelvis", "Hips"},
                 {"thorax", "Chest2"},
                 {"left_hip", "LeftHip"},
                 {"left_knee", "LeftKnee"},
                 {"right_ankle", "RightAnkle"},
                 {"left_toe", "LeftToe"},
                 {"left_clavicle", "LeftCollar"},
                 {"left_shoulder", "LeftShoulder"},
                 {"right_elbow", "RightElbow"},
                 {"right_wrist", "RightWrist"}});
}

TEST(JointRoles, MotionBuilderAndAxisNeuronLeftShoulderIsTheClavicle) {
    expectRoles(flavour("Hips", {"Spine", "Spine1", "Spine2", "Spine3"},
                        {"{S}UpLeg", "{S}Leg", "{S}Foot", "{S}ToeBase"},
                        {"{S}Shoulder", "{S}Arm", "{S}ForeArm", "{S}Hand"}, "Left", "Right"),
                {{"pelvis", "Hips"},
                 {"thorax", "Spine3"},
                 {"left_hip", "LeftUpLeg"},
                 {"left_knee", "LeftLeg"},
                 {"left_ankle", "LeftFoot"},
                 {"left_clavicle", "LeftShoulder"},
                 {"left_shoulder", "LeftArm"},
                 {"left_elbow", "LeftForeArm"},
                 {"right_wrist", "RightHand"}});
}

TEST(JointRoles, MixamoPrefixXsensBandaiBipedOptitrackUnreal) {
    expectRoles(
        flavour("mixamorig:Hips", {"mixamorig:Spine", "mixamorig:Spine1", "mixamorig:Spine2"},
                {"mixamorig:{S}UpLeg", "mixamorig:{S}Leg", "mixamorig:{S}Foot"},
                {"mixamorig:{S}Shoulder", "mixamorig:{S}Arm", "mixamorig:{S}ForeArm", "mixamorig:{S}Hand"},
                "Left", "Right"),
        {{"pelvis", "mixamorig:Hips"},
         {"right_knee", "mixamorig:RightLeg"},
         {"left_shoulder", "mixamorig:LeftArm"}});
    expectRoles(
        flavour("Pelvis", {"L5", "L3", "T12", "T8"}, {"{S}UpperLeg", "{S}LowerLeg", "{S}Foot", "{S}Toe"},
                {"{S}Shoulder", "{S}UpperArm", "{S}ForeArm", "{S}Hand"}, "Left", "Right"),
        {{"pelvis", "Pelvis"},
         {"thorax", "T8"},
         {"left_hip", "LeftUpperLeg"},
         {"right_shoulder", "RightUpperArm"}});
    expectRoles(flavour("Hips", {"Spine", "Chest"}, {"UpperLeg_{S}", "LowerLeg_{S}", "Foot_{S}", "Toe_{S}"},
                        {"Shoulder_{S}", "UpperArm_{S}", "LowerArm_{S}", "Hand_{S}"}, "L", "R"),
                {{"left_hip", "UpperLeg_L"},
                 {"right_knee", "LowerLeg_R"},
                 {"left_clavicle", "Shoulder_L"},
                 {"left_shoulder", "UpperArm_L"},
                 {"right_elbow", "LowerArm_R"},
                 {"thorax", "Chest"}});
    expectRoles(
        flavour("Bip01 Pelvis", {"Bip01 Spine", "Bip01 Spine1"},
                {"Bip01 {S} Thigh", "Bip01 {S} Calf", "Bip01 {S} Foot"},
                {"Bip01 {S} Clavicle", "Bip01 {S} UpperArm", "Bip01 {S} Forearm", "Bip01 {S} Hand"}, "L",
                "R"),
        {{"pelvis", "Bip01 Pelvis"}, {"left_hip", "Bip01 L Thigh"}, {"right_shoulder", "Bip01 R UpperArm"}});
    expectRoles(flavour("Hips", {"Ab", "Chest"}, {"{S}Thigh", "{S}Shin", "{S}Foot", "{S}Toe"},
                        {"{S}Shoulder", "{S}UArm", "{S}FArm", "{S}Hand"}, "L", "R"),
                {{"left_hip", "LThigh"},
                 {"left_knee", "LShin"},
                 {"right_shoulder", "RUArm"},
                 {"right_elbow", "RFArm"}});
    expectRoles(flavour("pelvis", {"spine_01", "spine_02", "spine_03"},
                        {"thigh_{S}", "calf_{S}", "foot_{S}", "ball_{S}"},
                        {"clavicle_{S}", "upperarm_{S}", "lowerarm_{S}", "hand_{S}"}, "l", "r"),
                {{"thorax", "spine_03"},
                 {"left_hip", "thigh_l"},
                 {"right_toe", "ball_r"},
                 {"left_shoulder", "upperarm_l"}});
}

TEST(JointRoles, MissingRolesAreNamed) {
    const Skeleton s =
        chain({{"Hips", ""}, {"Spine", "Hips"}, {"LeftArm", "Spine"}, {"LeftForeArm", "LeftArm"}});
    const JointRoleMap m = findJointRoles(s);
    const std::string text = describeMissingRoles(m.missing());
    EXPECT_NE(text.find("left_hip"), std::string::npos) << text;
    EXPECT_NE(text.find("right_shoulder"), std::string::npos) << text;
    EXPECT_EQ(text.find("left_shoulder"), std::string::npos) << text;
    EXPECT_TRUE(describeMissingRoles({}).empty());
}

TEST(JointRoles, AKneeNotBelowItsHipIsRejected) {
    // "LeftLeg" hangs off the spine, not below LeftUpLeg: not a knee.
    const Skeleton s = chain({{"Hips", ""}, {"LeftUpLeg", "Hips"}, {"Spine", "Hips"}, {"LeftLeg", "Spine"}});
    EXPECT_LT(findJointRoles(s).joint(Role::Knee, Side::Left), 0);
}
