// A six-channel BVH rig in the Bandai Namco layout, strides on it, and its clips written as BVH
// (the pose features' and the BVH training set's tests).
#pragma once

#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "core/atomic_file.h"
#include "mocap/bvh_io.h"
#include "mocap/forward_kinematics.h"
#include "mocap/skeleton.h"

namespace tdbn::test {

// joint_Root (static) -> Hips -> Spine -> Chest -> Neck -> Head and the arms and legs, every joint
// with Xposition Yposition Zposition Zrotation Xrotation Yrotation, bones along local X: the
// Bandai Namco layout, in centimetres. `thigh_cm` sizes the thighs (another bone length).
inline SkeletonDesc six_channel_rig(double thigh_cm = 40.0) {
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
inline Motion stride(const Skeleton& s, int frames, double hz, double speed, double heading) {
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

inline Skeleton rig_skeleton(double thigh_cm = 40.0) {
    auto s = skeleton_build(six_channel_rig(thigh_cm), "six");
    REQUIRE_MESSAGE(s.ok(), (s.ok() ? "" : s.error().message));
    return s.value();
}

// Every joint's world position in every frame, metres.
inline Eigen::MatrixXd joint_points(const Skeleton& s, const Motion& m) {
    return fk_motion_points(s, m);
}

inline void write_clip(const std::string& path, const Skeleton& s, const Motion& m) {
    auto text = bvh_format(s, m);
    REQUIRE(text.ok());
    REQUIRE(file_write_atomic(path, text.value()).ok());
}

}  // namespace tdbn::test
