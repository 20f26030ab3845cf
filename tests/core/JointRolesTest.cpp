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

namespace {

// Both sides of a tree given for the left side with {s} (side letter or word) where the side goes; parents
// must come first. `sides` maps {s} to the left and right spellings, e.g. {"l", "r"} or {"Left", "Right"}.
Skeleton sided(const std::vector<std::pair<std::string, std::string>>& trunk,
               const std::vector<std::pair<std::string, std::string>>& limbs,
               const std::pair<std::string, std::string>& sides) {
    std::vector<std::pair<std::string, std::string>> n = trunk;
    for (const std::string& side : {sides.first, sides.second})
        for (auto [name, parent] : limbs) {
            for (std::string* s : {&name, &parent})
                if (const auto p = s->find("{s}"); p != std::string::npos) s->replace(p, 3, side);
            n.push_back({name, parent});
        }
    return chain(n);
}

}  // namespace

TEST(JointRoles, BiovisionAndCmuBvhNames) {
    // Biovision: LeftHip / LeftCollar, and LeftShoulder is the humerus (no upper-arm joint).
    expectRoles(sided({{"Hips", ""}, {"Chest", "Hips"}, {"Neck", "Chest"}, {"Head", "Neck"}},
                      {{"{s}Hip", "Hips"},
                       {"{s}Knee", "{s}Hip"},
                       {"{s}Ankle", "{s}Knee"},
                       {"{s}Collar", "Chest"},
                       {"{s}Shoulder", "{s}Collar"},
                       {"{s}Elbow", "{s}Shoulder"},
                       {"{s}Wrist", "{s}Elbow"}},
                      {"Left", "Right"}),
                {{"pelvis", "Hips"},
                 {"thorax", "Chest"},
                 {"head", "Head"},
                 {"left_hip", "LeftHip"},
                 {"right_knee", "RightKnee"},
                 {"left_ankle", "LeftAnkle"},
                 {"left_toe", "(none)"},
                 {"left_clavicle", "LeftCollar"},
                 {"left_shoulder", "LeftShoulder"},
                 {"right_elbow", "RightElbow"},
                 {"right_wrist", "RightWrist"}});
    // CMU BVH with MotionBuilder leg names and Biovision arm names; "LHipJoint" is not the hip.
    expectRoles(sided({{"Hips", ""}, {"LowerBack", "Hips"}, {"Spine", "LowerBack"}, {"Spine1", "Spine"}},
                      {{"{s}HipJoint", "Hips"},
                       {"{s}UpLeg", "{s}HipJoint"},
                       {"{s}Leg", "{s}UpLeg"},
                       {"{s}Foot", "{s}Leg"},
                       {"{s}ToeBase", "{s}Foot"},
                       {"{s}Collar", "Spine1"},
                       {"{s}Shoulder", "{s}Collar"},
                       {"{s}Elbow", "{s}Shoulder"},
                       {"{s}Wrist", "{s}Elbow"}},
                      {"Left", "Right"}),
                {{"thorax", "Spine1"},
                 {"left_hip", "LeftUpLeg"},
                 {"left_knee", "LeftLeg"},
                 {"left_toe", "LeftToeBase"},
                 {"left_shoulder", "LeftShoulder"}});
}

TEST(JointRoles, CmuAsfNamesWithGluedLowerCaseSides) {
    expectRoles(sided({{"root", ""},
                       {"lowerback", "root"},
                       {"upperback", "lowerback"},
                       {"thorax", "upperback"},
                       {"lowerneck", "thorax"},
                       {"upperneck", "lowerneck"},
                       {"head", "upperneck"}},
                      {{"{s}hipjoint", "root"},
                       {"{s}femur", "{s}hipjoint"},
                       {"{s}tibia", "{s}femur"},
                       {"{s}foot", "{s}tibia"},
                       {"{s}toes", "{s}foot"},
                       {"{s}clavicle", "thorax"},
                       {"{s}humerus", "{s}clavicle"},
                       {"{s}radius", "{s}humerus"},
                       {"{s}wrist", "{s}radius"},
                       {"{s}hand", "{s}wrist"},
                       {"{s}thumb", "{s}hand"}},
                      {"l", "r"}),
                {{"pelvis", "root"},
                 {"thorax", "thorax"},
                 {"head", "head"},
                 {"left_hip", "lfemur"},
                 {"right_knee", "rtibia"},
                 {"left_ankle", "lfoot"},
                 {"right_toe", "rtoes"},
                 {"left_clavicle", "lclavicle"},
                 {"right_shoulder", "rhumerus"},
                 {"left_elbow", "lradius"},
                 {"right_wrist", "rwrist"}});
}

