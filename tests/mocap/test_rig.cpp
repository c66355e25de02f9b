// The rig: joint roles found by name for each naming convention, given in the data description,
// refused when missing; the body parts, leg chains and channels that follow from it.
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <map>

#include "features/pose_features.h"
#include "gait/gait_config.h"
#include "gait/gait_model.h"
#include "gait/gait_training.h"
#include "mocap/asf_reader.h"
#include "mocap/bvh_io.h"
#include "mocap/forward_kinematics.h"
#include "support/rig_roles.h"
#include "synthesis/leg_ik.h"
#include "test_support.h"

using namespace tdbn;
using tdbn::test::roles_of;

namespace {

// A humanoid in BVH form (metres, three rotations per joint, the pelvis also translating), its
// joints named through `name` from generic keys; `extra_thigh_joint` puts a twist joint between
// the hips and the knees.
SkeletonDesc humanoid(const std::map<std::string, std::string>& name,
                      bool extra_thigh_joint = false) {
    SkeletonDesc d;
    d.name = "humanoid";
    d.convention = EulerConvention::kFirstOutermost;
    const std::vector<Channel> rot = {Channel::kRz, Channel::kRx, Channel::kRy};
    const auto add = [&](const std::string& key, const std::string& parent, Vec3 offset) {
        JointDesc j;
        j.name = name.count(key) ? name.at(key) : key;
        j.parent = -1;
        for (std::size_t k = 0; k < d.joints.size(); ++k)
            if (d.joints[k].name == (name.count(parent) ? name.at(parent) : parent))
                j.parent = static_cast<int>(k);
        j.offset = offset;
        j.channels = rot;
        if (d.joints.empty())
            j.channels.insert(j.channels.begin(), {Channel::kTx, Channel::kTy, Channel::kTz});
        d.joints.push_back(j);
    };
    add("pelvis", "", Vec3(0, 1, 0));
    add("spine", "pelvis", Vec3(0, 0.1, 0));
    add("chest", "spine", Vec3(0, 0.2, 0));
    add("neck", "chest", Vec3(0, 0.2, 0));
    add("head", "neck", Vec3(0, 0.1, 0));
    for (const auto& [side, x] :
         {std::pair{std::string("L"), 1.0}, std::pair{std::string("R"), -1.0}}) {
        add("clavicle" + side, "chest", Vec3(0.05 * x, 0.15, 0));
        add("shoulder" + side, "clavicle" + side, Vec3(0.12 * x, 0, 0));
        add("elbow" + side, "shoulder" + side, Vec3(0.28 * x, 0, 0));
        add("wrist" + side, "elbow" + side, Vec3(0.25 * x, 0, 0));
        add("hip" + side, "pelvis", Vec3(0.1 * x, -0.05, 0));
        std::string above_knee = "hip" + side;
        if (extra_thigh_joint) {
            add("twist" + side, "hip" + side, Vec3(0, -0.2, 0));
            above_knee = "twist" + side;
        }
        add("knee" + side, above_knee, Vec3(0, extra_thigh_joint ? -0.22 : -0.42, 0));
        add("ankle" + side, "knee" + side, Vec3(0, -0.42, 0));
        add("toe" + side, "ankle" + side, Vec3(0, -0.05, 0.12));
    }
    return d;
}

const std::map<std::string, std::string> kMotionBuilder = {{"pelvis", "Hips"},
                                                           {"spine", "Spine"},
                                                           {"chest", "Spine1"},
                                                           {"neck", "Neck"},
                                                           {"head", "Head"},
                                                           {"clavicleL", "LeftShoulder"},
                                                           {"shoulderL", "LeftArm"},
                                                           {"elbowL", "LeftForeArm"},
                                                           {"wristL", "LeftHand"},
                                                           {"hipL", "LeftUpLeg"},
                                                           {"kneeL", "LeftLeg"},
                                                           {"ankleL", "LeftFoot"},
                                                           {"toeL", "LeftToeBase"},
                                                           {"clavicleR", "RightShoulder"},
                                                           {"shoulderR", "RightArm"},
                                                           {"elbowR", "RightForeArm"},
                                                           {"wristR", "RightHand"},
                                                           {"hipR", "RightUpLeg"},
                                                           {"kneeR", "RightLeg"},
                                                           {"ankleR", "RightFoot"},
                                                           {"toeR", "RightToeBase"},
                                                           {"twistL", "LeftUpLegRoll"},
                                                           {"twistR", "RightUpLegRoll"}};

const std::map<std::string, std::string> kBandai = {{"pelvis", "Hips"},
                                                    {"spine", "Spine"},
                                                    {"chest", "Chest"},
                                                    {"neck", "Neck"},
                                                    {"head", "Head"},
                                                    {"clavicleL", "Shoulder_L"},
                                                    {"shoulderL", "UpperArm_L"},
                                                    {"elbowL", "LowerArm_L"},
                                                    {"wristL", "Hand_L"},
                                                    {"hipL", "UpperLeg_L"},
                                                    {"kneeL", "LowerLeg_L"},
                                                    {"ankleL", "Foot_L"},
                                                    {"toeL", "Toes_L"},
                                                    {"clavicleR", "Shoulder_R"},
                                                    {"shoulderR", "UpperArm_R"},
                                                    {"elbowR", "LowerArm_R"},
                                                    {"wristR", "Hand_R"},
                                                    {"hipR", "UpperLeg_R"},
                                                    {"kneeR", "LowerLeg_R"},
                                                    {"ankleR", "Foot_R"},
                                                    {"toeR", "Toes_R"}};

const std::map<std::string, std::string> kUnderscore = {{"pelvis", "pelvis"},
                                                        {"spine", "spine"},
                                                        {"chest", "chest"},
                                                        {"neck", "neck"},
                                                        {"head", "head"},
                                                        {"clavicleL", "l_collar"},
                                                        {"shoulderL", "l_shoulder"},
                                                        {"elbowL", "l_elbow"},
                                                        {"wristL", "l_wrist"},
                                                        {"hipL", "l_hip"},
                                                        {"kneeL", "l_knee"},
                                                        {"ankleL", "l_ankle"},
                                                        {"toeL", "l_toe"},
                                                        {"clavicleR", "r_collar"},
                                                        {"shoulderR", "r_shoulder"},
                                                        {"elbowR", "r_elbow"},
                                                        {"wristR", "r_wrist"},
                                                        {"hipR", "r_hip"},
                                                        {"kneeR", "r_knee"},
                                                        {"ankleR", "r_ankle"},
                                                        {"toeR", "r_toe"}};

// What every convention's humanoid must resolve to, in its own names.
void check_humanoid_roles(const std::map<std::string, std::string>& names, const Skeleton& s,
                          const std::string& prefix = "") {
    const auto roles = roles_of(s);
    const std::map<std::string, std::string> expected = {{"pelvis", "pelvis"},
                                                         {"spine", "spine"},
                                                         {"chest", "chest"},
                                                         {"neck", "neck"},
                                                         {"head", "head"},
                                                         {"left_hip", "hipL"},
                                                         {"left_knee", "kneeL"},
                                                         {"left_ankle", "ankleL"},
                                                         {"left_toe", "toeL"},
                                                         {"left_shoulder", "shoulderL"},
                                                         {"left_elbow", "elbowL"},
                                                         {"left_wrist", "wristL"},
                                                         {"right_hip", "hipR"},
                                                         {"right_knee", "kneeR"},
                                                         {"right_ankle", "ankleR"},
                                                         {"right_toe", "toeR"},
                                                         {"right_shoulder", "shoulderR"},
                                                         {"right_elbow", "elbowR"},
                                                         {"right_wrist", "wristR"}};
    for (const auto& [role, key] : expected)
        CHECK_MESSAGE(roles.at(role) == prefix + names.at(key), role);
}

Skeleton built(SkeletonDesc d) {
    auto s = skeleton_build(d, "humanoid");
    REQUIRE_MESSAGE(s.ok(), (s.ok() ? "" : s.error().message));
    return s.value();
}

}  // namespace

