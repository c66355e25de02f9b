// BVH as a training source: a hierarchy of six-channel joints under a static root, with bones
// along local X (a rotated rest pose) and Euler angles near their wrap, read by glob, checked for
// one skeleton, encoded by angles relative to each joint's mean rotation, trained on, and written
// back on the same hierarchy.
#include <doctest/doctest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "core/atomic_file.h"
#include "features/pose_features.h"
#include "gait/gait_config.h"
#include "gait/gait_training.h"
#include "mocap/bvh_io.h"
#include "mocap/clip_file.h"
#include "mocap/forward_kinematics.h"
#include "mocap/motion_convert.h"
#include "test_support.h"

using namespace tdbn;

namespace {

// joint_Root (static) -> Hips -> Spine -> Chest -> Neck -> Head and the arms and legs, every joint
// with Xposition Yposition Zposition Zrotation Xrotation Yrotation, bones along local X: the
// Bandai Namco layout, in centimetres. `thigh_cm` sizes the thighs (another bone length).
SkeletonDesc six_channel_rig(double thigh_cm = 40.0) {
    SkeletonDesc d;
    d.name = "six";
    d.convention = EulerConvention::kFirstOutermost;
    d.metres_per_unit = 0.01;
    const std::vector<Channel> six = {Channel::kTx, Channel::kTy, Channel::kTz,
                                      Channel::kRz, Channel::kRx, Channel::kRy};
    const auto add = [&](const std::string& name, const std::string& parent, Vec3 offset) {
        JointDesc j;
        j.name = name;
        for (std::size_t k = 0; k < d.joints.size(); ++k)
            if (d.joints[k].name == parent) j.parent = static_cast<int>(k);
        j.offset = offset;
        j.channels = six;
        d.joints.push_back(j);
    };
    add("joint_Root", "", Vec3::Zero());
    add("Hips", "joint_Root", Vec3(0, 90, 0));
    add("Spine", "Hips", Vec3(15, 0, 0));
    add("Chest", "Spine", Vec3(10, 0, 0));
    add("Neck", "Chest", Vec3(16, 0, 0));
    add("Head", "Neck", Vec3(6, 0, 0));
    for (const char* side : {"_L", "_R"}) {
        const double z = side[1] == 'L' ? 1 : -1;
        const std::string s = side;
        add("Shoulder" + s, "Chest", Vec3(13, 0, 5 * z));
        add("UpperArm" + s, "Shoulder" + s, Vec3(5, 0, 0));
        add("LowerArm" + s, "UpperArm" + s, Vec3(28, 0, 0));
        add("Hand" + s, "LowerArm" + s, Vec3(24, 0, 0));
        add("UpperLeg" + s, "Hips", Vec3(0, 0, 9 * z));
        add("LowerLeg" + s, "UpperLeg" + s, Vec3(thigh_cm, 0, 0));
        add("Foot" + s, "LowerLeg" + s, Vec3(41, 0, 0));
        add("Toes" + s, "Foot" + s, Vec3(12, 0, 0));
    }
    d.joints.back().end_site = Vec3(5, 0, 0);
    return d;
}

// `frames` of a stride at `hz`: position channels repeat the offsets, the hips travel along z at
// `speed` cm per frame and turn to face `heading`; every joint's angles sit near where Euler angles
// wrap (Z rotations about 180 degrees, crossing it), as the Bandai spine's do.
Motion stride(const Skeleton& s, int frames, double hz, double speed, double heading) {
    Motion m;
    m.fps = 30;
    m.values = Eigen::MatrixXd::Zero(s.channel_count(), frames);
    const int hips = s.find_joint("Hips");
    for (int t = 0; t < frames; ++t) {
        const double phase = 2 * M_PI * hz * t / m.fps;
        for (int j = 0; j < s.joint_count(); ++j) {
            const int c = s.channel_begin(j);
            for (int k = 0; k < 3; ++k) m.values(c + k, t) = s.offset(j)[k];
            if (j == 0) continue;
            const double sway = std::sin(phase + j);
            m.values(c + 3, t) = j == hips ? 90 + 3 * sway : 178 + 6 * sway;  // Z: wraps at 180
            m.values(c + 4, t) = 10 * std::cos(phase + 2 * j);
            m.values(c + 5, t) = (j == hips ? heading : -20) + 15 * sway;
        }
        m.values(s.channel_begin(hips) + 2, t) = speed * t;
        m.values(s.channel_begin(hips) + 1, t) = 90 + 2 * std::sin(2 * phase);
    }
    // Angles as a BVH exporter writes them: each in (-180, 180].
    for (int c = 0; c < s.channel_count(); ++c)
        if (channel_is_rotation(s.channel(c)))
            for (int t = 0; t < frames; ++t) m.values(c, t) = std::remainder(m.values(c, t), 360.0);
    return m;
}

Skeleton rig_skeleton(double thigh_cm = 40.0) {
    auto s = skeleton_build(six_channel_rig(thigh_cm), "six");
    REQUIRE_MESSAGE(s.ok(), (s.ok() ? "" : s.error().message));
    return s.value();
}

// Every joint's world position in every frame, metres.
Eigen::MatrixXd joint_points(const Skeleton& s, const Motion& m) { return fk_motion_points(s, m); }

void write_clip(const std::string& path, const Skeleton& s, const Motion& m) {
    auto text = bvh_format(s, m);
    REQUIRE(text.ok());
    REQUIRE(file_write_atomic(path, text.value()).ok());
}

}  // namespace