TEST(JointRoles, HumanIkAndMixamoTwistJointsAreNotChosen) {
    // Roll joints beside the chain (Maya HumanIK) and inside it (MotionBuilder), with a character prefix.
    for (const std::string prefix : {"", "Character1_", "mixamorig:"})
        expectRoles(sided({{prefix + "Hips", ""},
                           {prefix + "Spine", prefix + "Hips"},
                           {prefix + "Spine1", prefix + "Spine"},
                           {prefix + "Spine2", prefix + "Spine1"},
                           {prefix + "Neck", prefix + "Spine2"},
                           {prefix + "Head", prefix + "Neck"}},
                          {{prefix + "{s}UpLeg", prefix + "Hips"},
                           {prefix + "{s}UpLegRoll", prefix + "{s}UpLeg"},
                           {prefix + "{s}Leg", prefix + "{s}UpLeg"},
                           {prefix + "{s}LegRoll", prefix + "{s}Leg"},
                           {prefix + "{s}Foot", prefix + "{s}Leg"},
                           {prefix + "{s}ToeBase", prefix + "{s}Foot"},
                           {prefix + "{s}Shoulder", prefix + "Spine2"},
                           {prefix + "{s}Arm", prefix + "{s}Shoulder"},
                           {prefix + "{s}ArmRoll", prefix + "{s}Arm"},
                           {prefix + "{s}ForeArm", prefix + "{s}ArmRoll"},
                           {prefix + "{s}ForeArmRoll", prefix + "{s}ForeArm"},
                           {prefix + "{s}Hand", prefix + "{s}ForeArmRoll"}},
                          {"Left", "Right"}),
                    {{"pelvis", prefix + "Hips"},
                     {"thorax", prefix + "Spine2"},
                     {"head", prefix + "Head"},
                     {"left_hip", prefix + "LeftUpLeg"},
                     {"right_knee", prefix + "RightLeg"},
                     {"left_ankle", prefix + "LeftFoot"},
                     {"left_toe", prefix + "LeftToeBase"},
                     {"left_clavicle", prefix + "LeftShoulder"},
                     {"right_shoulder", prefix + "RightArm"},
                     {"left_elbow", prefix + "LeftForeArm"},
                     {"right_wrist", prefix + "RightHand"}});
}

TEST(JointRoles, XsensAxisNeuronRokokoAndUnityNames) {
    expectRoles(sided({{"Pelvis", ""},
                       {"L5", "Pelvis"},
                       {"L3", "L5"},
                       {"T12", "L3"},
                       {"T8", "T12"},
                       {"Neck", "T8"},
                       {"Head", "Neck"}},
                      {{"{s}UpperLeg", "Pelvis"},
                       {"{s}LowerLeg", "{s}UpperLeg"},
                       {"{s}Foot", "{s}LowerLeg"},
                       {"{s}Toe", "{s}Foot"},
                       {"{s}Shoulder", "T8"},
                       {"{s}UpperArm", "{s}Shoulder"},
                       {"{s}ForeArm", "{s}UpperArm"},
                       {"{s}Hand", "{s}ForeArm"}},
                      {"Right", "Left"}),
                {{"pelvis", "Pelvis"},
                 {"thorax", "T8"},
                 {"head", "Head"},
                 {"right_hip", "RightUpperLeg"},
                 {"right_knee", "RightLowerLeg"},
                 {"right_toe", "RightToe"},
                 {"right_clavicle", "RightShoulder"},
                 {"right_shoulder", "RightUpperArm"},
                 {"right_wrist", "RightHand"}});
    expectRoles(sided({{"Hips", ""},
                       {"Spine", "Hips"},
                       {"Spine1", "Spine"},
                       {"Spine2", "Spine1"},
                       {"Spine3", "Spine2"},
                       {"Neck", "Spine3"},
                       {"Head", "Neck"}},
                      {{"{s}UpLeg", "Hips"},
                       {"{s}Leg", "{s}UpLeg"},
                       {"{s}Foot", "{s}Leg"},
                       {"{s}Shoulder", "Spine3"},
                       {"{s}Arm", "{s}Shoulder"},
                       {"{s}ForeArm", "{s}Arm"},
                       {"{s}Hand", "{s}ForeArm"}},
                      {"Right", "Left"}),
                {{"thorax", "Spine3"}, {"right_hip", "RightUpLeg"}, {"right_clavicle", "RightShoulder"}});
    // Rokoko: the spine joint the shoulders hang from is the thorax, whatever its number.
    expectRoles(sided({{"Hips", ""},
                       {"Spine1", "Hips"},
                       {"Spine2", "Spine1"},
                       {"Spine3", "Spine2"},
                       {"Spine4", "Spine3"},
                       {"Neck", "Spine4"},
                       {"Head", "Neck"}},
                      {{"{s}Thigh", "Hips"},
                       {"{s}Shin", "{s}Thigh"},
                       {"{s}Foot", "{s}Shin"},
                       {"{s}Toe", "{s}Foot"},
                       {"{s}Shoulder", "Spine4"},
                       {"{s}Arm", "{s}Shoulder"},
                       {"{s}ForeArm", "{s}Arm"},
                       {"{s}Hand", "{s}ForeArm"}},
                      {"Left", "Right"}),
                {{"thorax", "Spine4"},
                 {"left_hip", "LeftThigh"},
                 {"left_knee", "LeftShin"},
                 {"left_toe", "LeftToe"},
                 {"left_clavicle", "LeftShoulder"},
                 {"left_shoulder", "LeftArm"}});
    expectRoles(sided({{"Hips", ""},
                       {"Spine", "Hips"},
                       {"Chest", "Spine"},
                       {"UpperChest", "Chest"},
                       {"Neck", "UpperChest"},
                       {"Head", "Neck"}},
                      {{"{s}UpperLeg", "Hips"},
                       {"{s}LowerLeg", "{s}UpperLeg"},
                       {"{s}Foot", "{s}LowerLeg"},
                       {"{s}Toes", "{s}Foot"},
                       {"{s}Shoulder", "UpperChest"},
                       {"{s}UpperArm", "{s}Shoulder"},
                       {"{s}LowerArm", "{s}UpperArm"},
                       {"{s}Hand", "{s}LowerArm"}},
                      {"Left", "Right"}),
                {{"thorax", "UpperChest"},
                 {"left_hip", "LeftUpperLeg"},
                 {"left_knee", "LeftLowerLeg"},
                 {"left_toe", "LeftToes"},
                 {"left_clavicle", "LeftShoulder"},
                 {"left_shoulder", "LeftUpperArm"},
                 {"left_elbow", "LeftLowerArm"}});
}