TEST_CASE(
    "roles are found for MotionBuilder (with and without mixamorig:), Bandai and l_hip names") {
    check_humanoid_roles(kMotionBuilder, built(humanoid(kMotionBuilder)));
    check_humanoid_roles(kBandai, built(humanoid(kBandai)));
    check_humanoid_roles(kUnderscore, built(humanoid(kUnderscore)));
    std::map<std::string, std::string> mixamo;
    for (const auto& [k, v] : kMotionBuilder) mixamo[k] = "mixamorig:" + v;
    check_humanoid_roles(kMotionBuilder, built(humanoid(mixamo)), "mixamorig:");
    // Every convention gives the same five parts: the clavicles with the arms.
    auto parts = body_parts_from_rig(built(humanoid(kBandai)));
    REQUIRE(parts.ok());
    REQUIRE(parts.value().size() == 5);
    CHECK(parts.value()[0].bones ==
          std::vector<std::string>{"Hips", "Spine", "Chest", "Neck", "Head"});
    CHECK(parts.value()[2].bones ==
          std::vector<std::string>{"Shoulder_L", "UpperArm_L", "LowerArm_L", "Hand_L"});
    CHECK(parts.value()[4].bones ==
          std::vector<std::string>{"UpperLeg_L", "LowerLeg_L", "Foot_L", "Toes_L"});
}