TEST_CASE("relative angles: a six-channel rig with a rotated rest pose round-trips exactly") {
    const Skeleton s = rig_skeleton();
    CHECK(rig_root_joint(s) == s.find_joint("Hips"));
    const Motion m = stride(s, 90, 1.0, 3.0, 180.0);
    auto layout = feature_layout_build(s, {}, false, 1, AngleEncoding::kRelative);
    REQUIRE(layout.ok());
    FeatureLayout l = layout.value();
    // Only rotations are features: 21 joints below the static root, three angles each.
    CHECK(l.feature_count() == 21 * 3);
    CHECK(l.relative.size() == 21);
    Eigen::VectorXd fill = m.values.rowwise().mean();
    relative_references_fit(l, {m}, fill);
    relative_references_set(l, {fill.data(), static_cast<std::size_t>(fill.size())});
    const Eigen::MatrixXd f = features_from_motion(l, m);

    // Nothing wraps: the raw Z angles jump by about 360 degrees between frames, the features
    // never by more than a few degrees.
    double raw_jump = 0, feature_jump = 0;
    for (int t = 1; t < m.frame_count(); ++t) {
        raw_jump =
            std::max(raw_jump, (m.values.col(t) - m.values.col(t - 1)).cwiseAbs().maxCoeff());
        feature_jump = std::max(feature_jump, (f.col(t) - f.col(t - 1)).cwiseAbs().maxCoeff());
    }
    CHECK(raw_jump > 300);
    CHECK(feature_jump < 10);
    CHECK(f.cwiseAbs().maxCoeff() < 45);

    // Decoded into a frame of the training mean, the pose is the captured one (the hips' heading,
    // which the relative encoding leaves to root motion, set back from the capture).
    Motion back = m;
    for (int t = 0; t < m.frame_count(); ++t) {
        Eigen::VectorXd frame = fill;
        for (int k = 0; k < l.feature_count(); ++k) frame[l.channel[k]] = f(k, t);
        relative_angles_to_channels(l, {frame.data(), static_cast<std::size_t>(frame.size())});
        std::span<double> span(frame.data(), static_cast<std::size_t>(frame.size()));
        root_turn_to_heading(l.root, root_heading(l.root, m.frame(t)), span, nullptr);
        for (int c = 0; c < s.channel_count(); ++c)
            if (channel_is_rotation(s.channel(c))) back.values(c, t) = frame[c];
    }
    CHECK((joint_points(s, back) - joint_points(s, m)).cwiseAbs().maxCoeff() < 1e-9);
}

TEST_CASE("the Euler encoding of the paper is unchanged on an Acclaim skeleton by default") {
    const Skeleton s = rig_skeleton();
    CHECK(angle_encoding_resolve(AngleEncoding::kAuto, s) == AngleEncoding::kRelative);
    auto l = feature_layout_build(s, {}, false, 1, AngleEncoding::kEuler);
    REQUIRE(l.ok());
    const Motion m = stride(s, 10, 1.0, 3.0, 0.0);
    const Eigen::MatrixXd f = features_from_motion(l.value(), m);
    for (int k = 0; k < l.value().feature_count(); ++k)
        CHECK(f.row(k) == m.values.row(l.value().channel[k]));
}