TEST(JointRoles, UnrealRootIsNotThePelvisAndTwistBonesAreNotChosen) {
    expectRoles(sided({{"root", ""},
                       {"pelvis", "root"},
                       {"spine_01", "pelvis"},
                       {"spine_02", "spine_01"},
                       {"spine_03", "spine_02"},
                       {"neck_01", "spine_03"},
                       {"head", "neck_01"},
                       {"ik_foot_root", "root"}},
                      {{"thigh_{s}", "pelvis"},
                       {"thigh_twist_01_{s}", "thigh_{s}"},
                       {"calf_{s}", "thigh_{s}"},
                       {"calf_twist_01_{s}", "calf_{s}"},
                       {"foot_{s}", "calf_{s}"},
                       {"ball_{s}", "foot_{s}"},
                       {"clavicle_{s}", "spine_03"},
                       {"upperarm_{s}", "clavicle_{s}"},
                       {"upperarm_twist_01_{s}", "upperarm_{s}"},
                       {"lowerarm_{s}", "upperarm_{s}"},
                       {"lowerarm_twist_01_{s}", "lowerarm_{s}"},
                       {"hand_{s}", "lowerarm_{s}"},
                       {"ik_foot_{s}", "ik_foot_root"}},
                      {"l", "r"}),
                {{"pelvis", "pelvis"},
                 {"thorax", "spine_03"},
                 {"head", "head"},
                 {"left_hip", "thigh_l"},
                 {"left_knee", "calf_l"},
                 {"right_ankle", "foot_r"},
                 {"left_toe", "ball_l"},
                 {"left_clavicle", "clavicle_l"},
                 {"right_shoulder", "upperarm_r"},
                 {"left_elbow", "lowerarm_l"},
                 {"right_wrist", "hand_r"}});
}