TEST_CASE("roles named in the data description win over detection, and bad names are refused") {
    std::map<std::string, std::string> names = kBandai;
    names["ankleL"] = "Knoechel_L";  // a name no convention knows
    SkeletonDesc d = humanoid(names);
    CHECK_FALSE(built(d).rig().has(Role::kLeftAnkle));
    d.rig = {{"left_ankle", "Knoechel_L"}};
    const Skeleton s = built(d);
    CHECK(s.joint_name(s.rig().joint(Role::kLeftAnkle)) == "Knoechel_L");
    CHECK(s.describe().rig.size() == 1);
    // Model files keep the named roles with the skeleton; without any they write none.
    const nlohmann::json j = skeleton_to_json(s);
    CHECK(j.at("rig").at("left_ankle") == "Knoechel_L");
    auto back = skeleton_from_json(j, "model");
    REQUIRE(back.ok());
    CHECK(back.value().rig().joint(Role::kLeftAnkle) == s.rig().joint(Role::kLeftAnkle));
    CHECK_FALSE(skeleton_to_json(built(humanoid(kBandai))).contains("rig"));
    d.rig = {{"left_anckle", "Knoechel_L"}};
    auto bad_role = skeleton_build(d, "x.bvh");
    REQUIRE_FALSE(bad_role.ok());
    CHECK(bad_role.error().message.find("unknown role 'left_anckle'") != std::string::npos);
    d.rig = {{"left_ankle", "Ankle_L"}};
    auto bad_joint = skeleton_build(d, "x.bvh");
    REQUIRE_FALSE(bad_joint.ok());
    CHECK(bad_joint.error().message ==
          "x.bvh: rig: left_ankle names joint 'Ankle_L', which skeleton 'humanoid' lacks");
    // The data description's "rig" parses into roles, and an unknown role is named.
    auto cfg = gait_config_parse(nlohmann::json::parse(
                                     R"({"data": {"gaits": [{"name": "walk", "clips": ["w.bvh"]},
                                   {"name": "run", "clips": ["r.bvh"]}],
                         "rig": {"left_ankle": "Foot_L"}}})"),
                                 "c.json");
    REQUIRE_MESSAGE(cfg.ok(), (cfg.ok() ? "" : cfg.error().message));
    REQUIRE(cfg.value().data.rig.size() == 1);
    CHECK(gait_config_to_json(cfg.value())["data"]["rig"]["left_ankle"] == "Foot_L");
    CHECK(cfg.value().data.rig[0].joint == "Foot_L");
    auto bad_cfg =
        gait_config_parse(nlohmann::json::parse(
                              R"({"data": {"gaits": [{"name": "walk", "clips": ["w.bvh"]},
                                   {"name": "run", "clips": ["r.bvh"]}],
                         "rig": {"ankle": "Foot_L"}}})"),
                          "c.json");
    REQUIRE_FALSE(bad_cfg.ok());
    CHECK(bad_cfg.error().message.find("config.data.rig: unknown role 'ankle'") !=
          std::string::npos);
}