TEST_CASE(
    "BVH clips by glob: one skeleton, held-out clips never trained on, written back as read") {
    const std::string dir = (std::filesystem::temp_directory_path() /
                             ("tdbn-test-bvh-training-" + std::to_string(::getpid())))
                                .string();
    std::filesystem::create_directories(dir);
    const Skeleton s = rig_skeleton();
    write_clip(dir + "/set_walk_01.bvh", s, stride(s, 60, 1.0, 4.0, 0.0));
    write_clip(dir + "/set_walk_02.bvh", s, stride(s, 60, 1.0, -4.0, 180.0));
    write_clip(dir + "/set_walk_03.bvh", s, stride(s, 60, 1.0, 4.0, 0.0));
    write_clip(dir + "/set_run_01.bvh", s, stride(s, 40, 1.6, 10.0, 0.0));
    write_clip(dir + "/set_run_02.bvh", s, stride(s, 40, 1.6, -10.0, 180.0));
    const Skeleton longer = rig_skeleton(44.0);
    write_clip(dir + "/other_walk_01.bvh", longer, stride(longer, 60, 1.0, 4.0, 0.0));

    auto cfg = gait_config_load(std::string(TDBN_TEST_FIXTURES) + "/quick.json");
    REQUIRE(cfg.ok());
    GaitConfig c = cfg.value();
    c.data.skeleton = "set_walk_01.bvh";
    c.data.fps = 30;
    c.data.gaits = {{"walk", {"set_walk_*.bvh"}, {"set_walk_03.bvh"}}, {"run", {"set_run_*"}, {}}};
    c.data.seed_clip.clear();
    c.data.seed_frames.clear();
    c.model.frame_step = 1;
    c.parts.clear();  // the rig's five parts
    auto set = training_set_load(dir, c);
    REQUIRE_MESSAGE(set.ok(), (set.ok() ? "" : set.error().message));
    const TrainingSet& t = set.value();
    CHECK(t.clips.files == std::vector<std::string>{"set_walk_01.bvh", "set_walk_02.bvh",
                                                    "set_run_01.bvh", "set_run_02.bvh"});
    auto held = held_out_load(dir, c, t.skeleton);
    REQUIRE(held.ok());
    CHECK(held.value().files == std::vector<std::string>{"set_walk_03.bvh"});

    SUBCASE("a clip with another bone length is refused, naming it and the joint") {
        GaitConfig bad = c;
        bad.data.gaits[0].clips.push_back("other_walk_01.bvh");
        auto r = training_set_load(dir, bad);
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().message.find("other_walk_01.bvh") != std::string::npos);
        CHECK(r.error().message.find("LowerLeg_L") != std::string::npos);
    }
    SUBCASE("a pattern that matches nothing is refused, naming it") {
        GaitConfig bad = c;
        bad.data.gaits[1].clips = {"set_jog_*.bvh"};
        auto r = training_set_load(dir, bad);
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().message.find("set_jog_*.bvh") != std::string::npos);
        CHECK(r.error().message.find("matches no file") != std::string::npos);
    }
    SUBCASE("an AMC clip on a BVH skeleton is refused") {
        auto r = clip_read(std::string(TDBN_TEST_FIXTURES) + "/tiny.amc", t.skeleton);
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().message.find("ASF") != std::string::npos);
    }
    SUBCASE("a model trained on it writes BVH on the clips' hierarchy and channel order") {
        auto model = gait_train(t, c, Variant::kOriginal, 1, 1, {}, nullptr);
        REQUIRE_MESSAGE(model.ok(), (model.ok() ? "" : model.error().message));
        CHECK(model.value().layout.angles == AngleEncoding::kRelative);
        Motion out;
        out.fps = 30;
        out.values = Eigen::MatrixXd::Zero(s.channel_count(), 5);
        for (int f = 0; f < 5; ++f) out.values.col(f) = model.value().fill;
        auto text = motion_bvh_text(model.value().skeleton, out);
        REQUIRE(text.ok());
        auto read = bvh_parse(text.value(), "written.bvh");
        REQUIRE(read.ok());
        const Status same = bvh_same_skeleton(t.skeleton, read.value().skeleton, "written.bvh");
        CHECK_MESSAGE(same.ok(), (same.ok() ? "" : same.error().message));
        for (int k = 0; k < t.skeleton.channel_count(); ++k)
            CHECK(read.value().skeleton.channel(k) == t.skeleton.channel(k));
        CHECK_FALSE(motion_amc_text(model.value().skeleton, out).ok());
    }
    std::filesystem::remove_all(dir);
}