TEST(JointRoles, DazAndPoserBendJointsAreTheRoles) {
    // Poser: the buttock is not the hip; the unsided "hip" is the pelvis.
    expectRoles(
        sided({{"hip", ""}, {"abdomen", "hip"}, {"chest", "abdomen"}, {"neck", "chest"}, {"head", "neck"}},
              {{"{s}Buttock", "hip"},
               {"{s}Thigh", "{s}Buttock"},
               {"{s}Shin", "{s}Thigh"},
               {"{s}Foot", "{s}Shin"},
               {"{s}Toe", "{s}Foot"},
               {"{s}Collar", "chest"},
               {"{s}Shldr", "{s}Collar"},
               {"{s}ForeArm", "{s}Shldr"},
               {"{s}Hand", "{s}ForeArm"}},
              {"l", "r"}),
        {{"pelvis", "hip"},
         {"thorax", "chest"},
         {"left_hip", "lThigh"},
         {"right_knee", "rShin"},
         {"left_toe", "lToe"},
         {"left_clavicle", "lCollar"},
         {"right_shoulder", "rShldr"},
         {"left_elbow", "lForeArm"},
         {"right_wrist", "rHand"}});
    // Genesis: "pelvis" under "hip" holds the thighs; the Bend joint is the role, not the Twist one.
    expectRoles(sided({{"hip", ""},
                       {"pelvis", "hip"},
                       {"abdomenLower", "hip"},
                       {"abdomenUpper", "abdomenLower"},
                       {"chestLower", "abdomenUpper"},
                       {"chestUpper", "chestLower"},
                       {"neckLower", "chestUpper"},
                       {"head", "neckLower"}},
                      {{"{s}ThighBend", "pelvis"},
                       {"{s}ThighTwist", "{s}ThighBend"},
                       {"{s}Shin", "{s}ThighTwist"},
                       {"{s}Foot", "{s}Shin"},
                       {"{s}Toe", "{s}Foot"},
                       {"{s}Collar", "chestUpper"},
                       {"{s}ShldrBend", "{s}Collar"},
                       {"{s}ShldrTwist", "{s}ShldrBend"},
                       {"{s}ForearmBend", "{s}ShldrTwist"},
                       {"{s}ForearmTwist", "{s}ForearmBend"},
                       {"{s}Hand", "{s}ForearmTwist"}},
                      {"l", "r"}),
                {{"pelvis", "pelvis"},
                 {"thorax", "chestUpper"},
                 {"head", "head"},
                 {"left_hip", "lThighBend"},
                 {"left_knee", "lShin"},
                 {"left_ankle", "lFoot"},
                 {"left_clavicle", "lCollar"},
                 {"left_shoulder", "lShldrBend"},
                 {"right_elbow", "rForearmBend"},
                 {"right_wrist", "rHand"}});
}

TEST(JointRoles, MakeHumanLowerCaseSidesBeforeTheWord) {
    expectRoles(
        sided({{"hip", ""}, {"abdomen", "hip"}, {"chest", "abdomen"}, {"neck", "chest"}, {"head", "neck"}},
              {{"{s}collar", "chest"},
               {"{s}shoulder", "{s}collar"},
               {"{s}elbow", "{s}shoulder"},
               {"{s}hand", "{s}elbow"},
               {"{s}buttock", "hip"},
               {"{s}hip", "{s}buttock"},
               {"{s}knee", "{s}hip"},
               {"{s}foot", "{s}knee"},
               {"toe1-1.{s}", "{s}foot"},
               {"toe1-2.{s}", "toe1-1.{s}"}},
              {"r", "l"}),
        {{"pelvis", "hip"},
         {"thorax", "chest"},
         {"right_hip", "rhip"},
         {"left_hip", "lhip"},
         {"right_knee", "rknee"},
         {"left_ankle", "lfoot"},
         {"right_toe", "toe1-1.r"},
         {"left_clavicle", "lcollar"},
         {"right_shoulder", "rshoulder"},
         {"left_elbow", "lelbow"},
         {"right_wrist", "rhand"}});
}

TEST(JointRoles, MakeHumanDefaultRigNumbersItsBoneParts) {
    expectRoles(sided({{"root", ""},
                       {"spine05", "root"},
                       {"spine04", "spine05"},
                       {"spine03", "spine04"},
                       {"spine02", "spine03"},
                       {"spine01", "spine02"},
                       {"neck01", "spine01"},
                       {"head", "neck01"}},
                      {{"pelvis.{s}", "root"},
                       {"upperleg01.{s}", "pelvis.{s}"},
                       {"upperleg02.{s}", "upperleg01.{s}"},
                       {"lowerleg01.{s}", "upperleg02.{s}"},
                       {"lowerleg02.{s}", "lowerleg01.{s}"},
                       {"foot.{s}", "lowerleg02.{s}"},
                       {"toe1-1.{s}", "foot.{s}"},
                       {"clavicle.{s}", "spine01"},
                       {"shoulder01.{s}", "clavicle.{s}"},
                       {"upperarm01.{s}", "shoulder01.{s}"},
                       {"upperarm02.{s}", "upperarm01.{s}"},
                       {"lowerarm01.{s}", "upperarm02.{s}"},
                       {"lowerarm02.{s}", "lowerarm01.{s}"},
                       {"wrist.{s}", "lowerarm02.{s}"}},
                      {"L", "R"}),
                {{"pelvis", "root"},
                 {"thorax", "spine01"},
                 {"left_hip", "upperleg01.L"},
                 {"right_knee", "lowerleg01.R"},
                 {"left_ankle", "foot.L"},
                 {"right_toe", "toe1-1.R"},
                 {"left_clavicle", "clavicle.L"},
                 {"right_shoulder", "upperarm01.R"},
                 {"left_elbow", "lowerarm01.L"},
                 {"right_wrist", "wrist.R"}});
}

