// BVH rigs through the pose features (features/pose_features.h): a hierarchy of six-channel joints
// under a static root, with bones along local X (a rotated rest pose) and Euler angles near their
// wrap, encoded by angles relative to each joint's mean rotation; the paper's Euler encoding kept
// on an Acclaim skeleton.
#include <doctest/doctest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "core/atomic_file.h"
#include "features/pose_features.h"
#include "mocap/bvh_io.h"
#include "mocap/clip_file.h"
#include "mocap/forward_kinematics.h"
#include "mocap/motion_convert.h"
#include "support/six_channel_rig.h"
#include "test_support.h"

using namespace tdbn;

using namespace tdbn::test;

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