TEST_CASE("a skeleton without the roles is refused, naming what is missing and how to name it") {
    auto tiny = asf_read(test::fixture("tiny.asf"));
    REQUIRE(tiny.ok());
    auto st = rig_require(tiny.value(), roles_all(), "training");
    REQUIRE_FALSE(st.ok());
    const std::string& m = st.error().message;
    MESSAGE(m);
    CHECK(m.find("left_ankle") != std::string::npos);
    CHECK(m.find("right_toe") != std::string::npos);
    CHECK(m.find("pelvis,") == std::string::npos);  // the root is found
    CHECK(m.find("\"rig\"") != std::string::npos);
    CHECK(m.find("training") != std::string::npos);
    CHECK_FALSE(leg_chains_find(tiny.value()).ok());
    // Training with the rig's body parts refuses it, naming the roles and the option.
    // (A clip belongs to one gait: the fixture's clip is copied under a second name.)
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("tdbn-test-rig-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::filesystem::path fixtures(TDBN_TEST_FIXTURES);
    std::filesystem::copy_file(fixtures / "tiny.asf", dir / "tiny.asf",
                               std::filesystem::copy_options::overwrite_existing);
    for (const char* name : {"walk.amc", "run.amc"})
        std::filesystem::copy_file(fixtures / "tiny.amc", dir / name,
                                   std::filesystem::copy_options::overwrite_existing);
    GaitConfig cfg;
    cfg.data.skeleton = "tiny.asf";
    cfg.data.gaits = {{"walk", {"walk.amc"}, {}}, {"run", {"run.amc"}, {}}};
    cfg.data.seed_clip.clear();
    cfg.data.seed_frames.clear();
    auto set = training_set_load(dir.string(), cfg);
    std::filesystem::remove_all(dir);
    REQUIRE_FALSE(set.ok());
    const std::string& t = set.error().message;
    MESSAGE(t);
    CHECK(t.find("has no joint for the roles chest, left_shoulder, right_shoulder, left_hip, "
                 "right_hip, needed for the body parts") != std::string::npos);
    CHECK(t.find("option --skeleton") != std::string::npos);
}

TEST_CASE("an extra joint in the leg chain: the legs keep it, leg IK moves the toe through it") {
    const Skeleton s = built(humanoid(kMotionBuilder, true));
    auto legs = leg_chains_find(s);
    REQUIRE_MESSAGE(legs.ok(), (legs.ok() ? "" : legs.error().message));
    const LegChain& left = legs.value()[0];
    CHECK(left.path_length == 5);
    CHECK(s.joint_name(left.path[1]) == "LeftUpLegRoll");
    CHECK(left.length_m == doctest::Approx(0.84));
    CHECK(s.channel_label(left.knee_channel) == "LeftLeg.RX");
    auto parts = body_parts_from_rig(s);
    REQUIRE(parts.ok());
    CHECK(parts.value()[4].bones == std::vector<std::string>{"LeftUpLeg", "LeftUpLegRoll",
                                                             "LeftLeg", "LeftFoot", "LeftToeBase"});
    // Bend the knee a little so the leg is not straight, then ask for the toe 10 cm higher and
    // 5 cm forward.
    std::vector<double> frame(static_cast<std::size_t>(s.channel_count()), 0.0);
    frame[static_cast<std::size_t>(left.knee_channel)] = 20;
    std::vector<Vec3> p(static_cast<std::size_t>(s.joint_count()));
    std::vector<Mat3> r(static_cast<std::size_t>(s.joint_count()));
    fk_pose(s, frame, p, r);
    const Vec3 target = p[static_cast<std::size_t>(left.toe)] + Vec3(0, 0.1, 0.05);
    const double miss = leg_ik_solve(s, left, target, frame, p, r);
    CHECK(miss < 1e-3);
    fk_pose(s, frame, p, r);
    CHECK((p[static_cast<std::size_t>(left.toe)] - target).norm() < 1e-3);
}

TEST_CASE("Bandai Namco files: every role found") {
    const std::string path =
        std::string(TDBN_CMU_DIR_DEFAULT) + "/../bandai/dataset-2/dataset-2_walk_normal_001.bvh";
    if (!std::filesystem::exists(path)) {
        MESSAGE(path << " not found; skipped");
        return;
    }
    auto bvh = bvh_read(path);
    REQUIRE(bvh.ok());
    const Skeleton& s = bvh.value().skeleton;
    CHECK(rig_require(s, roles_all(), "training").ok());
    CHECK(roles_of(s).at("pelvis") == "Hips");
    CHECK(roles_of(s).at("left_ankle") == "Foot_L");
    CHECK(roles_of(s).at("right_shoulder") == "UpperArm_R");
    CHECK(leg_chains_find(s).ok() == true);
}