TEST(JointRoles, MayaSuffixesAndBipedNames) {
    expectRoles(
        sided({{"Hips", ""}, {"Spine", "Hips"}, {"Chest", "Spine"}, {"Neck", "Chest"}, {"Head", "Neck"}},
              {{"UpperLeg_{s}", "Hips"},
               {"LowerLeg_{s}", "UpperLeg_{s}"},
               {"Foot_{s}", "LowerLeg_{s}"},
               {"Toes_{s}", "Foot_{s}"},
               {"Shoulder_{s}", "Chest"},
               {"UpperArm_{s}", "Shoulder_{s}"},
               {"LowerArm_{s}", "UpperArm_{s}"},
               {"Hand_{s}", "LowerArm_{s}"}},
              {"L", "R"}),
        {{"pelvis", "Hips"},
         {"thorax", "Chest"},
         {"left_hip", "UpperLeg_L"},
         {"right_knee", "LowerLeg_R"},
         {"left_ankle", "Foot_L"},
         {"right_toe", "Toes_R"},
         {"left_clavicle", "Shoulder_L"},
         {"left_shoulder", "UpperArm_L"},
         {"right_elbow", "LowerArm_R"},
         {"right_wrist", "Hand_R"}});
    // 3ds Max Biped: the thighs hang off the spine, the clavicles off the neck; "Bip01" itself is no pelvis.
    expectRoles(sided({{"Bip01", ""},
                       {"Bip01 Pelvis", "Bip01"},
                       {"Bip01 Spine", "Bip01 Pelvis"},
                       {"Bip01 Spine1", "Bip01 Spine"},
                       {"Bip01 Spine2", "Bip01 Spine1"},
                       {"Bip01 Neck", "Bip01 Spine2"},
                       {"Bip01 Head", "Bip01 Neck"}},
                      {{"Bip01 {s} Thigh", "Bip01 Spine"},
                       {"Bip01 {s} Calf", "Bip01 {s} Thigh"},
                       {"Bip01 {s} Foot", "Bip01 {s} Calf"},
                       {"Bip01 {s} Toe0", "Bip01 {s} Foot"},
                       {"Bip01 {s} Clavicle", "Bip01 Neck"},
                       {"Bip01 {s} UpperArm", "Bip01 {s} Clavicle"},
                       {"Bip01 {s}UpArmTwist", "Bip01 {s} UpperArm"},
                       {"Bip01 {s} Forearm", "Bip01 {s} UpperArm"},
                       {"Bip01 {s} Hand", "Bip01 {s} Forearm"}},
                      {"L", "R"}),
                {{"pelvis", "Bip01 Pelvis"},
                 {"thorax", "Bip01 Spine2"},
                 {"head", "Bip01 Head"},
                 {"left_hip", "Bip01 L Thigh"},
                 {"right_knee", "Bip01 R Calf"},
                 {"left_toe", "Bip01 L Toe0"},
                 {"left_clavicle", "Bip01 L Clavicle"},
                 {"right_shoulder", "Bip01 R UpperArm"},
                 {"left_elbow", "Bip01 L Forearm"},
                 {"right_wrist", "Bip01 R Hand"}});
}

TEST(JointRoles, NamesInOtherScriptsAreUnknownAndUntouched) {
    const std::vector<std::pair<std::string, std::string>> names = {{"骨盆", ""},          {"左大腿", "骨盆"},
                                                                    {"左小腿", "左大腿"},  {"左脚", "左小腿"},
                                                                    {"LeftHip左", "骨盆"}, {"左hip", "骨盆"}};
    const Skeleton s = chain(names);
    const JointRoleMap m = findJointRoles(s);
    for (const RoleKey& k : allRoleKeys())
        if (isSided(k.role)) {
            EXPECT_LT(m.joint(k), 0) << roleKeyName(k);
        }
    EXPECT_EQ(m.joint(Role::Pelvis), 0);  // the first root, as for any unknown names
    for (std::size_t i = 0; i < names.size(); ++i)
        EXPECT_EQ(s.joint(static_cast<int>(i)).name, names[i].first);
}
